// `tcc plan --dispatch EVENTS.jsonl`: execution events replayed on the plan's STN (seed 003's
// online adaptation), the windows after each.
#include <cmath>

#include "tcc/plan/assembly_plan.h"
#include "tcc/plan/stn_execution.h"
#include "tcc/plan/stn_solver.h"
#include "tcc/support/strings.h"

#include "schedule_build.h"

namespace tcc::plan {

namespace {

// An event with its task and agent found in the plan.
struct Event : model::DispatchEvent {
  int task_index = -1, agent_index = -1;
};

int FindAgent(const model::Plan& b, const std::string& name) {
  for (size_t a = 0; a < b.agents.size(); ++a)
    if (b.agents[a].name == name) return static_cast<int>(a);
  return -1;
}

std::optional<Event> CheckEvent(const model::DispatchEvent& in, const model::Project& p,
                                const model::Plan& b, DiagnosticEngine& diags) {
  auto bad = [&](const SourceLoc& at, const std::string& msg) {
    diags.Report(DiagCode::kDispatchBadEvent, at, msg);
    return std::nullopt;
  };
  Event e{in};
  e.task_index = p.FindTask(e.task);
  if (e.task_index < 0) return bad(e.task_loc, "unknown task " + Quote(e.task));
  e.agent_index = FindAgent(b, e.agent);
  if (e.agent_index < 0) return bad(e.agent_loc, "unknown agent " + Quote(e.agent));
  if (!b.allowed[e.task_index * b.agents.size() + e.agent_index])
    return bad(e.agent_loc, "agent " + Quote(e.agent) + " cannot do task " + Quote(e.task));
  if (!std::isfinite(e.time) || e.time < 0)
    return bad(e.time_loc, "time must be a non-negative number of seconds");
  return e;
}

std::vector<model::ScheduledTask> Windows(const model::Project& p, const model::Plan& b,
                                          const plan::StnExecution& exec,
                                          const std::vector<int>& agent_of) {
  std::vector<model::ScheduledTask> out;
  for (int t : b.sequence.order) {
    model::ScheduledTask st;
    st.task = t;
    st.name = p.tasks[t].name;
    st.agent = b.agents[agent_of[t]].name;
    st.earliest_start = plan::TicksToSeconds(exec.earliest()[1 + 2 * t]);
    st.latest_start = plan::TicksToSeconds(exec.latest()[1 + 2 * t]);
    st.earliest_end = plan::TicksToSeconds(exec.earliest()[2 + 2 * t]);
    st.latest_end = plan::TicksToSeconds(exec.latest()[2 + 2 * t]);
    out.push_back(std::move(st));
  }
  return out;
}

void ReportRefusal(const model::Stn& stn, const Event& e, const plan::StnExecution& exec,
                   const std::vector<SourceLoc>& pinned_at, DiagnosticEngine& diags) {
  Diagnostic& d =
      diags.Report(DiagCode::kDispatchRefused, e.loc,
                   "event " + Quote(e.kind) + " of " + Quote(e.task) + " by " + Quote(e.agent) +
                       " at " + FormatDouble(e.time) + " s contradicts the plan; it is ignored");
  for (const plan::DistanceEdge& edge : exec.conflict().edges) {
    int pinned = exec.PinnedEvent(edge.constraint);
    if (pinned >= 0) {
      d.notes.push_back(
          {pinned_at[pinned],
           Quote(stn.events[pinned].name) + " happened at " +
               FormatDouble(plan::TicksToSeconds(edge.upper ? edge.weight : -edge.weight)) + " s"});
      continue;
    }
    const model::StnConstraint& c = stn.constraints[edge.constraint];
    const SourceLoc& at = edge.upper ? c.max_loc : c.min_loc;
    d.notes.push_back({at.valid() ? at : c.loc, plan::DescribeBound(stn, edge)});
  }
}

}  // namespace

std::optional<std::vector<model::DispatchStep>> ReplayDispatch(
    const model::Project& project, const model::Plan& built,
    const std::vector<model::DispatchEvent>& events, DiagnosticEngine& diags) {
  const model::Project& p = project;
  const model::Plan& b = built;
  std::optional<std::vector<plan::TickConstraint>> tc = plan::ConvertStn(b.dispatch_stn, diags);
  if (!tc) return std::nullopt;
  plan::StnExecution exec(static_cast<int>(b.dispatch_stn.events.size()), *tc);
  if (!exec.Start()) return std::nullopt;
  std::vector<model::DispatchStep> steps;
  std::vector<int> agent_of = b.agent_of;
  std::vector<SourceLoc> pinned_at(b.dispatch_stn.events.size());  // the event line of each pin
  for (const model::DispatchEvent& n : events) {
    std::optional<Event> e = CheckEvent(n, p, b, diags);
    if (!e) continue;
    plan::StnExecution before = exec;
    std::vector<int> agents_before = agent_of;
    plan::Ticks at = 0;
    plan::SecondsToTicks(e->time, &at);
    bool accepted = true;
    int t = e->task_index;
    if (e->agent_index != agent_of[t]) {
      // Another agent does the task: its durations, and no longer the old agent's order.
      double lo, hi;
      AgentDuration(p, b, t, e->agent_index, &lo, &hi);
      plan::Ticks tlo = 0, thi = 0;
      plan::SecondsToTicks(lo, &tlo);
      plan::SecondsToTicks(hi, &thi);
      accepted &= exec.SetBounds(b.duration_constraint[t], tlo, thi);
      for (const auto& [c, first, second] : b.agent_order)
        if (accepted && (first == t || second == t))
          accepted &= exec.SetBounds(c, -plan::kInfinity, plan::kInfinity);
      agent_of[t] = e->agent_index;
    }
    int event = e->kind == "done" ? 2 + 2 * t : 1 + 2 * t;
    SourceLoc pinned_before = pinned_at[event];
    if (accepted && !exec.executed(event)) {
      pinned_at[event] = e->loc;
      accepted = exec.Execute(event, at);
    }
    if (!accepted) {
      ReportRefusal(b.dispatch_stn, *e, exec, pinned_at, diags);
      pinned_at[event] = pinned_before;
      exec = before;
      agent_of = agents_before;
    }
    steps.push_back({e->kind, e->task, e->agent, e->time, accepted, Windows(p, b, exec, agent_of)});
  }
  return steps;
}

}  // namespace tcc::plan
