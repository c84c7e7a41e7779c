// UTF-8 validation and code-point columns. Every text tcc reads must be UTF-8 (YAML 1.2 and
// JSON both say so); load checks it once, so that every later writer may assume it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tcc {

/// Byte offset of the first byte that does not start a well-formed UTF-8 sequence (RFC 3629:
/// no overlong forms, no surrogates, nothing above U+10FFFF), or npos when \p text is valid.
size_t FirstInvalidUtf8(std::string_view text);

/// \p text with each byte that is not part of well-formed UTF-8 replaced by \p replacement
/// (one byte for one, so that byte columns still line up).
std::string ReplaceInvalidUtf8(std::string_view text, char replacement);

/// The 1-based code-point column of 1-based byte column \p byte_column in \p line (SARIF's
/// `unicodeCodePoints`); columns past the end count one per byte.
uint32_t CodePointColumn(std::string_view line, uint32_t byte_column);

}  // namespace tcc
