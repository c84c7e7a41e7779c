// `tcc-run`: reading a bundle (spec/bundle.md) with its meshes, and the runner's input files
// (answers, world) into lib/runtime's types. Running them is lib/runtime's job.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "tcc/model/part.h"
#include "tcc/runtime/bundle.h"
#include "tcc/runtime/operator.h"
#include "tcc/runtime/sim.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct LoadBundleOptions {
  bool teach = false;        // parameters marked teach may lack values
  bool load_meshes = false;  // --sim needs them
};

struct LoadedBundle {
  runtime::Bundle bundle;
  std::string folder;                         // the bundle's folder ("" = the working directory)
  std::map<std::string, model::Mesh> meshes;  // by part name, in metres
};

/// Reads, parses and validates the bundle at \p path and (with load_meshes) its meshes. An
/// unreadable file is a fatal diagnostic; nullopt after any error.
std::optional<LoadedBundle> LoadBundle(const std::string& path, const LoadBundleOptions& options,
                                       SourceManager& sources, DiagnosticEngine& diags);

/// `--answers FILE` (YAML).
std::optional<runtime::AnswersFile> LoadAnswers(const std::string& path, SourceManager& sources,
                                                DiagnosticEngine& diags);

/// `--world FILE` (YAML).
std::optional<runtime::WorldFile> LoadWorld(const std::string& path, const runtime::Bundle& bundle,
                                            SourceManager& sources, DiagnosticEngine& diags);

/// The text of a file next to the bundle (the URScript program); nullopt when unreadable.
std::optional<std::string> ReadBundleFile(const LoadedBundle& bundle, const std::string& name);

}  // namespace tcc::pipeline
