#include "scope.h"

#include "tcc/support/strings.h"

namespace tcc::resolve {

const model::Symbol* Scope::Find(std::string_view name) const {
  auto it = symbols_.find(name);
  if (it != symbols_.end()) return &it->second;
  return parent_ ? parent_->Find(name) : nullptr;
}

std::vector<std::string> Scope::Names() const {
  std::vector<std::string> v = parent_ ? parent_->Names() : std::vector<std::string>{};
  for (const auto& [k, s] : symbols_) v.push_back(k);
  return v;
}

model::Dialect DialectOf(const model::Skill& skill) {
  return skill.teaching_dialect ? model::Dialect::kTeaching : model::Dialect::kTcc;
}

Scope SkillScope(const model::Skill& skill, const model::Project& project) {
  Scope scope;
  for (const model::ParamDecl& p : skill.params) {
    scope.Add(p.name, model::Symbol{p.type, std::nullopt, false, "parameter"});
  }
  model::Type pose{model::ValueKind::kPose, {}, false};
  for (const model::ModelInstance& m : skill.models) {
    scope.Add(m.name, model::Symbol{pose, std::nullopt, false, "model"});
    if (const model::ModelMaster* master = project.FindMaster(m.master)) {
      for (const model::MasterFrame& f : master->frames) {
        scope.Add(m.name + "." + f.name, model::Symbol{pose, std::nullopt, false, "model frame"});
      }
    }
  }
  scope.Add("_RESULT", model::Symbol{model::Type{model::ValueKind::kInt, {}, false}, std::nullopt,
                                     true, "result"});
  return scope;
}

std::unique_ptr<model::Expr> CheckIn(const model::ExprText& text, const Scope& scope,
                                     model::Dialect dialect, const model::Type* expected,
                                     const std::string& what, DiagnosticEngine& diags) {
  if (!text.literal && expected && expected->kind == model::ValueKind::kString &&
      !IsStringReference(text, scope)) {
    // A string parameter takes the text itself ("M4", "close"), unless it names a string.
    model::ExprText literal = text;
    literal.literal = model::Value::String(text.text);
    return model::CheckedExpr(literal, scope.Lookup(), {}, diags);
  }
  model::CheckOptions o;
  o.dialect = dialect;
  o.known_names = scope.Names();
  std::unique_ptr<model::Expr> e = model::CheckedExpr(text, scope.Lookup(), o, diags);
  if (!e) return nullptr;
  if (expected && !expected->Accepts(e->type)) {
    bool unit = expected->kind == e->type.kind;
    diags.Report(unit ? DiagCode::kExprUnitMismatch : DiagCode::kExprTypeMismatch, text.loc,
                 what + " must be " + WithArticle(expected->ToString()) + ", but " +
                     Quote(text.text) + " is " + WithArticle(e->type.ToString()));
    return nullptr;
  }
  return e;
}

bool IsStringReference(const model::ExprText& text, const Scope& scope) {
  if (text.quoted || !IsIdentifier(text.text)) return false;
  const model::Symbol* s = scope.Find(text.text);
  return s && s->type.kind == model::ValueKind::kString;
}

}  // namespace tcc::resolve
