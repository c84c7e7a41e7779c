// `tcc compile`: the whole pipeline, writing the bundle and the other outputs (spec/bundle.md).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "tcc/load/project_loader.h"
#include "tcc/pipeline/plan.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

/// The stage after which RunCompile ends without writing anything (`tcc compile --stop-after`),
/// in pipeline order; kNone runs the whole pipeline.
enum class StopAfter { kNone, kLoad, kCheck, kResolve };

struct CompileOptions {
  load::LoadOptions load;
  std::string output_dir;
  /// Which outputs to write: bundle, urscript, dot, gltf, report (empty: all).
  std::set<std::string> emit;
  StopAfter stop_after = StopAfter::kNone;
  std::string profile;
  AssemblyOptions assembly;  // its `load` is not used
  /// The world file templated parts are anchored to; empty: the workflow's `world:`.
  std::string world;
};

struct CompileResult {
  std::vector<std::string> written;  // paths relative to the output folder, in order
  bool stopped = false;
};

/// Runs the pipeline on \p path. Every output is written to a temporary file and renamed,
/// so an error never leaves a half-written output; nothing is written when errors were found.
CompileResult RunCompile(const std::string& path, const CompileOptions& options,
                         SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::pipeline
