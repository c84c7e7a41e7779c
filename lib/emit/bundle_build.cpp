// Builds the bundle model from the resolved program: parts, controller, flow parameters, the
// workflow, and for each task instance its parameters and its skill's state machine with every
// state's configuration resolved (folded where possible, run-time expressions where not).
#include "tcc/emit/bundle_build.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "tcc/emit/values.h"
#include "tcc/model/expr_lang.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

using bundle::BValue;
using model::Value;

// Names an expression may use while a task instance is being compiled.
class Symbols {
 public:
  void Set(const std::string& name, model::Symbol s) { map_[name] = std::move(s); }
  model::SymbolLookup Lookup() const {
    return [this](std::string_view n) -> const model::Symbol* {
      auto it = map_.find(std::string(n));
      return it == map_.end() ? nullptr : &it->second;
    };
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> v;
    for (const auto& [k, s] : map_) v.push_back(k);
    return v;
  }

 private:
  std::map<std::string, model::Symbol> map_;
};

BValue Constant(const Value& v) {
  BValue b;
  b.type = v.type;
  b.constant = v;
  return b;
}

BValue Residual(const model::Type& type, std::string text) {
  BValue b;
  b.type = type;
  b.expr_text = std::move(text);
  return b;
}

// An expression's value for the bundle: a folded constant, or the residual expression; neither
// (written as null) after an error.
BValue ValueOrExpr(const model::ExprText& text, const model::Type& want, const Symbols& symbols,
                   model::Dialect dialect, DiagnosticEngine& diags, const std::string& what) {
  if (text.literal) {
    Value c;
    if (model::CoerceValue(*text.literal, want, dialect, &c)) return Constant(c);
    return Constant(*text.literal);
  }
  if (want.kind == model::ValueKind::kString) {
    // A string parameter takes text as is, unless it names a string symbol.
    const model::Symbol* s =
        IsIdentifier(text.text) && !text.quoted ? symbols.Lookup()(text.text) : nullptr;
    if (!s || s->type.kind != model::ValueKind::kString) return Constant(Value::String(text.text));
  }
  std::unique_ptr<model::Expr> e = model::ParsedExpr(text, diags);
  if (!e) return BValue{};
  model::CheckOptions o;
  o.dialect = dialect;
  o.known_names = symbols.Names();
  if (!model::CheckExpr(*e, text, symbols.Lookup(), o, diags)) return BValue{};
  std::optional<Value> v = model::FoldExpr(e, symbols.Lookup(), dialect);
  Value c;
  if (v && model::CoerceValue(*v, want, dialect, &c)) return Constant(c);
  if (v) {
    diags.Report(DiagCode::kExprTypeMismatch, text.loc,
                 what + " must be " + WithArticle(want.ToString()));
    return BValue{};
  }
  return Residual(model::Type{want.kind, {}, false}, e->ToString());
}

// Symbols of a task instance: its resolved parameters (values; run-time ones as run-time).
Symbols InstanceSymbols(const model::TaskInstance& inst) {
  Symbols s;
  for (const model::ResolvedParam& p : inst.params) {
    model::Symbol sym{p.type, std::nullopt, true, "parameter"};
    if (p.state == model::ResolvedParam::State::kValue && p.value) {
      sym.value = p.value;
      sym.runtime = false;
    }
    s.Set(p.name, sym);
  }
  s.Set("_RESULT", model::Symbol{model::Type{model::ValueKind::kInt, {}, false}, std::nullopt, true,
                                 "result"});
  return s;
}

// The unit a parameter is written with: SI, for quantities and vectors only.
std::string UnitOf(const model::Type& t) {
  if (t.kind != model::ValueKind::kScalar && t.kind != model::ValueKind::kVec3) return "";
  return model::SiUnitSymbol(t.dim);
}

// The flow parameter a task parameter reads at run time: its binding when that names a flow
// parameter of the bundle, else the one its provenance names (a sub-workflow's parameter bound
// on); none when it is bound to a constant (a feature frame), whose value is folded.
std::string FlowBinding(const model::ResolvedParam& p, const std::set<std::string>& flow) {
  if (p.binding.empty()) return "";
  if (flow.count(p.binding)) return p.binding;
  if (p.source.rfind("flow:", 0) == 0 && flow.count(p.source.substr(5))) return p.source.substr(5);
  return "";
}

bundle::Param TaskParam(const model::ResolvedParam& p, const std::set<std::string>& flow) {
  bundle::Param out;
  out.name = p.name;
  out.type = p.type;
  out.set = std::string(model::ParamSetName(p.set));
  out.source = p.source;
  out.unit = UnitOf(p.type);
  switch (p.state) {
    case model::ResolvedParam::State::kValue:
      if (p.value) out.value = Constant(*p.value);
      break;
    case model::ResolvedParam::State::kRuntime:
      if (!p.output) out.value = Residual(p.type, p.expr);  // an output is written by its skill
      break;
    case model::ResolvedParam::State::kTaught:
      out.teach = true;
      break;
    case model::ResolvedParam::State::kMissing:
      break;
  }
  out.binding = FlowBinding(p, flow);
  out.hidden = p.hidden;
  out.output = p.output;
  return out;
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
      return number ? std::optional<Value>(Value::Scalar(Clean(d), t.dim)) : std::nullopt;
    case model::ValueKind::kInt:
      if (c.type.kind == model::ValueKind::kInt) return Value::Int(c.i);
      return number ? std::optional<Value>(Value::Int(static_cast<long>(Clean(d)))) : std::nullopt;
    case model::ValueKind::kBool:
      return c.type.kind == model::ValueKind::kBool ? std::optional<Value>(c) : std::nullopt;
    case model::ValueKind::kString:
      return c.type.kind == model::ValueKind::kString ? std::optional<Value>(c) : std::nullopt;
    case model::ValueKind::kVec3:
      if (c.type.kind != model::ValueKind::kVec3) return std::nullopt;
      return Value::Vector(model::Vec3(Clean(c.v.x()), Clean(c.v.y()), Clean(c.v.z())), t.dim);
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
      a.number = c.type.kind == model::ValueKind::kInt ? static_cast<double>(c.i) : Clean(c.s);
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
      a.text = ValueJson(c).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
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
    Symbols config_symbols;
    for (const model::ParamDecl& p : atomic->params) {
      const model::Argument* given = nullptr;
      for (const auto& a : n.args) {
        if (a.name == p.name) given = &a;
      }
      BValue v;
      if (p.output) {
        // The instance parameter the skill writes its result into.
        v = Constant(Value::String(given ? given->value.text : p.name));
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
      config_symbols.Set(p.name, sym);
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
                          const Symbols& config_symbols) {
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
            v = Constant(*val);
          } else {
            v = Residual(model::Type{e->type.kind, {}, false}, e->ToString());
          }
        }
      }
      if (a.name == "expr" && out.kind == bundle::Monitor::Kind::kCondition) {
        out.condition = Residual(model::Type{model::ValueKind::kBool, {}, false},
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
    double d = Clean(c.type.kind == model::ValueKind::kInt ? static_cast<double>(c.i) : c.s);
    if (name == "threshold" && number)
      m->threshold = d;
    else if (name == "tolerance" && number)
      m->tolerance = d;
    else if (name == "depth" && number)
      m->depth = d;
    else if (name == "seconds" && number)
      m->seconds = d;
    else if (name == "axis" && c.type.kind == model::ValueKind::kVec3)
      m->axis = model::Vec3(Clean(c.v.x()), Clean(c.v.y()), Clean(c.v.z()));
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
  Symbols symbols_;
  model::Dialect dialect_;
};

std::vector<bundle::Cylinder> Cylinders(const std::vector<model::FeatureCylinder>& facts) {
  std::vector<bundle::Cylinder> out;
  for (const model::FeatureCylinder& f : facts) {
    bundle::Cylinder c;
    c.feature = f.feature;
    c.radius = f.radius;
    c.z_min = f.z_min;
    c.z_max = f.z_max;
    c.hole = f.side == model::FeatureCylinder::Side::kHole;
    c.blind = c.hole && f.blind;
    out.push_back(std::move(c));
  }
  return out;
}

void AddParts(const BundleInput& in, BuiltBundle* out) {
  const model::Project& project = *in.project;
  std::vector<const model::Part*> parts;
  for (const auto& p : project.parts) parts.push_back(&p);
  std::sort(parts.begin(), parts.end(),
            [](const model::Part* a, const model::Part* b) { return a->name < b->name; });
  for (const model::Part* p : parts) {
    bundle::Part& part = out->bundle.parts.emplace_back();
    part.name = p->name;
    part.fixed = p->fixed;
    part.assembled = p->pose;
    part.start = p->start ? *p->start : p->pose;
    if (p->mesh && p->mesh->mesh_index >= 0) {
      part.mesh = "meshes/" + p->name + ".stl";
      out->files.push_back(
          {part.mesh, WriteBinaryStl(project.meshes[p->mesh->mesh_index], p->name)});
    }
    for (const auto& f : p->features) part.features[f.name] = f.frame;
    if (auto it = in.cylinders.find(p->name); it != in.cylinders.end()) {
      part.cylinders = Cylinders(it->second);
    }
  }
}

void AddController(const model::Project& project, const std::string& profile, bundle::Bundle* b) {
  b->controller_profile = profile;
  const model::ControllerProfile* p = project.FindProfile(profile);
  if (!p) return;
  b->implements = p->implements;
  std::sort(b->implements.begin(), b->implements.end());
  for (const auto& c : p->commands) {
    bundle::Command& command = b->commands.emplace_back();
    command.name = c.name;
    command.returns = c.returns;
    for (const auto& a : c.args) command.args.push_back({a.name, a.type, a.length, a.out});
  }
}

bundle::Workflow WorkflowOf(const model::ResolvedProgram& program,
                            const std::vector<std::string>& order) {
  bundle::Workflow w;
  using K = bundle::WorkflowNode::Kind;
  if (program.workflow.present) {
    w.initial = program.workflow.initial;
    for (const model::FlatNode& n : program.workflow.nodes) {
      bundle::WorkflowNode& node = w.nodes.emplace_back();
      node.name = n.name;
      switch (n.kind) {
        case model::FlatNode::Kind::kTask:
          node.kind = K::kTask;
          node.task = n.instance;
          node.next = n.next;
          break;
        case model::FlatNode::Kind::kDecision:
          node.kind = K::kDecision;
          node.condition.type = {model::ValueKind::kBool, {}, false};
          node.condition.expr_text = n.condition;
          node.then = n.then_node;
          node.otherwise = n.else_node;
          break;
        case model::FlatNode::Kind::kMerge:
          node.kind = K::kMerge;
          node.next = n.next;
          break;
        case model::FlatNode::Kind::kFinal:
          node.kind = K::kFinal;
          node.outcome = n.outcome;
          break;
      }
    }
    return w;
  }
  // Made from the plan: the task instances one after the other.
  for (size_t i = 0; i < order.size(); ++i) {
    bundle::WorkflowNode& node = w.nodes.emplace_back();
    node.name = order[i];
    node.kind = K::kTask;
    node.task = order[i];
    node.next = i + 1 < order.size() ? order[i + 1] : "end";
  }
  bundle::WorkflowNode& end = w.nodes.emplace_back();
  end.name = "end";
  end.kind = K::kFinal;
  end.outcome = "success";
  w.initial = order.empty() ? "end" : order.front();
  return w;
}

}  // namespace

BuiltBundle BuildBundle(const BundleInput& in, DiagnosticEngine& diags) {
  const model::Project& project = *in.project;
  const model::ResolvedProgram& program = *in.program;
  BuiltBundle out;
  bundle::Bundle& b = out.bundle;
  b.name = project.name;
  b.source_hash = in.source_hash;
  AddController(project, in.profile, &b);
  AddParts(in, &out);
  for (const auto& t : project.cell.tools) b.tools.push_back({t.name, t.kind, t.station, {}});
  for (const auto& a : project.cell.agents) {
    b.agents.push_back(
        {a.name, a.kind == model::Agent::Kind::kHuman ? "human" : "robot", a.can, {}});
  }
  if (project.cell.agents.empty()) b.agents.push_back({"robot", "robot", {}, {}});
  std::set<std::string> flow_names;
  for (const auto& f : program.flow) {
    // A flow parameter without a value is written while the program runs (an output).
    bundle::Param& p = b.flow.emplace_back();
    p.name = f.path;
    p.type = f.type;
    p.unit = UnitOf(f.type);
    if (f.value && !f.runtime) p.value = Constant(*f.value);
    flow_names.insert(f.path);
  }

  std::vector<std::string> order = in.order;
  if (order.empty()) {
    for (const auto& i : program.instances) order.push_back(i.path);
  }
  b.workflow = WorkflowOf(program, order);

  std::map<std::string, const model::TaskInstance*> by_path;
  for (const auto& i : program.instances) by_path[i.path] = &i;
  for (const std::string& path : order) {
    auto it = by_path.find(path);
    if (it == by_path.end()) continue;
    const model::TaskInstance& inst = *it->second;
    const model::Task* task =
        inst.task.empty() ? nullptr : &project.tasks[project.FindTask(inst.task)];
    const model::Skill* skill = project.FindSkill(inst.skill);
    bundle::Task& t = b.tasks.emplace_back();
    t.name = inst.path;
    t.skill = inst.skill;
    t.type = task ? std::string(model::TaskTypeName(task->type)) : "skill";
    t.agent = task && !task->agent.empty() ? task->agent : "robot";
    if (task && in.agents.count(task->name)) t.agent = in.agents.at(task->name);
    if (task && task->moving.valid()) t.part = task->moving.part;
    if (task && task->target && task->target->valid()) t.target = task->target->part;
    for (const auto& p : inst.params) t.params.push_back(TaskParam(p, flow_names));
    if (skill) t.fsm = TaskFsmBuilder(project, *skill, inst, diags).Build();
  }
  if (in.has_schedule) {
    bundle::Schedule& s = b.schedule.emplace();
    s.makespan = in.makespan;
    for (const auto& step : in.schedule) {
      s.steps.push_back(
          {step.task, step.agent, step.start_lo, step.start_hi, step.end_lo, step.end_hi});
    }
  }
  b.robot.home = model::Pose::FromRpy(model::Vec3(0.3, 0, 0.4), M_PI, 0, 0);
  b.robot.tool_frame = model::Pose{};
  b.robot.max_speed = 1.0;
  b.robot.max_acceleration = 2.0;
  b.robot.max_force = 150.0;
  return out;
}

std::string WriteBinaryStl(const model::Mesh& mesh, const std::string& name) {
  std::string out(80, ' ');
  std::string header = "tcc bundle mesh " + name + " (metres)";
  out.replace(0, std::min<size_t>(header.size(), 80), header.substr(0, 80));
  auto put_u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  auto put_f32 = [&](double v) {
    float f = static_cast<float>(v);
    out.append(reinterpret_cast<const char*>(&f), 4);
  };
  put_u32(static_cast<uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const model::Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    model::Vec3 n = (b - a).cross(c - a);
    double len = n.norm();
    if (len > 0) n /= len;
    for (const model::Vec3* v : {static_cast<const model::Vec3*>(&n), &a, &b, &c}) {
      put_f32(v->x());
      put_f32(v->y());
      put_f32(v->z());
    }
    out.append(2, '\0');
  }
  return out;
}

}  // namespace tcc::emit
