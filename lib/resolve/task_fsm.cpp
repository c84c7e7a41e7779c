// The state machine of each task instance, as the runner will run it (spec/bundle.md "Tasks"):
// every state's configuration, the monitors' settings, the transitions' calls and
// reconfigurations and the decisions' conditions checked against the instance's parameters
// and folded where they are known, residual run-time expressions where not. A state's action
// block (exit calls, its own monitors, pre- and postconditions) is resolved the same way; a
// state that calls another skill becomes a block with that skill's state machine, whose
// parameters are bound to the call's arguments (in the instance's terms, so that what is left
// for run time reads the instance's parameters only).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "tcc/model/expr_lang.h"
#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

#include "check_internal.h"
#include "resolver.h"
#include "scope.h"

namespace tcc::resolve::resolver {

namespace {

using bundle::BValue;
using model::Value;

// A called skill's parameters as expressions in the task instance's terms (a literal, or what
// is left for run time), and its output parameters as the instance parameters they write.
using Bindings = std::map<std::string, std::shared_ptr<const model::Expr>>;
using Outputs = std::map<std::string, std::string>;

// Replaces the names \p b binds with their expressions.
void Substitute(std::unique_ptr<model::Expr>& e, const Bindings& b) {
  if (e->kind == model::Expr::Kind::kVariable) {
    if (auto it = b.find(e->name); it != b.end()) {
      e = it->second->Clone();
      return;
    }
  }
  for (auto& a : e->args) Substitute(a, b);
}

std::shared_ptr<const model::Expr> LiteralExpr(const Value& v) {
  auto lit = std::make_shared<model::Expr>();
  lit->kind = model::Expr::Kind::kLiteral;
  lit->value = v;
  lit->type = v.type;
  return lit;
}

// An expression's value for the bundle: a folded constant, or the residual expression; neither
// (written as null) after an error. The text is checked in \p check and folded in \p fold,
// with the names \p bindings binds (a called skill's parameters) replaced first.
BValue ValueOrExpr(const model::ExprText& text, const model::Type& want, const Scope& check,
                   const Scope& fold, const Bindings* bindings, model::Dialect dialect,
                   DiagnosticEngine& diags, const std::string& what) {
  if (text.literal) {
    Value c;
    if (model::CoerceValue(*text.literal, want, dialect, &c)) return BValue::Constant(c);
    return BValue::Constant(*text.literal);
  }
  // A string parameter takes text as is, unless it names a string symbol.
  if (want.kind == model::ValueKind::kString && !IsStringReference(text, check))
    return BValue::Constant(Value::String(text.text));
  // Types are not required here: the skill checks reported mismatches already; a constant is
  // coerced to the parameter's type below.
  std::unique_ptr<model::Expr> e = CheckIn(text, check, dialect, nullptr, what, diags);
  if (!e) return BValue{};
  if (bindings) Substitute(e, *bindings);
  std::optional<Value> v = model::FoldExpr(e, fold.Lookup(), dialect);
  Value c;
  if (v && model::CoerceValue(*v, want, dialect, &c)) return BValue::Constant(c);
  if (v) {
    diags.Report(DiagCode::kExprTypeMismatch, text.loc,
                 what + " must be " + WithArticle(want.ToString()));
    return BValue{};
  }
  BValue b = BValue::Expression(model::Type{want.kind, {}, false}, e->ToString());
  b.expr = std::move(e);  // the checked residual, which the URScript writer translates
  return b;
}

BValue ValueOrExpr(const model::ExprText& text, const model::Type& want, const Scope& symbols,
                   model::Dialect dialect, DiagnosticEngine& diags, const std::string& what) {
  return ValueOrExpr(text, want, symbols, symbols, nullptr, dialect, diags, what);
}

// A bool value as a condition's text: "true", "false" or the residual expression.
BValue ConditionValue(const BValue& v) {
  if (!v.constant) return v;
  bool yes = v.constant->type.kind == model::ValueKind::kBool && v.constant->b;
  return BValue::Expression(model::Type{model::ValueKind::kBool, {}, false},
                            yes ? "true" : "false");
}

// The scope of a task instance: its resolved parameters (values; run-time ones as run-time).
Scope InstanceSymbols(const model::TaskInstance& inst) {
  Scope s;
  for (const model::ResolvedParam& p : inst.params) {
    model::Symbol sym{p.type, std::nullopt, true, "parameter"};
    if (p.state == model::ResolvedParam::State::kValue && p.value) {
      sym.value = p.value;
      sym.runtime = false;
    }
    s.Add(p.name, sym);
  }
  s.Add("_RESULT", model::Symbol{model::Type{model::ValueKind::kInt, {}, false}, std::nullopt, true,
                                 "result"});
  return s;
}

// A constant as the symbol a monitor setting may name: the value as the bundle writes it
// (tidied, emit::Clean), when it has the parameter's kind.
std::optional<Value> ConfigSymbolValue(const BValue& v, const model::Type& t) {
  if (!v.constant) return std::nullopt;
  const Value& c = *v.constant;
  bool number = c.type.kind == model::ValueKind::kScalar || c.type.kind == model::ValueKind::kInt;
  double d = c.type.kind == model::ValueKind::kInt ? static_cast<double>(c.i) : c.s;
  switch (t.kind) {
    case model::ValueKind::kScalar:
      return number ? std::optional<Value>(Value::Scalar(TidyNumber(d), t.dim)) : std::nullopt;
    case model::ValueKind::kInt:
      if (c.type.kind == model::ValueKind::kInt) return Value::Int(c.i);
      return number ? std::optional<Value>(Value::Int(static_cast<long>(TidyNumber(d))))
                    : std::nullopt;
    case model::ValueKind::kBool:
      return c.type.kind == model::ValueKind::kBool ? std::optional<Value>(c) : std::nullopt;
    case model::ValueKind::kString:
      return c.type.kind == model::ValueKind::kString ? std::optional<Value>(c) : std::nullopt;
    case model::ValueKind::kVec3:
      if (c.type.kind != model::ValueKind::kVec3) return std::nullopt;
      return Value::Vector(
          model::Vec3(TidyNumber(c.v.x()), TidyNumber(c.v.y()), TidyNumber(c.v.z())), t.dim);
    default:
      return std::nullopt;
  }
}

// A call argument is a plain JSON scalar: numbers and booleans as such, everything else as
// text (an expression, or a vector's JSON).
bundle::CallArg CallArgOf(const BValue& v) {
  bundle::CallArg a;
  if (!v.constant) {
    a.text = v.expr_text;
    return a;
  }
  const Value& c = *v.constant;
  switch (c.type.kind) {
    case model::ValueKind::kScalar:
    case model::ValueKind::kInt:
      a.kind = bundle::CallArg::Kind::kNumber;
      a.is_number = true;
      a.number = c.type.kind == model::ValueKind::kInt ? static_cast<double>(c.i) : TidyNumber(c.s);
      a.text = c.type.kind == model::ValueKind::kInt ? std::to_string(c.i) : FormatDouble(a.number);
      return a;
    case model::ValueKind::kBool:
      a.kind = bundle::CallArg::Kind::kBool;
      a.text = c.b ? "true" : "false";
      return a;
    case model::ValueKind::kString:
      a.text = c.str;
      return a;
    default:
      a.constant = c;  // written as its JSON text (bundle_writer.cpp)
      return a;
  }
}

bool MonitorKindOf(const std::string& name, bundle::Monitor::Kind* kind) {
  using K = bundle::Monitor::Kind;
  static const std::pair<const char*, K> kKinds[] = {
      {"reached", K::kReached},          {"force_above", K::kForceAbove},
      {"torque_above", K::kTorqueAbove}, {"depth_reached", K::kDepthReached},
      {"timeout", K::kTimeout},          {"collision", K::kCollision},
      {"gripper", K::kGripper},          {"condition", K::kCondition}};
  for (const auto& [n, k] : kKinds) {
    if (name == n) {
      *kind = k;
      return true;
    }
  }
  return false;
}

// Nested blocks deeper than this are not built (calls that recurse are reported by the checks;
// the runner reads 16 levels).
constexpr int kMaxCallDepth = 15;

class TaskFsmBuilder {
 public:
  /// The skill of a task instance.
  TaskFsmBuilder(const model::Project& project, const model::Skill& skill,
                 const model::TaskInstance& inst, DiagnosticEngine& diags)
      : project_(project),
        skill_(skill),
        diags_(diags),
        symbols_(InstanceSymbols(inst)),
        block_symbols_(&symbols_),
        fold_(&block_symbols_),
        dialect_(DialectOf(skill)) {
    for (const bundle::RuntimeName& n : bundle::RuntimeNames()) {
      if (!symbols_.Find(n.name))
        block_symbols_.Add(n.name, model::Symbol{n.type, std::nullopt, true, "run-time value"});
    }
  }

  /// A skill that a state of \p outer calls, with its parameters bound.
  TaskFsmBuilder(const model::Skill& callee, const TaskFsmBuilder& outer, Bindings bindings,
                 Outputs outputs)
      : project_(outer.project_),
        skill_(callee),
        diags_(outer.diags_),
        symbols_(SkillScope(callee, outer.project_)),
        block_symbols_(BlockScope(callee, outer.project_)),
        fold_(outer.fold_),
        dialect_(DialectOf(callee)),
        nested_(true),
        bindings_(std::move(bindings)),
        outputs_(std::move(outputs)),
        depth_(outer.depth_ + 1) {}

  bundle::Fsm Build() {
    bundle::Fsm fsm;
    fsm.initial = Initial();
    for (const model::SkillNode& n : skill_.nodes) {
      if (n.kind == model::SkillNode::Kind::kInitial || n.kind == model::SkillNode::Kind::kMerge) {
        continue;
      }
      fsm.states.push_back(State(n));
    }
    for (const model::SkillTransition& t : skill_.transitions) {
      const model::SkillNode* from = skill_.FindNode(t.from);
      if (!from || from->kind == model::SkillNode::Kind::kInitial ||
          from->kind == model::SkillNode::Kind::kMerge ||
          from->kind == model::SkillNode::Kind::kDecision) {
        continue;  // initial and merge exits are folded into their targets; decisions carry
                   // then/else
      }
      bundle::Transition out;
      out.from = t.from;
      out.to = Resolve(t.to);
      out.on = t.on.empty() ? DefaultEvent(*from) : t.on;
      for (const model::TransitionCall& c : t.calls) out.calls.push_back(CallOf(c));
      const model::SkillNode* to = skill_.FindNode(t.to);
      const model::AtomicSkill* ta = to ? project_.FindAtomicSkill(to->call) : nullptr;
      for (const model::Argument& arg : t.configure) {
        const model::ParamDecl* d = ta ? ta->FindParam(arg.name) : nullptr;
        out.configure[arg.name] = Eval(arg.value, d ? d->type : model::Type{}, Quote(arg.name));
      }
      fsm.transitions.push_back(std::move(out));
    }
    return fsm;
  }

 private:
  // An expression of this skill (a configuration value, an argument) for the bundle.
  BValue Eval(const model::ExprText& text, const model::Type& want, const std::string& what) {
    return ValueOrExpr(text, want, symbols_, *fold_, nested_ ? &bindings_ : nullptr, dialect_,
                       diags_, what);
  }
  // The same for a condition or a monitor setting, which may read the run-time names.
  BValue EvalBlock(const model::ExprText& text, const model::Type& want, const std::string& what) {
    return ValueOrExpr(text, want, block_symbols_, *fold_, nested_ ? &bindings_ : nullptr, dialect_,
                       diags_, what);
  }

  bundle::Call CallOf(const model::TransitionCall& c) {
    const model::AtomicSkill* a = project_.FindAtomicSkill(c.call);
    bundle::Call call;
    call.call = c.call;
    call.loc = c.loc;
    const model::Type length{model::ValueKind::kScalar, model::dim::kLength, false};
    for (const model::Argument& arg : c.args) {
      const model::ParamDecl* d = a ? a->FindParam(arg.name) : nullptr;
      const model::Type& type = d                     ? d->type
                                : c.call == "retract" ? length  // retract's distance
                                                      : model::Type{};
      call.args[arg.name] = CallArgOf(Eval(arg.value, type, "argument " + Quote(arg.name)));
    }
    return call;
  }

  // A merge passes straight through: transitions into it go to its successor.
  std::string Resolve(const std::string& name, int depth = 0) const {
    const model::SkillNode* n = skill_.FindNode(name);
    if (!n || depth > 64) return name;
    if (n->kind == model::SkillNode::Kind::kMerge || n->kind == model::SkillNode::Kind::kInitial) {
      for (const auto& t : skill_.transitions) {
        if (t.from == name) return Resolve(t.to, depth + 1);
      }
    }
    return name;
  }

  std::string Initial() const {
    for (const model::SkillNode& n : skill_.nodes) {
      if (n.kind == model::SkillNode::Kind::kInitial) return Resolve(n.name);
    }
    return skill_.nodes.empty() ? "" : Resolve(skill_.nodes.front().name);
  }

  std::string DefaultEvent(const model::SkillNode& n) const {
    if (const model::AtomicSkill* a = project_.FindAtomicSkill(n.call)) {
      if (!a->events.empty()) return a->events.front();
    }
    if (const model::Skill* callee = CalledSkill(project_, n.call)) {
      std::vector<std::string> finals = FinalOutcomes(*callee);
      if (!finals.empty() && std::find(finals.begin(), finals.end(), "success") == finals.end())
        return finals.front();
      return "success";
    }
    return "done";
  }

  // A state: its activity, then the action block around it.
  bundle::State State(const model::SkillNode& n) {
    bundle::State s = Activity(n);
    if (s.kind == bundle::State::Kind::kSkill || s.kind == bundle::State::Kind::kDialog ||
        s.kind == bundle::State::Kind::kBlock) {
      ActionBlock(n, &s);
    }
    return s;
  }

  bundle::State Activity(const model::SkillNode& n) {
    bundle::State s;
    s.name = n.name;
    s.loc = n.call_loc.line ? n.call_loc : n.loc;
    switch (n.kind) {
      case model::SkillNode::Kind::kFinal:
        s.kind = bundle::State::Kind::kFinal;
        s.outcome = n.outcome;
        return s;
      case model::SkillNode::Kind::kDecision: {
        s.kind = bundle::State::Kind::kDecision;
        model::Type b{model::ValueKind::kBool, {}, false};
        BValue c = Eval(n.condition, b, "condition");
        bool folded =
            c.constant && c.constant->type.kind == model::ValueKind::kBool && c.constant->b;
        s.condition = c.constant ? (folded ? "true" : "false") : c.expr_text;
        for (const auto& t : skill_.transitions) {
          if (t.from != n.name) continue;
          (t.on == "false" ? s.otherwise : s.then) = Resolve(t.to);
        }
        return s;
      }
      default:
        break;
    }
    const model::AtomicSkill* atomic = project_.FindAtomicSkill(n.call);
    if (!atomic) {
      if (const model::Skill* callee = CalledSkill(project_, n.call)) return Block(n, *callee, s);
      s.kind = bundle::State::Kind::kCommand;
      s.command = n.call;
      for (const model::Argument& a : n.args) {
        s.config[a.name] =
            Eval(a.value, model::Type{model::ValueKind::kScalar, {}, true}, Quote(a.name));
      }
      return s;
    }
    if (atomic->name == "wait_user") return Dialog(n, std::move(s));
    s.kind = bundle::State::Kind::kSkill;
    s.skill = atomic->name;
    s.transfer = n.transfer;
    if (atomic->name != "move_cartesian") s.transfer = false;  // reported by CheckNode
    Scope config_symbols;
    for (const model::ParamDecl& p : atomic->params) {
      const model::Argument* given = nullptr;
      for (const auto& a : n.args) {
        if (a.name == p.name) given = &a;
      }
      BValue v;
      if (p.output) {
        // The instance parameter the skill writes its result into.
        std::string into = given ? given->value.text : p.name;
        if (auto it = outputs_.find(into); it != outputs_.end()) into = it->second;
        v = BValue::Constant(Value::String(into));
      } else if (given) {
        v = Eval(given->value, p.type, "argument " + Quote(p.name) + " of state " + Quote(n.name));
      } else if (p.default_value) {
        v = ValueOrExpr(*p.default_value, p.type, config_symbols, model::Dialect::kTcc, diags_,
                        "default of " + Quote(p.name));
      } else {
        continue;  // configured by an incoming transition, or reported by the checks
      }
      // Constants feed the monitors' settings.
      model::Symbol sym{p.type, std::nullopt, true, "config"};
      if (v.constant && !p.output) {
        sym.value = ConfigSymbolValue(v, p.type);
        sym.runtime = !sym.value;
      }
      config_symbols.Add(p.name, sym);
      s.config[p.name] = std::move(v);
    }
    for (const model::MonitorDecl& m : atomic->monitors) {
      // `done`, `failed` and `answer` restate the activity's own outcomes (spec/bundle.md
      // "Atomic skills"): the runner's activity ends on them by itself.
      if (m.kind == "done" || m.kind == "failed" || m.kind == "answer") continue;
      s.monitors.push_back(Monitor(m, n, config_symbols));
    }
    for (const auto& a : n.model_actions) {
      s.model_actions.push_back(
          {a.kind == model::ModelAction::Kind::kAttach ? "attach" : "detach", a.model});
    }
    return s;
  }

  // A state that calls a skill: a block whose activity is that skill's state machine.
  bundle::State Block(const model::SkillNode& n, const model::Skill& callee, bundle::State s) {
    s.kind = bundle::State::Kind::kBlock;
    s.fsm = std::make_shared<bundle::Fsm>();
    if (depth_ >= kMaxCallDepth) return s;  // a cycle, reported by CheckSkillCallCycles
    Bindings bindings;
    Outputs outputs;
    BindCall(n, callee, &bindings, &outputs);
    TaskFsmBuilder inner(callee, *this, std::move(bindings), std::move(outputs));
    *s.fsm = inner.Build();
    for (const auto& a : n.model_actions) {
      s.model_actions.push_back(
          {a.kind == model::ModelAction::Kind::kAttach ? "attach" : "detach", a.model});
    }
    return s;
  }

  // An expression of this skill, typed \p want, in the instance's terms: a literal when it
  // folds, else what is left for run time.
  std::shared_ptr<const model::Expr> Bound(const model::ExprText& text, const model::Type& want,
                                           const Scope& check, const Bindings* bindings,
                                           model::Dialect dialect) {
    DiagnosticEngine quiet;  // checked with the skills (CheckSkillCall, CheckSkill)
    std::unique_ptr<model::Expr> e = CheckIn(text, check, dialect, &want, "argument", quiet);
    if (!e) return nullptr;
    if (bindings) Substitute(e, *bindings);
    std::optional<Value> v = model::FoldExpr(e, fold_->Lookup(), dialect);
    Value c;
    if (v && model::CoerceValue(*v, want, dialect, &c)) return LiteralExpr(c);
    return std::shared_ptr<const model::Expr>(std::move(e));
  }

  // The callee's parameters from the call's arguments, then its defaults and table lookups
  // (which may read the others).
  void BindCall(const model::SkillNode& n, const model::Skill& callee, Bindings* out,
                Outputs* outs) {
    std::vector<const model::ParamDecl*> todo;
    for (const model::ParamDecl& p : callee.params) {
      const model::Argument* given = nullptr;
      for (const auto& a : n.args) {
        if (a.name == p.name) given = &a;
      }
      if (p.output) {
        std::string into = given ? given->value.text : p.name;
        if (auto it = outputs_.find(into); it != outputs_.end()) into = it->second;
        (*outs)[p.name] = into;
        continue;
      }
      if (!given) {
        todo.push_back(&p);
        continue;
      }
      if (auto e =
              Bound(given->value, p.type, symbols_, nested_ ? &bindings_ : nullptr, dialect_)) {
        CheckRange(n, callee, p, *e, given->value.loc);
        (*out)[p.name] = std::move(e);
      }
    }
    Scope callee_scope = SkillScope(callee, project_);
    model::Dialect callee_dialect = DialectOf(callee);
    bool progress = true;
    while (progress && !todo.empty()) {
      progress = false;
      for (auto it = todo.begin(); it != todo.end();) {
        const model::ParamDecl& p = **it;
        std::shared_ptr<const model::Expr> e;
        bool ready = true;
        if (p.default_value) {
          DiagnosticEngine quiet;
          std::unique_ptr<model::Expr> t =
              CheckIn(*p.default_value, callee_scope, callee_dialect, &p.type, "default", quiet);
          if (t) {
            std::vector<std::string> names;
            model::CollectNames(*t, &names);
            for (const std::string& name : names) {
              if (callee.FindParam(name) && !out->count(name)) ready = false;
            }
          }
          if (ready && t) e = Bound(*p.default_value, p.type, callee_scope, out, callee_dialect);
        } else if (p.derive) {
          auto key = out->find(p.derive->key);
          if (key == out->end()) {
            ready = callee.FindParam(p.derive->key) == nullptr;
          } else {
            e = Derived(n, callee, p, *key->second);
          }
        }
        if (!ready) {
          ++it;
          continue;
        }
        if (e) (*out)[p.name] = std::move(e);
        it = todo.erase(it);
        progress = true;
      }
    }
  }

  // A derived parameter of a called skill (seed 004 iii): the table's row the key names.
  std::shared_ptr<const model::Expr> Derived(const model::SkillNode& n, const model::Skill& callee,
                                             const model::ParamDecl& p, const model::Expr& key) {
    const model::Table* table = project_.FindTable(p.derive->table);
    if (!table || key.kind != model::Expr::Kind::kLiteral) return nullptr;
    const Value& kv = key.value;
    std::string row_key = kv.type.kind == model::ValueKind::kString ? kv.str : kv.ToString();
    const model::TableRow* row = table->FindRow(row_key);
    if (!row) {
      std::vector<std::string> keys;
      for (const auto& r : table->rows) keys.push_back(r.key);
      SourceLoc at = n.call_loc;
      for (const auto& a : n.args) {
        if (a.name == p.derive->key) at = a.value.loc;
      }
      Diagnostic& d = diags_.Report(DiagCode::kMissingTableRow, at,
                                    "table " + Quote(table->name) + " has no row " +
                                        Quote(row_key) + " (state " + Quote(n.name) + " derives " +
                                        Quote(p.name) + " of skill " + Quote(callee.name) +
                                        " from it); rows: " + Join(keys, ", "));
      d.notes.push_back({table->loc, "the table"});
      return nullptr;
    }
    auto v = row->values.find(p.derive->column);
    if (v == row->values.end()) return nullptr;
    return LiteralExpr(p.type.kind == model::ValueKind::kInt
                           ? Value::Int(std::lround(v->second))
                           : Value::Scalar(v->second, p.type.dim));
  }

  void CheckRange(const model::SkillNode& n, const model::Skill& callee, const model::ParamDecl& p,
                  const model::Expr& e, const SourceLoc& at) {
    if (e.kind != model::Expr::Kind::kLiteral || e.value.type.kind != model::ValueKind::kScalar)
      return;
    double v = e.value.s;
    if ((p.min && v < *p.min - 1e-12 * std::abs(*p.min)) ||
        (p.max && v > *p.max + 1e-12 * std::abs(*p.max))) {
      Diagnostic& d =
          diags_.Report(DiagCode::kParamOutOfRange, at,
                        Quote(p.name) + " of skill " + Quote(callee.name) + " called by state " +
                            Quote(n.name) + " is " + FormatDouble(v) + " (SI), outside [" +
                            (p.min ? FormatDouble(*p.min) : "-inf") + ", " +
                            (p.max ? FormatDouble(*p.max) : "inf") + "]");
      d.notes.push_back({p.loc, "the range is declared here"});
    }
  }

  // The action block around the activity (seed 004): exit calls, the state's own monitors,
  // pre- and postconditions.
  void ActionBlock(const model::SkillNode& n, bundle::State* s) {
    for (const model::TransitionCall& c : n.exit_calls) {
      bundle::Call call = CallOf(c);
      auto action = call.args.find("action");
      if (call.call == "gripper" && action != call.args.end() && action->second.text != "open" &&
          action->second.text != "close") {
        SourceLoc at = c.loc;
        for (const auto& a : c.args) {
          if (a.name == "action") at = a.value.loc;
        }
        diags_.Report(DiagCode::kExitCallInvalid, at,
                      "the exit handler of state " + Quote(n.name) +
                          " calls the gripper with action " + Quote(action->second.text) +
                          "; it is open or close");
      }
      s->exit_calls.push_back(std::move(call));
    }
    for (const model::MonitorDecl& m : n.monitors) s->monitors.push_back(StateMonitor(m, n));
    const model::Type b{model::ValueKind::kBool, {}, false};
    auto conditions = [&](const std::vector<model::ConditionDecl>& in, const char* fallback,
                          const char* what, std::vector<bundle::Condition>* out) {
      for (const model::ConditionDecl& c : in) {
        bundle::Condition cond;
        cond.expr = ConditionValue(EvalBlock(c.expr, b, what));
        cond.expr.loc = c.expr.loc;
        cond.outcome = c.outcome.empty() ? fallback : c.outcome;
        cond.after = c.after;
        cond.loc = c.loc;
        out->push_back(std::move(cond));
      }
    };
    conditions(n.preconditions, "precondition_failed", "precondition", &s->preconditions);
    conditions(n.postconditions, "postcondition_failed", "postcondition", &s->postconditions);
  }

  // A monitor a state declares itself: its settings are expressions over the skill's
  // parameters, constants by the time the program is compiled (a condition is evaluated while
  // it runs).
  bundle::Monitor StateMonitor(const model::MonitorDecl& m, const model::SkillNode& n) {
    bundle::Monitor out;
    out.event = m.event;
    out.loc = m.loc;
    if (!MonitorKindOf(m.kind, &out.kind)) return out;  // reported by CheckActionBlock
    for (const model::Argument& a : m.args) {
      if (a.name == "description") continue;
      if (a.name == "expr") {
        out.condition =
            ConditionValue(EvalBlock(a.value, model::Type{model::ValueKind::kBool, {}, false},
                                     "condition of monitor " + Quote(m.event)));
        out.condition.loc = a.value.loc;
        continue;
      }
      model::Dimension dim = a.name == "seconds"                               ? model::dim::kTime
                             : a.name != "threshold"                           ? model::dim::kLength
                             : out.kind == bundle::Monitor::Kind::kTorqueAbove ? model::dim::kTorque
                                                                               : model::dim::kForce;
      model::Type want = a.name == "axis"    ? model::Type{model::ValueKind::kVec3, {}, true}
                         : a.name == "state" ? model::Type{model::ValueKind::kString, {}, false}
                                             : model::Type{model::ValueKind::kScalar, dim, false};
      BValue v = EvalBlock(a.value, want, "monitor setting " + Quote(a.name));
      if (!v.constant && v.expr_text.empty()) continue;  // reported
      if (!SetMonitorField(a.name, v, &out)) {
        diags_.Report(DiagCode::kMonitorInvalid, a.value.loc,
                      "monitor setting " + Quote(a.name) + " of state " + Quote(n.name) +
                          " must be known when the program is compiled, but " +
                          Quote(a.value.text) + " is known only while it runs");
      }
    }
    if (out.kind == bundle::Monitor::Kind::kGripper) {
      if (out.gripper_state == "close") out.gripper_state = "closed";
      if (out.gripper_state != "open" && out.gripper_state != "closed" &&
          out.gripper_state != "failed") {
        SourceLoc at = m.loc;
        for (const auto& a : m.args) {
          if (a.name == "state") at = a.value.loc;
        }
        diags_.Report(
            DiagCode::kMonitorInvalid, at,
            "a gripper monitor's state is open, closed or failed, not " + Quote(out.gripper_state));
      }
    }
    return out;
  }

  // A monitor's settings are constants (the runner reads numbers, a unit axis, a gripper state).
  bundle::Monitor Monitor(const model::MonitorDecl& m, const model::SkillNode& n,
                          const Scope& config_symbols) {
    bundle::Monitor out;
    out.event = m.event;
    out.loc = m.loc;
    if (!MonitorKindOf(m.kind, &out.kind)) {
      diags_.Report(DiagCode::kUnknownCommand, m.loc,
                    "monitor kind " + Quote(m.kind) + " of state " + Quote(n.name) +
                        " is not one a runner observes");
      return out;
    }
    for (const model::Argument& a : m.args) {
      DiagnosticEngine quiet;  // monitor settings were checked with the atomic skill
      BValue v = ValueOrExpr(a.value, model::Type{model::ValueKind::kScalar, {}, true},
                             config_symbols, model::Dialect::kTcc, quiet, Quote(a.name));
      if (!v.constant && v.expr_text.empty()) {
        // Not a scalar: vectors and strings.
        if (auto e = model::ParsedExpr(a.value, quiet)) {
          model::CheckOptions o;
          model::CheckExpr(*e, a.value, config_symbols.Lookup(), o, quiet);
          if (auto val = model::FoldExpr(e, config_symbols.Lookup(), model::Dialect::kTcc)) {
            v = BValue::Constant(*val);
          } else {
            v = BValue::Expression(model::Type{e->type.kind, {}, false}, e->ToString());
          }
        }
      }
      if (a.name == "expr" && out.kind == bundle::Monitor::Kind::kCondition) {
        out.condition = BValue::Expression(model::Type{model::ValueKind::kBool, {}, false},
                                           v.constant ? a.value.text : v.expr_text);
        continue;
      }
      if (!SetMonitorField(a.name, v, &out)) {
        diags_.Report(DiagCode::kCommandArgMismatch, a.value.loc,
                      "monitor setting " + Quote(a.name) + " of state " + Quote(n.name) +
                          " must be a constant " +
                          (a.name == "axis"    ? "vector"
                           : a.name == "state" ? "gripper state"
                                               : "number") +
                          " when the program is compiled");
      }
    }
    if (out.kind == bundle::Monitor::Kind::kGripper && out.gripper_state == "close") {
      out.gripper_state = "closed";
    }
    return out;
  }

  static bool SetMonitorField(const std::string& name, const BValue& v, bundle::Monitor* m) {
    if (!v.constant) return false;
    const Value& c = *v.constant;
    bool number = c.type.kind == model::ValueKind::kScalar || c.type.kind == model::ValueKind::kInt;
    double d = TidyNumber(c.type.kind == model::ValueKind::kInt ? static_cast<double>(c.i) : c.s);
    if (name == "threshold" && number)
      m->threshold = d;
    else if (name == "tolerance" && number)
      m->tolerance = d;
    else if (name == "depth" && number)
      m->depth = d;
    else if (name == "seconds" && number)
      m->seconds = d;
    else if (name == "axis" && c.type.kind == model::ValueKind::kVec3)
      m->axis = model::Vec3(TidyNumber(c.v.x()), TidyNumber(c.v.y()), TidyNumber(c.v.z()));
    else if (name == "state" && c.type.kind == model::ValueKind::kString)
      m->gripper_state = c.str;
    else
      return false;
    return true;
  }

  // A wait_user state is a dialog: the question, the answers it offers (the events it has an
  // exit for, and abort) and the one --auto gives (abort unless the skill says otherwise).
  bundle::State Dialog(const model::SkillNode& n, bundle::State s) {
    s.kind = bundle::State::Kind::kDialog;
    s.dialog = "continue?";
    for (const model::Argument& a : n.args) {
      if (a.name != "message") continue;
      BValue v =
          Eval(a.value, model::Type{model::ValueKind::kString, {}, false}, "argument 'message'");
      bool text = v.constant && v.constant->type.kind == model::ValueKind::kString;
      s.dialog = text ? v.constant->str : a.value.text;
    }
    s.choices = DialogChoices(project_, skill_, n);
    s.dialog_default = n.dialog_default.empty() ? "abort" : n.dialog_default;
    return s;
  }

  const model::Project& project_;
  const model::Skill& skill_;
  DiagnosticEngine& diags_;
  // Names the skill's expressions may use (a called skill's: its own parameters, bound), and
  // with the run-time names for conditions and monitors; fold_ is the instance's.
  Scope symbols_;
  Scope block_symbols_;
  const Scope* fold_;
  model::Dialect dialect_;
  bool nested_ = false;
  Bindings bindings_;
  Outputs outputs_;
  int depth_ = 0;
};

}  // namespace

bundle::Fsm ResolveTaskFsm(const model::Project& project, const model::Skill& skill,
                           const model::TaskInstance& instance, DiagnosticEngine& diags) {
  return TaskFsmBuilder(project, skill, instance, diags).Build();
}

}  // namespace tcc::resolve::resolver
