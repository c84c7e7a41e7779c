// Lookups and names of the bundle model.
#include "tcc/model/bundle.h"

#include "find_by_name.h"

namespace tcc::bundle {

using model::FindByName;

const State* Fsm::FindState(std::string_view name) const { return FindByName(states, name); }
const Transition* Fsm::FindTransition(std::string_view from, std::string_view on) const {
  for (const Transition& t : transitions) {
    if (t.from == from && t.on == on) return &t;
  }
  return nullptr;
}
const Param* Task::FindParam(std::string_view name) const { return FindByName(params, name); }
const WorkflowNode* Workflow::FindNode(std::string_view name) const {
  return FindByName(nodes, name);
}
const Part* Bundle::FindPart(std::string_view name) const { return FindByName(parts, name); }
const Task* Bundle::FindTask(std::string_view name) const { return FindByName(tasks, name); }
const Tool* Bundle::FindTool(std::string_view name) const { return FindByName(tools, name); }
const Param* Bundle::FindFlow(std::string_view name) const { return FindByName(flow, name); }

const std::vector<RuntimeName>& RuntimeNames() {
  using model::Type;
  using model::ValueKind;
  static const std::vector<RuntimeName> kNames = {
      {"tcp", Type{ValueKind::kPose, {}, false}},
      {"force", Type{ValueKind::kVec3, model::dim::kForce, false}},
      {"torque", Type{ValueKind::kVec3, model::dim::kTorque, false}},
      {"gripper_closed", Type{ValueKind::kBool, {}, false}},
      {"holding", Type{ValueKind::kString, {}, false}},
      {"time", Type{ValueKind::kScalar, model::dim::kTime, false}},
      {"last_outcome", Type{ValueKind::kString, {}, false}}};
  return kNames;
}

std::string_view MonitorKindName(Monitor::Kind kind) {
  switch (kind) {
    case Monitor::Kind::kReached:
      return "reached";
    case Monitor::Kind::kForceAbove:
      return "force_above";
    case Monitor::Kind::kTorqueAbove:
      return "torque_above";
    case Monitor::Kind::kDepthReached:
      return "depth_reached";
    case Monitor::Kind::kTimeout:
      return "timeout";
    case Monitor::Kind::kCollision:
      return "collision";
    case Monitor::Kind::kGripper:
      return "gripper";
    case Monitor::Kind::kCondition:
      return "condition";
  }
  return "?";
}

std::string_view StateKindName(State::Kind kind) {
  switch (kind) {
    case State::Kind::kSkill:
      return "skill";
    case State::Kind::kDialog:
      return "dialog";
    case State::Kind::kFinal:
      return "final";
    case State::Kind::kBlock:
      return "block";
    case State::Kind::kDecision:
      return "decision";
    case State::Kind::kCommand:
      return "command";
  }
  return "?";
}

}  // namespace tcc::bundle
