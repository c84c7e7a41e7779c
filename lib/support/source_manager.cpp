#include "tcc/support/source_manager.h"

#include <algorithm>

namespace tcc {

namespace {
const std::string kEmpty;
}

FileId SourceManager::AddBuffer(std::string display_path, std::string contents) {
  auto file = std::make_unique<File>();
  file->path = std::move(display_path);
  file->contents = std::move(contents);
  files_.push_back(std::move(file));
  return static_cast<FileId>(files_.size());
}

FileId SourceManager::Find(std::string_view display_path) const {
  for (size_t i = 0; i < files_.size(); ++i) {
    if (files_[i]->path == display_path) return static_cast<FileId>(i + 1);
  }
  return kNoFile;
}

const std::vector<size_t>& SourceManager::LineStarts(const File& f) {
  std::call_once(f.lines_made, [&f] {
    const std::string& text = f.contents;
    f.line_starts.push_back(0);
    for (size_t i = 0; i < text.size(); ++i) {
      // \r\n, \n and a lone \r all end a line (YAML 1.2 and JSON agree on this).
      if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
        f.line_starts.push_back(i + 1);
      }
    }
  });
  return f.line_starts;
}

const SourceManager::File* SourceManager::Get(FileId id) const {
  if (id == kNoFile || id > files_.size()) return nullptr;
  return files_[id - 1].get();
}

const std::string& SourceManager::path(FileId id) const {
  const File* f = Get(id);
  return f ? f->path : kEmpty;
}

const std::string& SourceManager::contents(FileId id) const {
  const File* f = Get(id);
  return f ? f->contents : kEmpty;
}

std::string_view SourceManager::LineText(FileId id, uint32_t line) const {
  const File* f = Get(id);
  if (!f || line == 0) return {};
  const std::vector<size_t>& starts = LineStarts(*f);
  if (line > starts.size()) return {};
  size_t begin = starts[line - 1];
  size_t end = line < starts.size() ? starts[line] : f->contents.size();
  std::string_view text(f->contents);
  text = text.substr(begin, end - begin);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

void SourceManager::OffsetToLineColumn(FileId id, size_t offset, uint32_t* line,
                                       uint32_t* column) const {
  const File* f = Get(id);
  if (!f) {
    *line = *column = 0;
    return;
  }
  offset = std::min(offset, f->contents.size());
  const std::vector<size_t>& starts = LineStarts(*f);
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  size_t index = static_cast<size_t>(it - starts.begin()) - 1;
  *line = static_cast<uint32_t>(index + 1);
  *column = static_cast<uint32_t>(offset - starts[index] + 1);
}

}  // namespace tcc
