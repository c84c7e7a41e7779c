// The plan of an analysed assembly: schedule section, precedence, agents, sequence, STN.
#include "schedule_build.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "tcc/plan/assembly_plan.h"
#include "tcc/plan/sequence.h"
#include "tcc/plan/stn_solver.h"
#include "tcc/support/strings.h"

namespace tcc::plan {

namespace {

// Seed 003's defaults: a human takes 10-20 s per step, a robot 20-30 s.
constexpr double kHumanDuration[2] = {10, 20};
constexpr double kRobotDuration[2] = {20, 30};

bool Resolve(const model::Project& p, const std::string& name, const SourceLoc& loc, int* index,
             DiagnosticEngine& diags) {
  *index = p.FindTask(name);
  if (*index >= 0) return true;
  std::vector<std::string> names;
  for (const model::Task& t : p.tasks) names.push_back(t.name);
  std::string guess = ClosestMatch(name, names);
  diags.Report(DiagCode::kUnknownTask, loc,
               "unknown task " + Quote(name) +
                   (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
  return false;
}

bool ResolveSpec(const model::Project& p, model::ScheduleSpec& spec, DiagnosticEngine& diags) {
  bool ok = true;
  for (auto* list : {&spec.releases, &spec.deadlines})
    for (model::TaskTimeBound& b : *list)
      ok &= Resolve(p, b.task, b.task_loc, &b.task_index, diags);
  for (model::TaskTool& t : spec.tools) ok &= Resolve(p, t.task, t.task_loc, &t.task_index, diags);
  for (model::SyncConstraint& c : spec.sync)
    for (model::ScheduleEventRef* r : {&c.from, &c.to})
      if (!r->task.empty()) ok &= Resolve(p, r->task, r->loc, &r->task_index, diags);
  return ok;
}

std::string ReasonText(const model::Project& p, const model::PrecedenceEdge& e,
                       const model::PrecedenceReason& r) {
  const std::string& a = p.tasks[e.before].name;
  const std::string& b = p.tasks[e.after].name;
  if (r.kind == model::PrecedenceReason::Kind::kUser)
    return Quote(b) + " is written to come after " + Quote(a);
  int moving = p.tasks[e.before].moving.part_index;
  return Quote(a) + " must come before " + Quote(b) + ": part " + Quote(p.parts[r.part].name) +
         " (placed by " + Quote(b) + ") blocks the removal of " +
         (moving >= 0 ? Quote(p.parts[moving].name) : Quote(a)) + " after " +
         FormatSignificant(r.travel * 1000, 3) + " mm";
}

// The main workflow's task nodes in run order: depth first from the initial node, following
// each node's edges in the order written, every node once; sub-workflows are not entered.
std::vector<const model::WorkflowNode*> RunOrder(const model::Workflow& wf) {
  std::vector<const model::WorkflowNode*> out;
  std::vector<std::string> seen;
  std::function<void(const model::WorkflowNode&)> visit = [&](const model::WorkflowNode& n) {
    if (std::find(seen.begin(), seen.end(), n.name) != seen.end()) return;
    seen.push_back(n.name);
    if (n.kind == model::WorkflowNode::Kind::kTask && !n.task.empty()) out.push_back(&n);
    for (const model::WorkflowEdge& e : wf.edges)
      if (e.from == n.name)
        if (const model::WorkflowNode* next = wf.FindNode(e.to)) visit(*next);
  };
  for (const model::WorkflowNode& n : wf.nodes)
    if (n.kind == model::WorkflowNode::Kind::kInitial) visit(n);
  return out;
}

// Checks the workflow's order against the precedence graph; *fixed = the order when the
// workflow runs every task exactly once.
bool CheckWorkflowOrder(const model::Project& p, const model::PrecedenceGraph& precedence,
                        std::vector<int>* fixed, DiagnosticEngine& diags) {
  if (!p.workflow) return true;
  std::vector<const model::WorkflowNode*> nodes = RunOrder(*p.workflow);
  std::vector<int> pos(p.tasks.size(), -1);
  std::vector<int> order;
  bool once = true;
  for (const model::WorkflowNode* n : nodes) {
    int t = p.FindTask(n->task);
    if (t < 0) continue;
    if (pos[t] >= 0)
      once = false;
    else
      pos[t] = static_cast<int>(order.size()), order.push_back(t);
  }
  bool ok = true;
  for (const model::PrecedenceEdge& e : precedence.edges) {
    if (e.implied || pos[e.before] < 0 || pos[e.after] < 0 || pos[e.before] < pos[e.after])
      continue;
    // The first node of each task (the one that fixed its position).
    const model::WorkflowNode* late = nullptr;
    const model::WorkflowNode* early = nullptr;
    for (const model::WorkflowNode* n : nodes) {
      if (!late && n->task == p.tasks[e.before].name) late = n;
      if (!early && n->task == p.tasks[e.after].name) early = n;
    }
    const std::string& before = p.tasks[e.before].name;
    const std::string& after = p.tasks[e.after].name;
    Diagnostic& d = diags.Report(DiagCode::kSequenceOrderViolation, late->loc,
                                 "the workflow runs " + Quote(before) + " after " + Quote(after) +
                                     ", but " + Quote(before) + " must come first");
    d.notes.push_back({early->loc, Quote(after) + " runs here, earlier"});
    for (const model::PrecedenceReason& r : e.reasons) {
      SourceLoc at = r.kind == model::PrecedenceReason::Kind::kUser ? r.loc : p.tasks[e.after].loc;
      d.notes.push_back({at, ReasonText(p, e, r)});
    }
    ok = false;
  }
  if (ok && once && order.size() == p.tasks.size()) *fixed = order;
  return ok;
}

std::string ToolOf(const model::Project& p, const model::ScheduleSpec& spec, int t) {
  for (const model::TaskTool& tt : spec.tools)
    if (tt.task_index == t) return tt.tool;
  const model::Task& task = p.tasks[t];
  if (task.type == model::TaskType::kToolChange) return task.tool;
  std::string want = task.type == model::TaskType::kScrew ? "screwdriver" : "gripper";
  for (const model::Tool& tool : p.cell.tools)
    if (tool.kind == want) return tool.name;
  return "";
}

plan::SequenceProblem SequenceProblemOf(const model::Project& p,
                                        const std::vector<model::TaskGeometry>& geometry,
                                        const PlanBuild& b, SequenceObjective cost) {
  plan::SequenceProblem sp;
  int n = static_cast<int>(p.tasks.size());
  sp.task_count = n;
  sp.predecessors = b.predecessors;
  if (cost != SequenceObjective::kToolChanges && cost != SequenceObjective::kTravel) return sp;
  sp.transition.assign(static_cast<size_t>(n + 1) * n, 0.0);
  std::vector<std::string> tools(n);
  std::vector<const model::TaskGeometry*> geo(n, nullptr);
  for (int t = 0; t < n; ++t) tools[t] = ToolOf(p, b.spec, t);
  for (const model::TaskGeometry& g : geometry)
    if (g.task >= 0 && g.task < n && g.has_frame) geo[g.task] = &g;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double c = 0;
      if (cost == SequenceObjective::kToolChanges)
        c = !tools[i].empty() && !tools[j].empty() && tools[i] != tools[j] ? 1 : 0;
      else if (geo[i] && geo[j])
        c = (geo[i]->frame.position - geo[j]->frame.position).norm();
      sp.transition[static_cast<size_t>(i) * n + j] = c;
    }
  }
  return sp;
}

const char* CostName(SequenceObjective c) {
  switch (c) {
    case SequenceObjective::kToolChanges:
      return "tool_changes";
    case SequenceObjective::kTravel:
      return "travel";
    case SequenceObjective::kMakespan:
      return "makespan";
    case SequenceObjective::kNone:
      break;
  }
  return "none";
}

bool Capable(const model::Task& t, const model::Agent& a) {
  std::string type(model::TaskTypeName(t.type));
  if (!t.agent.empty() && t.agent != a.name) return false;
  return a.can.empty() || std::find(a.can.begin(), a.can.end(), type) != a.can.end();
}

bool ToTicks(double s, plan::Ticks* out) {
  return plan::SecondsToTicks(s, out) != plan::TickConversion::kOutOfRange;
}

bool BuildAllocation(const model::Project& p, PlanBuild& b, DiagnosticEngine& diags) {
  std::vector<model::Agent> implicit;
  const std::vector<model::Agent>* agents = &p.cell.agents;
  if (agents->empty()) {
    implicit.push_back(model::Agent{});
    implicit.back().name = "robot";
    agents = &implicit;
  }
  for (const model::Agent& a : *agents)
    b.agents.push_back({a.name, a.kind == model::Agent::Kind::kHuman ? "human" : "robot"});
  plan::AllocationProblem& ap = b.allocation;
  int n = static_cast<int>(p.tasks.size()), m = static_cast<int>(agents->size());
  ap.task_count = n;
  ap.agent_count = m;
  ap.predecessors = b.predecessors;
  ap.duration_min.assign(static_cast<size_t>(n) * m, 0);
  ap.duration_max.assign(static_cast<size_t>(n) * m, 0);
  ap.allowed.assign(static_cast<size_t>(n) * m, 0);
  b.duration_locs.assign(static_cast<size_t>(n) * m, SourceLoc{});
  ap.release.assign(n, 0);
  bool ok = true;
  for (int t = 0; t < n; ++t) {
    bool any = false;
    for (int a = 0; a < m; ++a) {
      if (!Capable(p.tasks[t], (*agents)[a])) continue;
      double lo, hi;
      AgentDuration(p, b, t, a, &lo, &hi);
      ok &=
          ToTicks(lo, &ap.duration_min[ap.at(t, a)]) && ToTicks(hi, &ap.duration_max[ap.at(t, a)]);
      ap.allowed[ap.at(t, a)] = 1;
      any = true;
    }
    if (!any) {
      const model::Task& task = p.tasks[t];
      std::string type(model::TaskTypeName(task.type));
      Diagnostic& d = diags.Report(
          DiagCode::kNoCapableAgent, task.agent.empty() ? task.loc : task.agent_loc,
          "no agent can do " + type + " task " + Quote(task.name) +
              (task.agent.empty() ? "" : " (it asks for agent " + Quote(task.agent) + ")"));
      for (const model::Agent& ag : *agents)
        if (ag.can_loc.valid())
          d.notes.push_back(
              {ag.can_loc, "agent " + Quote(ag.name) + " can do only " + Join(ag.can, ", ")});
      ok = false;
    }
  }
  for (const model::TaskTimeBound& r : b.spec.releases) {
    plan::Ticks v;
    if (ToTicks(r.seconds, &v)) ap.release[r.task_index] = std::max(ap.release[r.task_index], v);
  }
  return ok;
}

// The plan without the state that built it.
model::Plan Finished(PlanBuild& b) { return std::move(static_cast<model::Plan&>(b)); }

// The allocation's order and agents as the schedule's sequence.
void ApplyAllocation(const plan::AllocationResult& r, SequenceObjective cost, PlanBuild& b) {
  b.agent_of = r.agent;
  if (cost == SequenceObjective::kMakespan && b.sequence.method != "workflow" &&
      b.sequence.method != "transfers") {
    b.sequence.order = r.order;
    b.sequence.cost = "makespan";
    b.sequence.value = plan::TicksToSeconds(r.makespan_max);
    b.sequence.method = r.exact ? "branch_and_bound" : "heuristic";
    b.sequence.exact = r.exact;
  }
  b.schedule.allocation = r.exact ? "branch_and_bound" : "greedy";
  b.schedule.allocation_exact = r.exact;
}

}  // namespace

void AgentDuration(const model::Project& p, const model::Plan& b, int t, int a, double* lo,
                   double* hi) {
  std::string type(model::TaskTypeName(p.tasks[t].type));
  bool human = b.agents[a].kind == "human";
  *lo = human ? kHumanDuration[0] : kRobotDuration[0];
  *hi = human ? kHumanDuration[1] : kRobotDuration[1];
  if (a >= static_cast<int>(p.cell.agents.size())) return;
  const auto& d = p.cell.agents[a].durations;
  auto it = d.find(type);
  if (it == d.end()) it = d.find("default");
  if (it != d.end()) *lo = it->second.lo, *hi = it->second.hi;
}

std::optional<model::Plan> BuildPlan(const model::Project& p,
                                     const model::PrecedenceGraph& precedence,
                                     const std::vector<model::TaskGeometry>& geometry,
                                     const PlanOptions& options, DiagnosticEngine& diags) {
  if (!precedence.acyclic()) return std::nullopt;
  bool with_schedule = options.schedule;
  PlanBuild b;
  b.spec = p.schedule;
  b.predecessors.assign(p.tasks.size(), {});
  b.predecessor_why.assign(p.tasks.size(), {});
  for (const model::PrecedenceEdge& e : precedence.edges) {
    if (e.implied) continue;
    b.predecessors[e.after].push_back(e.before);
    std::string why = "precedence";
    SourceLoc at = p.tasks[e.after].loc;
    if (!e.reasons.empty()) {
      const model::PrecedenceReason& r = e.reasons.front();
      if (r.kind == model::PrecedenceReason::Kind::kUser) {
        why = "written with after:";
        at = r.loc;
      } else {
        why = "part " + Quote(p.parts[r.part].name) + " blocks";
      }
    }
    b.predecessor_why[e.after].push_back({why, at});
  }
  bool ok = ResolveSpec(p, b.spec, diags);
  std::vector<int> fixed;
  ok &= CheckWorkflowOrder(p, precedence, &fixed, diags);
  if (!ok) return std::nullopt;
  plan::SequenceProblem sp = SequenceProblemOf(p, geometry, b, options.cost);
  b.sequence.cost = CostName(options.cost);
  if (fixed.empty() && !options.order.empty()) {
    b.sequence.order = options.order;
    b.sequence.method = "transfers";  // set like a workflow's: an allocation for this order
    b.sequence.exact = options.cost == SequenceObjective::kNone;
  } else if (!fixed.empty()) {
    b.sequence.order = fixed;
    b.sequence.method = "workflow";
    b.sequence.exact = options.cost == SequenceObjective::kNone;
  } else if (options.cost == SequenceObjective::kNone ||
             options.cost == SequenceObjective::kMakespan) {
    b.sequence.order = plan::TopologicalOrder(sp);
    b.sequence.method = "topological";
  } else {
    plan::SequenceResult r = plan::OptimalSequence(sp);
    b.sequence.order = r.order;
    b.sequence.method = r.exact ? "dp" : "heuristic";
    b.sequence.exact = r.exact;
  }
  if (options.cost == SequenceObjective::kToolChanges || options.cost == SequenceObjective::kTravel)
    b.sequence.value = plan::SequenceCost(sp, b.sequence.order);
  if (!with_schedule && options.cost != SequenceObjective::kMakespan) return Finished(b);
  if (!BuildAllocation(p, b, diags)) return std::nullopt;
  b.allowed = b.allocation.allowed;
  plan::AllocationResult r =
      options.cost == SequenceObjective::kMakespan && b.sequence.method != "workflow" &&
              b.sequence.method != "transfers"
          ? plan::AllocateAndOrder(b.allocation, options.allocation)
          : plan::AllocateForOrder(b.allocation, b.sequence.order, options.allocation);
  if (!r.feasible) return std::nullopt;
  ApplyAllocation(r, options.cost, b);
  if (!with_schedule) return Finished(b);
  if (!SolveWindows(p, b, diags)) return std::nullopt;
  return Finished(b);
}

}  // namespace tcc::plan
