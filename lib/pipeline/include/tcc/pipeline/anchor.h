// `tcc anchor`: a workflow's part templates anchored to the parts of a world file and the grid
// placements of area goals (spec/anchor.md).
#pragma once

#include <optional>
#include <string>

#include "tcc/load/project_loader.h"
#include "tcc/model/anchor.h"
#include "tcc/model/project.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct AnchoredProject {
  model::WorldModel world;
  model::Anchoring anchoring;
};

/// Reads the world file (\p world_path, else the project's `world:`) and anchors the project's
/// templates to it. nullopt when there is no world file, it has errors, or its types do not
/// fit the ontology; an incomplete anchoring is returned after its anchor-incomplete errors.
std::optional<AnchoredProject> AnchorProject(const model::Project& project,
                                             const std::string& world_path, SourceManager& sources,
                                             DiagnosticEngine& diags);

enum class AnchorFormat { kJson, kText };

struct AnchorRunOptions {
  load::LoadOptions load;
  std::string world;  // overrides the workflow's `world:` when not empty
  AnchorFormat format = AnchorFormat::kJson;
};

struct AnchorRunOutput {
  bool anchored = false;  // an assignment was attempted (the inputs had no errors)
  bool complete = false;
  std::string text;  // for stdout; empty unless anchored
};

/// `tcc anchor FILE [--world W]`: loads, anchors and renders the assignment, its cost and the
/// placements (or, when incomplete, the unserved templates).
AnchorRunOutput RunAnchor(const std::string& path, const AnchorRunOptions& options,
                          SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::pipeline
