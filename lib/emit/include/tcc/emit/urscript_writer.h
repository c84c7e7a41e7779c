// URScript programs for Universal Robots arms (README "tcc compile"): one program per bundle,
// movel on p[x, y, z, rx, ry, rz] (metres, rotation vector), force_mode for guarded, insertion
// and pressing states, the gripper and the screwdriver through digital outputs, timeouts and
// progress messages.
#pragma once

#include <string>
#include <vector>

#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::emit {

struct UrScriptInput {
  const model::Project* project = nullptr;
  const model::ResolvedProgram* program = nullptr;
  std::vector<std::string> order;  // instance paths in the order they run
  std::string source_hash;
  std::string profile;
};

/// The program text, printed from each instance's resolved state machine (TaskInstance::fsm:
/// constants and checked residual trees); nothing is checked or folded here. States the arm
/// cannot run (no such atomic skill on a UR: recognize) become a stop with a message, and a
/// note says so.
std::string WriteUrScript(const UrScriptInput& input, DiagnosticEngine& diags);

}  // namespace tcc::emit
