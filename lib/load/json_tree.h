// The located tree of a JSON document (model::Node), one consumer of the JSON reader
// (json_reader.h). Private to load.
#pragma once

#include <optional>

#include "tcc/load/document.h"

namespace tcc::load {

/// Builds the same tree the YAML reader would build for this JSON (kinds, scalar text as
/// written, `quoted` for strings, locations and JSON-pointer paths, duplicate keys reported
/// and the first one kept), in one pass at tens of MB/s instead of yaml-cpp's ~1 MB/s.
/// Reports document-too-large and nesting-too-deep like the YAML reader; nullopt after an error.
std::optional<model::Node> BuildJsonTree(const SourceManager& sources, FileId file,
                                         DiagnosticEngine& diags, const DocumentLimits& limits);

}  // namespace tcc::load
