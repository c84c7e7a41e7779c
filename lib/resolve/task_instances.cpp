// One task instance per task node (or per task, without a workflow): the skill it runs, the
// parts assembled before it, and whether the controller profile can run that skill.
#include "tcc/support/strings.h"

#include "check_internal.h"
#include "resolver.h"

namespace tcc::resolve::resolver {

namespace {

void CheckProfileSupport(ResolverState& s, const model::Skill& skill) {
  if (!s.profile || !s.checked_skills.insert(skill.name).second) return;
  for (const model::SkillNode& n : skill.nodes) {
    if (n.kind != model::SkillNode::Kind::kCall) continue;
    if (s.profile->Implements(n.call) || s.profile->FindCommand(n.call)) continue;
    if (const model::Skill* callee = CalledSkill(s.project, n.call)) {
      CheckProfileSupport(s, *callee);  // a nested block runs the callee's calls
      continue;
    }
    if (!s.project.FindAtomicSkill(n.call) && ProfilesWith(s.project, n.call).empty())
      continue;  // reported by the checks
    std::vector<std::string> have = ProfilesWith(s.project, n.call);
    Diagnostic& d = s.diags.Report(DiagCode::kUnknownCommand, n.call_loc,
                                   "skill " + Quote(skill.name) + " calls " + Quote(n.call) +
                                       ", which controller profile " + Quote(s.profile->name) +
                                       " does not provide");
    d.notes.push_back({s.profile->loc, have.empty()
                                           ? std::string("no shipped profile provides it")
                                           : "profiles that provide it: " + Join(have, ", ")});
    if (s.project.cell.controller_loc.valid())
      d.notes.push_back({s.project.cell.controller_loc, "the cell selects this profile"});
  }
}

}  // namespace

void Instantiate(ResolverState& s, const Frame* f, const model::WorkflowNode* node,
                 const model::Task* task, const std::string& path) {
  Pending p;
  p.frame = f;
  p.node = node;
  p.task = task;
  p.instance.path = path;
  p.instance.task = task ? task->name : "";
  p.instance.loc = node ? node->loc : task->loc;
  std::string skill = node && !node->skill.empty() ? node->skill : (task ? task->skill : "");
  const model::TaskContext* ctx = task ? FindContext(s, task->name) : nullptr;
  if (skill.empty() && ctx) {
    skill = ctx->skill;
    p.instance.selection_reason = ctx->selection_reason;
  }
  p.instance.skill = skill;
  p.placed = s.placed;
  if (task &&
      (task->type == model::TaskType::kInsert || task->type == model::TaskType::kPlace ||
       task->type == model::TaskType::kPickAndPlace || task->type == model::TaskType::kScrew)) {
    s.placed.insert(task->moving.part);
  }
  if (skill.empty()) {
    Diagnostic& d = s.diags.Report(DiagCode::kNoSkillSelected, p.instance.loc,
                                   "no skill for " + Quote(path) +
                                       ": name one with 'skill:', or give the geometry a "
                                       "selection rule can use");
    if (ctx) {
      for (const auto& [loc, why] : ctx->rejected) d.notes.push_back({loc, why});
    }
  } else if (!(p.skill = s.project.FindSkill(skill))) {
    if (!task || task->skill.empty()) {  // a task's own unknown skill is reported by the checks
      s.diags.Report(DiagCode::kUnknownSkill, node ? node->ref_loc : p.instance.loc,
                     "unknown skill " + Quote(skill));
    }
  }
  if (p.skill) {
    CheckProfileSupport(s, *p.skill);
    if (f && node) NoteFlowUse(s, p, *f, *node);
  }
  s.pending.push_back(std::move(p));
}

const model::TaskContext* FindContext(const ResolverState& s, const std::string& task) {
  auto it = s.contexts.find(task);
  return it == s.contexts.end() ? nullptr : &it->second;
}

}  // namespace tcc::resolve::resolver
