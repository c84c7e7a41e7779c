// The abstract syntax of expressions (spec/expressions.md). Parsing, type checking and
// constant folding are in lib/resolve; lib/runtime evaluates what could not be folded.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/value.h"
#include "tcc/support/diagnostic.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

struct Expr;
struct ParsedText;

/// An expression as written: its text and where the text starts (the YAML scalar). Values
/// written as YAML structure (a pose mapping) arrive already evaluated in `literal`, with
/// `text` their printed form.
struct ExprText {
  std::string text;
  SourceLoc loc;
  std::optional<Value> literal;
  bool quoted = false;  // written as a quoted YAML string: a string where strings are expected
  /// The text parsed once, by lib/load (load::ParseExpressions), with what the parser said;
  /// stages take the tree with ParsedExpr (expr_lang.h) and never parse again.
  std::shared_ptr<const ParsedText> parsed;
  bool empty() const { return text.empty() && !literal; }
};

struct Expr {
  enum class Kind {
    kLiteral,   // value
    kVariable,  // name (may contain '.', e.g. body.wing_frame)
    kUnary,     // op: "-", "!"
    kBinary,    // op: + - * / == != < <= > >= && ||
    kCall,      // name(args)
    kVector,    // [a, b, c] (3 items) or [x, y, z, R, P, Y] (6 items, a teachingPlugin frame)
  };
  Kind kind = Kind::kLiteral;
  std::string name;  // variable or function name, or the operator
  Value value;       // literal
  std::vector<std::unique_ptr<Expr>> args;
  size_t offset = 0, length = 0;  // byte range in the expression text, for diagnostics
  Type type;                      // filled by the type checker

  std::unique_ptr<Expr> Clone() const;
  /// Prints the expression back in tcc syntax (canonical spacing).
  std::string ToString() const;
};

/// The parser's result for one ExprText: the tree, or the syntax errors it reported. Whether
/// they are errors depends on where the text is used (a string parameter takes any text), so
/// they are kept and reported by the stage that needs the expression.
struct ParsedText {
  std::unique_ptr<Expr> tree;
  std::vector<Diagnostic> errors;
};

}  // namespace tcc::model
