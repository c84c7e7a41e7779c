// Every expression of a loaded project is parsed here, once (spec/expressions.md): the stages
// after load type-check and fold copies of these trees (model::ParsedExpr) and never parse.
#include "tcc/load/expressions.h"

#include "tcc/model/expr_lang.h"

namespace tcc::load {

namespace {

void Parse(model::ExprText& e) {
  // Structured values (a pose mapping) arrive evaluated; empty texts mean "not given".
  if (e.literal || e.text.empty() || e.parsed) return;
  model::ParseInto(&e);
}

void Parse(std::optional<model::ExprText>& e) {
  if (e) Parse(*e);
}

void Parse(std::vector<model::Argument>& args) {
  for (model::Argument& a : args) Parse(a.value);
}

void Parse(std::vector<model::ParamDecl>& params) {
  for (model::ParamDecl& p : params) Parse(p.default_value);
}

void ParseSkill(model::Skill& skill) {
  Parse(skill.params);
  for (model::ModelInstance& m : skill.models) {
    Parse(m.pose);
    Parse(m.end_pose);
  }
  for (model::SkillNode& n : skill.nodes) {
    Parse(n.args);
    Parse(n.condition);
    for (model::ModelAction& a : n.model_actions) Parse(a.target);
    for (model::TransitionCall& c : n.exit_calls) Parse(c.args);
    for (model::MonitorDecl& m : n.monitors) Parse(m.args);
    for (model::ConditionDecl& c : n.preconditions) Parse(c.expr);
    for (model::ConditionDecl& c : n.postconditions) Parse(c.expr);
  }
  for (model::SkillTransition& t : skill.transitions) {
    for (model::TransitionCall& c : t.calls) Parse(c.args);
    Parse(t.configure);
  }
}

void Parse(model::Workflow& w) {
  for (model::FlowParam& p : w.params) Parse(p.value);
  for (model::WorkflowNode& n : w.nodes) {
    Parse(n.condition);
    Parse(n.params);
  }
}

}  // namespace

void ParseExpressions(model::Project& project) {
  for (model::Task& t : project.tasks) Parse(t.params);
  for (model::AtomicSkill& a : project.atomic_skills) {
    Parse(a.params);
    for (model::MonitorDecl& m : a.monitors) Parse(m.args);
  }
  for (model::Skill& s : project.skills) ParseSkill(s);
  for (model::ModelMaster& m : project.masters) ParseExpressions(m);
  for (model::SelectionRule& r : project.selection) {
    for (model::SkillCandidate& c : r.candidates) {
      Parse(c.when);
      Parse(c.params);
      if (c.infer) Parse(c.infer->inputs);
    }
  }
  if (project.workflow) Parse(*project.workflow);
  for (model::Workflow& w : project.workflows) Parse(w);
}

void ParseExpressions(model::Skill& skill) { ParseSkill(skill); }

void ParseExpressions(model::ModelMaster& master) {
  for (model::MasterFrame& f : master.frames) Parse(f.value);
}

}  // namespace tcc::load
