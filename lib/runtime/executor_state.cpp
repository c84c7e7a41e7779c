// One state as an action block: entry, preconditions, the activity with its observers, the
// exit handler (always), postconditions; dialogs; teach-in with trial confirmation.
#include <algorithm>

#include "tcc/runtime/skills.h"
#include "tcc/support/strings.h"

#include "executor_impl.h"
#include "json_text.h"
#include "scope.h"

namespace tcc::runtime {

namespace {

using model::Value;

bool IsReserved(const std::string& o) { return o == kAborted || o == kPreempted; }

std::string ConfigJson(const std::map<std::string, Value>& config) {
  std::map<std::string, std::string> members;
  for (const auto& [k, v] : config) members[k] = ValueJson(v);
  return JsonObject(members);
}

}  // namespace

Outcome Executor::RunState(const State& s, const Fsm& fsm, const std::string& parent,
                           const Config* overrides) {
  (void)fsm;
  const std::string path = parent + "/" + s.name;
  if (++entries_ > options_.max_state_entries) {
    return AbortRun("more than " + std::to_string(options_.max_state_entries) + " state entries");
  }
  Outcome abort;
  if (!AskStep(s, path, &abort)) return abort;
  if (s.kind == State::Kind::kFinal) {
    Emit(Event(now(), "enter").Text("path", path).Text("kind", "final"));
    Outcome o;
    o.name = s.outcome;
    Emit(Event(now(), "exit").Text("path", path).Text("outcome", o.name));
    last_path_ = path;
    return o;
  }
  std::vector<const Param*> teach =
      options_.teach ? PendingTeach(s, overrides) : std::vector<const Param*>{};
  while (true) {
    for (const Param* p : teach) {
      if (!Teach(*p, path, &abort)) return abort;
    }
    Outcome o = RunBlockOnce(s, path, overrides);
    if (teach.empty() || o.abort_run || o.preempt_level >= 0) return o;
    std::string values;
    for (const Param* p : teach) {
      std::optional<Value> v = scope_.Param(p->name);
      values += (values.empty() ? "" : ", ") + p->name + " = " + (v ? v->ToString() : "?");
    }
    Question q;
    q.kind = Question::Kind::kTrial;
    q.path = path;
    q.text = "did " + s.name + " work with " + values + "? (it ended on " + o.name + ")";
    q.choices = {"yes", "no", "abort"};
    Answer a = Ask(q);
    if (!a.error.empty()) return AbortRun(a.error);
    Emit(Event(now(), "trial")
             .Text("path", path)
             .Text("answer", a.choice)
             .Text("by", a.by)
             .Text("outcome", o.name));
    if (a.choice == "abort") return AbortRun("aborted by the user at the trial of " + path);
    if (a.choice == "yes") {
      for (const Param* p : teach) {
        std::string key = task_->name + "/" + p->name;
        taught_keys_.insert(key);
        std::optional<Value> v = scope_.Param(p->name);
        auto it = std::find_if(taught_.begin(), taught_.end(), [&](const TaughtValue& t) {
          return t.task == task_->name && t.param == p->name;
        });
        TaughtValue tv{task_->name, p->name, p->unit, v.value_or(Value{})};
        if (it != taught_.end()) {
          *it = tv;
        } else {
          taught_.push_back(tv);
        }
      }
      return o;
    }
  }
}

Outcome Executor::RunBlockOnce(const State& s, const std::string& path, const Config* overrides) {
  const SkillInfo* info = s.kind == State::Kind::kSkill ? FindAtomicSkill(s.skill) : nullptr;
  Level level;
  level.path = path;
  level.state = &s;
  level.entered = now();
  level.entry_position = backend_.sensors().tcp.position;
  level.moves = info && info->moves;
  levels_.push_back(level);
  const size_t my_level = levels_.size() - 1;
  Event enter(now(), "enter");
  enter.Text("path", path).Text("kind", std::string(StateKindName(s.kind)));
  if (!s.skill.empty()) enter.Text("skill", s.skill);
  Emit(enter);
  ArmInjections(path);
  Outcome o;
  if (std::optional<Outcome> failed = CheckConditions(s.preconditions, nullptr, path)) {
    o = *failed;
  } else if (s.kind == State::Kind::kBlock) {
    o = RunFsm(*s.fsm, path);
  } else if (s.kind == State::Kind::kDialog) {
    o = RunDialog(s, path, s.dialog);
  } else {
    o = RunActivity(s, path, overrides);
  }
  // Preemption from an observer of this very block: the block ends on that observer's event.
  if (o.preempt_level == static_cast<int>(my_level)) {
    o.name = o.observer_event;
    o.preempt_level = -1;
  } else if (o.preempt_level >= 0) {
    o.name = kPreempted;
  }
  std::string exit_failed = ExitHandler(&s, path);
  DisarmInjections();
  levels_.pop_back();
  if (!exit_failed.empty()) {
    // A failed exit call leaves the cell in doubt: the state ends on aborted, however its
    // activity ended (an enclosing preemption stops here); an aborted run stays aborted.
    if (o.abort_run) {
      o.reason += "; then " + exit_failed;
    } else {
      o.name = kAborted;
      o.reason = exit_failed;
      o.preempt_level = -1;
      o.observer_event.clear();
    }
  } else if (!o.abort_run && o.preempt_level < 0 && !IsReserved(o.name)) {
    if (std::optional<Outcome> failed = CheckConditions(s.postconditions, &o, path)) o = *failed;
  }
  Event exit(now(), "exit");
  exit.Text("path", path).Text("outcome", o.name);
  if (!o.reason.empty()) exit.Text("reason", o.reason);
  Emit(exit);
  last_path_ = path;
  return o;
}

Outcome Executor::RunActivity(const State& s, const std::string& path, const Config* overrides) {
  std::map<std::string, Value> config;
  std::string error;
  if (!EvaluateConfig(s, overrides, &config, &error)) {
    Emit(Event(now(), "error").Text("path", path).Text("message", error));
    Outcome o;
    o.name = kAborted;
    o.reason = error;
    return o;
  }
  if (auto f = config.find("task_frame"); f != config.end())
    levels_.back().task_frame = f->second.pose;
  Event c(now(), "config");
  c.Text("path", path);
  c.json["config"] = ConfigJson(config);
  Emit(c);
  if (s.skill == "wait_user") return RunDialog(s, path, config["message"].str);
  Activity a;
  a.skill = s.skill;
  a.config = config;
  a.task = task_->name;
  a.part = task_->part;
  a.target = task_->target;
  a.path = path;
  a.hand = TaskHand();
  a.via = s.via;
  BeginResult begun = backend_.Begin(a);
  if (!begun.started()) {
    Emit(Event(now(), "error").Text("path", path).Text("message", begun.error));
    Outcome o;
    o.name = kAborted;
    o.reason = begun.error;
    return o;
  }
  Outcome o = RunCycles();
  if (s.skill == "screw_in") {
    // The goal check needs what the drive reached (executor_goals.cpp).
    record_.screwed = true;
    record_.tightened = record_.tightened || o.name == "tightened";
    record_.torque = backend_.sensors().torque.norm();
    auto t = config.find("torque");
    if (t != config.end()) record_.required = t->second.AsNumber().value_or(0);
  }
  if (s.skill == "recognize" && o.name == "found" && backend_.recognized()) {
    Value pose = Value::MakePose(*backend_.recognized());
    std::string target = config.count("result") ? config["result"].str : "result";
    scope_.SetResult(pose);
    std::string flow = task_->FindParam(target) ? scope_.SetParam(target, pose) : "";
    Event e(now(), "result");
    e.Text("path", path).Text("param", target);
    if (!flow.empty()) e.Text("flow", flow);
    e.json["value"] = ValueJson(pose);
    Emit(e);
  }
  return o;
}

Outcome Executor::RunDialog(const State& s, const std::string& path, const std::string& question) {
  Question q;
  q.kind = Question::Kind::kDialog;
  q.path = path;
  q.text = question;
  q.choices = s.kind == State::Kind::kDialog ? DialogChoices(s)
                                             : std::vector<std::string>{"continue", "abort"};
  q.default_choice = s.kind == State::Kind::kDialog ? DialogDefault(s) : "abort";
  Answer a = Ask(q);
  if (!a.error.empty()) return AbortRun(a.error);
  Emit(Event(now(), "dialog")
           .Text("path", path)
           .Text("question", question)
           .Text("answer", a.choice)
           .Text("by", a.by));
  Outcome o;
  o.name = a.choice;
  return o;
}

bool Executor::EvaluateConfig(const State& s, const Config* overrides,
                              std::map<std::string, Value>* out, std::string* error) {
  const SkillInfo* info = FindAtomicSkill(s.skill);
  Config merged = s.config;
  if (overrides) {
    for (const auto& [k, v] : *overrides) merged[k] = v;
  }
  for (const auto& [key, v] : merged) {
    std::string why;
    std::optional<Value> value = scope_.Eval(v, &why);
    if (!value) {
      *error = "configuration value '" + key + "': " + why;
      return false;
    }
    const ConfigKey* k = info ? info->FindKey(key) : nullptr;
    Value coerced;
    if (k && model::CoerceValue(*value, k->type, model::Dialect::kTcc, &coerced)) value = coerced;
    (*out)[key] = *value;
  }
  return true;
}

std::optional<Outcome> Executor::CheckConditions(const std::vector<Condition>& conditions,
                                                 const Outcome* after, const std::string& path) {
  for (const Condition& c : conditions) {
    if (after && !c.after.empty() &&
        std::find(c.after.begin(), c.after.end(), after->name) == c.after.end()) {
      continue;
    }
    std::string error;
    std::optional<Value> v = scope_.Eval(c.expr, &error);
    Outcome o;
    if (!v) {
      o.name = kAborted;
      o.reason = error;
    } else if (v->AsNumber().value_or(0) == 0) {
      o.name = c.outcome;
      o.reason = std::string(after ? "postcondition" : "precondition") + " '" + c.expr.expr_text +
                 "' is false";
    } else {
      continue;
    }
    Emit(Event(now(), "condition")
             .Text("path", path)
             .Text("expr", c.expr.expr_text)
             .Text("outcome", o.name)
             .Text("reason", o.reason));
    return o;
  }
  return std::nullopt;
}

std::vector<const Param*> Executor::PendingTeach(const State& s, const Config* overrides) const {
  std::vector<std::string> names;
  auto collect = [&](const Config& c) {
    for (const auto& [k, v] : c) {
      if (v.expr) model::CollectNames(*v.expr, &names);
    }
  };
  collect(s.config);
  if (overrides) collect(*overrides);
  std::vector<const Param*> out;
  for (const std::string& n : names) {
    const Param* p = task_->FindParam(n);
    if (!p || !p->teach || taught_keys_.count(task_->name + "/" + n)) continue;
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

bool Executor::Teach(const Param& p, const std::string& path, Outcome* abort) {
  Question q;
  q.kind = Question::Kind::kTeach;
  q.path = path;
  q.task = task_->name;
  q.param = p.name;
  q.type = p.type;
  q.unit = p.unit;
  q.current = scope_.Param(p.name);
  q.text = "teach " + p.name + " (" + p.type.ToString() + ") for " + path;
  q.choices = {"value"};
  while (true) {
    Answer a = Ask(q);
    if (!a.error.empty()) {
      *abort = AbortRun(a.error);
      return false;
    }
    std::string error;
    std::optional<Value> v;
    if (a.value.empty() && q.current) {
      v = q.current;
    } else {
      BValue b;
      b.type = p.type;
      b.expr_text = a.value;
      DiagnosticEngine scratch;
      Reader r(scratch, kBundleStyle);
      SymbolTable types;  // the answer may use the task's names and the run-time ones
      types = ScopeTypes(bundle_, task_);
      b.expr = CheckRuntimeExpr(a.value, SourceLoc{}, p.type, types, r);
      if (!b.expr) {
        std::vector<Diagnostic> d = scratch.Sorted();
        error = d.empty() ? "not a value" : d.front().message;
      } else {
        v = scope_.Eval(b, &error);
      }
    }
    if (!v) {
      Emit(Event(now(), "error")
               .Text("path", path)
               .Text("message", "teach " + p.name + ": " + error));
      if (a.by != "terminal") {
        *abort = AbortRun("teach " + p.name + ": " + error);
        return false;
      }
      continue;  // ask again on the terminal
    }
    std::string flow = scope_.SetParam(p.name, *v);
    Event e(now(), "teach");
    e.Text("path", path).Text("param", p.name).Text("by", a.by);
    e.json["value"] = ValueJson(*scope_.Param(p.name));
    if (!flow.empty()) e.Text("flow", flow);
    Emit(e);
    return true;
  }
}

}  // namespace tcc::runtime
