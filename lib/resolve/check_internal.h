// The pieces of CheckProgram, one file each. Private to lib/resolve.
#pragma once

#include <string>
#include <vector>

#include "tcc/model/project.h"
#include "tcc/support/diagnostic_engine.h"

#include "scope.h"

namespace tcc::resolve {

/// A skill's static scope (SkillScope) and the run-time names (bundle::RuntimeNames): what a
/// state's conditions and condition monitors may read.
Scope BlockScope(const model::Skill& skill, const model::Project& project);

bool CheckSkill(const model::Skill& skill, const model::Project& project, DiagnosticEngine& diags);
bool CheckAtomicSkills(const model::Project& project, DiagnosticEngine& diags);
bool CheckWorkflow(const model::Workflow& wf, const model::Project& project,
                   DiagnosticEngine& diags);
bool CheckSubworkflowCycles(const model::Project& project, DiagnosticEngine& diags);

/// The action block around a state's activity: its exit calls, monitors, pre- and
/// postconditions and a dialog's default (check_blocks.cpp).
bool CheckActionBlock(const model::Skill& skill, const model::SkillNode& n,
                      const model::Project& project, DiagnosticEngine& diags);
/// A state of \p skill that calls the skill \p callee: its arguments bind the callee's
/// parameters.
bool CheckSkillCall(const model::Skill& skill, const model::SkillNode& n,
                    const model::Skill& callee, const model::Project& project,
                    DiagnosticEngine& diags);
/// Skills that call themselves, directly or through others (TCC0937).
bool CheckSkillCallCycles(const model::Project& project, DiagnosticEngine& diags);
/// The skill a call state runs as a nested block: nullptr when \p call names an atomic skill
/// or a controller command (those come first).
const model::Skill* CalledSkill(const model::Project& project, std::string_view call);
/// The outcomes of \p skill's final states, in order.
std::vector<std::string> FinalOutcomes(const model::Skill& skill);
/// Every outcome a call state may end on besides the reserved ones: its activity's events (a
/// called skill's final outcomes), its monitors' events and its conditions' outcomes.
std::vector<std::string> StateOutcomes(const model::Project& project, const model::SkillNode& n);
/// The answers a wait_user state offers: the events it has an exit for, and abort.
std::vector<std::string> DialogChoices(const model::Project& project, const model::Skill& skill,
                                       const model::SkillNode& n);

/// An argument of a call state that names no parameter of what it calls (\p callee: "skill
/// 'x'", "atomic skill 'y'"), with the closest of \p names as a fix-it (TCC0904's family).
void ReportNoSuchParam(const model::Argument& arg, const std::string& callee,
                       const std::vector<std::string>& names, DiagnosticEngine& diags);

/// The shipped profiles that run \p call (for "which profiles have it" notes).
std::vector<std::string> ProfilesWith(const model::Project& project, std::string_view call);

}  // namespace tcc::resolve
