// The executor: runs the bundle's workflow and each task's FSM of action blocks on a backend,
// with seed 004's semantics (spec/runtime.md "Semantics"): observers run in parallel with the
// activity on one clock, the first one to fire preempts it, the exit handler always runs,
// nested blocks preempt inside-out, errors end states on `aborted`.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "tcc/runtime/backend.h"
#include "tcc/runtime/bundle.h"
#include "tcc/runtime/operator.h"
#include "tcc/runtime/trace.h"

namespace tcc::runtime {

/// `--inject KIND@STATE[+SECONDS]`: the fault happens SECONDS (default 0.01) after the first
/// entry of the state whose path ends with STATE.
struct Injection {
  FaultKind kind = FaultKind::kTimeout;
  std::string state;
  double delay = 0.01;
  std::string text;  // as given
};

/// Parses "KIND@STATE[+SECONDS]"; an error text when malformed.
std::string ParseInjection(std::string_view text, Injection* out);
/// The state paths of the bundle ("task/state", "task/block/state"), for --inject checks.
std::vector<std::string> StatePaths(const Bundle& bundle);

struct RunOptions {
  bool teach = false;      // --teach: ask for taught parameters where they are needed
  bool step = false;       // --step: pause before every state
  double max_time = 3600;  // run-time limit (s); the run aborts beyond it
  int sample_every = 10;   // cycles between pose/wrench samples (100 Hz at 1 kHz)
  size_t max_state_entries = 1000000;
  std::vector<Injection> injections;
  /// An orderly abort requested from outside the run: when it holds a signal number (set
  /// asynchronously, by the tool's SIGINT/SIGTERM handler; the library installs none), the run
  /// aborts at the next control cycle or question, "interrupted by SIGINT", exit handlers and
  /// all. Not checked inside exit handlers, which run to their end.
  const std::atomic<int>* interrupt = nullptr;
  /// Pacing (--realtime): called every `pace_every` control cycles with the simulated time, and
  /// may sleep there so that the simulation keeps to the wall clock. The library itself never
  /// sleeps, so a run without it is as fast as it can be and deterministic.
  std::function<void(double sim_time)> pace;
  int pace_every = 10;
};

struct TaughtValue {
  std::string task, param, unit;
  model::Value value;
};

struct RunResult {
  std::string outcome;  // the workflow's outcome ("success", or the failing outcome)
  bool success = false;
  double end_time = 0;
  std::string final_node, final_path;  // where the run ended
  std::string reason;                  // why it failed, when it did
  std::vector<TaughtValue> taught;
  std::vector<std::string> warnings;  // e.g. an injection whose state was never entered
};

RunResult Execute(const Bundle& bundle, const RunOptions& options, Backend& backend, Operator& op,
                  EventSink& sink);

}  // namespace tcc::runtime
