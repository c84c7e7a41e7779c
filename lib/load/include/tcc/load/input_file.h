// A document named on the command line, read and parsed.
#pragma once

#include <optional>
#include <string>

#include "tcc/model/node.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::load {

/// Reads \p path (as given on the command line) into \p sources and parses it as JSON
/// (\p json) or YAML. An unreadable file is a fatal diagnostic.
std::optional<model::Node> LoadDocumentFile(const std::string& path, bool json,
                                            SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::load
