// The executor's state machine machinery (private): the stack of running action blocks, the
// control-cycle loop with its observers, and everything a run accumulates.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tcc/runtime/executor.h"

#include "run_scope.h"

namespace tcc::runtime {

/// How a state, an FSM or a task ended.
struct Outcome {
  std::string name;
  /// >= 0: an observer of the block at this level fired; the states inside it end on
  /// `preempted` (innermost first) and the block ends on `observer_event`.
  int preempt_level = -1;
  std::string observer_event;
  bool abort_run = false;  // a user abort or the run-time limit: every level ends on aborted
  std::string reason;
};

/// A running action block.
struct Level {
  std::string path;
  const State* state = nullptr;  // nullptr for the task level
  double entered = 0;
  model::Vec3 entry_position = model::Vec3::Zero();
  model::Pose task_frame;
  bool moves = false;
  bool suspended = false;  // its observers are off (a preemption handler runs inside it)
};

/// What a task's atomic skills did that its goal check needs (goals.h).
struct TaskRecord {
  bool screwed = false;             // a screw_in state ran
  bool tightened = false;           // one ended on `tightened`
  double torque = 0, required = 0;  // N*m: measured when it ended, and its threshold
};

struct ArmedInjection {
  const Injection* injection;
  double due = 0;
  size_t level = 0;
};

class Executor {
 public:
  Executor(const Bundle& bundle, const RunOptions& options, Backend& backend, Operator& op,
           EventSink& sink);
  RunResult Run();

 private:
  // Workflow and tasks (executor.cpp).
  Outcome RunTask(const Task& task);
  Outcome RunFsm(const Fsm& fsm, const std::string& parent);
  Outcome RunState(const State& s, const Fsm& fsm, const std::string& parent,
                   const Config* overrides);
  Outcome RunBlockOnce(const State& s, const std::string& path, const Config* overrides);
  Outcome RunActivity(const State& s, const std::string& path, const Config* overrides);
  Outcome RunDialog(const State& s, const std::string& path, const std::string& question);
  bool FollowTransition(const Fsm& fsm, const Transition& t, const std::string& parent,
                        Outcome* failed);
  /// Runs a transition's or (exit_handler) an exit handler's call; its result: "done", the
  /// activity's other outcome, "error: <why>", "preempted" or "interrupted". An exit handler's
  /// call is not interrupted: it runs to its end, during an abort of the run too. \p observed:
  /// the enclosing blocks' observers and the safety observers stay on while it runs (a
  /// transition's calls; call_observers.cpp).
  std::string RunCall(const Call& call, const std::string& path, bool exit_handler = false,
                      bool observed = false);
  std::optional<Outcome> ObserveCall(const std::string& path);
  /// The task's `hand` parameter (which arm), 0 when it has none.
  long TaskHand();
  bool EvaluateConfig(const State& s, const Config* overrides,
                      std::map<std::string, model::Value>* out, std::string* error);
  std::optional<Outcome> CheckConditions(const std::vector<Condition>& conditions,
                                         const Outcome* after, const std::string& path);
  std::vector<const Param*> PendingTeach(const State& s, const Config* overrides) const;
  bool Teach(const Param& p, const std::string& path, Outcome* abort);
  void EmitEnd(const RunResult& r);
  /// The task's post-condition (goals.h): nullopt when it holds (or cannot be measured).
  std::optional<Outcome> CheckTaskGoal(const Task& task);
  /// The run's: every part the program assembles is within tolerance of its assembled pose.
  std::optional<std::string> CheckAssembly();
  /// A task's tolerance parameter (m or rad) when it has one, else \p fallback.
  double Tolerance(const Task* task, const char* param, double fallback);

  // Cycles and observers (cycles.cpp).
  Outcome RunCycles();
  std::optional<Outcome> Observe();
  bool MonitorFires(const Monitor& m, const Level& level);
  std::optional<Outcome> FireInjections();
  void ArmInjections(const std::string& path);
  void DisarmInjections();
  /// Before a control cycle: an interrupt, the run-time limit, pause requests, pacing; false
  /// when the run must abort.
  bool Tick(Outcome* abort);
  void Pace();                          // RunOptions::pace, every pace_every cycles
  std::string InterruptReason() const;  // "interrupted by SIGINT", "" while none
  bool HandlePause(const std::string& path, Outcome* abort);
  bool AskStep(const State& s, const std::string& path, Outcome* abort);
  /// Stops the motion, ends force mode, runs the state's exit calls (all of them, to their
  /// end); why the first failing exit call failed, "" when none did.
  std::string ExitHandler(const State* s, const std::string& path);
  void StepOnce();
  void Sample(bool always = false);
  Answer Ask(Question q);
  Outcome AbortRun(const std::string& reason);

  void Emit(Event e) { sink_.Emit(e); }
  double now() const { return backend_.sensors().time; }
  const std::string& innermost_path() const;

  const Bundle& bundle_;
  const RunOptions& options_;
  Backend& backend_;
  Operator& op_;
  EventSink& sink_;
  std::map<std::string, model::Value> flow_;
  RunScope scope_;
  const Task* task_ = nullptr;
  std::vector<Level> levels_;
  size_t cycle_ = 0;
  size_t entries_ = 0;
  bool step_mode_ = false;
  std::string last_path_;
  std::string last_outcome_;
  // Injections: armed when their state is entered, fired once.
  std::vector<bool> injection_used_;
  std::vector<ArmedInjection> armed_;
  bool injected_timeout_ = false;
  size_t injected_timeout_level_ = 0;
  double dropout_since_ = -1;
  std::optional<Outcome> pending_abort_;  // an abort that arrived while a call ran
  std::optional<Outcome> call_preempt_;   // an enclosing observer that fired while a call ran
  TaskRecord record_;
  // Teach-in.
  std::set<std::string> taught_keys_;
  std::vector<TaughtValue> taught_;
};

}  // namespace tcc::runtime
