// A document named on the command line, read and parsed.
#include "tcc/load/input_file.h"

#include "tcc/load/document.h"
#include "tcc/support/file_system.h"
#include "tcc/support/strings.h"

namespace tcc::load {

std::optional<model::Node> LoadDocumentFile(const std::string& path, bool json,
                                            SourceManager& sources, DiagnosticEngine& diags) {
  RealFileSystem fs;
  ReadResult r = fs.ReadFile(path);
  if (r.status != ReadResult::kOk) {
    diags.Report(r.status == ReadResult::kIsDirectory ? DiagCode::kInputIsDirectory
                                                      : DiagCode::kInputUnreadable,
                 SourceLoc{}, "cannot read " + Quote(path) + ": " + r.error);
    return std::nullopt;
  }
  FileId file = sources.AddBuffer(path, std::move(r.contents));
  return json ? load::ParseJson(sources, file, diags) : load::ParseYaml(sources, file, diags);
}

}  // namespace tcc::load
