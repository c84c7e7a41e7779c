// The control-cycle loop: the activity and its observers run in parallel on one clock; the
// outermost observer that fires wins; implicit safety observers (collision, force limit,
// sensor watchdog); fault injection; pause and single-step; exit handlers; sampling.
#include <cmath>
#include <csignal>

#include "tcc/runtime/skills.h"
#include "tcc/support/strings.h"

#include "executor_impl.h"
#include "json_text.h"

namespace tcc::runtime {

namespace {

constexpr double kWatchdog = 0.005;  // s without force/torque data before a moving state aborts

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGHUP) return "SIGHUP";
  return "signal " + std::to_string(signal);
}

std::string CallText(const Call& call) {
  std::string text = call.call;
  for (const auto& [k, v] : call.args) text += " " + k + "=" + v.text;
  return text;
}

}  // namespace

std::string Executor::InterruptReason() const {
  int signal = options_.interrupt ? options_.interrupt->load(std::memory_order_relaxed) : 0;
  return signal == 0 ? "" : "interrupted by " + SignalName(signal);
}

void Executor::Pace() {
  if (options_.pace && options_.pace_every > 0 &&
      cycle_ % static_cast<size_t>(options_.pace_every) == 0) {
    options_.pace(now());
  }
}

const std::string& Executor::innermost_path() const {
  static const std::string kNone;
  return levels_.empty() ? kNone : levels_.back().path;
}

Answer Executor::Ask(Question q) {
  q.time = now();
  // An interrupt ends the run at a question too (the terminal's read is cut short by it).
  Answer a;
  if (InterruptReason().empty()) a = op_.Ask(q);
  if (std::string why = InterruptReason(); !why.empty()) {
    a.error = why;
    return a;
  }
  if (a.error.empty() && q.kind != Question::Kind::kTeach &&
      std::find(q.choices.begin(), q.choices.end(), a.choice) == q.choices.end()) {
    a.error = "answer " + Quote(a.choice) + " is not one of " + Join(q.choices, ", ");
  }
  return a;
}

bool Executor::Tick(Outcome* abort) {
  if (pending_abort_) {
    *abort = *pending_abort_;
    return false;
  }
  if (std::string why = InterruptReason(); !why.empty()) {
    *abort = AbortRun(why);
    pending_abort_ = *abort;
    return false;
  }
  if (now() > options_.max_time) {
    *abort = AbortRun("the run-time limit of " + FormatDouble(options_.max_time) +
                      " s (--max-time) was reached");
    pending_abort_ = *abort;
    return false;
  }
  ++cycle_;
  Pace();
  if (cycle_ % 10 == 0 && op_.PauseRequested(now(), innermost_path())) {
    if (!HandlePause(innermost_path(), abort)) {
      pending_abort_ = *abort;
      return false;
    }
  }
  return true;
}

bool Executor::HandlePause(const std::string& path, Outcome* abort) {
  Emit(Event(now(), "pause").Text("path", path));
  Question q;
  q.kind = Question::Kind::kPause;
  q.path = path;
  q.text = "paused at " + FormatFixed(now(), 3) + " s in " + path;
  q.choices = {"resume", "step", "abort"};
  Answer a = Ask(q);
  if (!a.error.empty()) {
    *abort = AbortRun(a.error);
    return false;
  }
  Emit(Event(now(), "resume").Text("path", path).Text("answer", a.choice).Text("by", a.by));
  if (a.choice == "abort") {
    *abort = AbortRun("aborted by the user while paused in " + path);
    return false;
  }
  step_mode_ = a.choice == "step";
  return true;
}

bool Executor::AskStep(const State& s, const std::string& path, Outcome* abort) {
  if (op_.PauseRequested(now(), path) && !HandlePause(path, abort)) return false;
  if (!step_mode_) return true;
  Question q;
  q.kind = Question::Kind::kStep;
  q.path = path;
  q.text = "next: " + path + (s.skill.empty() ? "" : " (" + s.skill + ")");
  q.choices = {"step", "continue", "abort"};
  Answer a = Ask(q);
  if (!a.error.empty()) {
    *abort = AbortRun(a.error);
    return false;
  }
  Emit(Event(now(), "step").Text("path", path).Text("answer", a.choice).Text("by", a.by));
  if (a.choice == "abort") {
    *abort = AbortRun("aborted by the user before " + path);
    return false;
  }
  if (a.choice == "continue") step_mode_ = false;
  return true;
}

void Executor::Sample(bool always) {
  if (!always && cycle_ % static_cast<size_t>(options_.sample_every) != 0) return;
  if (always && cycle_ % static_cast<size_t>(options_.sample_every) == 0) return;  // just sampled
  const Sensors& s = backend_.sensors();
  Event e(now(), "sample");
  e.vector["pose"] = PoseNumbers(s.tcp);
  if (s.wrench_valid) {
    e.vector["wrench"] = {s.force.x(),  s.force.y(),  s.force.z(),
                          s.torque.x(), s.torque.y(), s.torque.z()};
  } else {
    e.vector["wrench"] = {};
  }
  Emit(e);
}

void Executor::StepOnce() {
  ++cycle_;
  Pace();
  backend_.Step();
  Sample();
}

Outcome Executor::RunCycles() {
  dropout_since_ = -1;
  while (true) {
    Outcome abort;
    if (!Tick(&abort)) return abort;
    if (std::optional<Outcome> o = FireInjections()) return *o;
    StepResult step = backend_.Step();
    Sample();
    if (std::optional<Outcome> o = Observe()) {
      Sample(true);  // the wrench that made the observer fire
      return *o;
    }
    if (!step.running()) {
      Sample(true);
      Emit(Event(now(), "observer")
               .Text("path", innermost_path())
               .Text("kind", "activity")
               .Text("event", step.outcome));
      Outcome o;
      o.name = step.outcome;
      return o;
    }
  }
}

bool Executor::MonitorFires(const Monitor& m, const Level& level) {
  const Sensors& s = backend_.sensors();
  auto along = [&](const model::Vec3& v) {
    if (!m.axis) return v.norm();
    return std::abs(v.dot(level.task_frame.rotation * *m.axis));
  };
  switch (m.kind) {
    case Monitor::Kind::kReached:
      return s.goal_distance >= 0 && s.goal_distance <= m.Tolerance() && !s.moving;
    case Monitor::Kind::kForceAbove:
      return s.wrench_valid && along(s.force) >= std::abs(m.threshold);
    case Monitor::Kind::kTorqueAbove:
      return s.wrench_valid && along(s.torque) >= std::abs(m.threshold);
    case Monitor::Kind::kDepthReached: {
      model::Vec3 d = s.tcp.position - level.entry_position;
      double travelled = m.axis ? d.dot(level.task_frame.rotation * *m.axis) : d.norm();
      return travelled >= m.depth - m.Tolerance();
    }
    case Monitor::Kind::kTimeout:
      return now() - level.entered >= m.seconds - 1e-9;
    case Monitor::Kind::kCollision:
      return s.collision;
    case Monitor::Kind::kGripper:
      return s.gripper == m.gripper_state;
    case Monitor::Kind::kCondition: {
      std::string error;
      std::optional<model::Value> v = scope_.Eval(m.condition, &error);
      return v && v->AsNumber().value_or(0) != 0;
    }
  }
  return false;
}

std::optional<Outcome> Executor::Observe() {
  const size_t inner = levels_.size() - 1;
  for (size_t i = 0; i < levels_.size(); ++i) {
    const Level& level = levels_[i];
    if (level.suspended || !level.state) continue;
    for (size_t k = 0; k < level.state->monitors.size(); ++k) {
      const Monitor& m = level.state->monitors[k];
      if (!MonitorFires(m, level)) continue;
      Event e(now(), "observer");
      e.Text("path", level.path)
          .Text("kind", std::string(MonitorKindName(m.kind)))
          .Text("event", m.event);
      e.Number("monitor", static_cast<double>(k));
      Outcome o;
      o.name = m.event;
      if (m.kind == Monitor::Kind::kCollision) {
        // What was hit: the part, or what the simulator knows of it.
        const std::string& with = backend_.sensors().collision_with;
        o.reason = "collision with " + (with.empty() ? std::string("the environment") : with);
        e.Text("reason", o.reason);
      }
      Emit(e);
      if (i != inner) {
        o.name = kPreempted;
        o.preempt_level = static_cast<int>(i);
        o.observer_event = m.event;
        Emit(Event(now(), "preempt").Text("path", levels_[inner].path).Text("by", level.path));
      }
      return o;
    }
  }
  const Level& level = levels_[inner];
  if (!level.moves || level.suspended) return std::nullopt;
  const Sensors& s = backend_.sensors();
  auto implicit = [&](const std::string& event, const std::string& reason) {
    Emit(Event(now(), "observer")
             .Text("path", level.path)
             .Text("kind", "safety")
             .Text("event", event)
             .Text("reason", reason));
    Outcome o;
    o.name = event;
    o.reason = reason;
    return o;
  };
  if (s.collision) {
    return implicit("collision", "collision with " + (s.collision_with.empty() ? "the environment"
                                                                               : s.collision_with));
  }
  if (s.wrench_valid && s.force.norm() > bundle_.robot.max_force) {
    return implicit("force_exceeded", "force " + FormatSignificant(s.force.norm(), 4) +
                                          " N above the robot's max_force " +
                                          FormatDouble(bundle_.robot.max_force) + " N");
  }
  if (!s.wrench_valid) {
    if (dropout_since_ < 0) dropout_since_ = now();
    if (now() - dropout_since_ >= kWatchdog - 1e-9) {
      return implicit(kAborted, "no force/torque data for " + FormatDouble(kWatchdog * 1000) +
                                    " ms (sensor dropout)");
    }
  } else {
    dropout_since_ = -1;
  }
  return std::nullopt;
}

void Executor::ArmInjections(const std::string& path) {
  for (size_t i = 0; i < options_.injections.size(); ++i) {
    const Injection& inj = options_.injections[i];
    if (injection_used_[i] || !PathMatches(path, inj.state)) continue;
    injection_used_[i] = true;
    ArmedInjection a{&inj, now() + inj.delay, levels_.size() - 1};
    if (inj.kind == FaultKind::kGripperFail) {
      Emit(Event(now(), "inject").Text("kind", "gripper_fail").Text("path", path));
      backend_.Inject(inj.kind);  // the next gripper action fails
      continue;
    }
    armed_.push_back(a);
  }
}

void Executor::DisarmInjections() {
  const size_t level = levels_.size() - 1;
  for (size_t i = 0; i < armed_.size();) {
    if (armed_[i].level >= level) {
      Emit(Event(now(), "inject")
               .Text("kind", std::string(FaultKindName(armed_[i].injection->kind)))
               .Text("path", levels_[level].path)
               .Flag("expired", true));
      armed_.erase(armed_.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
}

std::optional<Outcome> Executor::FireInjections() {
  for (size_t i = 0; i < armed_.size(); ++i) {
    if (now() + 1e-12 < armed_[i].due) continue;
    ArmedInjection a = armed_[i];
    armed_.erase(armed_.begin() + static_cast<long>(i));
    const Level& level = levels_[a.level];
    Emit(Event(now(), "inject")
             .Text("kind", std::string(FaultKindName(a.injection->kind)))
             .Text("path", level.path));
    switch (a.injection->kind) {
      case FaultKind::kUserAbort:
        return AbortRun("user abort (injected) in " + level.path);
      case FaultKind::kTimeout: {
        // The target block's timeout observer fires now.
        std::string event = "timeout";
        if (level.state) {
          for (const Monitor& m : level.state->monitors) {
            if (m.kind == Monitor::Kind::kTimeout) {
              event = m.event;
              break;
            }
          }
        }
        Emit(Event(now(), "observer")
                 .Text("path", level.path)
                 .Text("kind", "timeout")
                 .Text("event", event)
                 .Flag("injected", true));
        Outcome o;
        o.name = event;
        if (a.level != levels_.size() - 1) {
          o.name = kPreempted;
          o.preempt_level = static_cast<int>(a.level);
          o.observer_event = event;
          Emit(Event(now(), "preempt").Text("path", innermost_path()).Text("by", level.path));
        }
        return o;
      }
      default:
        backend_.Inject(a.injection->kind);
        break;
    }
    --i;
  }
  return std::nullopt;
}

std::string Executor::ExitHandler(const State* s, const std::string& path) {
  Emit(Event(now(), "exit_handler").Text("path", path));
  backend_.BeginStop();
  size_t guard = 0;
  while (!backend_.stopped() && guard++ < 1000000) StepOnce();
  backend_.ClearFaults();
  if (!s) return "";
  // Every exit call runs, also after one failed: each brings the cell nearer a safe state.
  std::string failed;
  for (const Call& c : s->exit_calls) {
    std::string result = RunCall(c, path, /*exit_handler=*/true, /*observed=*/false);
    if (result == "done") continue;
    std::string why = "the exit call " + CallText(c) + " of " + path + " failed (" + result + ")";
    Emit(Event(now(), "error").Text("path", path).Text("message", why));
    if (failed.empty()) failed = why;
  }
  return failed;
}

}  // namespace tcc::runtime
