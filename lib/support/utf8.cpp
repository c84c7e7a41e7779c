#include "tcc/support/utf8.h"

#include <cstdint>
#include <cstring>
#include <string_view>

namespace tcc {

namespace {

// Length of the well-formed sequence at \p i, or 0 (the table of RFC 3629, section 4).
size_t SequenceLength(std::string_view s, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return n;
}

}  // namespace

size_t FirstInvalidUtf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    // Runs of ASCII, the common case, are checked eight bytes at a time.
    if (i + 8 <= text.size()) {
      uint64_t word;
      std::memcpy(&word, text.data() + i, 8);
      if ((word & 0x8080808080808080ull) == 0) {
        i += 8;
        continue;
      }
    }
    size_t n = SequenceLength(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string ReplaceInvalidUtf8(std::string_view text, char replacement) {
  std::string out(text);
  for (size_t i = 0; i < out.size();) {
    size_t bad = FirstInvalidUtf8(std::string_view(out).substr(i));
    if (bad == std::string_view::npos) break;
    out[i + bad] = replacement;
    i += bad + 1;
  }
  return out;
}

uint32_t CodePointColumn(std::string_view line, uint32_t byte_column) {
  if (byte_column == 0) return 0;
  size_t bytes = byte_column - 1;  // bytes before the column
  uint32_t column = 1;
  for (size_t i = 0; i < bytes && i < line.size(); ++i) {
    // Continuation bytes (10xxxxxx) do not start a code point.
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++column;
  }
  if (bytes > line.size()) column += static_cast<uint32_t>(bytes - line.size());
  return column;
}

}  // namespace tcc
