#include "tcc/support/json_out.h"

#include <cmath>

#include "tcc/support/number_format.h"
#include "tcc/support/utf8.h"

namespace tcc {

namespace {

void AppendEscapedAscii(std::string& out, unsigned char c) {
  static const char* kHex = "0123456789abcdef";
  switch (c) {
    case '"':
      out += "\\\"";
      return;
    case '\\':
      out += "\\\\";
      return;
    case '\b':
      out += "\\b";
      return;
    case '\f':
      out += "\\f";
      return;
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default:
      if (c < 0x20) {
        out += "\\u00";
        out += kHex[c >> 4];
        out += kHex[c & 15];
      } else {
        out += static_cast<char>(c);
      }
  }
}

}  // namespace

void AppendJsonString(std::string& out, std::string_view s) {
  out += '"';
  while (!s.empty()) {
    size_t bad = FirstInvalidUtf8(s);
    std::string_view good = s.substr(0, bad);
    for (unsigned char c : good) {
      if (c < 0x20 || c == '"' || c == '\\') {
        AppendEscapedAscii(out, c);
      } else {
        out += static_cast<char>(c);
      }
    }
    if (bad == std::string_view::npos) break;
    out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER, one per invalid byte
    s.remove_prefix(bad + 1);
  }
  out += '"';
}

std::string JsonQuote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  AppendJsonString(out, s);
  return out;
}

std::string JsonNumber(double value) { return std::isfinite(value) ? FormatDouble(value) : "null"; }

void JsonWriter::Newline() {
  out_ += '\n';
  out_.append(2 * level_empty_.size(), ' ');
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (level_empty_.empty()) return;
  if (!level_empty_.back()) out_ += ',';
  level_empty_.back() = false;
  Newline();
}

void JsonWriter::Open(char c) {
  BeforeValue();
  out_ += c;
  level_empty_.push_back(true);
}

void JsonWriter::Close(char c) {
  bool empty = level_empty_.back();
  level_empty_.pop_back();
  if (!empty) Newline();
  out_ += c;
  if (level_empty_.empty()) out_ += '\n';
}

void JsonWriter::Key(std::string_view key) {
  BeforeValue();
  AppendJsonString(out_, key);
  out_ += ": ";
  after_key_ = true;
}

void JsonWriter::String(std::string_view s) {
  BeforeValue();
  AppendJsonString(out_, s);
}

void JsonWriter::Number(double v) {
  BeforeValue();
  out_ += JsonNumber(v);
}

void JsonWriter::Raw(std::string_view text) {
  BeforeValue();
  out_ += text;
}

void JsonWriter::Bool(bool b) {
  BeforeValue();
  out_ += b ? "true" : "false";
}

void JsonWriter::Null() {
  BeforeValue();
  out_ += "null";
}

void JsonWriter::InlineArray(const std::vector<double>& values) {
  BeforeValue();
  out_ += '[';
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out_ += ", ";
    out_ += JsonNumber(values[i]);
  }
  out_ += ']';
}

}  // namespace tcc
