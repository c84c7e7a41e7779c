// Lexer and recursive-descent parser of the expression language.
#include <cctype>
#include <charconv>

#include "tcc/model/expr_lang.h"
#include "tcc/support/strings.h"

namespace tcc::model {

namespace {

constexpr int kMaxDepth = 200;  // hostile input must not overflow the stack

struct Token {
  enum Kind { kEnd, kNumber, kName, kString, kOp } kind = kEnd;
  std::string text;
  size_t offset = 0, length = 0;
  Value number;  // kNumber, with its unit applied
};

SourceLoc At(const ExprText& src, size_t offset, size_t length) {
  return ExprLoc(src, offset, length);
}

class Parser {
 public:
  Parser(const ExprText& src, DiagnosticEngine& diags)
      : src_(src), text_(src.text), diags_(diags) {}

  std::unique_ptr<Expr> Parse() {
    if (!Next()) return nullptr;
    if (tok_.kind == Token::kEnd) {
      Error(0, text_.size(), "empty expression");
      return nullptr;
    }
    auto e = ParseOr(0);
    if (!e) return nullptr;
    if (tok_.kind != Token::kEnd) {
      Error(tok_.offset, tok_.length, "unexpected " + Describe(tok_) + " after the expression");
      return nullptr;
    }
    return e;
  }

 private:
  void Error(size_t offset, size_t length, const std::string& msg) {
    if (failed_) return;
    failed_ = true;
    diags_.Report(DiagCode::kExprSyntax, At(src_, offset, length), msg + " in " + Quote(text_));
  }

  static std::string Describe(const Token& t) {
    switch (t.kind) {
      case Token::kEnd:
        return "end of expression";
      case Token::kNumber:
        return "number " + Quote(t.text);
      case Token::kName:
        return "name " + Quote(t.text);
      case Token::kString:
        return "string";
      case Token::kOp:
        return Quote(t.text);
    }
    return "token";
  }

  static bool NameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  }
  static bool NameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  }

  bool Next() {
    size_t i = pos_;
    while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
    tok_ = Token{};
    tok_.offset = i;
    if (i >= text_.size()) {
      pos_ = i;
      return true;
    }
    char c = text_[i];
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < text_.size() &&
         std::isdigit(static_cast<unsigned char>(text_[i + 1])))) {
      return LexNumber(i);
    }
    if (NameStart(c)) {
      size_t j = i;
      while (j < text_.size() && NameChar(text_[j])) ++j;
      tok_.kind = Token::kName;
      tok_.text = text_.substr(i, j - i);
      tok_.length = j - i;
      pos_ = j;
      return true;
    }
    if (c == '"') {
      size_t j = i + 1;
      std::string s;
      while (j < text_.size() && text_[j] != '"') {
        if (text_[j] == '\\' && j + 1 < text_.size()) ++j;
        s += text_[j++];
      }
      if (j >= text_.size()) {
        Error(i, text_.size() - i, "unterminated string");
        return false;
      }
      tok_.kind = Token::kString;
      tok_.text = s;
      tok_.length = j + 1 - i;
      pos_ = j + 1;
      return true;
    }
    static const char* kOps[] = {"&&", "||", "==", "!=", "<=", ">=", "<", ">", "+",
                                 "-",  "*",  "/",  "!",  "(",  ")",  "[", "]", ","};
    for (const char* op : kOps) {
      size_t n = std::char_traits<char>::length(op);
      if (text_.compare(i, n, op) == 0) {
        tok_.kind = Token::kOp;
        tok_.text = op;
        tok_.length = n;
        pos_ = i + n;
        return true;
      }
    }
    Error(i, 1, "unexpected character " + Quote(std::string(1, c)));
    return false;
  }

  // A number, optionally followed by a unit: "0.1 mm", "90deg", "1.2 N*m", "5 mm/s". The unit
  // is the longest run of unit characters ('*', '/', '^' included, no spaces inside) that
  // parses as a unit; `2 m` is 2 metres, `2 * m` multiplies by the variable m.
  bool LexNumber(size_t i) {
    size_t j = i;
    while (j < text_.size() &&
           (std::isdigit(static_cast<unsigned char>(text_[j])) || text_[j] == '.'))
      ++j;
    if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
      size_t k = j + 1;
      if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
      if (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) {
        while (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) ++k;
        j = k;
      }
    }
    double value;
    auto [p, ec] = std::from_chars(text_.data() + i, text_.data() + j, value);
    if (ec != std::errc() || p != text_.data() + j) {
      Error(i, j - i, "malformed number " + Quote(text_.substr(i, j - i)));
      return false;
    }
    size_t end = j;
    tok_.number = Value::Scalar(value, Dimension{}, /*poly=*/true);
    size_t u = j;
    while (u < text_.size() && text_[u] == ' ') ++u;
    if (u < text_.size() && std::isalpha(static_cast<unsigned char>(text_[u]))) {
      size_t v = u;
      while (v < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[v])) || text_[v] == '*' ||
              text_[v] == '/' || text_[v] == '^' || text_[v] == '-' ||
              static_cast<unsigned char>(text_[v]) >= 0x80)) {
        ++v;
      }
      // Trailing operators belong to the expression, not the unit ("2 m*x" is not a unit).
      for (; v > u; --v) {
        double scale;
        Dimension dim;
        size_t off, len;
        std::string unit = text_.substr(u, v - u);
        if (unit.back() != '*' && unit.back() != '/' && unit.back() != '-' &&
            ParseUnit(unit, &scale, &dim, &off, &len)) {
          tok_.number = Value::Scalar(value * scale, dim, false);
          end = v;
          break;
        }
      }
      if (end == j && u < text_.size() && !NameStart(text_[u])) {
        // not a unit and not a name: let the parser complain about it
      } else if (end == j) {
        size_t w = u;
        while (w < text_.size() && NameChar(text_[w])) ++w;
        Error(u, w - u,
              "unknown unit " + Quote(text_.substr(u, w - u)) +
                  " (write '*' to multiply by a parameter)");
        return false;
      }
    }
    tok_.kind = Token::kNumber;
    tok_.text = text_.substr(i, end - i);
    tok_.length = end - i;
    pos_ = end;
    return true;
  }

  bool Is(const char* op) const { return tok_.kind == Token::kOp && tok_.text == op; }

  std::unique_ptr<Expr> Node(Expr::Kind kind, std::string name, size_t offset, size_t end) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->name = std::move(name);
    e->offset = offset;
    e->length = end > offset ? end - offset : 1;
    return e;
  }

  size_t End() const { return prev_end_; }

  bool Advance() {
    prev_end_ = tok_.offset + tok_.length;
    return Next();
  }

  using Sub = std::unique_ptr<Expr> (Parser::*)(int);

  std::unique_ptr<Expr> Binary(int depth, Sub next, std::initializer_list<const char*> ops) {
    auto lhs = (this->*next)(depth);
    while (lhs) {
      const char* matched = nullptr;
      for (const char* op : ops) {
        if (Is(op)) matched = op;
      }
      if (!matched) break;
      if (!Advance()) return nullptr;
      auto rhs = (this->*next)(depth);
      if (!rhs) return nullptr;
      size_t start = lhs->offset;
      size_t end = rhs->offset + rhs->length;
      auto e = Node(Expr::Kind::kBinary, matched, start, end);
      e->args.push_back(std::move(lhs));
      e->args.push_back(std::move(rhs));
      lhs = std::move(e);
    }
    return lhs;
  }

  std::unique_ptr<Expr> ParseOr(int d) { return Binary(d, &Parser::ParseAnd, {"||"}); }
  std::unique_ptr<Expr> ParseAnd(int d) { return Binary(d, &Parser::ParseEq, {"&&"}); }
  std::unique_ptr<Expr> ParseEq(int d) { return Binary(d, &Parser::ParseRel, {"==", "!="}); }
  std::unique_ptr<Expr> ParseRel(int d) {
    return Binary(d, &Parser::ParseAdd, {"<=", ">=", "<", ">"});
  }
  std::unique_ptr<Expr> ParseAdd(int d) { return Binary(d, &Parser::ParseMul, {"+", "-"}); }
  std::unique_ptr<Expr> ParseMul(int d) { return Binary(d, &Parser::ParseUnary, {"*", "/"}); }

  std::unique_ptr<Expr> ParseUnary(int depth) {
    if (depth > kMaxDepth) {
      Error(tok_.offset, tok_.length, "expression nests too deeply");
      return nullptr;
    }
    if (Is("-") || Is("!")) {
      std::string op = tok_.text;
      size_t start = tok_.offset;
      if (!Advance()) return nullptr;
      auto arg = ParseUnary(depth + 1);
      if (!arg) return nullptr;
      auto e = Node(Expr::Kind::kUnary, op, start, arg->offset + arg->length);
      e->args.push_back(std::move(arg));
      return e;
    }
    return ParsePrimary(depth + 1);
  }

  std::unique_ptr<Expr> ParsePrimary(int depth) {
    Token t = tok_;
    switch (t.kind) {
      case Token::kNumber: {
        auto e = Node(Expr::Kind::kLiteral, "", t.offset, t.offset + t.length);
        e->value = t.number;
        if (!Advance()) return nullptr;
        return e;
      }
      case Token::kString: {
        auto e = Node(Expr::Kind::kLiteral, "", t.offset, t.offset + t.length);
        e->value = Value::String(t.text);
        if (!Advance()) return nullptr;
        return e;
      }
      case Token::kName: {
        if (!Advance()) return nullptr;
        if (t.text == "true" || t.text == "false") {
          auto e = Node(Expr::Kind::kLiteral, "", t.offset, t.offset + t.length);
          e->value = Value::Bool(t.text == "true");
          return e;
        }
        if (Is("(")) {
          if (!Advance()) return nullptr;
          auto e = Node(Expr::Kind::kCall, t.text, t.offset, t.offset);
          if (!ParseList(depth, ")", &e->args)) return nullptr;
          e->length = End() - t.offset;
          return e;
        }
        return Node(Expr::Kind::kVariable, t.text, t.offset, t.offset + t.length);
      }
      case Token::kOp:
        if (Is("(")) {
          if (!Advance()) return nullptr;
          auto e = ParseOr(depth + 1);
          if (!e) return nullptr;
          if (!Is(")")) {
            Error(tok_.offset, tok_.length, "expected ')' but found " + Describe(tok_));
            return nullptr;
          }
          if (!Advance()) return nullptr;
          return e;
        }
        if (Is("[")) {
          if (!Advance()) return nullptr;
          auto e = Node(Expr::Kind::kVector, "", t.offset, t.offset);
          if (!ParseList(depth, "]", &e->args)) return nullptr;
          e->length = End() - t.offset;
          if (e->args.size() != 3 && e->args.size() != 6) {
            Error(t.offset, e->length,
                  "a vector has 3 elements [x, y, z] (or 6, a frame [x, y, z, R, P, Y]), not " +
                      std::to_string(e->args.size()));
            return nullptr;
          }
          return e;
        }
        break;
      default:
        break;
    }
    Error(t.offset, t.length, "expected a value but found " + Describe(t));
    return nullptr;
  }

  bool ParseList(int depth, const char* close, std::vector<std::unique_ptr<Expr>>* out) {
    if (Is(close)) return Advance();
    while (true) {
      auto e = ParseOr(depth + 1);
      if (!e) return false;
      out->push_back(std::move(e));
      if (Is(",")) {
        if (!Advance()) return false;
        continue;
      }
      if (Is(close)) return Advance();
      Error(tok_.offset, tok_.length,
            std::string("expected ',' or '") + close + "' but found " + Describe(tok_));
      return false;
    }
  }

  const ExprText& src_;
  const std::string& text_;
  DiagnosticEngine& diags_;
  Token tok_;
  size_t pos_ = 0, prev_end_ = 0;
  bool failed_ = false;
};

}  // namespace

SourceLoc ExprLoc(const ExprText& src, size_t offset, size_t length) {
  SourceLoc loc = src.loc;
  // Exact for one-line scalars; a folded or multi-line scalar points at its start.
  const bool one_line = src.loc.length >= src.text.size();
  if (loc.line && loc.column && one_line) {
    // Quoted YAML scalars start one column before their text.
    const bool quoted = src.loc.length >= src.text.size() + 2;
    loc.column += static_cast<uint32_t>(offset + (quoted ? 1 : 0));
    loc.length = static_cast<uint32_t>(std::max<size_t>(length, 1));
  }
  return loc;
}

std::unique_ptr<Expr> ParseExpr(const ExprText& text, DiagnosticEngine& diags) {
  Parser p(text, diags);
  return p.Parse();
}

void ParseInto(ExprText* text) {
  auto parsed = std::make_shared<ParsedText>();
  DiagnosticEngine errors;
  parsed->tree = ParseExpr(*text, errors);
  parsed->errors = errors.Sorted();
  text->parsed = std::move(parsed);
}

std::unique_ptr<Expr> ParsedExpr(const ExprText& text, DiagnosticEngine& diags) {
  if (!text.parsed) {
    // Every text a stage reads comes from lib/load (load::ParseExpressions); one that did not
    // is a tcc bug, reported rather than parsed here.
    diags.Report(DiagCode::kExprSyntax, text.loc,
                 "internal error: expression " + Quote(text.text) +
                     " was not parsed when it was loaded (a tcc bug; please report it)");
    return nullptr;
  }
  if (text.parsed->tree) return text.parsed->tree->Clone();
  for (const Diagnostic& d : text.parsed->errors) {
    Diagnostic& again = diags.Report(d.severity, d.code, d.loc, d.message);
    again.notes = d.notes;
    again.fix = d.fix;
  }
  return nullptr;
}

std::unique_ptr<Expr> Expr::Clone() const {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->name = name;
  e->value = value;
  e->offset = offset;
  e->length = length;
  e->type = type;
  for (const auto& a : args) e->args.push_back(a->Clone());
  return e;
}

namespace {
int Precedence(const std::string& op) {
  if (op == "||") return 1;
  if (op == "&&") return 2;
  if (op == "==" || op == "!=") return 3;
  if (op == "<" || op == "<=" || op == ">" || op == ">=") return 4;
  if (op == "+" || op == "-") return 5;
  return 6;  // * /
}
}  // namespace

std::string Expr::ToString() const {
  switch (kind) {
    case Kind::kLiteral:
      return value.ToString();
    case Kind::kVariable:
      return name;
    case Kind::kUnary: {
      std::string a = args[0]->ToString();
      if (args[0]->kind == Kind::kBinary) a = "(" + a + ")";
      return name + a;
    }
    case Kind::kBinary: {
      int p = Precedence(name);
      auto side = [&](const Expr& e, bool right) {
        std::string s = e.ToString();
        if (e.kind == Kind::kBinary) {
          int q = Precedence(e.name);
          if (q < p || (right && q == p)) s = "(" + s + ")";
        }
        return s;
      };
      return side(*args[0], false) + " " + name + " " + side(*args[1], true);
    }
    case Kind::kCall:
    case Kind::kVector: {
      std::string s = kind == Kind::kCall ? name + "(" : "[";
      for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i]->ToString();
      return s + (kind == Kind::kCall ? ")" : "]");
    }
  }
  return "";
}

void CollectNames(const Expr& expr, std::vector<std::string>* names) {
  if (expr.kind == Expr::Kind::kVariable) names->push_back(expr.name);
  for (const auto& a : expr.args) CollectNames(*a, names);
}

}  // namespace tcc::model
