// One-pass recursive-descent JSON reader: checks RFC 8259 syntax and hands keys and values to
// its handler as it reads them (numbers kept as written), with a message that says what was
// expected.
#include "json_reader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "tcc/support/strings.h"

namespace tcc::load {

namespace {

// Deeper documents are refused like the YAML reader refuses them (and the C++ stack stays
// small: each level is one frame of Value()).
constexpr int kMaxDepth = 500;

class JsonReader {
 public:
  JsonReader(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
             const DocumentLimits& limits, JsonHandler& handler)
      : sources_(sources),
        file_(file),
        text_(sources.contents(file)),
        diags_(diags),
        limits_(limits),
        handler_(handler) {}

  bool Read() {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // UTF-8 byte order mark
    SkipSpace();
    if (!Value(0)) return false;
    SkipSpace();
    if (pos_ < text_.size()) {
      return Fail(pos_, 1, "unexpected " + Describe(pos_) + " after the document's value");
    }
    return true;
  }

 private:
  // One object's keys so far, for finding duplicates.
  struct Keys {
    std::vector<std::string> text;  // [0, count): this object's keys so far
    struct Position {
      uint32_t line, column, length;
    };
    std::vector<Position> at;  // where they are (for "first given here")
    size_t count = 0;
  };

  bool Value(int depth) {
    if (!CountNode()) return false;
    if (pos_ >= text_.size())
      return Fail(pos_, 1, "unexpected end of the document; expected a value");
    JsonSpot at = Spot(pos_, 1);
    char c = text_[pos_];
    if (c == '{' || c == '[') {
      if (depth >= kMaxDepth) {
        diags_.Report(DiagCode::kNestingTooDeep, JsonLoc(file_, at),
                      "the document nests too deeply; tcc reads at most a few hundred levels");
        return false;
      }
      return c == '{' ? Object(at, depth) : Array(at, depth);
    }
    if (c == '"') {
      size_t start = pos_;
      string_.clear();
      if (!String(&string_)) return false;
      at.length = static_cast<uint32_t>(pos_ - start);
      return handler_.Scalar(JsonScalar::kString, string_, at);
    }
    size_t start = pos_;
    bool number = c == '-' || (c >= '0' && c <= '9');
    if (number) {
      if (!Number()) return false;
    } else {
      while (pos_ < text_.size() && IsWordChar(text_[pos_])) ++pos_;
    }
    std::string_view token(text_.data() + start, pos_ - start);
    if (token.empty())
      return Fail(start, 1, "unexpected " + Describe(start) + "; expected a value");
    if (token == "null") {
      return handler_.Scalar(JsonScalar::kNull, token, at);  // length 1, as the YAML reader's
    }
    at.length = static_cast<uint32_t>(token.size());
    if (!number && token != "true" && token != "false") {
      std::string shown = Quote(token.substr(0, 40));
      if (token == "NaN" || token == "Infinity" || token == "nan" || token == "inf") {
        return Fail(start, token.size(),
                    shown + " is not a JSON value: JSON has no NaN or infinity (write null)");
      }
      return Fail(start, token.size(),
                  "unexpected " + shown +
                      "; expected a value (JSON's literals are true, false "
                      "and null, in lower case; strings are in double quotes)");
    }
    return handler_.Scalar(number ? JsonScalar::kNumber : JsonScalar::kBoolean, token, at);
  }

  // RFC 8259 section 6: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, kept as written.
  bool Number() {
    size_t start = pos_;
    auto digits = [&] {
      size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ > from;
    };
    auto bad = [&](const char* why) {
      while (pos_ < text_.size() && (IsWordChar(text_[pos_]) || text_[pos_] == '.' ||
                                     text_[pos_] == '+' || text_[pos_] == '-'))
        ++pos_;
      std::string_view token(text_.data() + start, pos_ - start);
      return Fail(start, token.size(), "invalid number " + Quote(token.substr(0, 40)) + ": " + why);
    };
    if (Peek() == '-') ++pos_;
    if (Peek() == '0') {
      ++pos_;
      if (Peek() >= '0' && Peek() <= '9') return bad("JSON numbers have no leading zeros");
    } else if (!digits()) {
      return bad("expected a digit");
    }
    if (Peek() == '.') {
      ++pos_;
      if (!digits()) return bad("expected a digit after '.'");
    }
    if (Peek() == 'e' || Peek() == 'E') {
      ++pos_;
      if (Peek() == '+' || Peek() == '-') ++pos_;
      if (!digits()) return bad("expected a digit in the exponent");
    }
    if (IsWordChar(Peek()) || Peek() == '.') return bad("unexpected text in a number");
    // Only an exponent or more than 308 digits can overflow a double; check just those.
    std::string_view token(text_.data() + start, pos_ - start);
    double value = 0;
    if ((token.find_first_of("eE") != std::string_view::npos || token.size() > 308) &&
        (!ParseDecimal(token, &value) || !std::isfinite(value))) {
      return Fail(start, token.size(),
                  "the number " + Quote(token.substr(0, 40)) + " is too large for a double");
    }
    return true;
  }

  bool Object(const JsonSpot& at, int depth) {
    if (!handler_.BeginObject(at)) return false;
    ++pos_;
    SkipSpace();
    if (Peek() == '}') {
      ++pos_;
      return handler_.EndObject();
    }
    // This depth's keys, for finding duplicates; the strings keep their capacity from sibling
    // to sibling, so a key costs an allocation only when it is longer than any before.
    Keys& keys = keys_[depth];
    keys.count = 0;
    // Small objects (the common case) look keys up linearly; large ones through a map.
    std::unordered_map<std::string, size_t> seen;
    size_t path_size = path_.size();
    while (true) {
      if (Peek() != '"') {
        return Fail(pos_, 1,
                    "expected a key in double quotes, not " + Describe(pos_) +
                        (Peek() == '}' ? " (JSON has no trailing comma)" : ""));
      }
      if (keys.count == keys.text.size()) {
        keys.text.emplace_back();
        keys.at.emplace_back();
      }
      std::string& key = keys.text[keys.count];
      key.clear();
      size_t key_start = pos_;
      if (!String(&key)) return false;
      path_.push_back('/');
      AppendPointer(key, &path_);
      if (!CountNode()) return false;
      JsonSpot key_at = Spot(key_start, static_cast<uint32_t>(pos_ - key_start));
      SkipSpace();
      if (Peek() != ':') return Fail(pos_, 1, "expected ':' after the key, not " + Describe(pos_));
      ++pos_;
      SkipSpace();
      size_t first = FindKey(keys, &seen);
      if (!handler_.Key(key, key_at, first != kNotFound)) return false;
      SourceLoc repeated_loc;  // made now: the value's pointers reuse path_
      if (first == kNotFound) {
        keys.at[keys.count++] = {key_at.line, key_at.column, key_at.length};
      } else {
        repeated_loc = JsonLoc(file_, key_at);
      }
      if (!Value(depth + 1)) return false;
      path_.resize(path_size);
      if (first != kNotFound) {
        // Reported once the value is known to be well-formed, like the tree reader did. The
        // key is still at keys.text[keys.count] (only kept keys advance the count), and the
        // first one has the same pointer.
        SourceLoc first_loc = repeated_loc;
        first_loc.line = keys.at[first].line;
        first_loc.column = keys.at[first].column;
        first_loc.length = keys.at[first].length;
        Diagnostic& d = diags_.Report(DiagCode::kDuplicateKey, std::move(repeated_loc),
                                      "duplicate key " + Quote(keys.text[keys.count]));
        d.notes.push_back({std::move(first_loc), "first given here"});
      }
      SkipSpace();
      if (Peek() == ',') {
        ++pos_;
        SkipSpace();
        continue;
      }
      if (Peek() != '}') {
        return Fail(pos_, 1, "expected ',' or '}' after a member, not " + Describe(pos_));
      }
      ++pos_;
      return handler_.EndObject();
    }
  }

  static constexpr size_t kNotFound = static_cast<size_t>(-1);
  static constexpr size_t kLinearKeys = 16;

  // The index of an earlier key equal to the one at keys.text[keys.count], or kNotFound (and
  // that key is remembered in \p seen once the object has many).
  static size_t FindKey(const Keys& keys, std::unordered_map<std::string, size_t>* seen) {
    size_t count = keys.count;
    const std::string& key = keys.text[count];
    if (count < kLinearKeys) {
      for (size_t i = 0; i < count; ++i) {
        if (keys.text[i] == key) return i;
      }
      if (count + 1 == kLinearKeys) {
        for (size_t i = 0; i < count; ++i) seen->emplace(keys.text[i], i);
        seen->emplace(key, count);
      }
      return kNotFound;
    }
    auto [it, inserted] = seen->emplace(key, count);
    return inserted ? kNotFound : it->second;
  }

  bool Array(const JsonSpot& at, int depth) {
    if (!handler_.BeginArray(at)) return false;
    ++pos_;
    SkipSpace();
    if (Peek() == ']') {
      ++pos_;
      return handler_.EndArray();
    }
    size_t path_size = path_.size();
    for (size_t index = 0;; ++index) {
      if (Peek() == ']')
        return Fail(pos_, 1, "expected a value after ',' (JSON has no trailing comma)");
      path_.push_back('/');
      AppendIndex(index, &path_);
      if (!Value(depth + 1)) return false;
      path_.resize(path_size);
      SkipSpace();
      if (Peek() == ',') {
        ++pos_;
        SkipSpace();
        continue;
      }
      if (Peek() != ']') {
        return Fail(pos_, 1, "expected ',' or ']' after an element, not " + Describe(pos_));
      }
      ++pos_;
      return handler_.EndArray();
    }
  }

  static void AppendIndex(size_t index, std::string* path) {
    char digits[20];
    size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + index % 10);
      index /= 10;
    } while (index > 0);
    while (n > 0) path->push_back(digits[--n]);
  }

  // Keys count as nodes, as in the YAML reader.
  bool CountNode() {
    if (++nodes_ <= limits_.max_nodes) return true;
    diags_.Report(DiagCode::kDocumentTooLarge, JsonLoc(file_, Spot(pos_, 1)),
                  "document expands to more than " + std::to_string(limits_.max_nodes) +
                      " nodes (aliases are expanded); tcc stops reading it");
    return false;
  }

  // Reads a string token at pos_ (the opening quote) and decodes its escapes to UTF-8.
  bool String(std::string* out) {
    size_t start = pos_++;
    while (pos_ < text_.size()) {
      size_t run = pos_;
      while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\\' &&
             static_cast<unsigned char>(text_[pos_]) >= 0x20)
        ++pos_;
      out->append(text_, run, pos_ - run);
      if (pos_ >= text_.size()) break;
      if (text_[pos_] == '"') {
        ++pos_;
        return true;
      }
      if (text_[pos_] != '\\') {
        return Fail(
            pos_, 1,
            text_[pos_] == '\n'
                ? "the string does not end on its line (a '\"' is missing)"
                : "a control character in a string must be written as an escape (\\t, \\u0001)");
      }
      size_t escape = pos_;
      if (!Escape(out)) {
        std::string_view shown = std::string_view(text_).substr(escape, 2);
        return Fail(
            escape, 2,
            "invalid escape " + Quote(shown) +
                "; JSON's are \\\" \\\\ \\/ \\b \\f \\n \\r \\t and \\uXXXX (4 hex digits)");
      }
    }
    return Fail(start, 1, "the string starting here does not end (a '\"' is missing)");
  }

  bool Escape(std::string* out) {
    if (pos_ + 1 >= text_.size()) return false;
    char e = text_[pos_ + 1];
    pos_ += 2;
    switch (e) {
      case '"':
        *out += '"';
        return true;
      case '\\':
        *out += '\\';
        return true;
      case '/':
        *out += '/';
        return true;
      case 'b':
        *out += '\b';
        return true;
      case 'f':
        *out += '\f';
        return true;
      case 'n':
        *out += '\n';
        return true;
      case 'r':
        *out += '\r';
        return true;
      case 't':
        *out += '\t';
        return true;
      case 'u':
        break;
      default:
        return false;
    }
    uint32_t cp;
    if (!Hex4(&cp)) return false;
    if (cp >= 0xD800 && cp <= 0xDBFF) {  // a surrogate pair
      uint32_t low;
      if (text_.compare(pos_, 2, "\\u") != 0) return false;
      pos_ += 2;
      if (!Hex4(&low) || low < 0xDC00 || low > 0xDFFF) return false;
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      return false;  // a low surrogate alone is no character
    }
    AppendUtf8(cp, out);
    return true;
  }

  bool Hex4(uint32_t* cp) {
    if (pos_ + 4 > text_.size()) return false;
    *cp = 0;
    for (int i = 0; i < 4; ++i) {
      char h = text_[pos_++];
      int digit = h >= '0' && h <= '9'   ? h - '0'
                  : h >= 'a' && h <= 'f' ? h - 'a' + 10
                  : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                         : -1;
      if (digit < 0) return false;
      *cp = *cp * 16 + static_cast<uint32_t>(digit);
    }
    return true;
  }

  static void AppendUtf8(uint32_t cp, std::string* out) {
    if (cp < 0x80) {
      *out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      *out += static_cast<char>(0xC0 | (cp >> 6));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *out += static_cast<char>(0xE0 | (cp >> 12));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (cp >> 18));
      *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  static void AppendPointer(const std::string& key, std::string* path) {
    if (std::none_of(key.begin(), key.end(), [](char c) { return c == '~' || c == '/'; })) {
      *path += key;  // the common case: nothing to escape
      return;
    }
    for (char c : key) {
      if (c == '~') {
        *path += "~0";
      } else if (c == '/') {
        *path += "~1";
      } else {
        *path += c;
      }
    }
  }

  static bool IsWordChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  }

  // "']'", "end of the document", "'€'": the character at \p offset, for messages.
  std::string Describe(size_t offset) const {
    if (offset >= text_.size()) return "the end of the document";
    unsigned char c = static_cast<unsigned char>(text_[offset]);
    if (c < 0x20) return "a control character";
    size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;  // the text is valid UTF-8
    return Quote(std::string_view(text_).substr(offset, n));
  }
  char Peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

  // Line breaks occur only here (a string may not hold one raw), so lines are counted here
  // and a node's line and column cost nothing: \r\n, \n and a lone \r end a line, as in
  // SourceManager.
  void SkipSpace() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c != ' ' && c != '\n' && c != '\r' && c != '\t') break;
      ++pos_;
      if (c == '\n' || (c == '\r' && Peek() != '\n')) {
        ++line_;
        line_start_ = pos_;
      }
    }
  }

  // The line and column of \p offset (a byte column, as SourceManager gives) and the current
  // JSON pointer.
  JsonSpot Spot(size_t offset, uint32_t length) const {
    JsonSpot at;
    if (offset >= line_start_) {
      at.line = line_;
      at.column = static_cast<uint32_t>(offset - line_start_ + 1);
    } else {
      sources_.OffsetToLineColumn(file_, offset, &at.line, &at.column);
    }
    at.length = length;
    at.pointer = path_;
    return at;
  }

  bool Fail(size_t offset, size_t length, const std::string& message) {
    SourceLoc loc = JsonLoc(file_, Spot(std::min(offset, text_.size()),
                                        static_cast<uint32_t>(std::clamp<size_t>(length, 1, 40))));
    loc.path.clear();
    diags_.Report(DiagCode::kJsonSyntax, loc, "JSON syntax error: " + message);
    return false;
  }

  const SourceManager& sources_;
  FileId file_;
  const std::string& text_;
  DiagnosticEngine& diags_;
  const DocumentLimits& limits_;
  JsonHandler& handler_;
  size_t pos_ = 0;
  size_t nodes_ = 0;
  uint32_t line_ = 1;
  size_t line_start_ = 0;
  std::string path_;    // the JSON pointer of the value being read
  std::string string_;  // the last string value, decoded
  std::vector<Keys> keys_ = std::vector<Keys>(kMaxDepth + 1);  // one per depth
};

}  // namespace

SourceLoc JsonLoc(FileId file, const JsonSpot& at) {
  SourceLoc loc;
  loc.file = file;
  loc.line = at.line;
  loc.column = at.column;
  loc.length = at.length;
  loc.path = at.pointer.empty() ? std::string_view("/") : at.pointer;
  return loc;
}

bool ReadJson(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
              const DocumentLimits& limits, JsonHandler& handler) {
  return JsonReader(sources, file, diags, limits, handler).Read();
}

}  // namespace tcc::load
