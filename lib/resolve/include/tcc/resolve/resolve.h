// Resolution (spec/resolve.md): the static checks of skills and workflows, and the value of
// every parameter of every task instance with its provenance. Precedence (param_values.cpp):
// an explicit value > a flow binding > inference (the task context) > a derivation table > the
// default; a primary parameter with no value is an error unless it may be taught at run time.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::resolve {

struct ResolveOptions {
  /// The controller profile to check against; empty: the cell's (`cell.controller`), or sim.
  std::string profile;
};

/// Checks every skill, workflow and task of \p project (teachingPlugin's pre-run validity
/// list and more, spec/resolve.md "Checks"). Returns false when an error was reported.
bool CheckProgram(const model::Project& project, const ResolveOptions& options,
                  DiagnosticEngine& diags);

/// Resolves every task instance. \p contexts gives, per task name, its context and selected
/// skill (from the geometry and inference stages); tasks missing there use their `skill:`.
model::ResolvedProgram ResolveProgram(const model::Project& project,
                                      const std::map<std::string, model::TaskContext>& contexts,
                                      const ResolveOptions& options, DiagnosticEngine& diags);

/// The profile the program is checked against (options, then the cell, then "sim").
std::string SelectedProfile(const model::Project& project, const ResolveOptions& options);

/// The controller profile \p name (from the command line), or nullptr after reporting
/// unknown-profile with the profiles there are.
const model::ControllerProfile* FindProfile(const model::Project& project, const std::string& name,
                                            DiagnosticEngine& diags);

/// The skills to export (`tcc export teaching`): those \p names gives (`--skill`, any skill of
/// the project), else every skill the entry file \p path itself defines. A name the project
/// does not define is unknown-skill; no skill to export is teaching-export-unsupported.
std::vector<const model::Skill*> SkillsToExport(const model::Project& project,
                                                const std::vector<std::string>& names,
                                                const std::string& path, DiagnosticEngine& diags);

}  // namespace tcc::resolve
