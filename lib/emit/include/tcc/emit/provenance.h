// What tcc's outputs record about their inputs (spec/bundle.md `source_hash`, the report's
// diagnostics), independent of the working directory.
#pragma once

#include <string>

#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::emit {

/// "sha256:<hex>" over the project's files: their paths relative to the entry file's folder
/// and their contents, so that the hash does not depend on the working directory.
std::string SourceHash(const SourceManager& sources, const std::string& entry_path);

/// The diagnostics so far, one per line (`path:line:col: severity: message [code]`), with
/// paths relative to the folder of \p entry (the workflow file).
std::string DiagnosticsText(const DiagnosticEngine& diags, const SourceManager& sources,
                            const std::string& entry);

}  // namespace tcc::emit
