// Writing JSON text: the one string escaper and the one pretty printer of every hand-written
// JSON output (nlohmann's dump() is used where a document is built as a tree; both escape
// alike). Numbers follow number_format.h; JSON has no NaN or infinity, so those become null.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tcc {

/// Appends \p s as a JSON string literal, quotes included. Escapes as nlohmann's dump() and
/// RFC 8259 do: `\"`, `\\`, `\b \f \n \r \t`, `\u00XX` for other control characters; UTF-8
/// passes unchanged. Invalid UTF-8 (which load never lets through) becomes U+FFFD, so that no
/// writer can produce a document that a strict reader rejects.
void AppendJsonString(std::string& out, std::string_view s);

/// `"..."`: AppendJsonString to a new string.
std::string JsonQuote(std::string_view s);

/// FormatDouble, or `null` for NaN and infinities.
std::string JsonNumber(double value);

/// A pretty printer: two spaces a level, `"key": value`, keys in the order the caller gives
/// them (callers sort them), a newline after the document.
class JsonWriter {
 public:
  void BeginObject() { Open('{'); }
  void EndObject() { Close('}'); }
  void BeginArray() { Open('['); }
  void EndArray() { Close(']'); }
  /// An array written on one line (short numeric vectors).
  void InlineArray(const std::vector<double>& values);
  void Key(std::string_view key);
  void String(std::string_view s);
  void Number(double v);
  /// A value given as its JSON text (exact big integers, nested documents).
  void Raw(std::string_view text);
  void Bool(bool b);
  void Null();

  const std::string& str() const { return out_; }

 private:
  void Open(char c);
  void Close(char c);
  void BeforeValue();
  void Newline();

  std::string out_;
  std::vector<bool> level_empty_;
  bool after_key_ = false;
};

}  // namespace tcc
