// The expression language (spec/expressions.md): parsing with positions, static type and
// unit checking, evaluation and constant folding. Grammar and built-ins are the
// teachingPlugin's (xyz, rpy, rotFromRpy, rpyFromRot, `[x,y,z,R,P,Y]` frames) extended with
// units, booleans, pose composition, inverse and offsets along frame axes.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "tcc/model/expr.h"
#include "tcc/model/value.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::model {

/// How bare numbers are read where a dimension is expected. tcc files use SI (radians);
/// files imported from the teachingPlugin use metres and degrees (its convention), so their
/// expressions keep their text and meaning.
enum class Dialect { kTcc, kTeaching };

/// Parses \p text; syntax errors are reported at their character position (TCC0901) and
/// yield nullptr.
std::unique_ptr<Expr> ParseExpr(const ExprText& text, DiagnosticEngine& diags);

/// The tree lib/load parsed for \p text (a copy each stage may type and fold), or nullptr after
/// reporting the syntax errors the parser found. Stages never parse: a text load did not parse
/// is reported as a tcc bug (TCC0901) and yields nullptr.
std::unique_ptr<Expr> ParsedExpr(const ExprText& text, DiagnosticEngine& diags);

/// Parses \p text into text.parsed, keeping the parser's diagnostics (lib/load calls this once
/// per expression).
void ParseInto(ExprText* text);

/// What a name means while checking and folding.
struct Symbol {
  Type type;
  std::optional<Value> value;  // known at compile time
  bool runtime = false;        // written while the program runs (a recognised pose)
  std::string origin;          // for messages: "task parameter", "flow parameter", ...
};

using SymbolLookup = std::function<const Symbol*(std::string_view name)>;

struct CheckOptions {
  Dialect dialect = Dialect::kTcc;
  /// Candidate names for did-you-mean suggestions on unknown names.
  std::vector<std::string> known_names;
};

/// Infers and records the type of every node; reports unknown names (TCC0902), type errors
/// (TCC0903), unit errors (TCC0904) and wrong calls (TCC0905) at their characters inside
/// \p source. Returns false when anything was reported.
bool CheckExpr(Expr& expr, const ExprText& source, const SymbolLookup& lookup,
               const CheckOptions& options, DiagnosticEngine& diags);

/// The checked tree of \p text: a structured value (text.literal) as a one-node tree, else
/// load's parse of it, type-checked; nullptr after reporting.
std::unique_ptr<Expr> CheckedExpr(const ExprText& text, const SymbolLookup& lookup,
                                  const CheckOptions& options, DiagnosticEngine& diags);

/// Evaluates a checked expression; nullopt when a variable has no value (or on a run-time
/// error such as division by zero, described in \p error).
std::optional<Value> EvalExpr(const Expr& expr, const SymbolLookup& lookup, Dialect dialect,
                              std::string* error = nullptr);

/// Folds every constant subtree of a checked expression in place; returns the value when the
/// whole expression folded.
std::optional<Value> FoldExpr(std::unique_ptr<Expr>& expr, const SymbolLookup& lookup,
                              Dialect dialect);

/// The names an expression reads.
void CollectNames(const Expr& expr, std::vector<std::string>* names);

/// The location of bytes [offset, offset + length) of an expression's text in its file.
SourceLoc ExprLoc(const ExprText& text, size_t offset, size_t length);

/// The built-in functions, for documentation and completion.
const std::vector<std::string>& BuiltinFunctionNames();

/// Converts a value to the SI-with-dimension form expected by \p target (bare numbers take
/// the dimension, in the dialect's unit); false if incompatible.
bool CoerceValue(const Value& in, const Type& target, Dialect dialect, Value* out);

}  // namespace tcc::model
