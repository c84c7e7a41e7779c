// Static checks of the action block around a skill state's activity (seed 004, spec/skills.md
// "Action blocks"): its exit handler's calls, its own monitors, its pre- and postconditions,
// a dialog's default answer, and states that call other skills (nested blocks), with the
// cycles such calls may form.
#include <algorithm>
#include <set>

#include "tcc/model/bundle.h"
#include "tcc/support/strings.h"

#include "check_internal.h"

namespace tcc::resolve {

namespace {

using model::Skill;
using model::SkillNode;
using model::Type;
using model::ValueKind;

bool IsReserved(std::string_view s) { return s == "aborted" || s == "preempted"; }

bool Contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

void AddUnique(std::vector<std::string>* v, const std::string& s) {
  if (!Contains(*v, s)) v->push_back(s);
}

// What a state monitor of each kind takes (spec/bundle.md "monitor"): required settings
// first, then the optional ones, each with the type its value must have.
struct MonitorSetting {
  const char* name;
  Type type;
  bool required;
};
struct MonitorKind {
  const char* name;
  std::vector<MonitorSetting> settings;
};

const std::vector<MonitorKind>& MonitorKinds() {
  const Type length{ValueKind::kScalar, model::dim::kLength, false};
  const Type axis{ValueKind::kVec3, {}, true};
  static const std::vector<MonitorKind> kKinds = {
      {"reached", {{"tolerance", length, false}}},
      {"force_above",
       {{"threshold", Type{ValueKind::kScalar, model::dim::kForce, false}, true},
        {"axis", axis, false}}},
      {"torque_above",
       {{"threshold", Type{ValueKind::kScalar, model::dim::kTorque, false}, true},
        {"axis", axis, false}}},
      {"depth_reached",
       {{"depth", length, true}, {"axis", axis, false}, {"tolerance", length, false}}},
      {"timeout", {{"seconds", Type{ValueKind::kScalar, model::dim::kTime, false}, true}}},
      {"collision", {}},
      {"gripper", {{"state", Type{ValueKind::kString, {}, false}, true}}},
      {"condition", {{"expr", Type{ValueKind::kBool, {}, false}, true}}}};
  return kKinds;
}

const MonitorKind* FindMonitorKind(std::string_view name) {
  for (const MonitorKind& k : MonitorKinds()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

}  // namespace

Scope BlockScope(const Skill& skill, const model::Project& project) {
  Scope scope = SkillScope(skill, project);
  for (const bundle::RuntimeName& n : bundle::RuntimeNames()) {
    if (!scope.Find(n.name))
      scope.Add(n.name, model::Symbol{n.type, std::nullopt, true, "run-time value"});
  }
  return scope;
}

const Skill* CalledSkill(const model::Project& project, std::string_view call) {
  if (project.FindAtomicSkill(call)) return nullptr;
  for (const model::ControllerProfile& p : project.profiles) {
    if (p.FindCommand(call)) return nullptr;
  }
  return project.FindSkill(call);
}

std::vector<std::string> FinalOutcomes(const Skill& skill) {
  std::vector<std::string> out;
  for (const SkillNode& n : skill.nodes) {
    if (n.kind == SkillNode::Kind::kFinal) AddUnique(&out, n.outcome);
  }
  return out;
}

std::vector<std::string> StateOutcomes(const model::Project& project, const SkillNode& n) {
  std::vector<std::string> out;
  if (n.kind != SkillNode::Kind::kCall) return out;
  if (const model::AtomicSkill* a = project.FindAtomicSkill(n.call)) {
    out = a->events;
  } else if (const Skill* callee = CalledSkill(project, n.call)) {
    out = FinalOutcomes(*callee);
  }
  for (const model::MonitorDecl& m : n.monitors) AddUnique(&out, m.event);
  for (const model::ConditionDecl& c : n.preconditions)
    AddUnique(&out, c.outcome.empty() ? "precondition_failed" : c.outcome);
  for (const model::ConditionDecl& c : n.postconditions)
    AddUnique(&out, c.outcome.empty() ? "postcondition_failed" : c.outcome);
  return out;
}

std::vector<std::string> DialogChoices(const model::Project& project, const Skill& skill,
                                       const SkillNode& n) {
  std::vector<std::string> out;
  const model::AtomicSkill* a = project.FindAtomicSkill(n.call);
  if (!a) return out;
  for (const std::string& e : a->events) {
    bool wired = e == "abort";
    for (const model::SkillTransition& t : skill.transitions) {
      // `next:` is the exit on the first event.
      wired |= t.from == n.name && (t.on == e || (t.on.empty() && e == a->events.front()));
    }
    if (wired) out.push_back(e);
  }
  if (!Contains(out, "abort")) out.push_back("abort");
  return out;
}

namespace {

class BlockChecker {
 public:
  BlockChecker(const Skill& skill, const SkillNode& n, const model::Project& project,
               DiagnosticEngine& diags)
      : skill_(skill),
        n_(n),
        project_(project),
        diags_(diags),
        scope_(BlockScope(skill, project)),
        dialect_(DialectOf(skill)),
        what_("state " + Quote(n.name) + " of skill " + Quote(skill.name)) {}

  bool Run() {
    for (const model::TransitionCall& c : n_.exit_calls) ExitCall(c);
    for (const model::MonitorDecl& m : n_.monitors) Monitor(m);
    for (const model::ConditionDecl& c : n_.preconditions) Condition(c, false);
    for (const model::ConditionDecl& c : n_.postconditions) Condition(c, true);
    Default();
    Unwired();
    return ok_;
  }

 private:
  // {call: retract, args: {distance: 20 mm}}: back along the tool's axis, away from the part.
  void Retract(const model::TransitionCall& c) {
    bool distance = false;
    const Type length{ValueKind::kScalar, model::dim::kLength, false};
    for (const model::Argument& arg : c.args) {
      if (arg.name != "distance") {
        diags_.Report(DiagCode::kExitCallInvalid, arg.loc,
                      "retract has no argument " + Quote(arg.name) + " (it takes distance)");
        ok_ = false;
        continue;
      }
      distance = true;
      if (!CheckIn(arg.value, scope_, dialect_, &length, "argument 'distance'", diags_)) {
        ok_ = false;
      }
    }
    if (!distance) {
      diags_.Report(DiagCode::kExitCallInvalid, c.loc,
                    "the exit handler's retract of " + what_ +
                        " needs args.distance (how far back along the tool's axis, e.g. 20 mm)");
      ok_ = false;
    }
  }

  void ExitCall(const model::TransitionCall& c) {
    const model::AtomicSkill* gripper = project_.FindAtomicSkill("gripper");
    if (c.call == "retract") return Retract(c);
    if (c.call != "gripper" || !gripper) {
      diags_.Report(DiagCode::kExitCallInvalid, c.loc,
                    "the exit handler of " + what_ + " calls " + Quote(c.call) +
                        "; an exit handler calls the gripper ({call: gripper, args: {action: "
                        "open}}) or retracts ({call: retract, args: {distance: 20 mm}}): it must "
                        "leave the cell safe whatever happened");
      ok_ = false;
      return;
    }
    bool action = false;
    for (const model::Argument& arg : c.args) {
      const model::ParamDecl* p = gripper->FindParam(arg.name);
      if (!p) {
        std::vector<std::string> names;
        for (const auto& q : gripper->params) names.push_back(q.name);
        std::string guess = ClosestMatch(arg.name, names);
        diags_.Report(DiagCode::kExitCallInvalid, arg.loc,
                      "the gripper has no argument " + Quote(arg.name) + " (it takes " +
                          Join(names, ", ") + ")" +
                          (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        ok_ = false;
        continue;
      }
      action |= arg.name == "action";
      if (!CheckIn(arg.value, scope_, dialect_, &p->type, "argument " + Quote(arg.name), diags_)) {
        ok_ = false;
        continue;
      }
      if (arg.name == "action" && !IsStringReference(arg.value, scope_) &&
          arg.value.text != "open" && arg.value.text != "close") {
        diags_.Report(DiagCode::kExitCallInvalid, arg.value.loc,
                      "the gripper's action is open or close, not " + Quote(arg.value.text));
        ok_ = false;
      }
    }
    if (!action) {
      diags_.Report(
          DiagCode::kExitCallInvalid, c.loc,
          "the exit handler's gripper call of " + what_ + " needs args.action (open or close)");
      ok_ = false;
    }
  }

  void Monitor(const model::MonitorDecl& m) {
    SourceLoc kind_at = m.kind_loc.valid() ? m.kind_loc : m.loc;
    const MonitorKind* kind = FindMonitorKind(m.kind);
    if (!kind) {
      std::vector<std::string> names;
      for (const MonitorKind& k : MonitorKinds()) names.push_back(k.name);
      std::string guess = ClosestMatch(m.kind, names);
      Diagnostic& d = diags_.Report(DiagCode::kMonitorInvalid, kind_at,
                                    "unknown monitor kind " + Quote(m.kind) + " in " + what_ +
                                        (guess.empty() ? "; the kinds are " + Join(names, ", ")
                                                       : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{kind_at, guess};
      ok_ = false;
      return;
    }
    SourceLoc event_at = m.event_loc.valid() ? m.event_loc : m.loc;
    if (IsReserved(m.event)) {
      diags_.Report(DiagCode::kReservedOutcome, event_at,
                    "monitor event " + Quote(m.event) + " of " + what_ +
                        " is a reserved outcome; name the event after what it observes");
      ok_ = false;
    } else if (!IsIdentifier(m.event)) {
      diags_.Report(DiagCode::kInvalidName, event_at,
                    "monitor event " + Quote(m.event) + " is not a valid outcome name");
      ok_ = false;
    }
    std::vector<std::string> takes;
    for (const MonitorSetting& s : kind->settings) takes.push_back(s.name);
    for (const model::Argument& a : m.args) {
      if (a.name == "description") continue;
      const MonitorSetting* setting = nullptr;
      for (const MonitorSetting& s : kind->settings) {
        if (a.name == s.name) setting = &s;
      }
      if (!setting) {
        std::string guess = ClosestMatch(a.name, takes);
        diags_.Report(DiagCode::kMonitorInvalid, a.loc,
                      "a " + Quote(m.kind) + " monitor has no setting " + Quote(a.name) +
                          (takes.empty()   ? " (it takes none)"
                           : guess.empty() ? " (it takes " + Join(takes, ", ") + ")"
                                           : "; did you mean " + Quote(guess) + "?"));
        ok_ = false;
        continue;
      }
      if (!CheckIn(a.value, scope_, dialect_, &setting->type, "monitor setting " + Quote(a.name),
                   diags_)) {
        ok_ = false;
      }
    }
    for (const MonitorSetting& s : kind->settings) {
      if (!s.required) continue;
      bool given = false;
      for (const model::Argument& a : m.args) given |= a.name == s.name;
      if (!given) {
        diags_.Report(DiagCode::kMonitorInvalid, m.loc,
                      "the " + Quote(m.kind) + " monitor " + Quote(m.event) + " of " + what_ +
                          " needs " + Quote(s.name));
        ok_ = false;
      }
    }
  }

  void Condition(const model::ConditionDecl& c, bool post) {
    const Type b{ValueKind::kBool, {}, false};
    const char* what = post ? "postcondition" : "precondition";
    if (!CheckIn(c.expr, scope_, dialect_, &b, what, diags_)) ok_ = false;
    if (IsReserved(c.outcome)) {
      diags_.Report(DiagCode::kReservedOutcome, c.outcome_loc,
                    std::string("the ") + what + " of " + what_ +
                        " ends it on the reserved outcome " + Quote(c.outcome) +
                        "; name the outcome after what failed");
      ok_ = false;
    } else if (!c.outcome.empty() && !IsIdentifier(c.outcome)) {
      diags_.Report(DiagCode::kInvalidName, c.outcome_loc,
                    Quote(c.outcome) + " is not a valid outcome name");
      ok_ = false;
    }
    if (!post && !c.after.empty()) {
      diags_.Report(DiagCode::kInvalidValue, c.after_locs.front(),
                    "'after' belongs to a postcondition (checked after these outcomes); a "
                    "precondition is checked on entry");
      ok_ = false;
      return;
    }
    std::vector<std::string> outcomes = StateOutcomes(project_, n_);
    for (size_t i = 0; i < c.after.size(); ++i) {
      if (Contains(outcomes, c.after[i]) && !IsReserved(c.after[i])) continue;
      std::string guess = ClosestMatch(c.after[i], outcomes);
      diags_.Report(DiagCode::kUnknownEvent, c.after_locs[i],
                    "the postcondition of " + what_ + " is checked after " + Quote(c.after[i]) +
                        ", which the state never ends on; its outcomes are " +
                        Join(outcomes, ", ") +
                        (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
      ok_ = false;
    }
  }

  void Default() {
    if (n_.dialog_default.empty() && !n_.dialog_default_loc.valid()) return;
    if (n_.kind != SkillNode::Kind::kCall || n_.call != "wait_user") {
      diags_.Report(DiagCode::kDialogDefaultInvalid, n_.dialog_default_loc,
                    "'default' is the answer tcc-run --auto gives a dialog, but " + what_ +
                        " is not a dialog (a call of wait_user)");
      ok_ = false;
      return;
    }
    std::vector<std::string> choices = DialogChoices(project_, skill_, n_);
    if (Contains(choices, n_.dialog_default)) return;
    std::string guess = ClosestMatch(n_.dialog_default, choices);
    Diagnostic& d =
        diags_.Report(DiagCode::kDialogDefaultInvalid, n_.dialog_default_loc,
                      "the default answer " + Quote(n_.dialog_default) + " of dialog " +
                          Quote(n_.name) + " is not one of its choices " + Join(choices, ", ") +
                          (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)") +
                          "; a choice is an answer the state has an exit for, and abort");
    if (!guess.empty()) d.fix = FixHint{n_.dialog_default_loc, guess};
    ok_ = false;
  }

  // An outcome of the block's own (a monitor's event, a condition's) that no exit takes ends
  // the whole skill on it: allowed, but said.
  void Unwired() {
    auto wired = [&](const std::string& o) {
      for (const model::SkillTransition& t : skill_.transitions) {
        if (t.from == n_.name && t.on == o) return true;
      }
      return false;
    };
    std::set<std::string> told;
    auto check = [&](const std::string& o, SourceLoc at, const std::string& by) {
      if (o.empty() || IsReserved(o) || wired(o) || !told.insert(o).second) return;
      diags_.Report(DiagCode::kOutcomeUnwired, at,
                    by + " ends " + what_ + " on " + Quote(o) +
                        ", which no exit takes: the skill then ends on " + Quote(o) +
                        " (wire it in 'exits:')");
    };
    for (const model::MonitorDecl& m : n_.monitors)
      check(m.event, m.event_loc.valid() ? m.event_loc : m.loc, "monitor " + Quote(m.event));
    for (const model::ConditionDecl& c : n_.preconditions) {
      check(c.outcome.empty() ? "precondition_failed" : c.outcome,
            c.outcome_loc.valid() ? c.outcome_loc : c.loc, "a precondition");
    }
    for (const model::ConditionDecl& c : n_.postconditions) {
      check(c.outcome.empty() ? "postcondition_failed" : c.outcome,
            c.outcome_loc.valid() ? c.outcome_loc : c.loc, "a postcondition");
    }
  }

  const Skill& skill_;
  const SkillNode& n_;
  const model::Project& project_;
  DiagnosticEngine& diags_;
  Scope scope_;
  model::Dialect dialect_;
  std::string what_;
  bool ok_ = true;
};

// The skills \p from calls, directly or through others, back to \p target: the chain, or
// empty.
bool FindCycle(const model::Project& project, const Skill& from, const std::string& target,
               std::vector<std::string>* chain, std::set<std::string>* seen) {
  for (const SkillNode& n : from.nodes) {
    if (n.kind != SkillNode::Kind::kCall) continue;
    const Skill* callee = CalledSkill(project, n.call);
    if (!callee) continue;
    chain->push_back(callee->name);
    if (callee->name == target) return true;
    if (seen->insert(callee->name).second && FindCycle(project, *callee, target, chain, seen))
      return true;
    chain->pop_back();
  }
  return false;
}

}  // namespace

bool CheckActionBlock(const Skill& skill, const SkillNode& n, const model::Project& project,
                      DiagnosticEngine& diags) {
  return BlockChecker(skill, n, project, diags).Run();
}

bool CheckSkillCall(const Skill& skill, const SkillNode& n, const Skill& callee,
                    const model::Project& project, DiagnosticEngine& diags) {
  bool ok = true;
  Scope scope = SkillScope(skill, project);
  model::Dialect dialect = DialectOf(skill);
  std::vector<std::string> names;
  for (const auto& p : callee.params) names.push_back(p.name);
  for (const model::Argument& arg : n.args) {
    const model::ParamDecl* p = callee.FindParam(arg.name);
    if (!p) {
      ReportNoSuchParam(arg, "skill " + Quote(callee.name), names, diags);
      ok = false;
      continue;
    }
    if (p->set == model::ParamSet::kInternal) {
      Diagnostic& d =
          diags.Report(DiagCode::kInternalOverride, arg.loc,
                       Quote(p->name) + " is an internal parameter of skill " + Quote(callee.name) +
                           "; only the skill's author may change it");
      d.notes.push_back({p->loc, "declared internal here"});
      ok = false;
      continue;
    }
    if (p->output) {
      // The called skill writes it: it must name a parameter of this skill to write into.
      const model::ParamDecl* into =
          IsIdentifier(arg.value.text) ? skill.FindParam(arg.value.text) : nullptr;
      if (!into || into->type.kind != p->type.kind) {
        diags.Report(DiagCode::kCommandArgMismatch, arg.value.loc,
                     Quote(p->name) + " of skill " + Quote(callee.name) +
                         " is an output: it must name a " + p->type.ToString() +
                         " parameter of skill " + Quote(skill.name) + " to write");
        ok = false;
      }
      continue;
    }
    ok &= CheckIn(arg.value, scope, dialect, &p->type,
                  "argument " + Quote(arg.name) + " of skill " + Quote(callee.name),
                  diags) != nullptr;
  }
  for (const model::ParamDecl& p : callee.params) {
    if (p.set != model::ParamSet::kPrimary || p.default_value || p.derive || p.output) continue;
    bool given = false;
    for (const auto& arg : n.args) given |= arg.name == p.name;
    if (given) continue;
    Diagnostic& d = diags.Report(
        DiagCode::kCommandArgMismatch, n.call_loc,
        "state " + Quote(n.name) + " calls skill " + Quote(callee.name) +
            " without its primary parameter " + Quote(p.name) +
            (p.teach ? " (a called skill's parameters are not taught: bind it to a parameter of " +
                           Quote(skill.name) + " marked teach)"
                     : ""));
    d.notes.push_back({p.loc, "declared here"});
    ok = false;
  }
  return ok;
}

bool CheckSkillCallCycles(const model::Project& project, DiagnosticEngine& diags) {
  bool ok = true;
  for (const Skill& skill : project.skills) {
    for (const SkillNode& n : skill.nodes) {
      if (n.kind != SkillNode::Kind::kCall) continue;
      const Skill* callee = CalledSkill(project, n.call);
      if (!callee) continue;
      std::vector<std::string> chain = {callee->name};
      std::set<std::string> seen = {callee->name};
      if (callee->name != skill.name && !FindCycle(project, *callee, skill.name, &chain, &seen)) {
        continue;
      }
      // Reported once, at the cycle's first skill by name.
      bool first = true;
      for (const std::string& c : chain) first &= skill.name <= c;
      if (!first) continue;
      diags.Report(DiagCode::kSkillCallCycle, n.call_loc,
                   "skill " + Quote(skill.name) + " calls itself (" + skill.name + " -> " +
                       Join(chain, " -> ") +
                       "): a state that calls a skill nests its state machine, which cannot "
                       "contain itself");
      ok = false;
    }
  }
  return ok;
}

}  // namespace tcc::resolve
