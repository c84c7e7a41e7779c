// What outputs say about their inputs: the source hash and the diagnostics of the run, with
// paths relative to the workflow's folder.
#include "tcc/emit/provenance.h"

#include <filesystem>

#include "tcc/support/sha256.h"

namespace tcc::emit {

namespace fs = std::filesystem;

namespace {

// A source's path as outputs name it: relative to the workflow's folder (std: files as they
// are), so that outputs do not depend on the working directory.
std::string OutputPath(const std::string& path, const std::string& entry_path) {
  if (path.rfind("std:", 0) == 0) return path;
  fs::path base = fs::path(entry_path).parent_path();
  return fs::path(path).lexically_relative(base.empty() ? "." : base).generic_string();
}

}  // namespace

std::string SourceHash(const SourceManager& sources, const std::string& entry_path) {
  Sha256 h;
  for (FileId id = 1; id <= sources.file_count(); ++id) {
    std::string path = OutputPath(sources.path(id), entry_path);
    h.Update(path);
    h.Update(std::string_view("\0", 1));
    h.Update(sources.contents(id));
    h.Update(std::string_view("\0", 1));
  }
  return "sha256:" + h.HexDigest();
}

std::string DiagnosticsText(const DiagnosticEngine& diags, const SourceManager& sources,
                            const std::string& entry) {
  std::string s;
  for (const Diagnostic& d : diags.Sorted()) {
    std::string where;
    if (d.loc.valid()) {
      std::string path = OutputPath(sources.path(d.loc.file), entry);
      where = path +
              (d.loc.line ? ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column)
                          : "") +
              ": ";
    }
    s += where + std::string(SeverityName(d.severity)) + ": " + d.message + " [" +
         FormatDiagCode(d.code) + "]\n";
  }
  return s;
}

}  // namespace tcc::emit
