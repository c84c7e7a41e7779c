// The executor: the workflow, tasks, FSMs and action blocks (seed 004), transitions with their
// calls and configuration, pre- and postconditions, dialogs and teach-in.
#include "tcc/runtime/executor.h"

#include <algorithm>

#include "tcc/runtime/skills.h"
#include "tcc/support/strings.h"

#include "executor_impl.h"
#include "goals.h"
#include "json_text.h"

namespace tcc::runtime {

namespace {

using model::Value;

constexpr double kMaxExitCall = 60;     // s: an exit handler's call that runs longer fails
constexpr double kRetractSpeed = 0.05;  // m/s: an exit handler's retract

}  // namespace

Executor::Executor(const Bundle& bundle, const RunOptions& options, Backend& backend, Operator& op,
                   EventSink& sink)
    : bundle_(bundle),
      options_(options),
      backend_(backend),
      op_(op),
      sink_(sink),
      scope_(bundle, backend, flow_) {
  injection_used_.assign(options.injections.size(), false);
  step_mode_ = options.step;
  for (const Param& f : bundle.flow) {
    if (f.value && f.value->constant) flow_[f.name] = *f.value->constant;
  }
}

Outcome Executor::AbortRun(const std::string& reason) {
  Outcome o;
  o.name = kAborted;
  o.abort_run = true;
  o.reason = reason;
  return o;
}

RunResult Executor::Run() {
  RunResult result;
  Event start(now(), "run");
  start.Text("bundle", bundle_.name)
      .Text("backend", backend_.name())
      .Text("source_hash", bundle_.source_hash);
  start.Number("rate", 1.0 / backend_.dt());
  Emit(start);
  if (backend_.runs_programs()) {
    ProgramResult p = backend_.RunProgram();
    Emit(Event(now(), "program")
             .Flag("ok", p.ok)
             .Text("message", p.message)
             .Number("bytes", static_cast<double>(p.bytes_sent)));
    result.success = p.ok;
    result.outcome = p.ok ? "success" : kAborted;
    result.reason = p.ok ? "" : p.message;
    EmitEnd(result);
    return result;
  }
  const Workflow& w = bundle_.workflow;
  const WorkflowNode* node = w.FindNode(w.initial);
  std::string outcome = "success";
  size_t steps = 0;
  while (node) {
    if (++steps > options_.max_state_entries) {
      outcome = kAborted;
      result.reason = "the workflow did not end after " + std::to_string(steps - 1) + " nodes";
      break;
    }
    result.final_node = node->name;
    Emit(Event(now(), "node")
             .Text("node", node->name)
             .Text("kind", node->task.empty() ? "" : "task"));
    std::string next;
    if (node->kind == WorkflowNode::Kind::kTask) {
      Outcome o = RunTask(*bundle_.FindTask(node->task));
      last_outcome_ = o.name;
      scope_.set_last_outcome(o.name);
      if (o.abort_run) {
        outcome = kAborted;
        result.reason = o.reason;
        break;
      }
      if (o.name == "success") {
        next = node->next;
      } else if (auto it = node->on.find(o.name); it != node->on.end()) {
        next = it->second;
      } else {
        outcome = o.name;
        result.reason = o.reason.empty() ? "task " + node->task + " ended on " + o.name : o.reason;
        break;
      }
    } else if (node->kind == WorkflowNode::Kind::kDecision) {
      scope_.SetTask(nullptr);
      std::string error;
      std::optional<Value> v = scope_.Eval(node->condition, &error);
      if (!v) {
        Emit(Event(now(), "error").Text("node", node->name).Text("message", error));
        outcome = kAborted;
        result.reason = error;
        break;
      }
      bool yes = v->AsNumber().value_or(0) != 0;
      Emit(Event(now(), "decision").Text("node", node->name).Flag("value", yes));
      next = yes ? node->then : node->otherwise;
    } else if (node->kind == WorkflowNode::Kind::kFinal) {
      outcome = node->outcome.empty() ? "success" : node->outcome;
      break;
    } else {
      next = node->next;
    }
    if (next.empty()) break;
    node = w.FindNode(next);
  }
  if (outcome == "success") {
    if (std::optional<std::string> why = CheckAssembly()) {
      outcome = "not_assembled";
      result.reason = *why;
    }
  }
  result.outcome = outcome;
  result.success = outcome == "success";
  result.final_path = last_path_;
  result.taught = taught_;
  for (size_t i = 0; i < options_.injections.size(); ++i) {
    if (!injection_used_[i]) {
      result.warnings.push_back("--inject " + options_.injections[i].text +
                                " never fired: no state " + Quote(options_.injections[i].state) +
                                " was entered");
    }
  }
  EmitEnd(result);
  return result;
}

void Executor::EmitEnd(const RunResult& r) {
  const Sensors& s = backend_.sensors();
  Event e(now(), "end");
  e.Text("outcome", r.outcome).Text("node", r.final_node).Text("path", r.final_path);
  if (!r.reason.empty()) e.Text("reason", r.reason);
  std::map<std::string, std::string> robot;
  robot["moving"] = s.moving ? "true" : "false";
  robot["force_mode"] = s.force_mode ? "true" : "false";
  robot["gripper"] = JsonQuote(s.gripper);
  robot["holding"] = JsonQuote(s.holding);
  robot["tool"] = JsonQuote(s.tool);
  robot["tcp"] = JsonNumbers(PoseNumbers(s.tcp));
  e.json["robot"] = JsonObject(robot);
  // Where every part ended, and how far that is from its assembled pose: what a run that
  // reports success must be judged by.
  std::map<std::string, std::string> parts, poses, angles;
  std::vector<std::string> waiting;
  for (const Part& p : bundle_.parts) {
    std::optional<model::Pose> now_pose = backend_.PartPose(p.name);
    if (!now_pose) continue;
    PartError err = MeasurePart(p, *now_pose);
    parts[p.name] = JsonNumber(err.position);
    angles[p.name] = JsonNumber(err.angle * 180 / std::numbers::pi);
    if (backend_.PartWaiting(p.name)) waiting.push_back(p.name);
    poses[p.name] = JsonNumbers(PoseNumbers(*now_pose));
  }
  e.json["assembly_error"] = JsonObject(parts);
  e.json["assembly_angle_error"] = JsonObject(angles);
  if (!waiting.empty()) e.json["in_feeder"] = JsonStrings(waiting);
  e.json["part_poses"] = JsonObject(poses);
  Emit(e);
}

Outcome Executor::RunTask(const Task& task) {
  task_ = &task;
  scope_.SetTask(&task);
  Emit(Event(now(), "task")
           .Text("task", task.name)
           .Text("skill", task.skill)
           .Text("type", task.type));
  for (const Param& p : task.params) {
    Event e(now(), "param");
    e.Text("task", task.name).Text("name", p.name).Text("source", p.source).Text("unit", p.unit);
    if (!p.set.empty()) e.Text("set", p.set);
    std::string error;
    std::optional<Value> v =
        p.teach && options_.teach && !p.value ? std::nullopt : scope_.Param(p.name, &error);
    if (v) {
      e.json["value"] = ValueJson(*v);
    } else if (p.value && p.value->is_expr()) {
      e.Text("expr", p.value->expr_text);
    }
    if (p.teach) e.Flag("teach", true);
    if (!p.binding.empty()) e.Text("binding", p.binding);
    Emit(e);
  }
  Level level;
  level.path = task.name;
  level.entered = now();
  level.entry_position = backend_.sensors().tcp.position;
  levels_.push_back(level);
  record_ = TaskRecord{};
  Outcome o = RunFsm(task.fsm, task.name);
  ExitHandler(nullptr, task.name);
  levels_.pop_back();
  if (o.name == "success" && !o.abort_run) {
    if (std::optional<Outcome> failed = CheckTaskGoal(task)) o = *failed;
  }
  Event end(now(), "task_end");
  end.Text("task", task.name).Text("outcome", o.name);
  if (!o.reason.empty()) end.Text("reason", o.reason);
  Emit(end);
  return o;
}

Outcome Executor::RunFsm(const Fsm& fsm, const std::string& parent) {
  const State* state = fsm.FindState(fsm.initial);
  const Config* overrides = nullptr;
  std::string why;  // why the last state that gave a reason ended as it did
  while (state) {
    Outcome o = RunState(*state, fsm, parent, overrides);
    overrides = nullptr;
    if (o.abort_run) return o;
    if (o.preempt_level >= 0) {
      // An enclosing block is preempting: a wired `preempted` runs its handler state (with the
      // enclosing observers off), then this FSM is left.
      if (const Transition* t = fsm.FindTransition(state->name, kPreempted)) {
        Emit(Event(now(), "transition")
                 .Text("from", parent + "/" + state->name)
                 .Text("on", kPreempted)
                 .Text("to", t->to));
        std::vector<bool> saved;
        for (Level& l : levels_) {
          saved.push_back(l.suspended);
          l.suspended = true;
        }
        Outcome failed;
        for (const Call& c : t->calls) RunCall(c, parent + "/" + state->name);
        if (const State* handler = fsm.FindState(t->to)) {
          Outcome h = RunState(*handler, fsm, parent, &t->configure);
          if (h.abort_run) return h;
        }
        for (size_t i = 0; i < saved.size() && i < levels_.size(); ++i)
          levels_[i].suspended = saved[i];
      }
      return o;
    }
    if (state->kind == State::Kind::kFinal) {
      // A failure says where it came from: "leg1/above_place ended on collision: collision
      // with 'leg2'".
      if (o.reason.empty() && o.name != "success") o.reason = why;
      return o;
    }
    if (!o.reason.empty())
      why = parent + "/" + state->name + " ended on " + o.name + ": " + o.reason;
    const Transition* t = fsm.FindTransition(state->name, o.name);
    if (!t) return o;
    Outcome failed;
    if (!FollowTransition(fsm, *t, parent, &failed)) {
      if (failed.preempt_level >= 0) return failed;  // an enclosing block's observer fired
      // A failed call ends the source state on `aborted`, which may itself be wired.
      const Transition* on_abort = fsm.FindTransition(state->name, kAborted);
      if (!on_abort || on_abort == t) return failed;
      t = on_abort;
      if (!FollowTransition(fsm, *t, parent, &failed)) return failed;
    }
    overrides = &t->configure;
    state = fsm.FindState(t->to);
  }
  return AbortRun("no state to run");  // unreachable after validation
}

bool Executor::FollowTransition(const Fsm& fsm, const Transition& t, const std::string& parent,
                                Outcome* failed) {
  (void)fsm;
  Emit(Event(now(), "transition")
           .Text("from", parent + "/" + t.from)
           .Text("on", t.on)
           .Text("to", t.to));
  for (const Call& c : t.calls) {
    std::string result =
        RunCall(c, parent + "/" + t.from, /*exit_handler=*/false, /*observed=*/true);
    if (result == "interrupted" && pending_abort_) {
      *failed = *pending_abort_;
      return false;
    }
    if (result == "preempted" && call_preempt_) {
      *failed = *call_preempt_;
      call_preempt_.reset();
      return false;
    }
    if (result != "done") {
      failed->name = kAborted;
      failed->reason =
          c.call + " call failed (" + result + ") in the transition " + t.from + " -> " + t.to;
      Emit(Event(now(), "error")
               .Text("path", parent + "/" + t.from)
               .Text("message", failed->reason));
      return false;
    }
  }
  return true;
}

long Executor::TaskHand() {
  if (!task_ || !task_->FindParam("hand")) return 0;
  std::optional<Value> v = scope_.Param("hand");
  if (!v) return 0;
  return v->type.kind == model::ValueKind::kInt ? v->i
                                                : static_cast<long>(v->AsNumber().value_or(0));
}

std::string Executor::RunCall(const Call& call, const std::string& path, bool exit_handler,
                              bool observed) {
  Activity a;
  a.path = path;
  a.task = task_ ? task_->name : "";
  a.part = task_ ? task_->part : "";
  a.target = task_ ? task_->target : "";
  a.hand = TaskHand();
  if (call.call == "gripper") {
    a.skill = "gripper";
  } else if (call.call == "retract") {
    a.skill = "move_cartesian";  // back along the tool's z, away from the part
  } else {
    a.skill = "tool_change";
  }
  for (const auto& [k, v] : call.args) {
    a.config[k] = v.is_number ? Value::Scalar(v.number) : Value::String(v.text);
  }
  if (call.call == "retract") {
    const double distance = a.config["distance"].AsNumber().value_or(0);
    const model::Pose& tcp = backend_.sensors().tcp;
    a.config["goal"] = Value::MakePose(
        model::Pose{tcp.position - tcp.rotation * model::Vec3(0, 0, distance), tcp.rotation});
    a.config["speed"] = Value::Scalar(kRetractSpeed);
  }
  std::map<std::string, std::string> args;
  for (const auto& [k, v] : a.config) args[k] = ValueJson(v);
  BeginResult begun = backend_.Begin(a);
  // The call event's `result`: the outcome, "error: <why>" when it did not start, or "interrupted".
  std::string result = begun.started() ? "" : "error: " + begun.error;
  // An exit handler's call is bounded by its own duration, and by this guard.
  const size_t max_cycles = static_cast<size_t>(kMaxExitCall / backend_.dt());
  for (size_t cycles = 0; begun.started(); ++cycles) {
    if (exit_handler) {
      if (cycles >= max_cycles) {
        result = "error: it did not end within " + FormatDouble(kMaxExitCall) + " s";
        break;
      }
      ++cycle_;
      Pace();
    } else if (Outcome abort; !Tick(&abort)) {
      pending_abort_ = abort;
      result = "interrupted";
      break;
    }
    StepResult step = backend_.Step();
    Sample();
    if (std::optional<Outcome> o = observed ? ObserveCall(path) : std::nullopt) {
      if (o->preempt_level >= 0) call_preempt_ = o;
      result = o->preempt_level >= 0 ? "preempted" : o->name + ": " + o->reason;
      break;
    }
    if (!step.running()) {
      result = step.outcome;
      break;
    }
  }
  if (call.call == "retract" && result == "reached") result = "done";  // it got there
  backend_.BeginStop();
  Event e(now(), "call");
  e.Text("call", call.call).Text("path", path).Text("result", result);
  if (exit_handler) e.Flag("exit_handler", true);
  e.json["args"] = JsonObject(args);
  Emit(e);
  return result;
}

}  // namespace tcc::runtime
