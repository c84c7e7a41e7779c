// The pieces of CheckProgram, one file each. Private to lib/resolve.
#pragma once

#include <string>
#include <vector>

#include "tcc/model/project.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::resolve {

bool CheckSkill(const model::Skill& skill, const model::Project& project, DiagnosticEngine& diags);
bool CheckAtomicSkills(const model::Project& project, DiagnosticEngine& diags);
bool CheckWorkflow(const model::Workflow& wf, const model::Project& project,
                   DiagnosticEngine& diags);
bool CheckSubworkflowCycles(const model::Project& project, DiagnosticEngine& diags);

/// The shipped profiles that run \p call (for "which profiles have it" notes).
std::vector<std::string> ProfilesWith(const model::Project& project, std::string_view call);

}  // namespace tcc::resolve
