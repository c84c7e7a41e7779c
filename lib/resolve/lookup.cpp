// Controller profiles and skills named on the command line, found in the project.
#include "tcc/resolve/resolve.h"
#include "tcc/support/strings.h"

namespace tcc::resolve {

namespace {

std::vector<std::string> ProfileNames(const std::vector<model::ControllerProfile>& profiles) {
  std::vector<std::string> names;
  for (const auto& p : profiles) names.push_back(p.name);
  return names;
}

void UnknownProfile(const std::string& name, const std::vector<std::string>& names,
                    DiagnosticEngine& diags) {
  std::string guess = ClosestMatch(name, names);
  diags.Report(DiagCode::kUnknownProfile, SourceLoc{},
               "unknown controller profile " + Quote(name) + " (profiles: " + Join(names, ", ") +
                   ")" + (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
}

}  // namespace

const model::ControllerProfile* FindProfile(const model::Project& project, const std::string& name,
                                            DiagnosticEngine& diags) {
  const model::ControllerProfile* profile = project.FindProfile(name);
  if (!profile) UnknownProfile(name, ProfileNames(project.profiles), diags);
  return profile;
}

std::vector<const model::Skill*> SkillsToExport(const model::Project& project,
                                                const std::vector<std::string>& names,
                                                const std::string& path, DiagnosticEngine& diags) {
  std::vector<const model::Skill*> skills;
  for (const std::string& name : names) {
    if (const model::Skill* s = project.FindSkill(name)) {
      skills.push_back(s);
      continue;
    }
    std::vector<std::string> own;
    for (const auto& s : project.skills) {
      if (s.loc.file == project.entry_file) own.push_back(s.name);
    }
    std::string guess = ClosestMatch(name, own);
    diags.Report(DiagCode::kUnknownSkill, SourceLoc{},
                 "--skill " + Quote(name) + ": " + Quote(path) + " defines no such skill" +
                     (guess.empty() ? (own.empty() ? "" : " (it defines " + Join(own, ", ") + ")")
                                    : "; did you mean " + Quote(guess) + "?"));
  }
  if (names.empty()) {
    for (const auto& s : project.skills) {
      if (s.loc.file == project.entry_file) skills.push_back(&s);
    }
    if (skills.empty()) {
      diags.Report(DiagCode::kTeachingExportUnsupported,
                   SourceLoc{project.entry_file, 1, 1, 1, "/"},
                   Quote(path) +
                       " defines no skills to export (skills its imports define are exported with "
                       "--skill NAME)");
    }
  }
  return skills;
}

}  // namespace tcc::resolve
