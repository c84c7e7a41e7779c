// Schema-level reading of tasks and their FSMs: states (action blocks), monitors, transitions,
// calls, pre- and postconditions.
#include "tcc/support/strings.h"

#include "bundle_read.h"

namespace tcc::runtime {

void BundleReader::Task(const Node& n, runtime::Task* t) const {
  ObjReader o(r_, n, {"name", "type", "skill", "agent", "part", "target", "parameters", "fsm"});
  if (!o.ok()) return;
  t->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &t->name);
  if (const Node* v = o.Get("type")) r_.String(*v, &t->type);
  if (const Node* v = o.Get("skill")) r_.String(*v, &t->skill);
  if (const Node* v = o.Get("agent")) r_.String(*v, &t->agent);
  if (const Node* v = o.Get("part"); v && !model::ScalarIsNull(*v)) r_.Name(*v, &t->part);
  if (const Node* v = o.Get("target"); v && !model::ScalarIsNull(*v)) r_.Name(*v, &t->target);
  if (const Node* v = o.Get("parameters"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) {
      runtime::Param p;
      if (Param(item, &p)) t->params.push_back(std::move(p));
    }
  }
  if (const Node* v = o.Required("fsm")) Fsm(*v, &t->fsm, 0);
}

void BundleReader::Fsm(const Node& n, runtime::Fsm* f, int depth) const {
  ObjReader o(r_, n, {"initial", "states", "transitions"});
  if (!o.ok()) return;
  f->loc = n.loc;
  if (const Node* v = o.Required("initial")) r_.Name(*v, &f->initial);
  if (const Node* v = o.Required("states"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) State(item, &f->states.emplace_back(), depth);
  }
  if (const Node* v = o.Get("transitions"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) Transition(item, &f->transitions.emplace_back());
  }
}

void BundleReader::State(const Node& n, runtime::State* s, int depth) const {
  ObjReader o(
      r_, n,
      {"name",          "kind",    "skill",         "config",         "monitors", "outcome",
       "dialog",        "exit",    "preconditions", "postconditions", "fsm",      "description",
       "model_actions", "command", "args",          "condition",      "then",     "else",
       "transfer",      "via",     "choices",       "default"});
  if (!o.ok()) return;
  s->loc = n.loc;
  if (const Node* v = o.Required("name")) r_.Name(*v, &s->name);
  std::string kind = "skill";
  const Node* kind_node = o.Get("kind");
  if (kind_node) r_.String(*kind_node, &kind);
  if (kind == "skill") {
    s->kind = State::Kind::kSkill;
    if (const Node* v = o.Required("skill")) r_.Name(*v, &s->skill);
  } else if (kind == "dialog") {
    s->kind = State::Kind::kDialog;
    if (const Node* v = o.Required("dialog")) r_.String(*v, &s->dialog);
    if (const Node* v = o.Get("choices")) r_.StringList(*v, &s->choices);
    if (const Node* v = o.Get("default")) r_.Name(*v, &s->dialog_default);
  } else if (kind == "final") {
    s->kind = State::Kind::kFinal;
    s->outcome = "success";
    if (const Node* v = o.Get("outcome")) r_.Name(*v, &s->outcome);
  } else if (kind == "block") {
    s->kind = State::Kind::kBlock;
    s->fsm = std::make_shared<runtime::Fsm>();
    if (depth + 1 >= kMaxBlockDepth) {
      r_.Report(r_.style().invalid, n,
                "blocks nest deeper than " + std::to_string(kMaxBlockDepth) + " levels");
    } else if (const Node* v = o.Required("fsm")) {
      Fsm(*v, s->fsm.get(), depth + 1);
    }
  } else if (kind == "decision") {
    // Written by tcc for skills that branch; bundle_check.cpp says the runner cannot run them.
    s->kind = State::Kind::kDecision;
    if (const Node* v = o.Required("condition")) r_.String(*v, &s->condition);
    if (const Node* v = o.Get("then")) r_.Name(*v, &s->then);
    if (const Node* v = o.Get("else")) r_.Name(*v, &s->otherwise);
  } else if (kind == "command") {
    s->kind = State::Kind::kCommand;
    if (const Node* v = o.Required("command")) r_.Name(*v, &s->command);
    if (const Node* v = o.Get("args")) Config(*v, &s->config);
  } else if (kind_node) {
    r_.Report(r_.style().invalid, *kind_node,
              "unknown state kind " + Quote(kind) +
                  "; one of skill, dialog, final, block, decision, command");
  }
  if (const Node* v = o.Get("model_actions"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) {
      ObjReader a(r_, item, {"action", "model"});
      if (!a.ok()) continue;
      bundle::ModelAction action;
      if (const Node* x = a.Required("action"); x && r_.String(*x, &action.action) &&
                                                action.action != "attach" &&
                                                action.action != "detach") {
        r_.Report(r_.style().invalid, *x,
                  "unknown model action " + Quote(action.action) + "; attach or detach");
      }
      if (const Node* x = a.Required("model")) r_.String(*x, &action.model);
      s->model_actions.push_back(std::move(action));
    }
  }
  if (const Node* v = o.Get("config")) Config(*v, &s->config);
  if (const Node* v = o.Get("monitors"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) Monitor(item, &s->monitors.emplace_back());
  }
  if (const Node* v = o.Get("exit")) Calls(*v, &s->exit_calls);
  if (const Node* v = o.Get("transfer")) r_.Bool(*v, &s->transfer);
  if (const Node* v = o.Get("via"); v && r_.ExpectSequence(*v)) {
    for (const Node& item : v->items) r_.Pose(item, &s->via.emplace_back());
  }
  if (const Node* v = o.Get("preconditions"))
    Conditions(*v, &s->preconditions, "precondition_failed");
  if (const Node* v = o.Get("postconditions"))
    Conditions(*v, &s->postconditions, "postcondition_failed");
  if (s->kind == State::Kind::kFinal && !s->monitors.empty()) {
    r_.Report(r_.style().invalid, *o.Get("monitors"), "a final state has no activity to observe");
  }
}

void BundleReader::Config(const Node& n, runtime::Config* out) const {
  if (!n.is_mapping()) {
    r_.Report(r_.style().wrong_type, n, "expected an object, not " + WithArticle(n.KindName()));
    return;
  }
  for (size_t i = 0; i < n.keys.size(); ++i) {
    BValue v;
    if (Value(n.items[i], &v)) (*out)[n.keys[i].scalar] = std::move(v);
  }
}

void BundleReader::Monitor(const Node& n, runtime::Monitor* m) const {
  ObjReader o(r_, n,
              {"event", "kind", "threshold", "axis", "tolerance", "depth", "seconds", "state",
               "expr", "description"});
  if (!o.ok()) return;
  m->loc = n.loc;
  if (const Node* v = o.Required("event")) r_.Name(*v, &m->event);
  const Node* kind_node = o.Required("kind");
  std::string kind;
  if (!kind_node || !r_.String(*kind_node, &kind)) return;
  static const std::pair<const char*, Monitor::Kind> kKinds[] = {
      {"reached", Monitor::Kind::kReached},
      {"force_above", Monitor::Kind::kForceAbove},
      {"torque_above", Monitor::Kind::kTorqueAbove},
      {"depth_reached", Monitor::Kind::kDepthReached},
      {"timeout", Monitor::Kind::kTimeout},
      {"collision", Monitor::Kind::kCollision},
      {"gripper", Monitor::Kind::kGripper},
      {"condition", Monitor::Kind::kCondition}};
  bool found = false;
  for (const auto& [name, k] : kKinds) {
    if (kind == name) {
      m->kind = k;
      found = true;
    }
  }
  if (!found) {
    std::vector<std::string> names;
    for (const auto& [name, k] : kKinds) names.push_back(name);
    std::string guess = ClosestMatch(kind, names);
    r_.Report(r_.style().invalid, *kind_node,
              "unknown monitor kind " + Quote(kind) +
                  (guess.empty() ? "; one of " + Join(names, ", ")
                                 : "; did you mean " + Quote(guess) + "?"));
    return;
  }
  auto positive = [&](const char* key, double* out) {
    const Node* v = o.Required(key);
    if (v && r_.Number(*v, out) && *out <= 0) {
      r_.Report(r_.style().invalid, *v, std::string(key) + " must be positive");
    }
  };
  double number = 0;
  if (const Node* v = o.Get("axis")) {
    model::Vec3 axis;
    if (r_.Direction(*v, &axis)) m->axis = axis;
  }
  switch (m->kind) {
    case Monitor::Kind::kReached:
      if (const Node* v = o.Get("tolerance"); v && r_.Number(*v, &number)) {
        m->tolerance = number;
        if (number <= 0) r_.Report(r_.style().invalid, *v, "tolerance must be positive");
      }
      break;
    case Monitor::Kind::kForceAbove:
    case Monitor::Kind::kTorqueAbove:
      // Kept as written; the runner compares magnitudes.
      if (const Node* v = o.Required("threshold"); v && r_.Number(*v, &m->threshold)) {
        if (m->threshold == 0) r_.Report(r_.style().invalid, *v, "threshold must not be zero");
      }
      break;
    case Monitor::Kind::kDepthReached:
      positive("depth", &m->depth);
      // A guarded approach stops on contact a little inside the fit: the depth counts from
      // there, within Monitor::Tolerance() (kDepthTolerance unless given).
      if (const Node* v = o.Get("tolerance"); v && r_.Number(*v, &number)) {
        m->tolerance = number;
        if (number < 0) r_.Report(r_.style().invalid, *v, "tolerance cannot be negative");
      }
      break;
    case Monitor::Kind::kTimeout:
      positive("seconds", &m->seconds);
      break;
    case Monitor::Kind::kCollision:
      break;
    case Monitor::Kind::kGripper:
      if (const Node* v = o.Required("state");
          v && r_.String(*v, &m->gripper_state) && m->gripper_state != "open" &&
          m->gripper_state != "closed" && m->gripper_state != "failed") {
        r_.Report(r_.style().invalid, *v, "gripper state must be open, closed or failed");
      }
      break;
    case Monitor::Kind::kCondition:
      if (const Node* v = o.Required("expr"); v && r_.String(*v, &m->condition.expr_text)) {
        m->condition.type = {model::ValueKind::kBool, {}, false};
        m->condition.loc = v->loc;
      }
      break;
  }
}

void BundleReader::Transition(const Node& n, runtime::Transition* t) const {
  ObjReader o(r_, n, {"from", "on", "to", "calls", "configure"});
  if (!o.ok()) return;
  t->loc = n.loc;
  if (const Node* v = o.Required("from")) r_.Name(*v, &t->from);
  if (const Node* v = o.Required("on")) r_.Name(*v, &t->on);
  if (const Node* v = o.Required("to")) r_.Name(*v, &t->to);
  if (const Node* v = o.Get("calls")) Calls(*v, &t->calls);
  if (const Node* v = o.Get("configure")) Config(*v, &t->configure);
}

void BundleReader::Calls(const Node& n, std::vector<Call>* out) const {
  if (!r_.ExpectSequence(n)) return;
  for (const Node& item : n.items) {
    ObjReader o(r_, item, {"call", "args"});
    if (!o.ok()) continue;
    Call c;
    c.loc = item.loc;
    if (const Node* v = o.Required("call"); v && r_.Name(*v, &c.call) && c.call != "gripper" &&
                                            c.call != "tool" && c.call != "retract") {
      r_.Report(r_.style().invalid, *v,
                "unknown call " + Quote(c.call) + "; one of gripper, tool, retract");
      continue;
    }
    if (const Node* args = o.Get("args")) {
      if (!args->is_mapping()) {
        r_.Report(r_.style().wrong_type, *args,
                  "expected an object, not " + WithArticle(args->KindName()));
        continue;
      }
      for (size_t i = 0; i < args->keys.size(); ++i) {
        const Node& v = args->items[i];
        CallArg a;
        double d;
        if (!v.is_scalar()) {
          r_.Report(r_.style().wrong_type, v,
                    "expected a number or a string, not " + WithArticle(v.KindName()));
          continue;
        }
        a.text = v.scalar;
        bool flag = false;
        if (!v.quoted && model::ScalarToDouble(v, &d)) {
          a.is_number = r_.Number(v, &a.number);
          if (a.is_number) a.kind = CallArg::Kind::kNumber;
        } else if (!v.quoted && model::ScalarToBool(v, &flag)) {
          a.kind = CallArg::Kind::kBool;
        }
        c.args[args->keys[i].scalar] = a;
      }
    }
    out->push_back(std::move(c));
  }
}

void BundleReader::Conditions(const Node& n, std::vector<Condition>* out,
                              const char* default_outcome) const {
  if (!r_.ExpectSequence(n)) return;
  for (const Node& item : n.items) {
    Condition c;
    c.outcome = default_outcome;
    c.expr.type = {model::ValueKind::kBool, {}, false};
    c.loc = item.loc;
    if (item.is_scalar()) {
      if (!r_.String(item, &c.expr.expr_text)) continue;
      c.expr.loc = item.loc;
    } else {
      ObjReader o(r_, item, {"expr", "outcome", "after", "description"});
      if (!o.ok()) continue;
      const Node* e = o.Required("expr");
      if (!e || !r_.String(*e, &c.expr.expr_text)) continue;
      c.expr.loc = e->loc;
      if (const Node* v = o.Get("outcome")) r_.Name(*v, &c.outcome);
      if (const Node* v = o.Get("after")) r_.StringList(*v, &c.after);
    }
    out->push_back(std::move(c));
  }
}

}  // namespace tcc::runtime
