// The start of most stage tests: a project loaded from one workflow file held in memory
// (w.yaml), without reading meshes.
#pragma once

#include <optional>
#include <string>

#include "tcc/load/project_loader.h"
#include "tcc/support/file_system.h"

namespace tcc::testing {

inline std::optional<model::Project> LoadInMemory(const std::string& workflow_yaml,
                                                  SourceManager& sources, DiagnosticEngine& diags) {
  InMemoryFileSystem fs;
  fs.Add("w.yaml", workflow_yaml);
  load::LoadOptions o;
  o.file_system = &fs;
  o.load_meshes = false;
  return load::LoadProject("w.yaml", o, sources, diags);
}

}  // namespace tcc::testing
