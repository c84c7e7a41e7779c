// Graphviz DOT of the workflow and of composed skills (deterministic: nodes and edges in
// definition order, quoted identifiers).
#pragma once

#include <string>

#include "tcc/model/resolved.h"
#include "tcc/model/skill.h"

namespace tcc::emit {

/// The flat workflow (task instances, decisions, merges, finals).
std::string WorkflowDot(const std::string& name, const model::FlatWorkflow& workflow,
                        const std::vector<std::string>& linear_order);

/// A skill's state machine: states (with the atomic skill they run) and transitions labelled
/// with their events and calls.
std::string SkillDot(const model::Skill& skill);

}  // namespace tcc::emit
