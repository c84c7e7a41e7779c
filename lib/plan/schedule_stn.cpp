// The STN of a plan (durations, releases, precedence, agent order, deadlines, sync, horizon)
// and the schedule windows read off its solution.
#include <algorithm>
#include <cmath>

#include "tcc/plan/stn_solver.h"
#include "tcc/support/strings.h"

#include "schedule_build.h"

namespace tcc::plan {

namespace {

constexpr double kInf = model::kStnUnbounded;

SourceLoc First(const SourceLoc& a, const SourceLoc& b) { return a.valid() ? a : b; }

int StartOf(int t) { return 1 + 2 * t; }
int EndOf(int t) { return 2 + 2 * t; }

int EventOf(const model::ScheduleEventRef& r) {
  if (r.task.empty()) return 0;
  return r.end ? EndOf(r.task_index) : StartOf(r.task_index);
}

}  // namespace

model::Stn BuildPlanStn(const model::Project& p, PlanBuild& b, double horizon) {
  model::Stn stn;
  stn.AddEvent("origin", p.name_loc);
  int n = static_cast<int>(p.tasks.size());
  for (int t = 0; t < n; ++t) {
    stn.AddEvent(p.tasks[t].name + ".start", p.tasks[t].loc);
    stn.AddEvent(p.tasks[t].name + ".end", p.tasks[t].loc);
  }
  b.duration_constraint.assign(n, -1);
  b.agent_order.clear();
  for (int t = 0; t < n; ++t) {
    const model::Task& task = p.tasks[t];
    int a = b.agent_of[t];
    double lo, hi;
    AgentDuration(p, b, t, a, &lo, &hi);
    b.duration_constraint[t] = static_cast<int>(stn.constraints.size());
    model::StnConstraint& d =
        stn.AddConstraint(StartOf(t), EndOf(t), lo, hi,
                          "duration of " + Quote(task.name) + " (" + b.agents[a].name + ")");
    SourceLoc at = task.loc;
    if (a < static_cast<int>(p.cell.agents.size())) {
      const model::Agent& ag = p.cell.agents[a];
      auto it = ag.durations.find(std::string(model::TaskTypeName(task.type)));
      if (it == ag.durations.end()) it = ag.durations.find("default");
      at = it != ag.durations.end() ? it->second.loc : ag.loc;
    }
    d.loc = d.min_loc = d.max_loc = at;
    double release = 0;
    SourceLoc release_loc = task.loc;
    for (const model::TaskTimeBound& r : b.spec.releases)
      if (r.task_index == t && r.seconds >= release) release = r.seconds, release_loc = r.loc;
    model::StnConstraint& s =
        stn.AddConstraint(0, StartOf(t), release, kInf,
                          release > 0 ? "release of " + Quote(task.name)
                                      : Quote(task.name) + " starts after the origin");
    s.loc = s.min_loc = s.max_loc = release_loc;
  }
  for (int t = 0; t < n; ++t) {
    for (size_t k = 0; k < b.predecessors[t].size(); ++k) {
      int q = b.predecessors[t][k];
      const auto& [why, at] = b.predecessor_why[t][k];
      model::StnConstraint& c = stn.AddConstraint(
          EndOf(q), StartOf(t), 0, kInf,
          Quote(p.tasks[q].name) + " before " + Quote(p.tasks[t].name) + " (" + why + ")");
      c.loc = c.min_loc = c.max_loc = at;
    }
  }
  // One agent does one task at a time, in the sequence's order.
  std::vector<int> last(b.agents.size(), -1);
  for (int t : b.sequence.order) {
    int a = b.agent_of[t];
    if (last[a] >= 0) {
      b.agent_order.push_back({static_cast<int>(stn.constraints.size()), last[a], t});
      model::StnConstraint& c =
          stn.AddConstraint(EndOf(last[a]), StartOf(t), 0, kInf,
                            "agent " + Quote(b.agents[a].name) + " does " +
                                Quote(p.tasks[last[a]].name) + " before " + Quote(p.tasks[t].name));
      SourceLoc at =
          a < static_cast<int>(p.cell.agents.size()) ? p.cell.agents[a].loc : p.tasks[t].loc;
      c.loc = c.min_loc = c.max_loc = at;
    }
    last[a] = t;
  }
  for (const model::TaskTimeBound& d : b.spec.deadlines) {
    model::StnConstraint& c =
        stn.AddConstraint(0, EndOf(d.task_index), -kInf, d.seconds, "deadline of " + Quote(d.task));
    c.loc = c.min_loc = c.max_loc = d.loc;
  }
  for (const model::SyncConstraint& s : b.spec.sync) {
    model::StnConstraint& c =
        stn.AddConstraint(EventOf(s.from), EventOf(s.to), s.min, s.max, "sync");
    c.loc = s.loc;
    c.min_loc = First(s.min_loc, s.loc);
    c.max_loc = First(s.max_loc, s.loc);
  }
  if (std::isfinite(horizon)) {
    for (int t = 0; t < n; ++t) {
      model::StnConstraint& c = stn.AddConstraint(0, EndOf(t), -kInf, horizon, "horizon");
      c.loc = c.min_loc = c.max_loc = First(b.spec.horizon_loc, p.tasks[t].loc);
    }
  }
  return stn;
}

bool SolveWindows(const model::Project& p, PlanBuild& b, DiagnosticEngine& diags) {
  plan::StnSolveOptions quiet;
  quiet.report_inconsistency = false;
  // First without a horizon: consistency, and the earliest ends with minimum durations.
  model::Stn open = BuildPlanStn(p, b, kInf);
  std::optional<plan::StnSolveResult> first = plan::SolveStn(open, quiet, diags);
  if (!first) return false;
  if (!first->schedule.consistent) {
    plan::ReportNegativeCycle(open, first->schedule.cycle, diags);
    return false;
  }
  int n = static_cast<int>(p.tasks.size());
  auto max_end = [&](const plan::StnSchedule& s) {
    plan::Ticks m = 0;
    for (int t = 0; t < n; ++t) m = std::max(m, s.earliest[EndOf(t)]);
    return plan::TicksToSeconds(m);
  };
  b.schedule.makespan_min = max_end(first->schedule);
  // With every duration at its maximum: the worst-case makespan, the default horizon.
  model::Stn worst = open;
  for (int t = 0; t < n; ++t) {
    model::StnConstraint& c = worst.constraints[b.duration_constraint[t]];
    c.min = c.max;
  }
  std::optional<plan::StnSolveResult> w = plan::SolveStn(worst, quiet, diags);
  double makespan_max =
      w && w->schedule.consistent
          ? max_end(w->schedule)
          : plan::TicksToSeconds(
                plan::ScheduleInOrder(b.allocation, b.sequence.order, b.agent_of, true).makespan);
  b.schedule.makespan_max = makespan_max;
  double horizon = std::isfinite(b.spec.horizon) ? b.spec.horizon : makespan_max;
  b.schedule.horizon = horizon;
  b.dispatch_stn = BuildPlanStn(p, b, b.spec.horizon);
  b.stn = BuildPlanStn(p, b, horizon);
  std::optional<plan::StnSolveResult> solved = plan::SolveStn(b.stn, quiet, diags);
  if (!solved) return false;
  if (!solved->schedule.consistent) {
    plan::ReportNegativeCycle(b.stn, solved->schedule.cycle, diags);
    return false;
  }
  const plan::StnSchedule& s = solved->schedule;
  model::Schedule& out = b.schedule;
  out.sequence = b.sequence;
  out.agents = b.agents;
  auto sec = [](plan::Ticks t) { return plan::TicksToSeconds(t); };
  for (int t : b.sequence.order) {
    model::ScheduledTask st;
    st.task = t;
    st.name = p.tasks[t].name;
    st.type = std::string(model::TaskTypeName(p.tasks[t].type));
    st.agent = b.agents[b.agent_of[t]].name;
    const model::StnConstraint& d = b.stn.constraints[b.duration_constraint[t]];
    st.duration_min = d.min;
    st.duration_max = d.max;
    st.earliest_start = sec(s.earliest[StartOf(t)]);
    st.latest_start = sec(s.latest[StartOf(t)]);
    st.earliest_end = sec(s.earliest[EndOf(t)]);
    st.latest_end = sec(s.latest[EndOf(t)]);
    out.tasks.push_back(std::move(st));
  }
  return true;
}

}  // namespace tcc::plan
