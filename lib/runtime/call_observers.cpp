// Observers while a transition's calls run (seed 004: condition observers watch in parallel
// with everything inside their block): the state the transition leaves has ended, but the
// enclosing blocks' monitors and the implicit safety observers stay on. Exit-handler calls and
// a preemption handler's calls run unobserved.
#include "executor_impl.h"

namespace tcc::runtime {

std::optional<Outcome> Executor::ObserveCall(const std::string& path) {
  // The call stands as the innermost level: it has no monitors of its own, and the safety
  // observers (collision, force limit, sensor watchdog) apply to it as to a motion. Every
  // monitor that fires belongs to an enclosing level, so it preempts.
  Level call;
  call.path = path;
  call.entered = now();
  call.entry_position = backend_.sensors().tcp.position;
  call.moves = true;
  levels_.push_back(call);
  std::optional<Outcome> o = Observe();
  levels_.pop_back();
  return o;
}

}  // namespace tcc::runtime
