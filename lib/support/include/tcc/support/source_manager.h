// Owns the text of every input file so that diagnostics can quote source lines.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/support/source_loc.h"

namespace tcc {

class SourceManager {
 public:
  /// Adds a buffer; \p display_path is how the file is named in messages (as the user gave it,
  /// relative to the working directory when possible). Returns its id (never kNoFile).
  FileId AddBuffer(std::string display_path, std::string contents);

  /// The id of an already added file with this display path, or kNoFile.
  FileId Find(std::string_view display_path) const;

  const std::string& path(FileId id) const;
  const std::string& contents(FileId id) const;
  size_t file_count() const { return files_.size(); }

  /// The text of 1-based line \p line without its line terminator; empty if out of range.
  std::string_view LineText(FileId id, uint32_t line) const;

  /// 1-based line and column of byte \p offset.
  void OffsetToLineColumn(FileId id, size_t offset, uint32_t* line, uint32_t* column) const;

 private:
  struct File {
    std::string path;
    std::string contents;
    // The byte offset of each line, made on first use: most files are read without an error,
    // and the table of a large one costs more than reading it (77k lines, 0.6 MB, for 1 MB).
    mutable std::vector<size_t> line_starts;
    mutable std::once_flag lines_made;
  };
  const File* Get(FileId id) const;
  static const std::vector<size_t>& LineStarts(const File& f);
  std::vector<std::unique_ptr<File>> files_;
};

}  // namespace tcc
