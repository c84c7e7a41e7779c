// The skill bundle as the runner sees it: the bundle model of lib/model (tcc/model/bundle.h),
// which the runner's reader fills and its executor runs. The names are the runner's too.
#pragma once

#include "tcc/model/bundle.h"

namespace tcc::runtime {

using bundle::Agent;
using bundle::Bundle;
using bundle::BValue;
using bundle::Call;
using bundle::CallArg;
using bundle::Condition;
using bundle::Config;
using bundle::Cylinder;
using bundle::Fsm;
using bundle::kAborted;
using bundle::kDepthTolerance;
using bundle::kPreempted;
using bundle::Monitor;
using bundle::MonitorKindName;
using bundle::Param;
using bundle::Part;
using bundle::Robot;
using bundle::State;
using bundle::StateKindName;
using bundle::Task;
using bundle::Tool;
using bundle::Transition;
using bundle::Workflow;
using bundle::WorkflowNode;

}  // namespace tcc::runtime
