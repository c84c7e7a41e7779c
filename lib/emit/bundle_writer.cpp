// The skill bundle v1 (spec/bundle.md): parts, controller, flow parameters, the workflow, and
// for each task instance its parameters and its skill's state machine with every state's
// configuration resolved (folded where possible, run-time expressions where not).
#include "tcc/emit/bundle_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include <nlohmann/json.hpp>

#include "tcc/emit/values.h"
#include "tcc/model/expr_lang.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

using model::Value;
using nlohmann::json;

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

// An expression's value for the bundle: a folded constant, or the residual expression.
json ValueOrExpr(const model::ExprText& text, const model::Type& want, const Symbols& symbols,
                 model::Dialect dialect, DiagnosticEngine& diags, const std::string& what) {
  std::unique_ptr<model::Expr> e;
  if (text.literal) {
    Value c;
    if (model::CoerceValue(*text.literal, want, dialect, &c)) return ValueJson(c);
    return ValueJson(*text.literal);
  }
  if (want.kind == model::ValueKind::kString) {
    // A string parameter takes text as is, unless it names a string symbol.
    const model::Symbol* s =
        IsIdentifier(text.text) && !text.quoted ? symbols.Lookup()(text.text) : nullptr;
    if (!s || s->type.kind != model::ValueKind::kString) return ValueJson(Value::String(text.text));
  }
  e = model::ParseExpr(text, diags);
  if (!e) return json();
  model::CheckOptions o;
  o.dialect = dialect;
  o.known_names = symbols.Names();
  if (!model::CheckExpr(*e, text, symbols.Lookup(), o, diags)) return json();
  std::optional<Value> v = model::FoldExpr(e, symbols.Lookup(), dialect);
  Value c;
  if (v && model::CoerceValue(*v, want, dialect, &c)) return ValueJson(c);
  if (v) {
    diags.Report(DiagCode::kExprTypeMismatch, text.loc,
                 what + " must be " + WithArticle(want.ToString()));
    return json();
  }
  json j = {{"type", std::string(model::ValueKindName(want.kind))}, {"expr", e->ToString()}};
  return j;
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

// The flow parameter a task parameter reads at run time: its binding when that names a flow
// parameter of the bundle, else the one its provenance names (a sub-workflow's parameter bound
// on); none when it is bound to a constant (a feature frame), whose value is folded.
std::string FlowBinding(const model::ResolvedParam& p, const std::set<std::string>& flow) {
  if (p.binding.empty()) return "";
  if (flow.count(p.binding)) return p.binding;
  if (p.source.rfind("flow:", 0) == 0 && flow.count(p.source.substr(5))) return p.source.substr(5);
  return "";
}

json ParamJson(const model::ResolvedParam& p, const std::set<std::string>& flow) {
  json j = {{"name", p.name},
            {"type", std::string(model::ValueKindName(p.type.kind))},
            {"set", std::string(model::ParamSetName(p.set))},
            {"source", p.source}};
  std::string unit = model::SiUnitSymbol(p.type.dim);
  if (!unit.empty() &&
      (p.type.kind == model::ValueKind::kScalar || p.type.kind == model::ValueKind::kVec3))
    j["unit"] = unit;
  switch (p.state) {
    case model::ResolvedParam::State::kValue:
      if (p.value) j["value"] = ValueJson(*p.value)["value"];
      break;
    case model::ResolvedParam::State::kRuntime:
      if (!p.output) j["expr"] = p.expr;  // an output is written by its skill, not computed
      break;
    case model::ResolvedParam::State::kTaught:
      j["teach"] = true;
      break;
    case model::ResolvedParam::State::kMissing:
      break;
  }
  if (std::string b = FlowBinding(p, flow); !b.empty()) j["binding"] = b;
  if (p.hidden) j["hidden"] = true;
  if (p.output) j["output"] = true;
  return j;
}

class TaskFsmWriter {
 public:
  TaskFsmWriter(const model::Project& project, const model::Skill& skill,
                const model::TaskInstance& inst, DiagnosticEngine& diags)
      : project_(project),
        skill_(skill),
        inst_(inst),
        diags_(diags),
        symbols_(InstanceSymbols(inst)),
        dialect_(skill.teaching_dialect ? model::Dialect::kTeaching : model::Dialect::kTcc) {}

  json Write() {
    json states = json::array();
    for (const model::SkillNode& n : skill_.nodes) {
      if (n.kind == model::SkillNode::Kind::kInitial || n.kind == model::SkillNode::Kind::kMerge)
        continue;
      states.push_back(State(n));
    }
    json transitions = json::array();
    for (const model::SkillTransition& t : skill_.transitions) {
      const model::SkillNode* from = skill_.FindNode(t.from);
      if (!from || from->kind == model::SkillNode::Kind::kInitial ||
          from->kind == model::SkillNode::Kind::kMerge ||
          from->kind == model::SkillNode::Kind::kDecision) {
        continue;  // initial and merge exits are folded into their targets; decisions carry
                   // then/else
      }
      json j = {{"from", t.from},
                {"to", Resolve(t.to)},
                {"on", t.on.empty() ? DefaultEvent(*from) : t.on}};
      json calls = json::array();
      for (const model::TransitionCall& c : t.calls) {
        const model::AtomicSkill* a = project_.FindAtomicSkill(c.call);
        json args = json::object();
        for (const model::Argument& arg : c.args) {
          const model::ParamDecl* d = a ? a->FindParam(arg.name) : nullptr;
          json v = ValueOrExpr(arg.value, d ? d->type : model::Type{}, symbols_, dialect_, diags_,
                               "argument " + Quote(arg.name));
          args[arg.name] = CallArg(v);
        }
        calls.push_back({{"call", c.call}, {"args", args}});
      }
      j["calls"] = calls;
      json configure = json::object();
      const model::SkillNode* to = skill_.FindNode(t.to);
      const model::AtomicSkill* ta = to ? project_.FindAtomicSkill(to->call) : nullptr;
      for (const model::Argument& arg : t.configure) {
        const model::ParamDecl* d = ta ? ta->FindParam(arg.name) : nullptr;
        configure[arg.name] = ValueOrExpr(arg.value, d ? d->type : model::Type{}, symbols_,
                                          dialect_, diags_, Quote(arg.name));
      }
      j["configure"] = configure;
      transitions.push_back(j);
    }
    return {{"initial", Initial()}, {"states", states}, {"transitions", transitions}};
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

  json State(const model::SkillNode& n) {
    json s = {{"name", n.name}};
    switch (n.kind) {
      case model::SkillNode::Kind::kFinal:
        s["kind"] = "final";
        s["outcome"] = n.outcome;
        return s;
      case model::SkillNode::Kind::kDecision: {
        s["kind"] = "decision";
        model::Type b{model::ValueKind::kBool, {}, false};
        json c = ValueOrExpr(n.condition, b, symbols_, dialect_, diags_, "condition");
        s["condition"] =
            c.contains("expr") ? c["expr"] : json(c.value("value", false) ? "true" : "false");
        for (const auto& t : skill_.transitions) {
          if (t.from != n.name) continue;
          s[t.on == "false" ? "else" : "then"] = Resolve(t.to);
        }
        return s;
      }
      default:
        break;
    }
    const model::AtomicSkill* atomic = project_.FindAtomicSkill(n.call);
    if (!atomic) {
      s["kind"] = "command";
      s["command"] = n.call;
      json args = json::object();
      for (const model::Argument& a : n.args)
        args[a.name] = ValueOrExpr(a.value, model::Type{model::ValueKind::kScalar, {}, true},
                                   symbols_, dialect_, diags_, Quote(a.name));
      s["args"] = args;
      return s;
    }
    if (atomic->name == "wait_user") return Dialog(n, s);
    s["kind"] = "skill";
    s["skill"] = atomic->name;
    json config = json::object();
    Symbols config_symbols;
    for (const model::ParamDecl& p : atomic->params) {
      const model::Argument* given = nullptr;
      for (const auto& a : n.args) {
        if (a.name == p.name) given = &a;
      }
      json v;
      if (p.output) {
        // The instance parameter the skill writes its result into.
        v = {{"type", "string"}, {"value", given ? given->value.text : p.name}};
      } else if (given) {
        v = ValueOrExpr(given->value, p.type, symbols_, dialect_, diags_,
                        "argument " + Quote(p.name) + " of state " + Quote(n.name));
      } else if (p.default_value) {
        v = ValueOrExpr(*p.default_value, p.type, config_symbols, model::Dialect::kTcc, diags_,
                        "default of " + Quote(p.name));
      } else {
        continue;  // configured by an incoming transition, or reported by the checks
      }
      config[p.name] = v;
      if (v.contains("value") && !p.output) {
        // Constants feed the monitors' settings.
        model::Symbol sym{p.type, std::nullopt, false, "config"};
        if (std::optional<Value> val = FromJson(v, p.type))
          sym.value = val;
        else
          sym.runtime = true;
        config_symbols.Set(p.name, sym);
      } else {
        config_symbols.Set(p.name, model::Symbol{p.type, std::nullopt, true, "config"});
      }
    }
    s["config"] = config;
    json monitors = json::array();
    for (const model::MonitorDecl& m : atomic->monitors) {
      // `done`, `failed` and `answer` restate the activity's own outcomes (spec/bundle.md
      // "Atomic skills"): the runner's activity ends on them by itself.
      if (m.kind == "done" || m.kind == "failed" || m.kind == "answer") continue;
      json mj = {{"event", m.event}, {"kind", m.kind}};
      for (const model::Argument& a : m.args) {
        DiagnosticEngine quiet;  // monitor settings were checked with the atomic skill
        json v = ValueOrExpr(a.value, model::Type{model::ValueKind::kScalar, {}, true},
                             config_symbols, model::Dialect::kTcc, quiet, Quote(a.name));
        if (v.is_null()) {
          // Not a scalar: vectors and strings.
          auto e = model::ParseExpr(a.value, quiet);
          if (e) {
            model::CheckOptions o;
            model::CheckExpr(*e, a.value, config_symbols.Lookup(), o, quiet);
            if (auto val = model::FoldExpr(e, config_symbols.Lookup(), model::Dialect::kTcc))
              v = ValueJson(*val);
            else
              v = {{"type", std::string(model::ValueKindName(e->type.kind))},
                   {"expr", e->ToString()}};
          }
        }
        mj[a.name] = v.contains("value") ? v["value"] : v;
      }
      if (m.kind == "gripper" && mj.value("state", json()) == "close") mj["state"] = "closed";
      monitors.push_back(mj);
    }
    s["monitors"] = monitors;
    if (!n.model_actions.empty()) {
      json acts = json::array();
      for (const auto& a : n.model_actions) {
        acts.push_back(
            {{"action", a.kind == model::ModelAction::Kind::kAttach ? "attach" : "detach"},
             {"model", a.model}});
      }
      s["model_actions"] = acts;
    }
    return s;
  }

  // A wait_user state is a dialog: the question, answered continue, repeat or abort.
  json Dialog(const model::SkillNode& n, json s) {
    s["kind"] = "dialog";
    std::string question = "continue?";
    for (const model::Argument& a : n.args) {
      if (a.name != "message") continue;
      json v = ValueOrExpr(a.value, model::Type{model::ValueKind::kString, {}, false}, symbols_,
                           dialect_, diags_, "argument 'message'");
      question = v.contains("value") && v["value"].is_string() ? v["value"].get<std::string>()
                                                               : a.value.text;
    }
    s["dialog"] = question;
    return s;
  }

  // Call arguments are plain numbers, strings or booleans (SI).
  static json CallArg(const json& v) {
    if (v.contains("value") && (v["value"].is_primitive())) return v["value"];
    if (v.contains("expr")) return v["expr"];
    return v.is_primitive() ? v : json(v.dump(-1, ' ', false, json::error_handler_t::replace));
  }

  static std::optional<Value> FromJson(const json& j, const model::Type& t) {
    if (!j.contains("value")) return std::nullopt;
    const json& v = j["value"];
    switch (t.kind) {
      case model::ValueKind::kScalar:
        return v.is_number() ? std::optional<Value>(Value::Scalar(v.get<double>(), t.dim))
                             : std::nullopt;
      case model::ValueKind::kInt:
        return v.is_number() ? std::optional<Value>(Value::Int(v.get<long>())) : std::nullopt;
      case model::ValueKind::kBool:
        return v.is_boolean() ? std::optional<Value>(Value::Bool(v.get<bool>())) : std::nullopt;
      case model::ValueKind::kString:
        return v.is_string() ? std::optional<Value>(Value::String(v.get<std::string>()))
                             : std::nullopt;
      case model::ValueKind::kVec3:
        if (v.is_array() && v.size() == 3)
          return Value::Vector(model::Vec3(v[0], v[1], v[2]), t.dim);
        return std::nullopt;
      default:
        return std::nullopt;
    }
  }

  const model::Project& project_;
  const model::Skill& skill_;
  const model::TaskInstance& inst_;
  DiagnosticEngine& diags_;
  Symbols symbols_;
  model::Dialect dialect_;
};

// Ray parity: is \p p (part frame) inside the closed mesh? The odd ray direction keeps the
// ray off edges and vertices of axis-aligned meshes.
bool InsideMesh(const model::Mesh& mesh, const model::Vec3& p) {
  const model::Vec3 dir = model::Vec3(0.5773, 0.5779, 0.5767).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    const model::Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    model::Vec3 e1 = b - a, e2 = c - a, h = dir.cross(e2);
    double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    model::Vec3 s = p - a;
    double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    model::Vec3 q = s.cross(e1);
    double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// The cylindrical features of a part along their frame's z, for the simulator's analytic
// peg/hole contact (spec/bundle.md "Parts"): a hole when the material is outside the
// surface, a shaft when it is inside; blind when material closes the deep end.
json CylindersJson(const model::Part& part, const model::Mesh* mesh) {
  json out = json::array();
  for (const model::Feature& f : part.features) {
    const model::Primitive& c = f.primitive;
    if (c.kind != model::PrimitiveKind::kCylinder || c.radius <= 0 || c.parameter_range.size() < 4)
      continue;
    model::Pose inv = f.frame.Inverse();
    model::Vec3 center = inv.Apply(c.center), axis = inv.ApplyDirection(c.axis.normalized());
    if (std::abs(std::abs(axis.z()) - 1) > 1e-6 || std::hypot(center.x(), center.y()) > 1e-6)
      continue;
    double z0 = center.z() + axis.z() * c.parameter_range[2],
           z1 = center.z() + axis.z() * c.parameter_range[3];
    if (z0 > z1) std::swap(z0, z1);
    if (z1 - z0 < 1e-6) continue;
    json j = {
        {"feature", f.name}, {"radius", Clean(c.radius)}, {"from", Clean(z0)}, {"to", Clean(z1)}};
    if (mesh && mesh->closed()) {
      double eps = std::min(1e-3, 0.25 * c.radius), mid = 0.5 * (z0 + z1);
      auto at = [&](double r, double z) {
        return InsideMesh(*mesh, f.frame.Apply(model::Vec3(r, 0, z)));
      };
      bool outer = at(c.radius + eps, mid), inner = at(c.radius - eps, mid);
      if (outer == inner) continue;  // not a mating surface the simulator can use
      if (outer) {
        j["hole"] = true;
        j["blind"] = at(0, z1 + eps);
      }
    }
    out.push_back(j);
  }
  return out;
}

json PartsJson(const model::Project& project, std::vector<BundleFile>* files) {
  std::vector<const model::Part*> parts;
  for (const auto& p : project.parts) parts.push_back(&p);
  std::sort(parts.begin(), parts.end(),
            [](const model::Part* a, const model::Part* b) { return a->name < b->name; });
  json out = json::array();
  for (const model::Part* p : parts) {
    json j = {{"name", p->name},
              {"fixed", p->fixed},
              {"assembled", PoseJson(p->pose)},
              {"start", PoseJson(p->start ? *p->start : p->pose)}};
    if (p->mesh && p->mesh->mesh_index >= 0) {
      std::string path = "meshes/" + p->name + ".stl";
      files->push_back({path, WriteBinaryStl(project.meshes[p->mesh->mesh_index], p->name)});
      j["mesh"] = path;
    } else {
      j["mesh"] = nullptr;
    }
    json features = json::object();
    for (const auto& f : p->features) features[f.name] = PoseJson(f.frame);
    j["features"] = features;
    const model::Mesh* mesh =
        p->mesh && p->mesh->mesh_index >= 0 ? &project.meshes[p->mesh->mesh_index] : nullptr;
    json cylinders = CylindersJson(*p, mesh);
    if (!cylinders.empty()) j["cylinders"] = cylinders;
    out.push_back(j);
  }
  return out;
}

json ControllerJson(const model::Project& project, const std::string& profile) {
  const model::ControllerProfile* p = project.FindProfile(profile);
  json j = {{"profile", profile}, {"implements", json::array()}, {"commands", json::array()}};
  if (!p) return j;
  std::vector<std::string> implements = p->implements;
  std::sort(implements.begin(), implements.end());
  j["implements"] = implements;
  for (const auto& c : p->commands) {
    json args = json::array();
    for (const auto& a : c.args)
      args.push_back({{"name", a.name}, {"type", a.type}, {"length", a.length}, {"out", a.out}});
    j["commands"].push_back({{"name", c.name}, {"returns", c.returns}, {"args", args}});
  }
  return j;
}

json WorkflowJson(const model::ResolvedProgram& program, const std::vector<std::string>& order) {
  json nodes = json::array();
  std::string initial;
  if (program.workflow.present) {
    initial = program.workflow.initial;
    for (const model::FlatNode& n : program.workflow.nodes) {
      json j = {{"name", n.name}};
      switch (n.kind) {
        case model::FlatNode::Kind::kTask:
          j["kind"] = "task";
          j["task"] = n.instance;
          j["next"] = n.next;
          break;
        case model::FlatNode::Kind::kDecision:
          j["kind"] = "decision";
          j["condition"] = n.condition;
          j["then"] = n.then_node;
          j["else"] = n.else_node;
          break;
        case model::FlatNode::Kind::kMerge:
          j["kind"] = "merge";
          j["next"] = n.next;
          break;
        case model::FlatNode::Kind::kFinal:
          j["kind"] = "final";
          j["outcome"] = n.outcome;
          break;
      }
      nodes.push_back(j);
    }
  } else {
    // Made from the plan: the task instances one after the other.
    for (size_t i = 0; i < order.size(); ++i) {
      nodes.push_back({{"name", order[i]},
                       {"kind", "task"},
                       {"task", order[i]},
                       {"next", i + 1 < order.size() ? order[i + 1] : "end"}});
    }
    nodes.push_back({{"name", "end"}, {"kind", "final"}, {"outcome", "success"}});
    initial = order.empty() ? "end" : order.front();
  }
  return {{"initial", initial}, {"nodes", nodes}};
}

}  // namespace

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

BundleOutput WriteBundle(const BundleInput& in, DiagnosticEngine& diags) {
  const model::Project& project = *in.project;
  const model::ResolvedProgram& program = *in.program;
  BundleOutput out;
  json bundle;
  bundle["bundle"] = 1;
  bundle["name"] = project.name;
  bundle["source_hash"] = in.source_hash;
  bundle["controller"] = ControllerJson(project, in.profile);
  bundle["parts"] = PartsJson(project, &out.files);
  json tools = json::array();
  for (const auto& t : project.cell.tools) {
    json j = {{"name", t.name}, {"kind", t.kind}};
    if (t.station) j["station"] = PoseJson(*t.station);
    tools.push_back(j);
  }
  bundle["tools"] = tools;
  json agents = json::array();
  for (const auto& a : project.cell.agents) {
    agents.push_back({{"name", a.name},
                      {"kind", a.kind == model::Agent::Kind::kHuman ? "human" : "robot"},
                      {"can", a.can}});
  }
  if (project.cell.agents.empty())
    agents.push_back({{"name", "robot"}, {"kind", "robot"}, {"can", json::array()}});
  bundle["agents"] = agents;
  json flow = json::array();
  for (const auto& f : program.flow) {
    // A flow parameter without a value is written while the program runs (an output).
    json j = {{"name", f.path}, {"type", std::string(model::ValueKindName(f.type.kind))}};
    std::string unit = model::SiUnitSymbol(f.type.dim);
    if (!unit.empty() &&
        (f.type.kind == model::ValueKind::kScalar || f.type.kind == model::ValueKind::kVec3))
      j["unit"] = unit;
    if (f.value && !f.runtime) j["value"] = ValueJson(*f.value)["value"];
    flow.push_back(j);
  }
  bundle["flow"] = {{"params", flow}};
  std::set<std::string> flow_names;
  for (const auto& f : program.flow) flow_names.insert(f.path);

  std::vector<std::string> order = in.order;
  if (order.empty()) {
    for (const auto& i : program.instances) order.push_back(i.path);
  }
  bundle["workflow"] = WorkflowJson(program, order);

  std::map<std::string, const model::TaskInstance*> by_path;
  for (const auto& i : program.instances) by_path[i.path] = &i;
  json tasks = json::array();
  for (const std::string& path : order) {
    auto it = by_path.find(path);
    if (it == by_path.end()) continue;
    const model::TaskInstance& inst = *it->second;
    const model::Task* task =
        inst.task.empty() ? nullptr : &project.tasks[project.FindTask(inst.task)];
    const model::Skill* skill = project.FindSkill(inst.skill);
    json j = {{"name", inst.path}, {"skill", inst.skill}};
    j["type"] = task ? std::string(model::TaskTypeName(task->type)) : "skill";
    std::string agent = task && !task->agent.empty() ? task->agent : "robot";
    if (task && in.agents.count(task->name)) agent = in.agents.at(task->name);
    j["agent"] = agent;
    if (task && task->moving.valid()) j["part"] = task->moving.part;
    if (task && task->target && task->target->valid()) j["target"] = task->target->part;
    json params = json::array();
    for (const auto& p : inst.params) params.push_back(ParamJson(p, flow_names));
    j["parameters"] = params;
    if (skill) {
      TaskFsmWriter w(project, *skill, inst, diags);
      j["fsm"] = w.Write();
    }
    tasks.push_back(j);
  }
  bundle["tasks"] = tasks;
  if (in.has_schedule) {
    json steps = json::array();
    for (const auto& s : in.schedule) {
      steps.push_back({{"task", s.task},
                       {"agent", s.agent},
                       {"start", {Clean(s.start_lo), Clean(s.start_hi)}},
                       {"end", {Clean(s.end_lo), Clean(s.end_hi)}}});
    }
    bundle["schedule"] = {{"makespan", Clean(in.makespan)}, {"steps", steps}};
  }
  bundle["robot"] = {{"home", PoseJson(model::Pose::FromRpy(model::Vec3(0.3, 0, 0.4), M_PI, 0, 0))},
                     {"tool_frame", PoseJson(model::Pose{})},
                     {"max_speed", 1.0},
                     {"max_acceleration", 2.0},
                     {"max_force", 150.0}};
  out.json = bundle.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
  return out;
}

}  // namespace tcc::emit
