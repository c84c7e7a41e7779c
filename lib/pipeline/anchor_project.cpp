// `tcc anchor`: load (lib/load), anchor (lib/plan), write (lib/emit) (spec/anchor.md).
#include "tcc/emit/anchor_writer.h"
#include "tcc/load/world.h"
#include "tcc/pipeline/anchor.h"
#include "tcc/plan/anchor.h"

namespace tcc::pipeline {

std::optional<AnchoredProject> AnchorProject(const model::Project& project,
                                             const std::string& world_path, SourceManager& sources,
                                             DiagnosticEngine& diags) {
  std::string path = world_path.empty() ? project.world : world_path;
  if (path.empty()) {
    SourceLoc loc;
    loc.file = project.entry_file;
    loc.line = 1;
    loc.column = 1;
    diags.Report(DiagCode::kNoWorldModel, loc,
                 "no world file to anchor to: add 'world: <file>' to the workflow or pass --world");
    return std::nullopt;
  }
  SourceLoc referrer = world_path.empty() ? project.world_loc : SourceLoc{};
  std::optional<model::WorldModel> world = load::LoadWorldFile(path, referrer, sources, diags);
  if (!world) return std::nullopt;
  std::optional<model::Anchoring> anchoring = plan::Anchor(project, *world, diags);
  if (!anchoring) return std::nullopt;
  return AnchoredProject{std::move(*world), std::move(*anchoring)};
}

AnchorRunOutput RunAnchor(const std::string& path, const AnchorRunOptions& options,
                          SourceManager& sources, DiagnosticEngine& diags) {
  AnchorRunOutput out;
  size_t errors = diags.error_count();
  std::optional<model::Project> project = load::LoadProject(path, options.load, sources, diags);
  if (!project || diags.error_count() > errors || diags.has_fatal()) return out;
  if (project->templates.empty()) {
    SourceLoc loc;
    loc.file = project->entry_file;
    loc.line = 1;
    loc.column = 1;
    diags.Report(DiagCode::kMissingField, loc, "the workflow has no 'templates:' to anchor");
    return out;
  }
  std::optional<AnchoredProject> anchored = AnchorProject(*project, options.world, sources, diags);
  if (!anchored) return out;
  out.anchored = true;
  out.complete = anchored->anchoring.complete && diags.error_count() == errors;
  out.text = options.format == AnchorFormat::kJson
                 ? emit::AnchoringJson(*project, anchored->world, anchored->anchoring)
                 : emit::AnchoringText(*project, anchored->world, anchored->anchoring);
  return out;
}

}  // namespace tcc::pipeline
