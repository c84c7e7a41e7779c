// One-pass recursive-descent JSON reader: checks RFC 8259 syntax and builds the located tree
// in the same pass (numbers kept as written), with a message that says what was expected.
#include "json_tree.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "tcc/support/strings.h"

namespace tcc::load {

namespace {

using model::Node;

// Deeper documents are refused like the YAML reader refuses them (and the C++ stack stays
// small: each level is one frame of Value()).
constexpr int kMaxDepth = 500;

class JsonTreeBuilder {
 public:
  JsonTreeBuilder(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
                  const DocumentLimits& limits)
      : sources_(sources),
        file_(file),
        text_(sources.contents(file)),
        diags_(diags),
        limits_(limits),
        scratch_(kMaxDepth + 2) {}

  std::optional<Node> Build() {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // UTF-8 byte order mark
    Node root;
    std::string path;
    SkipSpace();
    if (!Value(&root, &path, 0)) return std::nullopt;
    SkipSpace();
    if (pos_ < text_.size()) {
      Fail(pos_, 1, "unexpected " + Describe(pos_) + " after the document's value");
      return std::nullopt;
    }
    return root;
  }

 private:
  bool Value(Node* out, std::string* path, int depth) {
    if (!CountNode(*path)) return false;
    if (pos_ >= text_.size())
      return Fail(pos_, 1, "unexpected end of the document; expected a value");
    out->loc = Loc(pos_, *path, 1);
    char c = text_[pos_];
    if (c == '{' || c == '[') {
      if (depth >= kMaxDepth) {
        diags_.Report(DiagCode::kNestingTooDeep, out->loc,
                      "the document nests too deeply; tcc reads at most a few hundred levels");
        return false;
      }
      return c == '{' ? Object(out, path, depth) : Array(out, path, depth);
    }
    if (c == '"') {
      out->kind = Node::Kind::kScalar;
      out->quoted = true;
      size_t start = pos_;
      if (!String(&out->scalar)) return false;
      out->loc.length = static_cast<uint32_t>(pos_ - start);
      return true;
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
      out->kind = Node::Kind::kNull;  // length 1, as the YAML reader gives nulls
      return true;
    }
    out->loc.length = static_cast<uint32_t>(token.size());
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
    out->kind = Node::Kind::kScalar;
    out->scalar = std::string(token);
    return true;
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

  bool Object(Node* out, std::string* path, int depth) {
    out->kind = Node::Kind::kMapping;
    ++pos_;
    SkipSpace();
    if (Peek() == '}') {
      ++pos_;
      return true;
    }
    // Members collect in this depth's scratch lists (their capacity is kept from sibling to
    // sibling), then move into vectors of the exact size: fewer allocations, less memory.
    Scratch& members = scratch_[depth];
    members.keys.clear();
    members.values.clear();
    // Small objects (the common case) look keys up linearly; large ones through a map.
    std::unordered_map<std::string, size_t> seen;
    size_t path_size = path->size();
    while (true) {
      if (Peek() != '"') {
        return Fail(pos_, 1,
                    "expected a key in double quotes, not " + Describe(pos_) +
                        (Peek() == '}' ? " (JSON has no trailing comma)" : ""));
      }
      Node key;
      size_t key_start = pos_;
      key.kind = Node::Kind::kScalar;
      key.quoted = true;
      if (!String(&key.scalar)) return false;
      path->push_back('/');
      AppendPointer(key.scalar, path);
      if (!CountNode(*path)) return false;
      key.loc = Loc(key_start, *path, static_cast<uint32_t>(pos_ - key_start));
      SkipSpace();
      if (Peek() != ':') return Fail(pos_, 1, "expected ':' after the key, not " + Describe(pos_));
      ++pos_;
      SkipSpace();
      Node value;
      if (!Value(&value, path, depth + 1)) return false;
      path->resize(path_size);
      size_t first = FindKey(members.keys, key.scalar, &seen);
      if (first == kNotFound) {
        members.keys.push_back(std::move(key));
        members.values.push_back(std::move(value));
      } else {
        Diagnostic& d =
            diags_.Report(DiagCode::kDuplicateKey, key.loc, "duplicate key " + Quote(key.scalar));
        d.notes.push_back({members.keys[first].loc, "first given here"});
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
      TakeInto(&members.keys, &out->keys);
      TakeInto(&members.values, &out->items);
      return true;
    }
  }

  static void TakeInto(std::vector<Node>* from, std::vector<Node>* to) {
    to->reserve(from->size());
    for (Node& n : *from) to->push_back(std::move(n));
    from->clear();
  }

  static constexpr size_t kNotFound = static_cast<size_t>(-1);
  static constexpr size_t kLinearKeys = 16;

  // The index of an earlier key equal to \p key, or kNotFound (and \p key is remembered).
  static size_t FindKey(const std::vector<Node>& keys, const std::string& key,
                        std::unordered_map<std::string, size_t>* seen) {
    size_t count = keys.size();
    if (count < kLinearKeys) {
      for (size_t i = 0; i < count; ++i) {
        if (keys[i].scalar == key) return i;
      }
      if (count + 1 == kLinearKeys) {
        for (size_t i = 0; i < count; ++i) seen->emplace(keys[i].scalar, i);
        seen->emplace(key, count);
      }
      return kNotFound;
    }
    auto [it, inserted] = seen->emplace(key, count);
    return inserted ? kNotFound : it->second;
  }

  bool Array(Node* out, std::string* path, int depth) {
    out->kind = Node::Kind::kSequence;
    ++pos_;
    SkipSpace();
    if (Peek() == ']') {
      ++pos_;
      return true;
    }
    std::vector<Node>& items = scratch_[depth].values;
    items.clear();
    size_t path_size = path->size();
    while (true) {
      if (Peek() == ']')
        return Fail(pos_, 1, "expected a value after ',' (JSON has no trailing comma)");
      path->push_back('/');
      *path += std::to_string(items.size());
      Node item;
      if (!Value(&item, path, depth + 1)) return false;
      items.push_back(std::move(item));
      path->resize(path_size);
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
      TakeInto(&items, &out->items);
      return true;
    }
  }

  // Keys count as nodes, as in the YAML reader.
  bool CountNode(const std::string& path) {
    if (++nodes_ <= limits_.max_nodes) return true;
    diags_.Report(DiagCode::kDocumentTooLarge, Loc(pos_, path, 1),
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

  SourceLoc Loc(size_t offset, const std::string& path, uint32_t length) const {
    SourceLoc loc;
    loc.file = file_;
    loc.path = path.empty() ? "/" : path;
    if (offset >= line_start_) {
      loc.line = line_;
      loc.column = static_cast<uint32_t>(offset - line_start_ + 1);
    } else {
      sources_.OffsetToLineColumn(file_, offset, &loc.line, &loc.column);
    }
    loc.length = length;
    return loc;
  }

  bool Fail(size_t offset, size_t length, const std::string& message) {
    SourceLoc loc = Loc(std::min(offset, text_.size()), "",
                        static_cast<uint32_t>(std::clamp<size_t>(length, 1, 40)));
    loc.path.clear();
    diags_.Report(DiagCode::kJsonSyntax, loc, "JSON syntax error: " + message);
    return false;
  }

  const SourceManager& sources_;
  FileId file_;
  const std::string& text_;
  DiagnosticEngine& diags_;
  const DocumentLimits& limits_;
  size_t pos_ = 0;
  size_t nodes_ = 0;
  uint32_t line_ = 1;
  size_t line_start_ = 0;
  struct Scratch {
    std::vector<Node> keys, values;
  };
  std::vector<Scratch> scratch_;  // one per depth
};

}  // namespace

std::optional<Node> BuildJsonTree(const SourceManager& sources, FileId file,
                                  DiagnosticEngine& diags, const DocumentLimits& limits) {
  return JsonTreeBuilder(sources, file, diags, limits).Build();
}

}  // namespace tcc::load
