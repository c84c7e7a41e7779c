// Reading the STN JSON format (spec/stn.md) into model::Stn, with located diagnostics.
#pragma once

#include <optional>
#include <string>

#include "tcc/model/node.h"
#include "tcc/model/stn.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::load {

/// Reads `{"events": [...], "constraints": [{"from", "to", "min", "max"}]}` from a parsed
/// document. Reports every problem with its location; nullopt after any error.
std::optional<model::Stn> ReadStn(const model::Node& root, DiagnosticEngine& diags);

/// Reads a well-formed STN document straight into model::Stn, without a tree (a tenth of the
/// memory and time): the STN ReadStn gives when it reports nothing. For anything else (a syntax
/// error, an error or a warning of ReadStn, "constraints" before "events") nullopt, reporting
/// nothing; ParseJson and ReadStn then say what is wrong.
std::optional<model::Stn> ReadWellFormedStn(const SourceManager& sources, FileId file);

/// Reads, parses and converts the file \p path (as given on the command line). An unreadable
/// file is a fatal diagnostic.
std::optional<model::Stn> LoadStnFile(const std::string& path, SourceManager& sources,
                                      DiagnosticEngine& diags);

}  // namespace tcc::load
