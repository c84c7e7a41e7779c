// `tcc fuzzy eval` and `tcc fuzzy export`: load a rule base, evaluate it on FLD data or a grid,
// write FLD or FLL text.
#pragma once

#include <optional>
#include <string>

#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct FuzzyEvalOptions {
  std::string engine;  // rule-base file
  std::string data;    // FLD input file; empty: evaluate on a grid
  int grid = 0;        // values per input variable, as fuzzylite's -values N -scope EachVariable
  int decimals = 3;    // as fuzzylite's -decimals
};

/// The FLD text `fuzzylite -i ENGINE -of fld [-d DATA | -values N -scope EachVariable]
/// -decimals D` prints: a header of variable names, then one row per point. nullopt after
/// diagnostics.
std::optional<std::string> RunFuzzyEval(const FuzzyEvalOptions& options, SourceManager& sources,
                                        DiagnosticEngine& diags);

/// The rule base as FLL text.
std::optional<std::string> RunFuzzyExport(const std::string& engine, SourceManager& sources,
                                          DiagnosticEngine& diags);

}  // namespace tcc::pipeline
