// A folder of outputs written file by file, each atomically, for `tcc compile`.
#pragma once

#include <string>
#include <vector>

#include "tcc/support/diagnostic_engine.h"

namespace tcc {

/// Writes every output atomically (WriteFileAtomically), so that an error never leaves a
/// half-written file; a failure is reported (output-unwritable, fatal) and the caller stops.
class OutputFolder {
 public:
  OutputFolder(const std::string& dir, DiagnosticEngine& diags) : dir_(dir), diags_(diags) {}

  /// Creates the folder; false after reporting.
  bool Prepare();
  /// Writes \p rel, a path inside the folder (its folders are created); false after reporting.
  bool Write(const std::string& rel, const std::string& contents);
  /// The paths written, relative to the folder, in order.
  std::vector<std::string> take() { return std::move(written_); }

 private:
  std::string dir_;
  DiagnosticEngine& diags_;
  std::vector<std::string> written_;
};

}  // namespace tcc
