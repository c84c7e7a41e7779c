// teachingPlugin import (task file -> load::ReadTeachingTasks -> resolve checks -> tcc YAML)
// and export (tcc file -> load + checks -> emit::WriteTeachingTasks).
#include "tcc/pipeline/teaching.h"

#include <filesystem>

#include "tcc/emit/skill_yaml.h"
#include "tcc/emit/teaching_writer.h"
#include "tcc/load/document.h"
#include "tcc/load/input_file.h"
#include "tcc/resolve/resolve.h"
#include "tcc/support/file_system.h"

namespace tcc::pipeline {

namespace {

std::vector<std::string> Header(const std::string& path,
                                const std::vector<load::TeachingTask>& tasks) {
  bool current = false, legacy = false;
  for (const auto& t : tasks)
    (t.format == load::TeachingFormat::kCurrent ? current : legacy) = true;
  std::string format = current && legacy ? "2019 and 2017 formats"
                       : legacy          ? "2017 format"
                                         : "2019 format";
  // Only the file's name: outputs never depend on where the input lies.
  std::string file = std::filesystem::path(path).filename().generic_string();
  return {
      "Imported from the teachingPlugin task file " + file + " (" + format +
          ") by tcc import teaching.",
      "Expressions keep the plugin's dialect: metres, and degrees for angles (spec/teaching.md)."};
}

}  // namespace

TeachingImportResult RunTeachingImport(const std::string& path,
                                       const TeachingImportOptions& options, SourceManager& sources,
                                       DiagnosticEngine& diags) {
  TeachingImportResult result;
  FileId file = load::ReadInputFile(path, sources, diags);
  if (file == kNoFile) return result;
  size_t errors_before = diags.error_count();
  // The standard library as `tcc check` loads it (atomic skills, profiles, ...), so that the
  // imported tasks are checked as the written file will be.
  InMemoryFileSystem library_fs;
  library_fs.Add("teaching-import.yaml", "tcc: 1\nname: teaching_import\n");
  load::LoadOptions lo;
  lo.file_system = &library_fs;
  lo.load_meshes = false;
  std::optional<model::Project> project =
      load::LoadProject("teaching-import.yaml", lo, sources, diags);
  if (!project) return result;
  const model::ControllerProfile* profile = resolve::FindProfile(*project, options.profile, diags);
  if (!profile) return result;
  std::optional<model::Node> root = load::ParseYaml(sources, file, diags);
  if (!root) return result;
  load::TeachingReadOptions read;
  read.profile = profile;
  std::optional<load::TeachingImport> imported = load::ReadTeachingTasks(*root, read, diags);
  if (!imported || diags.error_count() != errors_before) return result;

  // What `tcc check` would say about the output, but at the places in the task file.
  load::AddTeachingImport(*project, *imported);
  project->cell.controller = options.profile;
  resolve::ResolveOptions ro;
  ro.profile = options.profile;
  resolve::CheckProgram(*project, ro, diags);

  emit::SkillYamlOptions wo;
  wo.header = Header(path, imported->tasks);
  wo.project_name = load::TeachingIdentifier(std::filesystem::path(path).stem().generic_string());
  wo.controller = options.profile;
  result.yaml = emit::WriteSkillYaml(imported->skills, imported->masters, wo);
  result.tasks = imported->tasks;
  result.converted = true;
  return result;
}

TeachingExportResult RunTeachingExport(const std::string& path,
                                       const TeachingExportOptions& options, SourceManager& sources,
                                       DiagnosticEngine& diags) {
  TeachingExportResult result;
  std::optional<model::Project> project = load::LoadProject(path, options.load, sources, diags);
  if (!project || diags.has_errors()) return result;
  std::string profile_name = !options.profile.empty()            ? options.profile
                             : !project->cell.controller.empty() ? project->cell.controller
                                                                 : kTeachingProfile;
  const model::ControllerProfile* profile = resolve::FindProfile(*project, profile_name, diags);
  if (!profile) return result;
  resolve::ResolveOptions ro;
  ro.profile = profile_name;
  if (!resolve::CheckProgram(*project, ro, diags)) return result;

  std::vector<const model::Skill*> skills =
      resolve::SkillsToExport(*project, options.skills, path, diags);
  if (diags.has_errors()) return result;
  std::optional<std::string> yaml =
      emit::WriteTeachingTasks(skills, project->masters, *profile, diags);
  if (!yaml || diags.has_errors()) return result;
  result.yaml = std::move(*yaml);
  result.written = true;
  return result;
}

}  // namespace tcc::pipeline
