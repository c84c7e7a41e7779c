// Reading teachingPlugin task files (spec/teaching.md): the plugin's current (2019) format and
// the older 2017 one, into tcc skills (task models) and model masters.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/node.h"
#include "tcc/model/project.h"
#include "tcc/model/skill.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::load {

enum class TeachingFormat {
  kCurrent,     // models with master_name and pos, parameters with param_type (2019)
  kLegacy2017,  // models with rname and pos_x..rot_z, parameters with elem_num and "values" text
};

/// "2019" or "2017".
std::string_view TeachingFormatName(TeachingFormat f);

struct TeachingReadOptions {
  /// Maps positional arguments to argument names. Required.
  const model::ControllerProfile* profile = nullptr;
};

struct TeachingTask {
  std::string skill;  // the tcc name of the skill made from it
  TeachingFormat format = TeachingFormat::kCurrent;
  SourceLoc loc;
};

struct TeachingImport {
  std::vector<model::Skill> skills;  // one per task, in file order
  std::vector<model::ModelMaster> masters;
  std::vector<TeachingTask> tasks;
};

/// Reads a parsed teachingPlugin task file (a YAML sequence of task mappings). Every problem
/// is reported at its line and column; returns nullopt when the file is not a task list.
/// Skills come back with `teaching_dialect` set and every number kept as written.
std::optional<TeachingImport> ReadTeachingTasks(const model::Node& root,
                                                const TeachingReadOptions& options,
                                                DiagnosticEngine& diags);

/// The tcc identifier made from a plugin name: "pick and place" -> "pick_and_place".
std::string TeachingIdentifier(std::string_view name);

/// Adds the imported skills and masters to \p project (the standard library, say), replacing
/// its own of the same names, as the written file's definitions will when it is loaded.
void AddTeachingImport(model::Project& project, const TeachingImport& imported);

}  // namespace tcc::load
