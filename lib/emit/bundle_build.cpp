// Builds the bundle model from the resolved program: parts, controller, flow parameters, the
// workflow, and for each task instance its parameters and the state machine lib/resolve made
// of its skill (every configuration folded where possible, a checked run-time expression where
// not). Nothing here parses, checks or folds an expression.
#include "tcc/emit/bundle_build.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "tcc/emit/values.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

using bundle::BValue;
using model::Value;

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
      if (p.value) out.value = BValue::Constant(*p.value);
      break;
    case model::ResolvedParam::State::kRuntime:
      if (!p.output)
        out.value = BValue::Expression(p.type, p.expr);  // an output is written by its skill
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

BuiltBundle BuildBundle(const BundleInput& in) {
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
    if (f.value && !f.runtime) p.value = BValue::Constant(*f.value);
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
    bundle::Task& t = b.tasks.emplace_back();
    t.name = inst.path;
    t.skill = inst.skill;
    t.type = task ? std::string(model::TaskTypeName(task->type)) : "skill";
    t.agent = task && !task->agent.empty() ? task->agent : "robot";
    if (task && in.agents.count(task->name)) t.agent = in.agents.at(task->name);
    if (task && task->moving.valid()) t.part = task->moving.part;
    if (task && task->target && task->target->valid()) t.target = task->target->part;
    for (const auto& p : inst.params) t.params.push_back(TaskParam(p, flow_names));
    if (inst.fsm) t.fsm = *inst.fsm;  // resolved, checked and folded by lib/resolve
  }
  if (in.has_schedule) {
    bundle::Schedule& s = b.schedule.emplace();
    s.makespan = in.makespan;
    for (const auto& step : in.schedule) {
      s.steps.push_back(
          {step.task, step.agent, step.start_lo, step.start_hi, step.end_lo, step.end_hi});
    }
  }
  b.robot = bundle::Robot{};  // the home pose lib/motion plans the first transfer from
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
