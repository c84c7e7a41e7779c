// Name scopes for checking and folding expressions: a skill's parameters and models, a
// workflow's flow parameters, a task's context. Private to lib/resolve.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "tcc/model/expr_lang.h"
#include "tcc/model/project.h"

namespace tcc::resolve {

class Scope {
 public:
  explicit Scope(const Scope* parent = nullptr) : parent_(parent) {}

  void Add(const std::string& name, model::Symbol symbol) { symbols_[name] = std::move(symbol); }
  const model::Symbol* Find(std::string_view name) const;
  model::SymbolLookup Lookup() const {
    return [this](std::string_view n) { return Find(n); };
  }
  std::vector<std::string> Names() const;

 private:
  const Scope* parent_;
  std::map<std::string, model::Symbol, std::less<>> symbols_;
};

/// The static scope of a skill: its parameters (types only), models, their masters' frames
/// (`model.frame`) and `_RESULT`.
Scope SkillScope(const model::Skill& skill, const model::Project& project);

model::Dialect DialectOf(const model::Skill& skill);

/// Parses and type-checks \p text in \p scope; nullptr (after reporting) on errors. When
/// \p expected is given, the result must be storable there (TCC0903/TCC0904).
std::unique_ptr<model::Expr> CheckIn(const model::ExprText& text, const Scope& scope,
                                     model::Dialect dialect, const model::Type* expected,
                                     const std::string& what, DiagnosticEngine& diags);

/// True when \p text is a plain name of a string-typed symbol in \p scope (a reference, not
/// a literal string).
bool IsStringReference(const model::ExprText& text, const Scope& scope);

}  // namespace tcc::resolve
