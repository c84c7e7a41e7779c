// Schema-level reading of the bundle: top level, parts, tools, robot, values, parameters and
// the workflow. Tasks and FSMs are in fsm_read.cpp, semantic checks in bundle_check.cpp.
#include "bundle_read.h"

#include "tcc/support/strings.h"

namespace tcc::runtime {

void BundleReader::Top(const Node& root, Bundle* b) {
  ObjReader o(r_, root,
              {"$schema", "bundle", "name", "source_hash", "controller", "parts", "tools", "agents",
               "flow", "workflow", "tasks", "schedule", "robot"});
  if (!o.ok()) return;
  b->loc = root.loc;
  const Node* version = o.Get("bundle");
  double v = 0;
  if (!version) {
    r_.Report(DiagCode::kBundleVersion, root,
              "missing field 'bundle' (the format version, 1); is this a tcc bundle?");
    return;
  }
  if (!version->is_scalar() || version->quoted || !model::ScalarToDouble(*version, &v) || v != 1) {
    std::string shown =
        version->is_scalar() ? Quote(version->scalar) : WithArticle(version->KindName());
    r_.Report(DiagCode::kBundleVersion, *version,
              "bundle format version " + shown + " is not supported; tcc-run reads version 1");
    return;
  }
  if (const Node* n = o.Required("name")) r_.Name(*n, &b->name);
  if (const Node* n = o.Get("source_hash")) r_.String(*n, &b->source_hash);
  if (const Node* n = o.Get("controller")) Controller(*n, b);
  if (const Node* n = o.Required("parts"); n && r_.ExpectSequence(*n)) {
    for (const Node& item : n->items) Part(item, &b->parts.emplace_back());
  }
  if (const Node* n = o.Get("tools"); n && r_.ExpectSequence(*n)) {
    for (const Node& item : n->items) Tool(item, &b->tools.emplace_back());
  }
  if (const Node* n = o.Get("agents"); n && r_.ExpectSequence(*n)) {
    for (const Node& item : n->items) Agent(item, &b->agents.emplace_back());
  }
  if (const Node* n = o.Get("schedule")) Schedule(*n, b);
  if (const Node* n = o.Get("flow")) {
    ObjReader f(r_, *n, {"params"});
    if (const Node* ps = f.Get("params"); ps && r_.ExpectSequence(*ps)) {
      for (const Node& item : ps->items) Param(item, &b->flow.emplace_back());
    }
  }
  if (const Node* n = o.Required("workflow")) Workflow(*n, &b->workflow);
  if (const Node* n = o.Required("tasks"); n && r_.ExpectSequence(*n)) {
    for (const Node& item : n->items) Task(item, &b->tasks.emplace_back());
  }
  if (const Node* n = o.Get("robot")) Robot(*n, &b->robot);
}

void BundleReader::Controller(const Node& n, Bundle* b) const {
  ObjReader o(r_, n, {"profile", "implements", "commands"});
  if (const Node* p = o.Get("profile")) r_.String(*p, &b->controller_profile);
  if (const Node* i = o.Get("implements")) r_.StringList(*i, &b->implements);
  if (const Node* c = o.Get("commands"); c && r_.ExpectSequence(*c)) {
    for (const Node& item : c->items) {
      ObjReader co(r_, item, {"name", "returns", "args"});
      if (!co.ok()) continue;
      bundle::Command& command = b->commands.emplace_back();
      if (const Node* v = co.Required("name")) r_.Name(*v, &command.name);
      if (const Node* v = co.Get("returns")) r_.String(*v, &command.returns);
      if (const Node* v = co.Get("args"); v && r_.ExpectSequence(*v)) {
        for (const Node& arg : v->items) {
          ObjReader ao(r_, arg, {"name", "type", "length", "out"});
          if (!ao.ok()) continue;
          bundle::CommandArg& a = command.args.emplace_back();
          double length = 1;
          if (const Node* x = ao.Required("name")) r_.Name(*x, &a.name);
          if (const Node* x = ao.Get("type")) r_.String(*x, &a.type);
          if (const Node* x = ao.Get("length"); x && r_.Number(*x, &length))
            a.length = static_cast<int>(length);
          if (const Node* x = ao.Get("out")) r_.Bool(*x, &a.out);
        }
      }
    }
  }
}

void BundleReader::Agent(const Node& n, bundle::Agent* a) const {
  ObjReader o(r_, n, {"name", "kind", "can"});
  if (!o.ok()) return;
  a->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &a->name);
  if (const Node* v = o.Get("kind");
      v && r_.String(*v, &a->kind) && a->kind != "robot" && a->kind != "human") {
    r_.Report(r_.style().invalid, *v, "unknown agent kind " + Quote(a->kind) + "; robot or human");
  }
  if (const Node* v = o.Get("can")) r_.StringList(*v, &a->can);
}

// The plan's time windows: [lo, hi] pairs in seconds (informative; the runner does not wait).
void BundleReader::Schedule(const Node& n, Bundle* b) const {
  ObjReader o(r_, n, {"makespan", "steps"});
  if (!o.ok()) return;
  bundle::Schedule& s = b->schedule.emplace();
  if (const Node* v = o.Get("makespan")) r_.Number(*v, &s.makespan);
  auto window = [&](const Node* v, double* lo, double* hi) {
    if (!v || !r_.ExpectSequence(*v)) return;
    if (v->size() != 2) {
      r_.Report(r_.style().invalid, *v, "expected [earliest, latest] in seconds");
      return;
    }
    r_.Number(v->items[0], lo);
    r_.Number(v->items[1], hi);
  };
  if (const Node* v = o.Get("steps"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) {
      ObjReader so(r_, item, {"task", "agent", "start", "end"});
      if (!so.ok()) continue;
      bundle::ScheduleStep& step = s.steps.emplace_back();
      if (const Node* x = so.Required("task")) r_.String(*x, &step.task);
      if (const Node* x = so.Get("agent")) r_.String(*x, &step.agent);
      window(so.Get("start"), &step.start_lo, &step.start_hi);
      window(so.Get("end"), &step.end_lo, &step.end_hi);
    }
  }
}

void BundleReader::Part(const Node& n, runtime::Part* p) const {
  ObjReader o(r_, n, {"name", "mesh", "fixed", "start", "assembled", "features", "cylinders"});
  if (!o.ok()) return;
  p->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &p->name);
  if (const Node* v = o.Get("mesh"); v && !model::ScalarIsNull(*v)) {
    r_.String(*v, &p->mesh);
    p->mesh_loc = v->loc;
  }
  if (const Node* v = o.Get("fixed")) r_.Bool(*v, &p->fixed);
  if (const Node* v = o.Required("start")) r_.Pose(*v, &p->start);
  p->assembled = p->start;
  if (const Node* v = o.Get("assembled")) r_.Pose(*v, &p->assembled);
  if (const Node* v = o.Get("features")) {
    if (!v->is_mapping()) {
      r_.Report(r_.style().wrong_type, *v, "expected an object, not " + WithArticle(v->KindName()));
    } else {
      for (size_t i = 0; i < v->keys.size(); ++i) {
        model::Pose pose;
        if (r_.Pose(v->items[i], &pose)) p->features[v->keys[i].scalar] = pose;
      }
    }
  }
  if (const Node* v = o.Get("cylinders"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) Cylinder(item, &p->cylinders.emplace_back());
  }
}

void BundleReader::Cylinder(const Node& n, runtime::Cylinder* c) const {
  ObjReader o(r_, n, {"feature", "radius", "from", "to", "hole", "blind", "chamfer"});
  if (!o.ok()) return;
  c->loc = n.loc;
  if (const Node* v = o.Required("feature")) r_.Name(*v, &c->feature);
  if (const Node* v = o.Required("radius"); v && r_.Number(*v, &c->radius) && c->radius <= 0) {
    r_.Report(r_.style().invalid, *v, "the radius must be positive");
  }
  if (const Node* v = o.Required("from")) r_.Number(*v, &c->z_min);
  if (const Node* v = o.Required("to")) r_.Number(*v, &c->z_max);
  if (c->z_max <= c->z_min && o.Get("to")) {
    r_.Report(r_.style().invalid, *o.Get("to"), "'to' must be greater than 'from'");
  }
  if (const Node* v = o.Get("hole")) r_.Bool(*v, &c->hole);
  if (const Node* v = o.Get("blind")) r_.Bool(*v, &c->blind);
  if (const Node* v = o.Get("chamfer"); v && r_.Number(*v, &c->chamfer) && c->chamfer < 0) {
    r_.Report(r_.style().invalid, *v, "the chamfer cannot be negative");
  }
}

void BundleReader::Tool(const Node& n, runtime::Tool* t) const {
  ObjReader o(r_, n, {"name", "kind", "station", "settings"});
  if (!o.ok()) return;
  t->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &t->name);
  if (const Node* v = o.Get("kind")) r_.String(*v, &t->kind);
  if (const Node* v = o.Get("station")) {
    model::Pose p;
    if (r_.Pose(*v, &p)) t->station = p;
  }
}

void BundleReader::Robot(const Node& n, runtime::Robot* rb) const {
  ObjReader o(r_, n, {"home", "tool_frame", "max_speed", "max_acceleration", "max_force"});
  if (!o.ok()) return;
  if (const Node* v = o.Get("home")) r_.Pose(*v, &rb->home);
  if (const Node* v = o.Get("tool_frame")) r_.Pose(*v, &rb->tool_frame);
  struct {
    const char* key;
    double* out;
  } limits[] = {{"max_speed", &rb->max_speed},
                {"max_acceleration", &rb->max_acceleration},
                {"max_force", &rb->max_force}};
  for (auto& l : limits) {
    if (const Node* v = o.Get(l.key); v && r_.Number(*v, l.out) && *l.out <= 0) {
      r_.Report(r_.style().invalid, *v, std::string(l.key) + " must be positive");
      *l.out = 1;
    }
  }
}

bool BundleReader::TypeOf(const Node& type_node, const Node* unit_node, model::Type* out) const {
  std::string name;
  if (!r_.String(type_node, &name)) return false;
  model::ValueKind kind;
  if (!model::ParseValueKind(name, &kind)) {
    r_.Report(r_.style().invalid, type_node,
              "unknown value type " + Quote(name) +
                  "; one of scalar, vec3, pose, rotation, int, bool, string");
    return false;
  }
  model::Type t{kind, {}, false};
  if (unit_node) {
    std::string unit;
    if (!r_.String(*unit_node, &unit)) return false;
    double scale = 1;
    size_t off, len;
    if (!unit.empty() && unit != "1" && !model::ParseUnit(unit, &scale, &t.dim, &off, &len)) {
      r_.Report(r_.style().invalid, *unit_node, "unknown unit " + Quote(unit));
      return false;
    }
    if (std::abs(scale - 1) > 1e-12 && kind != model::ValueKind::kScalar &&
        kind != model::ValueKind::kVec3) {
      r_.Report(r_.style().invalid, *unit_node, "a " + name + " has no unit");
    } else if (std::abs(scale - 1) > 1e-12) {
      r_.Report(r_.style().invalid, *unit_node,
                "bundle values are SI; write " + Quote(model::SiUnitSymbol(t.dim)) + ", not " +
                    Quote(unit));
      return false;
    }
  }
  *out = t;
  return true;
}

}  // namespace tcc::runtime

namespace tcc::runtime {

namespace {

// A constant's JSON against its declared type.
bool ConstantValue(const Reader& r, const Node& v, const model::Type& t, model::Value* out) {
  using model::ValueKind;
  switch (t.kind) {
    case ValueKind::kScalar: {
      double d;
      if (!r.Number(v, &d)) return false;
      *out = model::Value::Scalar(d, t.dim);
      return true;
    }
    case ValueKind::kVec3: {
      model::Vec3 x;
      if (!r.Vec3(v, &x)) return false;
      *out = model::Value::Vector(x, t.dim);
      return true;
    }
    case ValueKind::kPose: {
      model::Pose p;
      if (!r.Pose(v, &p)) return false;
      *out = model::Value::MakePose(p);
      return true;
    }
    case ValueKind::kRotation: {
      model::Pose p;
      if (!r.Pose(v, &p)) return false;
      *out = model::Value::Rotation(p.rotation.toRotationMatrix());
      return true;
    }
    case ValueKind::kInt: {
      long i;
      if (!r.Int(v, &i)) return false;
      *out = model::Value::Int(i);
      return true;
    }
    case ValueKind::kBool: {
      bool b;
      if (!r.Bool(v, &b)) return false;
      *out = model::Value::Bool(b);
      return true;
    }
    case ValueKind::kString: {
      std::string s;
      if (!r.String(v, &s)) return false;
      *out = model::Value::String(s);
      return true;
    }
  }
  return false;
}

// Shorthands for hand-written bundles: 0.1, "close", true, [0, 0, 1], {"position", ...}.
bool ShorthandValue(const Reader& r, const Node& n, BValue* out) {
  using model::ValueKind;
  out->loc = n.loc;
  bool b;
  double d;
  if (n.is_scalar() && !n.quoted && model::ScalarToBool(n, &b)) {
    out->type = {ValueKind::kBool, {}, false};
    out->constant = model::Value::Bool(b);
    return true;
  }
  if (n.is_scalar() && !n.quoted && model::ScalarToDouble(n, &d)) {
    if (!r.Number(n, &d)) return false;
    out->type = {ValueKind::kScalar, {}, true};
    out->constant = model::Value::Scalar(d, {}, true);
    return true;
  }
  if (n.is_scalar()) {
    out->type = {ValueKind::kString, {}, false};
    out->constant = model::Value::String(n.scalar);
    return true;
  }
  if (n.is_sequence()) {
    model::Vec3 v;
    if (!r.Vec3(n, &v)) return false;
    out->type = {ValueKind::kVec3, {}, true};
    out->constant = model::Value::Vector(v, {}, true);
    return true;
  }
  if (n.is_mapping() && n.Find("position")) {
    model::Pose p;
    if (!r.Pose(n, &p)) return false;
    out->type = {ValueKind::kPose, {}, false};
    out->constant = model::Value::MakePose(p);
    return true;
  }
  r.Report(r.style().wrong_type, n, "expected a value, not " + WithArticle(n.KindName()));
  return false;
}

}  // namespace

bool BundleReader::Value(const Node& n, BValue* out) const {
  if (!n.is_mapping() || (!n.Find("type") && n.Find("position"))) return ShorthandValue(r_, n, out);
  ObjReader o(r_, n, {"type", "value", "expr", "unit"});
  out->loc = n.loc;
  const Node* type = o.Required("type");
  if (!type || !TypeOf(*type, o.Get("unit"), &out->type)) return false;
  const Node* value = o.Get("value");
  const Node* expr = o.Get("expr");
  if (value && expr) {
    r_.Report(r_.style().invalid, *expr, "a value has either 'value' or 'expr', not both");
    return false;
  }
  if (expr) {
    if (!r_.String(*expr, &out->expr_text)) return false;
    out->loc = expr->loc;
    return true;
  }
  if (!value) {
    r_.Report(r_.style().missing, n, "missing field 'value' (or 'expr')");
    return false;
  }
  model::Value v;
  if (!ConstantValue(r_, *value, out->type, &v)) return false;
  out->constant = v;
  return true;
}

bool BundleReader::Param(const Node& n, runtime::Param* p) const {
  ObjReader o(r_, n,
              {"name", "type", "unit", "set", "source", "value", "expr", "teach", "hidden",
               "binding", "description", "display_name", "output"});
  if (!o.ok()) return false;
  p->loc = n.loc;
  bool good = true;
  if (const Node* v = o.Required("name")) good &= r_.Name(*v, &p->name);
  const Node* type = o.Required("type");
  good &= type && TypeOf(*type, o.Get("unit"), &p->type);
  if (const Node* v = o.Get("unit")) r_.String(*v, &p->unit);
  if (const Node* v = o.Get("set")) {
    if (r_.String(*v, &p->set) && p->set != "primary" && p->set != "secondary" &&
        p->set != "internal") {
      r_.Report(r_.style().invalid, *v,
                "unknown parameter set " + Quote(p->set) + "; one of primary, secondary, internal");
    }
  }
  if (const Node* v = o.Get("source")) r_.String(*v, &p->source);
  if (const Node* v = o.Get("teach")) r_.Bool(*v, &p->teach);
  if (const Node* v = o.Get("hidden")) r_.Bool(*v, &p->hidden);
  if (const Node* v = o.Get("binding")) r_.Name(*v, &p->binding);
  if (const Node* v = o.Get("output")) r_.Bool(*v, &p->output);
  const Node* value = o.Get("value");
  const Node* expr = o.Get("expr");
  if (value && expr) {
    r_.Report(r_.style().invalid, *expr, "a parameter has either 'value' or 'expr', not both");
    return false;
  }
  if (good && (value || expr)) {
    BValue b;
    b.type = p->type;
    b.loc = (value ? value : expr)->loc;
    if (expr) {
      good &= r_.String(*expr, &b.expr_text);
    } else {
      model::Value c;
      good &= ConstantValue(r_, *value, p->type, &c);
      b.constant = c;
    }
    if (good) p->value = b;
  }
  return good;
}

void BundleReader::Workflow(const Node& n, runtime::Workflow* w) const {
  ObjReader o(r_, n, {"initial", "nodes"});
  if (!o.ok()) return;
  w->loc = n.loc;
  if (const Node* v = o.Required("initial")) r_.Name(*v, &w->initial);
  if (const Node* v = o.Required("nodes"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) WorkflowNode(item, &w->nodes.emplace_back());
  }
}

void BundleReader::WorkflowNode(const Node& n, runtime::WorkflowNode* w) const {
  ObjReader o(r_, n,
              {"name", "kind", "task", "condition", "outcome", "next", "then", "else", "on"});
  if (!o.ok()) return;
  w->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &w->name);
  if (const Node* v = o.Required("kind")) {
    std::string kind;
    static const std::pair<const char*, runtime::WorkflowNode::Kind> kKinds[] = {
        {"initial", WorkflowNode::Kind::kInitial},
        {"task", WorkflowNode::Kind::kTask},
        {"decision", WorkflowNode::Kind::kDecision},
        {"merge", WorkflowNode::Kind::kMerge},
        {"final", WorkflowNode::Kind::kFinal}};
    bool found = false;
    if (r_.String(*v, &kind)) {
      for (const auto& [name, k] : kKinds) {
        if (kind == name) {
          w->kind = k;
          found = true;
        }
      }
      if (!found) {
        r_.Report(
            r_.style().invalid, *v,
            "unknown node kind " + Quote(kind) + "; one of initial, task, decision, merge, final");
      }
    }
  }
  if (const Node* v = o.Get("task")) r_.Name(*v, &w->task);
  if (const Node* v = o.Get("condition")) {
    w->condition.type = {model::ValueKind::kBool, {}, false};
    w->condition.loc = v->loc;
    r_.String(*v, &w->condition.expr_text);
  }
  if (const Node* v = o.Get("outcome")) r_.Name(*v, &w->outcome);
  if (const Node* v = o.Get("next")) r_.Name(*v, &w->next);
  if (const Node* v = o.Get("then")) r_.Name(*v, &w->then);
  if (const Node* v = o.Get("else")) r_.Name(*v, &w->otherwise);
  if (const Node* v = o.Get("on")) {
    if (!v->is_mapping()) {
      r_.Report(r_.style().wrong_type, *v, "expected an object, not " + WithArticle(v->KindName()));
    } else {
      for (size_t i = 0; i < v->keys.size(); ++i) {
        std::string to;
        if (r_.Name(v->items[i], &to)) w->on[v->keys[i].scalar] = to;
      }
    }
  }
}

}  // namespace tcc::runtime
