#include "tcc/load/document.h"

#include <unordered_map>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "tcc/support/strings.h"
#include "tcc/support/utf8.h"

#include "json_reader.h"
#include "json_tree.h"

namespace tcc::load {

namespace {

using model::Node;

// Converts yaml-cpp's tree to ours. yaml-cpp shares aliased nodes; we copy them, so the
// node budget bounds the expansion (an alias bomb of 9^9 leaves stops here, not in malloc).
class Converter {
 public:
  Converter(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
            const DocumentLimits& limits)
      : sources_(sources), file_(file), diags_(diags), limits_(limits) {}

  bool Convert(const YAML::Node& in, const std::string& path, Node* out) {
    if (++nodes_ > limits_.max_nodes) {
      if (!reported_size_) {
        reported_size_ = true;
        diags_.Report(DiagCode::kDocumentTooLarge, Loc(in.Mark(), path, 0),
                      "document expands to more than " + std::to_string(limits_.max_nodes) +
                          " nodes (aliases are expanded); tcc stops reading it");
      }
      return false;
    }
    out->loc = Loc(in.Mark(), path, 0);
    switch (in.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        out->kind = Node::Kind::kNull;
        out->loc.length = 1;
        return true;
      case YAML::NodeType::Scalar: {
        out->kind = Node::Kind::kScalar;
        out->scalar = in.Scalar();
        out->quoted = in.Tag() == "!";
        out->loc.length = ScalarLength(in, *out);
        return true;
      }
      case YAML::NodeType::Sequence: {
        out->kind = Node::Kind::kSequence;
        out->loc.length = 1;
        out->items.reserve(in.size());
        size_t i = 0;
        for (const YAML::Node& item : in) {
          Node& child = out->items.emplace_back();
          if (!Convert(item, path + "/" + std::to_string(i++), &child)) return false;
        }
        return true;
      }
      case YAML::NodeType::Map: {
        out->kind = Node::Kind::kMapping;
        out->loc.length = 1;
        std::unordered_map<std::string, size_t> seen;
        for (const auto& kv : in) {
          Node key;
          std::string key_text = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
          std::string child_path = path + "/" + EscapePointer(key_text);
          if (!Convert(kv.first, child_path, &key)) return false;
          if (!key.is_scalar()) {
            diags_.Report(DiagCode::kWrongType, key.loc,
                          "mapping keys must be plain strings, not a " + key.KindName());
            continue;
          }
          auto [it, inserted] = seen.emplace(key.scalar, out->keys.size());
          if (!inserted) {
            Diagnostic& d = diags_.Report(DiagCode::kDuplicateKey, key.loc,
                                          "duplicate key " + Quote(key.scalar));
            d.notes.push_back({out->keys[it->second].loc, "first given here"});
            continue;  // keep the first, as yaml-cpp's lookup would
          }
          Node value;
          if (!Convert(kv.second, child_path, &value)) return false;
          out->keys.push_back(std::move(key));
          out->items.push_back(std::move(value));
        }
        return true;
      }
    }
    return true;
  }

  SourceLoc Loc(const YAML::Mark& mark, const std::string& path, uint32_t length) const {
    SourceLoc loc;
    loc.file = file_;
    loc.path = path.empty() ? "/" : path;
    if (!mark.is_null() && mark.line >= 0) {
      loc.line = static_cast<uint32_t>(mark.line) + 1;
      loc.column = static_cast<uint32_t>(mark.column) + 1;
    }
    loc.length = length;
    return loc;
  }

 private:
  // The scalar's extent on its line, for the caret underline: the text as written when it
  // is on one line (plus quotes), else one character.
  uint32_t ScalarLength(const YAML::Node& in, const Node& n) const {
    if (n.loc.line == 0) return 1;
    std::string_view line = sources_.LineText(file_, n.loc.line);
    size_t col = n.loc.column - 1;
    if (col >= line.size()) return 1;
    char first = line[col];
    if (first == '"' || first == '\'') {
      size_t end = line.find(first, col + 1);
      while (first == '"' && end != std::string_view::npos && line[end - 1] == '\\') {
        end = line.find(first, end + 1);
      }
      if (end != std::string_view::npos) return static_cast<uint32_t>(end - col + 1);
      return 1;
    }
    (void)in;
    if (line.substr(col, n.scalar.size()) == n.scalar && !n.scalar.empty()) {
      return static_cast<uint32_t>(n.scalar.size());
    }
    return 1;
  }

  static std::string EscapePointer(const std::string& key) {
    std::string out;
    for (char c : key) {
      if (c == '~')
        out += "~0";
      else if (c == '/')
        out += "~1";
      else
        out += c;
    }
    return out;
  }

  const SourceManager& sources_;
  FileId file_;
  DiagnosticEngine& diags_;
  const DocumentLimits& limits_;
  size_t nodes_ = 0;
  bool reported_size_ = false;
};

SourceLoc LocFromMark(FileId file, const YAML::Mark& mark) {
  SourceLoc loc;
  loc.file = file;
  if (!mark.is_null() && mark.line >= 0) {
    loc.line = static_cast<uint32_t>(mark.line) + 1;
    loc.column = static_cast<uint32_t>(mark.column) + 1;
    loc.length = 1;
  }
  return loc;
}

std::optional<Node> ParseWithYamlCpp(const SourceManager& sources, FileId file,
                                     DiagnosticEngine& diags, const DocumentLimits& limits,
                                     DiagCode syntax_code) {
  const std::string& text = sources.contents(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    diags.Report(DiagCode::kNestingTooDeep, LocFromMark(file, e.mark),
                 "the document nests too deeply; tcc reads at most a few hundred levels");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    std::string msg = e.msg;
    diags.Report(
        syntax_code, LocFromMark(file, e.mark),
        (syntax_code == DiagCode::kYamlSyntax ? "YAML syntax error: " : "JSON syntax error: ") +
            msg);
    return std::nullopt;
  }
  Node out;
  Converter converter(sources, file, diags, limits);
  try {
    if (!converter.Convert(root, "", &out)) return std::nullopt;
  } catch (const YAML::Exception& e) {
    diags.Report(syntax_code, LocFromMark(file, e.mark), "cannot read the document: " + e.msg);
    return std::nullopt;
  }
  return out;
}

}  // namespace

// YAML 1.2 and JSON text is Unicode; tcc reads UTF-8 (with or without a byte order mark) and
// says where it is not, once, here: every writer after load may then assume valid UTF-8.
bool CheckUtf8(const SourceManager& sources, FileId file, DiagnosticEngine& diags) {
  const std::string& text = sources.contents(file);
  size_t bad = FirstInvalidUtf8(text);
  if (bad == std::string::npos) return true;
  SourceLoc loc;
  loc.file = file;
  loc.length = 1;
  sources.OffsetToLineColumn(file, bad, &loc.line, &loc.column);
  unsigned char c = static_cast<unsigned char>(text[bad]);
  static const char* kHex = "0123456789ABCDEF";
  std::string byte = std::string("0x") + kHex[c >> 4] + kHex[c & 15];
  bool utf16 =
      text.size() >= 2 && ((c == 0xFF && text[1] == '\xFE') || (c == 0xFE && text[1] == '\xFF'));
  diags.Report(
      DiagCode::kInvalidUtf8, loc,
      utf16 ? "the file is UTF-16; tcc reads UTF-8 (convert it, e.g. iconv -f UTF-16 -t UTF-8)"
            : "byte " + byte +
                  " is not UTF-8; tcc reads UTF-8 text (was the file saved as Latin-1?)");
  return false;
}

std::optional<Node> ParseYaml(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
                              const DocumentLimits& limits) {
  if (!CheckUtf8(sources, file, diags)) return std::nullopt;
  return ParseWithYamlCpp(sources, file, diags, limits, DiagCode::kYamlSyntax);
}

std::optional<Node> ParseJson(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
                              const DocumentLimits& limits) {
  if (!CheckUtf8(sources, file, diags)) return std::nullopt;
  // One pass checks the syntax and builds the located tree (yaml-cpp, which could read JSON as
  // YAML flow syntax, is about 50 times slower: 1 MB took 0.6 s).
  return BuildJsonTree(sources, file, diags, limits);
}

}  // namespace tcc::load
