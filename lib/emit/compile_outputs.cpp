// What `tcc compile` writes beyond the bundle itself: the plan's schedule in the bundle's terms
// (task instances instead of tasks), and the graphs.
#include "tcc/emit/compile_outputs.h"

#include <algorithm>
#include <set>

#include "tcc/emit/assembly_graphs.h"
#include "tcc/emit/fsm_dot.h"

namespace tcc::emit {

void AddSchedule(const model::Schedule& schedule, const model::ResolvedProgram& program,
                 BundleInput& in) {
  auto instance_of = [&](const std::string& task) -> const model::TaskInstance* {
    for (const model::TaskInstance& i : program.instances) {
      if (i.task == task) return &i;
    }
    return nullptr;
  };
  in.has_schedule = true;
  in.makespan = schedule.makespan_max;
  for (const model::ScheduledTask& t : schedule.tasks) {
    const model::TaskInstance* inst = instance_of(t.name);
    if (!inst) continue;
    if (!program.workflow.present) in.order.push_back(inst->path);
    in.agents[t.name] = t.agent;
    in.schedule.push_back(
        {inst->path, t.agent, t.earliest_start, t.latest_start, t.earliest_end, t.latest_end});
  }
  // Instances the plan does not schedule (not assembly tasks) run after, in their own order.
  if (!program.workflow.present) {
    for (const model::TaskInstance& i : program.instances) {
      if (std::find(in.order.begin(), in.order.end(), i.path) == in.order.end())
        in.order.push_back(i.path);
    }
  }
}

std::vector<BundleFile> GraphFiles(const model::Project& project,
                                   const model::ResolvedProgram& program,
                                   const model::LiaisonGraph& liaison,
                                   const model::PrecedenceGraph& precedence,
                                   const std::vector<std::string>& order) {
  std::vector<BundleFile> out;
  out.push_back({"graphs/liaison.dot", LiaisonDot(project, liaison)});
  out.push_back({"graphs/precedence.dot", PrecedenceDot(project, precedence)});
  out.push_back({"graphs/workflow.dot", WorkflowDot(project.name, program.workflow, order)});
  std::set<std::string> used;
  for (const auto& i : program.instances) used.insert(i.skill);
  for (const std::string& s : used) {
    if (const model::Skill* skill = project.FindSkill(s))
      out.push_back({"graphs/skill_" + s + ".dot", SkillDot(*skill)});
  }
  return out;
}

}  // namespace tcc::emit
