// Fault-injection specs (--inject KIND@STATE[+SECONDS]), state paths, and Execute().
#include <cstdlib>

#include "tcc/support/strings.h"

#include "executor_impl.h"

namespace tcc::runtime {

namespace {

constexpr std::pair<FaultKind, const char*> kFaults[] = {
    {FaultKind::kTimeout, "timeout"},          {FaultKind::kCollision, "collision"},
    {FaultKind::kForceSpike, "force_spike"},   {FaultKind::kSensorDropout, "sensor_dropout"},
    {FaultKind::kGripperFail, "gripper_fail"}, {FaultKind::kUserAbort, "user_abort"}};

void CollectPaths(const Fsm& fsm, const std::string& parent, std::vector<std::string>* out) {
  for (const State& s : fsm.states) {
    std::string path = parent + "/" + s.name;
    out->push_back(path);
    if (s.fsm) CollectPaths(*s.fsm, path, out);
  }
}

}  // namespace

std::string_view FaultKindName(FaultKind kind) {
  for (const auto& [k, name] : kFaults) {
    if (k == kind) return name;
  }
  return "?";
}

bool ParseFaultKind(std::string_view text, FaultKind* kind) {
  for (const auto& [k, name] : kFaults) {
    if (text == name) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::string ParseInjection(std::string_view text, Injection* out) {
  size_t at = text.find('@');
  if (at == std::string_view::npos) return "expected KIND@STATE[+SECONDS], e.g. timeout@insert";
  std::string kind(text.substr(0, at));
  std::vector<std::string> kinds;
  for (const auto& [k, name] : kFaults) kinds.push_back(name);
  if (!ParseFaultKind(kind, &out->kind)) {
    std::string guess = ClosestMatch(kind, kinds);
    return "unknown fault " + Quote(kind) +
           (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)") + "; one of " +
           Join(kinds, ", ");
  }
  std::string rest(text.substr(at + 1));
  size_t plus = rest.find('+');
  out->state = rest.substr(0, plus);
  if (out->state.empty()) return "no state after '@'";
  if (plus != std::string::npos) {
    std::string delay = rest.substr(plus + 1);
    if (!delay.empty() && delay.back() == 's') delay.pop_back();
    double d = 0;
    if (!ParseDecimal(delay, &d) || !(d >= 0) || d > 1e6)
      return "bad delay " + Quote(rest.substr(plus + 1)) + " (seconds)";
    out->delay = d;
  }
  out->text = std::string(text);
  return "";
}

std::vector<std::string> StatePaths(const Bundle& bundle) {
  std::vector<std::string> paths;
  for (const Task& t : bundle.tasks) CollectPaths(t.fsm, t.name, &paths);
  return paths;
}

bool PathMatches(std::string_view path, std::string_view suffix) {
  if (suffix.empty() || path.size() < suffix.size()) return false;
  if (path.substr(path.size() - suffix.size()) != suffix) return false;
  return path.size() == suffix.size() || path[path.size() - suffix.size() - 1] == '/';
}

RunResult Execute(const Bundle& bundle, const RunOptions& options, Backend& backend, Operator& op,
                  EventSink& sink) {
  Executor executor(bundle, options, backend, op, sink);
  return executor.Run();
}

}  // namespace tcc::runtime
