// bundle.json from the bundle model: the one writer (spec/bundle.md). Every field as the
// model holds it; nlohmann's objects sort their keys, so the text does not depend on the order
// things were built in.
#include "tcc/emit/bundle_writer.h"

#include <charconv>

#include <nlohmann/json.hpp>

#include "tcc/emit/values.h"

namespace tcc::emit {

namespace {

using nlohmann::json;

// A configuration value: {"type", "value", "unit"} for a constant, {"type", "expr"} for a
// run-time expression, null where none could be computed (the compile reported why).
json BValueJson(const bundle::BValue& v) {
  if (v.constant) return ValueJson(*v.constant);
  if (v.expr_text.empty()) return json();
  return {{"type", std::string(model::ValueKindName(v.type.kind))}, {"expr", v.expr_text}};
}

json ConfigJson(const bundle::Config& config) {
  json j = json::object();
  for (const auto& [name, v] : config) j[name] = BValueJson(v);
  return j;
}

json CallArgJson(const bundle::CallArg& a) {
  switch (a.kind) {
    case bundle::CallArg::Kind::kBool:
      return a.text == "true";
    case bundle::CallArg::Kind::kNumber: {
      // Integers stay integers (5, not 5.0), as they were written.
      long long i = 0;
      auto [end, ec] = std::from_chars(a.text.data(), a.text.data() + a.text.size(), i);
      if (ec == std::errc() && end == a.text.data() + a.text.size()) return i;
      return a.number;
    }
    case bundle::CallArg::Kind::kString:
      break;
  }
  return a.text;
}

json CallsJson(const std::vector<bundle::Call>& calls) {
  json out = json::array();
  for (const bundle::Call& c : calls) {
    json args = json::object();
    for (const auto& [name, a] : c.args) args[name] = CallArgJson(a);
    out.push_back({{"call", c.call}, {"args", args}});
  }
  return out;
}

json MonitorJson(const bundle::Monitor& m) {
  using K = bundle::Monitor::Kind;
  json j = {{"event", m.event}, {"kind", std::string(bundle::MonitorKindName(m.kind))}};
  if (m.axis) j["axis"] = {Clean(m.axis->x()), Clean(m.axis->y()), Clean(m.axis->z())};
  if (m.tolerance) j["tolerance"] = Clean(*m.tolerance);
  switch (m.kind) {
    case K::kForceAbove:
    case K::kTorqueAbove:
      j["threshold"] = Clean(m.threshold);
      break;
    case K::kDepthReached:
      j["depth"] = Clean(m.depth);
      break;
    case K::kTimeout:
      j["seconds"] = Clean(m.seconds);
      break;
    case K::kGripper:
      j["state"] = m.gripper_state;
      break;
    case K::kCondition:
      j["expr"] = m.condition.expr_text;
      break;
    case K::kReached:
    case K::kCollision:
      break;
  }
  return j;
}

json FsmJson(const bundle::Fsm& fsm);

json ConditionsJson(const std::vector<bundle::Condition>& conditions) {
  json out = json::array();
  for (const bundle::Condition& c : conditions) {
    json j = {{"expr", c.expr.expr_text}, {"outcome", c.outcome}};
    if (!c.after.empty()) j["after"] = c.after;
    out.push_back(j);
  }
  return out;
}

json StateJson(const bundle::State& s) {
  using K = bundle::State::Kind;
  json j = {{"name", s.name}, {"kind", std::string(bundle::StateKindName(s.kind))}};
  switch (s.kind) {
    case K::kFinal:
      j["outcome"] = s.outcome;
      return j;
    case K::kDecision:
      j["condition"] = s.condition;
      if (!s.then.empty()) j["then"] = s.then;
      if (!s.otherwise.empty()) j["else"] = s.otherwise;
      return j;
    case K::kCommand:
      j["command"] = s.command;
      j["args"] = ConfigJson(s.config);
      return j;
    case K::kDialog:
      j["dialog"] = s.dialog;
      if (!s.choices.empty()) j["choices"] = s.choices;
      if (!s.dialog_default.empty()) j["default"] = s.dialog_default;
      break;
    case K::kSkill:
    case K::kBlock:
      break;
  }
  if (s.kind == K::kSkill) j["skill"] = s.skill;
  if (s.kind != K::kDialog) j["config"] = ConfigJson(s.config);
  json monitors = json::array();
  for (const bundle::Monitor& m : s.monitors) monitors.push_back(MonitorJson(m));
  if (s.kind != K::kDialog || !s.monitors.empty()) j["monitors"] = monitors;
  if (!s.model_actions.empty()) {
    json acts = json::array();
    for (const auto& a : s.model_actions)
      acts.push_back({{"action", a.action}, {"model", a.model}});
    j["model_actions"] = acts;
  }
  if (!s.exit_calls.empty()) j["exit"] = CallsJson(s.exit_calls);
  if (s.transfer) j["transfer"] = true;
  if (!s.via.empty()) {
    json via = json::array();
    for (const model::Pose& p : s.via) via.push_back(PoseJson(p));
    j["via"] = via;
  }
  if (!s.preconditions.empty()) j["preconditions"] = ConditionsJson(s.preconditions);
  if (!s.postconditions.empty()) j["postconditions"] = ConditionsJson(s.postconditions);
  if (s.kind == K::kBlock && s.fsm) j["fsm"] = FsmJson(*s.fsm);
  return j;
}

json FsmJson(const bundle::Fsm& fsm) {
  json states = json::array();
  for (const bundle::State& s : fsm.states) states.push_back(StateJson(s));
  json transitions = json::array();
  for (const bundle::Transition& t : fsm.transitions) {
    transitions.push_back({{"from", t.from},
                           {"to", t.to},
                           {"on", t.on},
                           {"calls", CallsJson(t.calls)},
                           {"configure", ConfigJson(t.configure)}});
  }
  return {{"initial", fsm.initial}, {"states", states}, {"transitions", transitions}};
}

// A parameter's value without its type (the parameter gives that).
json RawValue(const model::Value& v) { return ValueJson(v)["value"]; }

json FlowParamJson(const bundle::Param& p) {
  json j = {{"name", p.name}, {"type", std::string(model::ValueKindName(p.type.kind))}};
  if (!p.unit.empty()) j["unit"] = p.unit;
  if (p.value && p.value->constant) j["value"] = RawValue(*p.value->constant);
  return j;
}

json TaskParamJson(const bundle::Param& p) {
  json j = {{"name", p.name},
            {"type", std::string(model::ValueKindName(p.type.kind))},
            {"set", p.set},
            {"source", p.source}};
  if (!p.unit.empty()) j["unit"] = p.unit;
  if (p.value && p.value->constant) j["value"] = RawValue(*p.value->constant);
  if (p.value && !p.value->constant) j["expr"] = p.value->expr_text;
  if (p.teach) j["teach"] = true;
  if (!p.binding.empty()) j["binding"] = p.binding;
  if (p.hidden) j["hidden"] = true;
  if (p.output) j["output"] = true;
  return j;
}

json PartJson(const bundle::Part& p) {
  json j = {{"name", p.name},
            {"fixed", p.fixed},
            {"assembled", PoseJson(p.assembled)},
            {"start", PoseJson(p.start)},
            {"mesh", p.mesh.empty() ? json() : json(p.mesh)}};
  json features = json::object();
  for (const auto& [name, pose] : p.features) features[name] = PoseJson(pose);
  j["features"] = features;
  if (!p.cylinders.empty()) {
    json cylinders = json::array();
    for (const bundle::Cylinder& c : p.cylinders) {
      json cj = {{"feature", c.feature},
                 {"radius", Clean(c.radius)},
                 {"from", Clean(c.z_min)},
                 {"to", Clean(c.z_max)}};
      if (c.hole) {
        cj["hole"] = true;
        cj["blind"] = c.blind;
      }
      if (c.chamfer >= 0) cj["chamfer"] = Clean(c.chamfer);
      cylinders.push_back(cj);
    }
    j["cylinders"] = cylinders;
  }
  return j;
}

json WorkflowJson(const bundle::Workflow& w) {
  using K = bundle::WorkflowNode::Kind;
  json nodes = json::array();
  for (const bundle::WorkflowNode& n : w.nodes) {
    json j = {{"name", n.name}};
    switch (n.kind) {
      case K::kTask:
        j["kind"] = "task";
        j["task"] = n.task;
        j["next"] = n.next;
        break;
      case K::kDecision:
        j["kind"] = "decision";
        j["condition"] = n.condition.expr_text;
        j["then"] = n.then;
        j["else"] = n.otherwise;
        break;
      case K::kMerge:
        j["kind"] = "merge";
        j["next"] = n.next;
        break;
      case K::kFinal:
        j["kind"] = "final";
        j["outcome"] = n.outcome;
        break;
      case K::kInitial:
        j["kind"] = "initial";
        j["next"] = n.next;
        break;
    }
    nodes.push_back(j);
  }
  return {{"initial", w.initial}, {"nodes", nodes}};
}

}  // namespace

std::string WriteBundleJson(const bundle::Bundle& b) {
  json out;
  out["bundle"] = b.version;
  out["name"] = b.name;
  out["source_hash"] = b.source_hash;
  json commands = json::array();
  for (const bundle::Command& c : b.commands) {
    json args = json::array();
    for (const auto& a : c.args) {
      args.push_back({{"name", a.name}, {"type", a.type}, {"length", a.length}, {"out", a.out}});
    }
    commands.push_back({{"name", c.name}, {"returns", c.returns}, {"args", args}});
  }
  out["controller"] = {
      {"profile", b.controller_profile}, {"implements", b.implements}, {"commands", commands}};
  json parts = json::array();
  for (const bundle::Part& p : b.parts) parts.push_back(PartJson(p));
  out["parts"] = parts;
  json tools = json::array();
  for (const bundle::Tool& t : b.tools) {
    json j = {{"name", t.name}, {"kind", t.kind}};
    if (t.station) j["station"] = PoseJson(*t.station);
    tools.push_back(j);
  }
  out["tools"] = tools;
  json agents = json::array();
  for (const bundle::Agent& a : b.agents)
    agents.push_back({{"name", a.name}, {"kind", a.kind}, {"can", a.can}});
  out["agents"] = agents;
  json flow = json::array();
  for (const bundle::Param& p : b.flow) flow.push_back(FlowParamJson(p));
  out["flow"] = {{"params", flow}};
  out["workflow"] = WorkflowJson(b.workflow);
  json tasks = json::array();
  for (const bundle::Task& t : b.tasks) {
    json j = {{"name", t.name}, {"skill", t.skill}, {"type", t.type}, {"agent", t.agent}};
    if (!t.part.empty()) j["part"] = t.part;
    if (!t.target.empty()) j["target"] = t.target;
    json params = json::array();
    for (const bundle::Param& p : t.params) params.push_back(TaskParamJson(p));
    j["parameters"] = params;
    j["fsm"] = FsmJson(t.fsm);
    tasks.push_back(j);
  }
  out["tasks"] = tasks;
  if (b.schedule) {
    json steps = json::array();
    for (const bundle::ScheduleStep& s : b.schedule->steps) {
      steps.push_back({{"task", s.task},
                       {"agent", s.agent},
                       {"start", {Clean(s.start_lo), Clean(s.start_hi)}},
                       {"end", {Clean(s.end_lo), Clean(s.end_hi)}}});
    }
    out["schedule"] = {{"makespan", Clean(b.schedule->makespan)}, {"steps", steps}};
  }
  out["robot"] = {{"home", PoseJson(b.robot.home)},
                  {"tool_frame", PoseJson(b.robot.tool_frame)},
                  {"max_speed", b.robot.max_speed},
                  {"max_acceleration", b.robot.max_acceleration},
                  {"max_force", b.robot.max_force}};
  // Load lets no invalid UTF-8 through; replace rather than throw if a name still has some.
  return out.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

BundleOutput WriteBundle(const BundleInput& input) {
  BuiltBundle built = BuildBundle(input);
  return {WriteBundleJson(built.bundle), std::move(built.files)};
}

}  // namespace tcc::emit
