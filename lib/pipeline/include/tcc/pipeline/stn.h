// `tcc stn`: the STN JSON format (spec/stn.md) read by lib/load, solved by lib/plan, and
// the schedules or the dispatchable network written back as JSON or text.
#pragma once

#include <optional>
#include <string>

#include "tcc/model/stn.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

enum class StnOutputFormat { kJson, kText };

struct StnSolveOptions {
  StnOutputFormat format = StnOutputFormat::kJson;
  /// Print the minimal dispatchable network (as an STN in the input format) instead of the
  /// schedules. O(n^3): for plans of at most a few thousand events.
  bool dispatchable = false;
  /// More events than this is an error (stn-too-large) for --dispatchable: 2,001 events take
  /// about 4 s, 3,000 about 15 s.
  size_t dispatchable_limit = 3000;
};

struct StnSolveOutput {
  bool loaded = false;      // false: the input had errors (diagnostics say which)
  bool consistent = false;  // meaningful when loaded
  std::string text;         // what to print on stdout (empty when not loaded)
};

/// `tcc stn solve FILE`: schedules or the inconsistency (the negative cycle), plus the
/// stn-inconsistent diagnostic naming the constraints on the cycle.
StnSolveOutput RunStnSolve(const std::string& path, const StnSolveOptions& options,
                           SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::pipeline
