// A folder of outputs written file by file, each atomically.
#include "tcc/support/output_folder.h"

#include <filesystem>

#include "tcc/support/file_system.h"
#include "tcc/support/strings.h"

namespace tcc {

namespace fs = std::filesystem;

bool OutputFolder::Prepare() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    diags_.Report(
        DiagCode::kOutputUnwritable, SourceLoc{},
        "cannot create the output folder " + Quote(dir_) + (ec ? ": " + ec.message() : ""));
    return false;
  }
  return true;
}

bool OutputFolder::Write(const std::string& rel, const std::string& contents) {
  fs::path p = fs::path(dir_) / rel;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  std::string err = WriteFileAtomically(p.string(), contents);
  if (!err.empty()) {
    diags_.Report(DiagCode::kOutputUnwritable, SourceLoc{}, err);
    return false;
  }
  written_.push_back(rel);
  return true;
}

}  // namespace tcc
