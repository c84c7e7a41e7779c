// Rule-base and FLD files by path: on disk, or `std:` files of the standard library compiled
// into tcc.
#include <filesystem>

#include "tcc/load/fuzzy.h"
#include "tcc/support/embedded_file.h"
#include "tcc/support/file_system.h"
#include "tcc/support/strings.h"

namespace tcc::load {

namespace {

constexpr std::string_view kStdPrefix = "std:";

// Adds the file to \p sources; kNoFile after a fatal diagnostic.
FileId ReadInput(const std::string& path, SourceManager& sources, DiagnosticEngine& diags) {
  if (path.rfind(kStdPrefix, 0) == 0) {
    std::string key =
        "std/" +
        std::filesystem::path(path.substr(kStdPrefix.size())).lexically_normal().generic_string();
    if (const EmbeddedFile* f = FindSpecFile(key))
      return sources.AddBuffer(path, std::string(f->data));
    diags.Report(DiagCode::kInputUnreadable, SourceLoc{},
                 "the standard library has no " + Quote(path.substr(kStdPrefix.size())));
    return kNoFile;
  }
  ReadResult r = RealFileSystem().ReadFile(path);
  if (r.status != ReadResult::kOk) {
    diags.Report(r.status == ReadResult::kIsDirectory ? DiagCode::kInputIsDirectory
                                                      : DiagCode::kInputUnreadable,
                 SourceLoc{}, "cannot read " + Quote(path) + ": " + r.error);
    return kNoFile;
  }
  return sources.AddBuffer(std::filesystem::path(path).lexically_normal().generic_string(),
                           std::move(r.contents));
}

}  // namespace

std::optional<model::FuzzyEngine> LoadFuzzyEngine(const std::string& path, SourceManager& sources,
                                                  DiagnosticEngine& diags) {
  load::FuzzyFormat format = load::FuzzyFormatFromPath(path);
  if (format == load::FuzzyFormat::kUnknown) {
    diags.Report(DiagCode::kFuzzyEngineFormat, SourceLoc{},
                 "cannot tell the rule-base format of " + Quote(path) +
                     "; name it *.fll (fuzzylite), *.fis (MATLAB) or *.yaml (tcc)");
    return std::nullopt;
  }
  FileId file = ReadInput(path, sources, diags);
  if (file == kNoFile) return std::nullopt;
  return load::ReadFuzzyEngine(format, sources, file, diags);
}

std::optional<model::FuzzyEngine> LoadRuleBase(const model::InferSpec& spec, SourceManager& sources,
                                               DiagnosticEngine& diags) {
  // A relative path is relative to the file that names it, as every file reference is.
  std::string path = spec.rulebase;
  namespace fs = std::filesystem;
  std::string from = spec.loc.valid() ? sources.path(spec.loc.file) : "";
  if (path.rfind("std:", 0) != 0 && fs::path(path).is_relative() && !from.empty() &&
      from.rfind("std:", 0) != 0) {
    path = (fs::path(from).parent_path() / path).lexically_normal().generic_string();
  }
  return LoadFuzzyEngine(path, sources, diags);
}

std::optional<std::vector<FldRow>> LoadFld(const std::string& path, size_t inputs,
                                           SourceManager& sources, DiagnosticEngine& diags) {
  FileId data = ReadInput(path, sources, diags);
  if (data == kNoFile) return std::nullopt;
  return ReadFld(sources, data, inputs, diags);
}

}  // namespace tcc::load
