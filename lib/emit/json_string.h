// A string as a JSON literal, for the hand-written JSON outputs of tcc stn solve and
// tcc anchor.
#pragma once

#include <string>
#include <string_view>

namespace tcc::emit {

/// `"..."` with quotes, backslashes and control characters escaped.
inline std::string JsonString(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      static const char* kHex = "0123456789abcdef";
      out += "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace tcc::emit
