#include "scope.h"

#include "tcc/support/strings.h"

namespace tcc::runtime {

namespace {

using model::Symbol;
using model::Type;
using model::ValueKind;

Type Of(ValueKind k, model::Dimension d = {}) { return Type{k, d, false}; }

void Add(SymbolTable* t, const std::string& name, Type type, const char* origin) {
  Symbol s;
  s.type = type;
  s.runtime = true;
  s.origin = origin;
  t->symbols[name] = s;
}

}  // namespace

model::SymbolLookup SymbolTable::Lookup() const {
  return [this](std::string_view name) -> const Symbol* {
    auto it = symbols.find(std::string(name));
    return it == symbols.end() ? nullptr : &it->second;
  };
}

std::vector<std::string> SymbolTable::Names() const {
  std::vector<std::string> names;
  for (const auto& [k, v] : symbols) names.push_back(k);
  return names;
}

void AddRuntimeSymbols(const Bundle& bundle, SymbolTable* t) {
  for (const bundle::RuntimeName& n : bundle::RuntimeNames())
    Add(t, n.name, n.type, "run-time value");
  for (const Part& p : bundle.parts) {
    for (const char* what : {"pose", "start", "assembled"}) {
      Add(t, p.name + "." + what, Of(ValueKind::kPose), "part pose");
    }
    for (const auto& [feature, pose] : p.features) {
      Add(t, p.name + "." + feature, Of(ValueKind::kPose), "feature pose");
    }
  }
}

SymbolTable ScopeTypes(const Bundle& bundle, const Task* task) {
  SymbolTable t;
  AddRuntimeSymbols(bundle, &t);
  for (const Param& f : bundle.flow) Add(&t, f.name, f.type, "flow parameter");
  if (task) {
    Add(&t, "_RESULT", Of(ValueKind::kPose), "run-time value");
    for (const Param& p : task->params) {
      Type type = p.type;
      if (!p.binding.empty()) {
        if (const Param* f = bundle.FindFlow(p.binding)) type = f->type;
      }
      Add(&t, p.name, type, "task parameter");
    }
  }
  return t;
}

std::shared_ptr<const model::Expr> CheckRuntimeExpr(const std::string& text, const SourceLoc& loc,
                                                    const Type& want, const SymbolTable& table,
                                                    const Reader& r) {
  DiagnosticEngine scratch;
  model::ExprText src{text, loc, std::nullopt};
  std::unique_ptr<model::Expr> e = model::ParseExpr(src, scratch);
  bool good = e != nullptr;
  if (good) {
    model::CheckOptions options;
    options.known_names = table.Names();
    good = model::CheckExpr(*e, src, table.Lookup(), options, scratch);
  }
  if (!good || scratch.has_errors()) {
    for (const Diagnostic& d : scratch.Sorted()) {
      if (d.severity < Severity::kError) continue;
      SourceLoc at = d.loc;
      at.path = loc.path;
      Diagnostic& out = r.Report(DiagCode::kBundleBadExpression, at,
                                 "bad expression " + Quote(text) + ": " + d.message);
      out.notes = d.notes;
      break;  // the first problem; later ones usually follow from it
    }
    return nullptr;
  }
  if (!want.Accepts(e->type)) {
    r.Report(DiagCode::kBundleBadExpression, loc,
             "expression " + Quote(text) + " is " + WithArticle(e->type.ToString()) +
                 ", expected " + WithArticle(want.ToString()));
    return nullptr;
  }
  return std::shared_ptr<const model::Expr>(std::move(e));
}

}  // namespace tcc::runtime
