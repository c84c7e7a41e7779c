// The skill-library sections of tcc YAML: atomic_skills, profiles, skills, model_masters,
// tables (spec/skills.md).
#include "skill_reader.h"

#include <algorithm>
#include <set>

#include "tcc/support/strings.h"

#include "format_keys.h"

namespace tcc::load {

using model::ParamDecl;

namespace {

bool MappingOf(const Node& node, std::string_view what, DiagnosticEngine& diags) {
  if (node.is_mapping()) return true;
  diags.Report(
      DiagCode::kWrongType, node.loc,
      std::string(what) + " must be a mapping from names to definitions, not a " + node.KindName());
  return false;
}

std::vector<std::string> ReadNameList(const Node& node, std::string_view what,
                                      DiagnosticEngine& diags) {
  std::vector<std::string> out;
  if (node.is_scalar()) {
    out.push_back(node.scalar);
    return out;
  }
  if (!node.is_sequence()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 std::string(what) + " must be a list of names, not a " + node.KindName());
    return out;
  }
  for (const Node& item : node.items) {
    std::string s;
    if (ReadString(item, what, &s, diags)) out.push_back(s);
  }
  return out;
}

bool ReadType(const Node& node, std::string_view what, model::Type* type, std::string* unit_text,
              const Node* unit, DiagnosticEngine& diags) {
  std::string t;
  if (!ReadString(node, what, &t, diags)) return false;
  if (!model::ParseValueKind(t, &type->kind)) {
    static const std::vector<std::string> kKinds = {"bool",     "int",  "scalar", "vec3",
                                                    "rotation", "pose", "frame",  "string"};
    std::string guess = ClosestMatch(t, kKinds);
    Diagnostic& d =
        diags.Report(DiagCode::kInvalidValue, node.loc,
                     "unknown type " + Quote(t) + "; expected one of " + Join(kKinds, ", ") +
                         (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
    if (!guess.empty()) d.fix = FixHint{node.loc, guess};
    return false;
  }
  if (unit) {
    std::string u;
    if (!ReadString(*unit, "unit", &u, diags)) return false;
    double scale;
    size_t off, len;
    if (!model::ParseUnit(u, &scale, &type->dim, &off, &len)) {
      diags.Report(DiagCode::kUnknownUnit, SubLoc(*unit, off, len),
                   "unknown unit " + Quote(u.substr(off, len)));
      return false;
    }
    if (type->kind != model::ValueKind::kScalar && type->kind != model::ValueKind::kVec3) {
      diags.Report(DiagCode::kWrongType, unit->loc, "only scalar and vec3 values have units");
      return false;
    }
    *unit_text = u;
  }
  return true;
}

bool ReadParamDecl(const Node& key, const Node& node, ParamDecl* p, DiagnosticEngine& diags) {
  p->name = key.scalar;
  p->loc = key.loc;
  std::string what = "parameter " + Quote(p->name);
  MapReader map(node, what, kParamDeclKeys, diags);
  if (!map.ok()) return false;
  map.ReportUnknownKeys();
  const Node* type = map.Required("type", &key.loc);
  if (!type || !ReadType(*type, "type of " + what, &p->type, &p->unit, map.Get("unit"), diags))
    return false;
  if (const Node* s = map.Get("set")) {
    std::string set;
    if (ReadString(*s, "set", &set, diags)) {
      if (set == "primary")
        p->set = model::ParamSet::kPrimary;
      else if (set == "secondary")
        p->set = model::ParamSet::kSecondary;
      else if (set == "internal")
        p->set = model::ParamSet::kInternal;
      else
        diags.Report(DiagCode::kInvalidValue, s->loc,
                     "set must be primary, secondary or internal, not " + Quote(set));
    }
  }
  if (const Node* d = map.Get("default")) {
    model::ExprText e;
    if (ReadValueExpr(*d, "default of " + what, &e, diags)) p->default_value = e;
  }
  auto bound = [&](const char* k, std::optional<double>* out) {
    if (const Node* n = map.Get(k)) {
      double v;
      if (ReadQuantity(*n, std::string(k) + " of " + what, p->type.dim, &v, diags, true)) *out = v;
    }
  };
  bound("min", &p->min);
  bound("max", &p->max);
  if (p->min && p->max && *p->min > *p->max) {
    diags.Report(DiagCode::kValueOutOfRange, map.Get("min")->loc,
                 "min of " + what + " is above its max");
  }
  if (const Node* t = map.Get("teach")) ReadBool(*t, "teach", &p->teach, diags);
  if (const Node* h = map.Get("hide")) ReadBool(*h, "hide", &p->hidden, diags);
  if (const Node* h = map.Get("hidden")) ReadBool(*h, "hidden", &p->hidden, diags);
  if (const Node* o = map.Get("output")) ReadBool(*o, "output", &p->output, diags);
  if (const Node* d = map.Get("display")) ReadString(*d, "display", &p->display_name, diags);
  if (const Node* d = map.Get("description")) ReadString(*d, "description", &p->description, diags);
  if (const Node* m = map.Get("model")) ReadString(*m, "model", &p->model, diags);
  if (const Node* f = map.Get("frame")) ReadString(*f, "frame", &p->model_frame, diags);
  if (const Node* d = map.Get("derive")) {
    MapReader dm(*d, "derive of " + what, kDeriveKeys, diags);
    if (dm.ok()) {
      dm.ReportUnknownKeys();
      model::Derivation der;
      der.loc = d->loc;
      const Node* table = dm.Required("table");
      const Node* k = dm.Required("key");
      if (table && k && ReadString(*table, "table", &der.table, diags) &&
          ReadString(*k, "key", &der.key, diags)) {
        der.column = p->name;
        if (const Node* c = dm.Get("column")) ReadString(*c, "column", &der.column, diags);
        p->derive = der;
      }
    }
  }
  return true;
}

void ReadParamDecls(const Node& node, std::string_view what, std::vector<ParamDecl>* out,
                    DiagnosticEngine& diags) {
  if (!MappingOf(node, what, diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    if (!CheckIdentifier(node.keys[i], "parameter", diags)) continue;
    ParamDecl p;
    if (ReadParamDecl(node.keys[i], node.items[i], &p, diags)) out->push_back(std::move(p));
  }
}

void ReadAttachments(const Node& node, std::vector<model::Attachment>* out,
                     DiagnosticEngine& diags) {
  if (!node.is_sequence()) {
    diags.Report(DiagCode::kWrongType, node.loc, "attachments must be a list of file names");
    return;
  }
  for (const Node& item : node.items) {
    model::Attachment a;
    a.loc = item.loc;
    if (ReadString(item, "attachment", &a.name, diags)) out->push_back(a);
  }
}

// `calls:` of a transition, `exit:` of a state: [{call, args}].
void ReadCalls(const Node& node, std::string_view what, std::vector<model::TransitionCall>* out,
               DiagnosticEngine& diags) {
  if (!node.is_sequence()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 std::string(what) + " must be a list of {call, args}");
    return;
  }
  for (const Node& c : node.items) {
    MapReader cm(c, "call", kTransitionCallKeys, diags);
    if (!cm.ok()) continue;
    cm.ReportUnknownKeys();
    model::TransitionCall call;
    call.loc = c.loc;
    const Node* name = cm.Required("call");
    if (!name || !ReadString(*name, "call", &call.call, diags)) continue;
    call.loc = name->loc;  // errors about the call point at what it calls
    if (const Node* a = cm.Get("args"))
      ReadArguments(*a, "args of call " + Quote(call.call), &call.args, diags);
    out->push_back(std::move(call));
  }
}

// A monitor: {event, kind, <setting>: <expression>...} (spec/bundle.md "monitor").
bool ReadMonitorDecl(const Node& m, model::MonitorDecl* md, DiagnosticEngine& diags) {
  if (!m.is_mapping()) {
    diags.Report(DiagCode::kWrongType, m.loc, "a monitor is a mapping {event, kind, ...}");
    return false;
  }
  md->loc = m.loc;
  for (size_t k = 0; k < m.keys.size(); ++k) {
    const std::string& key = m.keys[k].scalar;
    if (key == "event") {
      ReadString(m.items[k], "event", &md->event, diags);
      md->event_loc = m.items[k].loc;
    } else if (key == "kind") {
      ReadString(m.items[k], "kind", &md->kind, diags);
      md->kind_loc = m.items[k].loc;
    } else {
      model::Argument arg;
      arg.name = key;
      arg.loc = m.keys[k].loc;
      if (ReadValueExpr(m.items[k], "monitor setting " + Quote(key), &arg.value, diags))
        md->args.push_back(arg);
    }
  }
  if (md->event.empty() || md->kind.empty()) {
    diags.Report(DiagCode::kMissingField, m.loc, "a monitor needs an 'event' and a 'kind'");
    return false;
  }
  return true;
}

// `preconditions:` / `postconditions:`: a list of conditions, each a bool expression or
// {condition, outcome, after, description}.
void ReadConditions(const Node& node, std::string_view what, std::vector<model::ConditionDecl>* out,
                    DiagnosticEngine& diags) {
  if (!node.is_sequence()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 std::string(what) + " must be a list of conditions ({condition, outcome})");
    return;
  }
  for (const Node& item : node.items) {
    model::ConditionDecl c;
    c.loc = item.loc;
    if (item.is_scalar()) {
      if (ReadValueExpr(item, what, &c.expr, diags)) out->push_back(std::move(c));
      continue;
    }
    MapReader cm(item, std::string(what).substr(0, what.size() - 1), kConditionKeys, diags);
    if (!cm.ok()) continue;
    cm.ReportUnknownKeys();
    const Node* e = cm.Required("condition");
    if (!e || !ReadValueExpr(*e, "condition", &c.expr, diags)) continue;
    if (const Node* o = cm.Get("outcome")) {
      ReadString(*o, "outcome", &c.outcome, diags);
      c.outcome_loc = o->loc;
    }
    if (const Node* a = cm.Get("after")) {
      std::vector<const Node*> items;
      if (a->is_sequence()) {
        for (const Node& i : a->items) items.push_back(&i);
      } else {
        items.push_back(a);
      }
      for (const Node* i : items) {
        std::string name;
        if (!ReadString(*i, "after", &name, diags)) continue;
        c.after.push_back(name);
        c.after_locs.push_back(i->loc);
      }
    }
    if (const Node* d = cm.Get("description")) ReadString(*d, "description", &c.description, diags);
    out->push_back(std::move(c));
  }
}

bool ReadTransitionTarget(const Node& node, const std::string& from, const std::string& on,
                          std::vector<model::SkillTransition>* out, DiagnosticEngine& diags) {
  model::SkillTransition t;
  t.from = from;
  t.on = on;
  t.loc = node.loc;
  if (node.is_scalar()) {
    t.to = node.scalar;
  } else {
    MapReader map(node, "transition on " + Quote(on.empty() ? "next" : on), kTransitionTargetKeys,
                  diags);
    if (!map.ok()) return false;
    map.ReportUnknownKeys();
    const Node* to = map.Required("to");
    if (!to || !ReadString(*to, "to", &t.to, diags)) return false;
    if (const Node* calls = map.Get("calls")) ReadCalls(*calls, "calls", &t.calls, diags);
    if (const Node* cfg = map.Get("configure"))
      ReadArguments(*cfg, "configure", &t.configure, diags);
  }
  out->push_back(std::move(t));
  return true;
}

void ReadSkillNode(const Node& key, const Node& node, model::Skill& skill,
                   DiagnosticEngine& diags) {
  model::SkillNode n;
  n.name = key.scalar;
  n.loc = key.loc;
  std::string what = "state " + Quote(n.name) + " of skill " + Quote(skill.name);
  MapReader map(node, what, kSkillStateKeys, diags);
  if (!map.ok()) return;
  map.ReportUnknownKeys();
  std::string kind = map.Get("call") ? "call" : "";
  if (const Node* k = map.Get("kind")) ReadString(*k, "kind", &kind, diags);
  if (kind == "initial")
    n.kind = model::SkillNode::Kind::kInitial;
  else if (kind == "final")
    n.kind = model::SkillNode::Kind::kFinal;
  else if (kind == "call")
    n.kind = model::SkillNode::Kind::kCall;
  else if (kind == "decision")
    n.kind = model::SkillNode::Kind::kDecision;
  else if (kind == "merge")
    n.kind = model::SkillNode::Kind::kMerge;
  else {
    diags.Report(
        DiagCode::kInvalidValue, map.Get("kind") ? map.Get("kind")->loc : key.loc,
        what + (kind.empty() ? " needs 'call' or a 'kind' (initial, final, decision, merge)"
                             : " has unknown kind " + Quote(kind) +
                                   "; expected initial, final, call, decision or merge"));
    return;
  }
  if (n.kind == model::SkillNode::Kind::kCall) {
    const Node* c = map.Required("call", &key.loc);
    if (!c || !ReadString(*c, "call", &n.call, diags)) return;
    n.call_loc = c->loc;
  }
  if (const Node* a = map.Get("args")) ReadArguments(*a, "args of " + what, &n.args, diags);
  if (const Node* c = map.Get("condition"))
    ReadValueExpr(*c, "condition of " + what, &n.condition, diags);
  if (n.kind == model::SkillNode::Kind::kDecision && n.condition.empty()) {
    diags.Report(DiagCode::kMissingField, key.loc, what + " is a decision without a 'condition'");
  }
  if (const Node* o = map.Get("outcome")) ReadString(*o, "outcome", &n.outcome, diags);
  if (const Node* d = map.Get("display")) ReadString(*d, "display", &n.display_name, diags);
  if (const Node* t = map.Get("transfer")) ReadBool(*t, "transfer", &n.transfer, diags);
  if (const Node* l = map.Get("layout")) ReadNumberList(*l, "layout", &n.layout, diags);
  if (const Node* acts = map.Get("model_actions")) {
    if (!acts->is_sequence()) {
      diags.Report(DiagCode::kWrongType, acts->loc, "model_actions must be a list");
    } else {
      for (const Node& a : acts->items) {
        MapReader am(a, "model action", kModelActionKeys, diags);
        if (!am.ok()) continue;
        am.ReportUnknownKeys();
        model::ModelAction ma;
        ma.loc = a.loc;
        std::string action;
        const Node* an = am.Required("action");
        const Node* mn = am.Required("model");
        if (!an || !mn || !ReadString(*an, "action", &action, diags) ||
            !ReadString(*mn, "model", &ma.model, diags))
          continue;
        if (action == "attach")
          ma.kind = model::ModelAction::Kind::kAttach;
        else if (action == "detach")
          ma.kind = model::ModelAction::Kind::kDetach;
        else {
          diags.Report(DiagCode::kInvalidValue, an->loc,
                       "model action must be attach or detach, not " + Quote(action));
          continue;
        }
        if (const Node* t = am.Get("target")) ReadValueExpr(*t, "target", &ma.target, diags);
        n.model_actions.push_back(std::move(ma));
      }
    }
  }
  // The action block around the activity (seed 004): only a call state has one.
  static const char* kBlockKeys[] = {"exit", "monitors", "preconditions", "postconditions"};
  for (const char* k : kBlockKeys) {
    const Node* v = map.Get(k);
    if (!v || n.kind == model::SkillNode::Kind::kCall) continue;
    diags.Report(DiagCode::kInvalidValue, v->loc,
                 Quote(k) + " belongs to a state with an activity ('call'); " + what +
                     " is of kind " + Quote(kind));
  }
  if (n.kind == model::SkillNode::Kind::kCall) {
    if (const Node* e = map.Get("exit")) ReadCalls(*e, "exit", &n.exit_calls, diags);
    if (const Node* ms = map.Get("monitors")) {
      if (!ms->is_sequence()) {
        diags.Report(DiagCode::kWrongType, ms->loc,
                     "monitors must be a list of {event, kind, ...}");
      } else {
        for (const Node& m : ms->items) {
          model::MonitorDecl md;
          if (ReadMonitorDecl(m, &md, diags)) n.monitors.push_back(std::move(md));
        }
      }
    }
    if (const Node* c = map.Get("preconditions"))
      ReadConditions(*c, "preconditions", &n.preconditions, diags);
    if (const Node* c = map.Get("postconditions"))
      ReadConditions(*c, "postconditions", &n.postconditions, diags);
  }
  if (const Node* d = map.Get("default")) {
    ReadString(*d, "default", &n.dialog_default, diags);
    n.dialog_default_loc = d->loc;
  }
  if (const Node* next = map.Get("next"))
    ReadTransitionTarget(*next, n.name, "", &skill.transitions, diags);
  if (const Node* then = map.Get("then"))
    ReadTransitionTarget(*then, n.name, "true", &skill.transitions, diags);
  if (const Node* els = map.Get("else"))
    ReadTransitionTarget(*els, n.name, "false", &skill.transitions, diags);
  // `exits:` rather than `on:`: YAML 1.1 readers (PyYAML, many editors) read the key `on` as
  // the boolean true.
  if (const Node* on = map.Get("exits")) {
    if (MappingOf(*on, "exits", diags)) {
      for (size_t i = 0; i < on->keys.size(); ++i) {
        if (ReadTransitionTarget(on->items[i], n.name, on->keys[i].scalar, &skill.transitions,
                                 diags)) {
          skill.transitions.back().loc = on->keys[i].loc;  // errors about the event point at it
        }
      }
    }
  }
  skill.nodes.push_back(std::move(n));
}

void ReadSkill(const Node& key, const Node& node, model::Project& project,
               DiagnosticEngine& diags) {
  model::Skill s;
  s.name = key.scalar;
  s.loc = key.loc;
  std::string what = "skill " + Quote(s.name);
  MapReader map(node, what, kSkillKeys, diags);
  if (!map.ok()) return;
  map.ReportUnknownKeys();
  if (const Node* d = map.Get("description")) ReadString(*d, "description", &s.description, diags);
  if (const Node* d = map.Get("display")) ReadString(*d, "display", &s.display_name, diags);
  if (const Node* k = map.Get("keywords")) s.keywords = ReadNameList(*k, "keywords", diags);
  if (const Node* i = map.Get("images")) ReadAttachments(*i, &s.images, diags);
  if (const Node* f = map.Get("files")) ReadAttachments(*f, &s.files, diags);
  if (const Node* i = map.Get("initialize")) ReadString(*i, "initialize", &s.initialize, diags);
  if (const Node* d = map.Get("dialect")) {
    std::string dialect;
    if (ReadString(*d, "dialect", &dialect, diags)) {
      if (dialect == "teaching")
        s.teaching_dialect = true;
      else if (dialect != "tcc")
        diags.Report(DiagCode::kInvalidValue, d->loc,
                     "dialect must be tcc or teaching, not " + Quote(dialect));
    }
  }
  if (const Node* p = map.Get("params")) ReadParamDecls(*p, "params of " + what, &s.params, diags);
  if (const Node* m = map.Get("models")) {
    if (MappingOf(*m, "models of " + what, diags)) {
      for (size_t i = 0; i < m->keys.size(); ++i) {
        if (!CheckIdentifier(m->keys[i], "model", diags)) continue;
        model::ModelInstance inst;
        inst.name = m->keys[i].scalar;
        inst.loc = m->keys[i].loc;
        MapReader im(m->items[i], "model " + Quote(inst.name), kSkillModelKeys, diags);
        if (!im.ok()) continue;
        im.ReportUnknownKeys();
        if (const Node* ms = im.Required("master", &inst.loc))
          ReadString(*ms, "master", &inst.master, diags);
        if (const Node* k = im.Get("kind")) {
          ReadString(*k, "kind", &inst.kind, diags);
          if (inst.kind != "work" && inst.kind != "env" && inst.kind != "ee") {
            diags.Report(DiagCode::kInvalidValue, k->loc,
                         "model kind must be work, env or ee, not " + Quote(inst.kind));
          }
        }
        if (const Node* p = im.Get("pose"))
          ReadValueExpr(*p, "pose of model " + Quote(inst.name), &inst.pose, diags);
        if (const Node* p = im.Get("end_pose"))
          ReadValueExpr(*p, "end pose of model " + Quote(inst.name), &inst.end_pose, diags);
        if (const Node* h = im.Get("hide")) ReadBool(*h, "hide", &inst.hidden, diags);
        s.models.push_back(std::move(inst));
      }
    }
  }
  if (const Node* states = map.Required("states", &key.loc)) {
    if (MappingOf(*states, "states of " + what, diags)) {
      for (size_t i = 0; i < states->keys.size(); ++i) {
        if (!CheckIdentifier(states->keys[i], "state", diags)) continue;
        ReadSkillNode(states->keys[i], states->items[i], s, diags);
      }
    }
  }
  if (const Node* ts = map.Get("transitions")) {
    if (!ts->is_sequence()) {
      diags.Report(DiagCode::kWrongType, ts->loc, "transitions must be a list of {from, to, on}");
    } else {
      for (const Node& t : ts->items) {
        MapReader tm(t, "transition", kSkillTransitionKeys, diags);
        if (!tm.ok()) continue;
        tm.ReportUnknownKeys();
        const Node* from = tm.Required("from");
        std::string f, on;
        if (!from || !ReadString(*from, "from", &f, diags)) continue;
        if (const Node* o = tm.Get("on")) ReadString(*o, "on", &on, diags);
        ReadTransitionTarget(t, f, on, &s.transitions, diags);
      }
    }
  }
  project.skills.push_back(std::move(s));
}

}  // namespace

bool ReadValueExpr(const Node& node, std::string_view what, model::ExprText* out,
                   DiagnosticEngine& diags) {
  out->loc = node.loc;
  if (node.is_scalar()) {
    out->text = node.scalar;
    out->quoted = node.quoted;
    return true;
  }
  if (node.is_sequence()) {
    // [a, b, c] as an expression; element positions are approximate, so they are checked here.
    std::string text = "[";
    for (size_t i = 0; i < node.items.size(); ++i) {
      if (!node.items[i].is_scalar()) {
        diags.Report(DiagCode::kWrongType, node.items[i].loc,
                     std::string(what) + ": vector elements must be numbers");
        return false;
      }
      text += (i ? ", " : "") + node.items[i].scalar;
    }
    out->text = text + "]";
    out->loc.length = 1;
    return true;
  }
  if (node.is_mapping()) {
    model::Pose p;
    if (!ReadPose(node, what, &p, diags)) return false;
    out->literal = model::Value::MakePose(p);
    out->text = out->literal->ToString();
    return true;
  }
  diags.Report(DiagCode::kWrongType, node.loc, std::string(what) + " has no value");
  return false;
}

void ReadArguments(const Node& node, std::string_view what, std::vector<model::Argument>* out,
                   DiagnosticEngine& diags) {
  if (!MappingOf(node, what, diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    model::Argument a;
    a.name = node.keys[i].scalar;
    a.loc = node.keys[i].loc;
    if (ReadValueExpr(node.items[i], std::string(what) + " " + Quote(a.name), &a.value, diags))
      out->push_back(std::move(a));
  }
}

void ReadAtomicSkills(const Node& node, model::Project& project, const LibraryContext& ctx,
                      DiagnosticEngine& diags) {
  if (!MappingOf(node, "atomic_skills", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "atomic skill", diags) ||
        !Unique(project.atomic_skills, key, "atomic skill", ctx, diags))
      continue;
    model::AtomicSkill a;
    a.name = key.scalar;
    a.loc = key.loc;
    MapReader map(node.items[i], "atomic skill " + Quote(a.name), kAtomicSkillKeys, diags);
    if (!map.ok()) continue;
    map.ReportUnknownKeys();
    if (const Node* d = map.Get("description"))
      ReadString(*d, "description", &a.description, diags);
    if (const Node* p = map.Get("params"))
      ReadParamDecls(*p, "params of atomic skill " + Quote(a.name), &a.params, diags);
    if (const Node* e = map.Required("events", &key.loc))
      a.events = ReadNameList(*e, "events", diags);
    if (const Node* in = map.Get("inputs")) a.inputs = ReadNameList(*in, "inputs", diags);
    if (const Node* o = map.Get("outputs")) a.outputs = ReadNameList(*o, "outputs", diags);
    if (const Node* ms = map.Get("monitors")) {
      if (!ms->is_sequence()) {
        diags.Report(DiagCode::kWrongType, ms->loc,
                     "monitors must be a list of {event, kind, ...}");
      } else {
        for (const Node& m : ms->items) {
          model::MonitorDecl md;
          if (!ReadMonitorDecl(m, &md, diags)) continue;
          if (std::find(a.events.begin(), a.events.end(), md.event) == a.events.end()) {
            diags.Report(DiagCode::kUnknownEvent, m.loc,
                         "monitor raises " + Quote(md.event) + ", which atomic skill " +
                             Quote(a.name) + " does not declare in its events");
            continue;
          }
          a.monitors.push_back(std::move(md));
        }
      }
    }
    project.atomic_skills.push_back(std::move(a));
  }
}

void ReadProfiles(const Node& node, model::Project& project, const LibraryContext& ctx,
                  DiagnosticEngine& diags) {
  if (!MappingOf(node, "profiles", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "profile", diags) ||
        !Unique(project.profiles, key, "controller profile", ctx, diags))
      continue;
    model::ControllerProfile p;
    p.name = key.scalar;
    p.loc = key.loc;
    MapReader map(node.items[i], "profile " + Quote(p.name), kProfileKeys, diags);
    if (!map.ok()) continue;
    map.ReportUnknownKeys();
    if (const Node* d = map.Get("description"))
      ReadString(*d, "description", &p.description, diags);
    if (const Node* im = map.Get("implements"))
      p.implements = ReadNameList(*im, "implements", diags);
    if (const Node* cmds = map.Get("commands")) {
      if (MappingOf(*cmds, "commands", diags)) {
        for (size_t j = 0; j < cmds->keys.size(); ++j) {
          model::CommandSignature c;
          c.name = cmds->keys[j].scalar;
          c.loc = cmds->keys[j].loc;
          MapReader cm(cmds->items[j], "command " + Quote(c.name), kCommandKeys, diags);
          if (!cm.ok()) continue;
          cm.ReportUnknownKeys();
          if (const Node* d = cm.Get("display")) ReadString(*d, "display", &c.display_name, diags);
          if (const Node* r = cm.Get("returns")) ReadString(*r, "returns", &c.returns, diags);
          if (const Node* args = cm.Get("args")) {
            if (!args->is_sequence()) {
              diags.Report(DiagCode::kWrongType, args->loc,
                           "args must be a list of {name, type, length, out}");
            } else {
              for (const Node& a : args->items) {
                MapReader am(a, "argument", kCommandArgKeys, diags);
                if (!am.ok()) continue;
                am.ReportUnknownKeys();
                model::CommandArg arg;
                arg.loc = a.loc;
                const Node* n = am.Required("name");
                const Node* t = am.Required("type");
                if (!n || !t || !ReadString(*n, "name", &arg.name, diags) ||
                    !ReadString(*t, "type", &arg.type, diags))
                  continue;
                if (arg.type != "double" && arg.type != "int" && arg.type != "string") {
                  diags.Report(
                      DiagCode::kInvalidValue, t->loc,
                      "argument type must be double, int or string, not " + Quote(arg.type));
                  continue;
                }
                long len = 1;
                if (const Node* l = am.Get("length")) {
                  if (ReadInt(*l, "length", &len, diags) && (len < 1 || len > 64)) {
                    diags.Report(DiagCode::kValueOutOfRange, l->loc,
                                 "argument length must be 1 to 64");
                    len = 1;
                  }
                }
                arg.length = static_cast<int>(len);
                if (const Node* o = am.Get("out")) ReadBool(*o, "out", &arg.out, diags);
                c.args.push_back(std::move(arg));
              }
            }
          }
          p.commands.push_back(std::move(c));
        }
      }
    }
    project.profiles.push_back(std::move(p));
  }
}

void ReadSkills(const Node& node, model::Project& project, const LibraryContext& ctx,
                DiagnosticEngine& diags) {
  if (!MappingOf(node, "skills", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "skill", diags) || !Unique(project.skills, key, "skill", ctx, diags))
      continue;
    ReadSkill(key, node.items[i], project, diags);
  }
}

void ReadMasters(const Node& node, model::Project& project, const LibraryContext& ctx,
                 DiagnosticEngine& diags) {
  if (!MappingOf(node, "model_masters", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "model master", diags) ||
        !Unique(project.masters, key, "model master", ctx, diags))
      continue;
    model::ModelMaster m;
    m.name = key.scalar;
    m.loc = key.loc;
    MapReader map(node.items[i], "model master " + Quote(m.name), kMasterKeys, diags);
    if (!map.ok()) continue;
    map.ReportUnknownKeys();
    if (const Node* f = map.Get("file")) ReadString(*f, "file", &m.file, diags);
    if (const Node* im = map.Get("image")) ReadString(*im, "image", &m.image, diags);
    if (const Node* frames = map.Get("frames")) {
      if (MappingOf(*frames, "frames", diags)) {
        for (size_t j = 0; j < frames->keys.size(); ++j) {
          model::MasterFrame fr;
          fr.name = frames->keys[j].scalar;
          fr.loc = frames->keys[j].loc;
          if (ReadValueExpr(frames->items[j], "frame " + Quote(fr.name), &fr.value, diags))
            m.frames.push_back(std::move(fr));
        }
      }
    }
    project.masters.push_back(std::move(m));
  }
}

void ReadTables(const Node& node, model::Project& project, const LibraryContext& ctx,
                DiagnosticEngine& diags) {
  if (!MappingOf(node, "tables", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "table", diags) || !Unique(project.tables, key, "table", ctx, diags))
      continue;
    model::Table t;
    t.name = key.scalar;
    t.loc = key.loc;
    std::string what = "table " + Quote(t.name);
    MapReader map(node.items[i], what, kTableKeys, diags);
    if (!map.ok()) continue;
    map.ReportUnknownKeys();
    if (const Node* d = map.Get("description"))
      ReadString(*d, "description", &t.description, diags);
    if (const Node* k = map.Required("key", &key.loc)) ReadString(*k, "key", &t.key, diags);
    const Node* cols = map.Required("columns", &key.loc);
    if (cols && MappingOf(*cols, "columns", diags)) {
      for (size_t j = 0; j < cols->keys.size(); ++j) {
        model::TableColumn c;
        c.name = cols->keys[j].scalar;
        if (!ReadString(cols->items[j], "column unit", &c.unit, diags)) continue;
        double scale;
        size_t off, len;
        if (!c.unit.empty() && c.unit != "1" &&
            !model::ParseUnit(c.unit, &scale, &c.dim, &off, &len)) {
          diags.Report(DiagCode::kUnknownUnit, SubLoc(cols->items[j], off, len),
                       "unknown unit " + Quote(c.unit.substr(off, len)));
          continue;
        }
        t.columns.push_back(std::move(c));
      }
    }
    const Node* rows = map.Required("rows", &key.loc);
    if (rows && MappingOf(*rows, "rows", diags)) {
      for (size_t j = 0; j < rows->keys.size(); ++j) {
        model::TableRow row;
        row.key = rows->keys[j].scalar;
        row.loc = rows->keys[j].loc;
        const Node& r = rows->items[j];
        if (!MappingOf(r, "row " + Quote(row.key), diags)) continue;
        for (size_t k = 0; k < r.keys.size(); ++k) {
          const std::string& col = r.keys[k].scalar;
          if (col == "source") {
            ReadString(r.items[k], "source", &row.source, diags);
            continue;
          }
          const model::TableColumn* c = t.FindColumn(col);
          if (!c) {
            std::vector<std::string> names;
            for (const auto& cc : t.columns) names.push_back(cc.name);
            names.push_back("source");
            std::string guess = ClosestMatch(col, names);
            diags.Report(DiagCode::kUnknownKey, r.keys[k].loc,
                         "unknown column " + Quote(col) + " in " + what +
                             (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
            continue;
          }
          double v;
          if (ReadQuantity(r.items[k], col + " of row " + Quote(row.key), c->dim, &v, diags))
            row.values[col] = v;
        }
        for (const auto& c : t.columns) {
          if (!row.values.count(c.name)) {
            diags.Report(DiagCode::kMissingField, row.loc,
                         "row " + Quote(row.key) + " of " + what + " has no " + Quote(c.name));
          }
        }
        if (row.source.empty()) {
          diags.Report(DiagCode::kMissingField, row.loc,
                       "row " + Quote(row.key) + " of " + what +
                           " has no 'source' (say where the numbers come from)");
        }
        t.rows.push_back(std::move(row));
      }
    }
    project.tables.push_back(std::move(t));
  }
}

void ReadSelection(const Node& node, model::Project& project, const LibraryContext& ctx,
                   DiagnosticEngine& diags) {
  if (!MappingOf(node, "selection", diags)) return;
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    model::TaskType type;
    if (!model::ParseTaskType(key.scalar, &type)) {
      std::string guess = ClosestMatch(key.scalar, model::TaskTypeNames());
      diags.Report(DiagCode::kInvalidValue, key.loc,
                   "unknown task type " + Quote(key.scalar) +
                       (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      continue;
    }
    if (const model::SelectionRule* existing = project.FindSelection(key.scalar)) {
      if (ctx.prelude) continue;  // the project's own rule for this task type wins
      Diagnostic& d =
          diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                       "the selection rule for " + Quote(key.scalar) + " tasks is defined twice");
      d.notes.push_back({existing->loc, "first defined here"});
      continue;
    }
    model::SelectionRule rule;
    rule.task_type = key.scalar;
    rule.loc = key.loc;
    const Node& list = node.items[i];
    if (!list.is_sequence()) {
      diags.Report(DiagCode::kWrongType, list.loc,
                   "a selection rule is a list of candidate skills");
      continue;
    }
    for (const Node& c : list.items) {
      MapReader cm(c, "candidate skill", kCandidateKeys, diags);
      if (!cm.ok()) continue;
      cm.ReportUnknownKeys();
      model::SkillCandidate cand;
      cand.loc = c.loc;
      const Node* s = cm.Required("skill");
      if (!s || !ReadString(*s, "skill", &cand.skill, diags)) continue;
      cand.loc = s->loc;
      if (const Node* w = cm.Get("when")) ReadValueExpr(*w, "when", &cand.when, diags);
      if (const Node* w = cm.Get("why")) ReadString(*w, "why", &cand.why, diags);
      if (const Node* p = cm.Get("params")) ReadArguments(*p, "params", &cand.params, diags);
      if (const Node* inf = cm.Get("infer")) {
        MapReader im(*inf, "infer", kInferKeys, diags);
        if (im.ok()) {
          im.ReportUnknownKeys();
          model::InferSpec spec;
          spec.loc = inf->loc;
          if (const Node* r = im.Required("rulebase"))
            ReadString(*r, "rulebase", &spec.rulebase, diags);
          if (const Node* in = im.Get("inputs")) ReadArguments(*in, "inputs", &spec.inputs, diags);
          if (const Node* out = im.Get("outputs")) {
            if (MappingOf(*out, "outputs", diags)) {
              for (size_t k = 0; k < out->keys.size(); ++k) {
                std::string sym;
                if (ReadString(out->items[k], "output", &sym, diags))
                  spec.outputs.emplace_back(out->keys[k].scalar, sym);
              }
            }
          }
          cand.infer = spec;
        }
      }
      rule.candidates.push_back(std::move(cand));
    }
    project.selection.push_back(std::move(rule));
  }
}

}  // namespace tcc::load
