// The state machine of each task instance, as the runner will run it (spec/bundle.md "Tasks"):
// every state's configuration, the monitors' settings, the transitions' calls and
// reconfigurations and the decisions' conditions checked against the instance's parameters
// and folded where they are known, residual run-time expressions where not.
#include <set>

#include "tcc/model/expr_lang.h"
#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

#include "resolver.h"
#include "scope.h"

namespace tcc::resolve::resolver {

namespace {

using bundle::BValue;
using model::Value;

// An expression's value for the bundle: a folded constant, or the residual expression; neither
// (written as null) after an error.
BValue ValueOrExpr(const model::ExprText& text, const model::Type& want, const Scope& symbols,
                   model::Dialect dialect, DiagnosticEngine& diags, const std::string& what) {
  if (text.literal) {
    Value c;
    if (model::CoerceValue(*text.literal, want, dialect, &c)) return BValue::Constant(c);
    return BValue::Constant(*text.literal);
  }
  // A string parameter takes text as is, unless it names a string symbol.
  if (want.kind == model::ValueKind::kString && !IsStringReference(text, symbols))
    return BValue::Constant(Value::String(text.text));
  // Types are not required here: the skill checks reported mismatches already; a constant is
  // coerced to the parameter's type below.
  std::unique_ptr<model::Expr> e = CheckIn(text, symbols, dialect, nullptr, what, diags);
  if (!e) return BValue{};
  std::optional<Value> v = model::FoldExpr(e, symbols.Lookup(), dialect);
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

class TaskFsmBuilder {
 public:
  TaskFsmBuilder(const model::Project& project, const model::Skill& skill,
                 const model::TaskInstance& inst, DiagnosticEngine& diags)
      : project_(project),
        skill_(skill),
        diags_(diags),
        symbols_(InstanceSymbols(inst)),
        dialect_(skill.teaching_dialect ? model::Dialect::kTeaching : model::Dialect::kTcc) {}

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
      for (const model::TransitionCall& c : t.calls) {
        const model::AtomicSkill* a = project_.FindAtomicSkill(c.call);
        bundle::Call call;
        call.call = c.call;
        for (const model::Argument& arg : c.args) {
          const model::ParamDecl* d = a ? a->FindParam(arg.name) : nullptr;
          call.args[arg.name] =
              CallArgOf(ValueOrExpr(arg.value, d ? d->type : model::Type{}, symbols_, dialect_,
                                    diags_, "argument " + Quote(arg.name)));
        }
        out.calls.push_back(std::move(call));
      }
      const model::SkillNode* to = skill_.FindNode(t.to);
      const model::AtomicSkill* ta = to ? project_.FindAtomicSkill(to->call) : nullptr;
      for (const model::Argument& arg : t.configure) {
        const model::ParamDecl* d = ta ? ta->FindParam(arg.name) : nullptr;
        out.configure[arg.name] = ValueOrExpr(arg.value, d ? d->type : model::Type{}, symbols_,
                                              dialect_, diags_, Quote(arg.name));
      }
      fsm.transitions.push_back(std::move(out));
    }
    return fsm;
  }

 private:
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
    return "done";
  }

  bundle::State State(const model::SkillNode& n) {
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
        BValue c = ValueOrExpr(n.condition, b, symbols_, dialect_, diags_, "condition");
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
      s.kind = bundle::State::Kind::kCommand;
      s.command = n.call;
      for (const model::Argument& a : n.args) {
        s.config[a.name] = ValueOrExpr(a.value, model::Type{model::ValueKind::kScalar, {}, true},
                                       symbols_, dialect_, diags_, Quote(a.name));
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
        v = BValue::Constant(Value::String(given ? given->value.text : p.name));
      } else if (given) {
        v = ValueOrExpr(given->value, p.type, symbols_, dialect_, diags_,
                        "argument " + Quote(p.name) + " of state " + Quote(n.name));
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

  // A wait_user state is a dialog: the question, answered continue, repeat or abort.
  bundle::State Dialog(const model::SkillNode& n, bundle::State s) {
    s.kind = bundle::State::Kind::kDialog;
    s.dialog = "continue?";
    for (const model::Argument& a : n.args) {
      if (a.name != "message") continue;
      BValue v = ValueOrExpr(a.value, model::Type{model::ValueKind::kString, {}, false}, symbols_,
                             dialect_, diags_, "argument 'message'");
      bool text = v.constant && v.constant->type.kind == model::ValueKind::kString;
      s.dialog = text ? v.constant->str : a.value.text;
    }
    return s;
  }

  const model::Project& project_;
  const model::Skill& skill_;
  DiagnosticEngine& diags_;
  Scope symbols_;
  model::Dialect dialect_;
};

}  // namespace

bundle::Fsm ResolveTaskFsm(const model::Project& project, const model::Skill& skill,
                           const model::TaskInstance& instance, DiagnosticEngine& diags) {
  return TaskFsmBuilder(project, skill, instance, diags).Build();
}

}  // namespace tcc::resolve::resolver
