// Static checks of workflows: the teachingPlugin's pre-run validity list, references,
// bindings, conditions, unbound flow parameters and sub-workflow cycles (spec/resolve.md).
#include <functional>
#include <set>

#include "tcc/support/strings.h"

#include "check_internal.h"
#include "fsm_check.h"
#include "scope.h"

namespace tcc::resolve {

namespace {

using model::Workflow;
using model::WorkflowNode;

// What a binding source names: a flow parameter, a model, or a model's frame (`model.frame`,
// where the model is a part with features or an instance of a master with frames).
enum class SourceKind { kNone, kFlowParam, kModel, kFrame };

SourceKind Classify(const Workflow& wf, const model::Project& project, const std::string& source) {
  if (wf.FindParam(source)) return SourceKind::kFlowParam;
  for (const model::FlowModel& m : wf.models) {
    if (m.name == source) return SourceKind::kModel;
  }
  size_t dot = source.find('.');
  if (dot == std::string::npos) return SourceKind::kNone;
  std::string model_name = source.substr(0, dot), frame = source.substr(dot + 1);
  for (const model::FlowModel& m : wf.models) {
    if (m.name != model_name) continue;
    if (!m.part.empty()) {
      int p = project.FindPart(m.part);
      if (p >= 0 && project.parts[p].FindFeature(frame)) return SourceKind::kFrame;
    }
    if (const model::ModelMaster* master = project.FindMaster(m.master)) {
      for (const auto& f : master->frames) {
        if (f.name == frame) return SourceKind::kFrame;
      }
    }
    if (frame == "origin") return SourceKind::kFrame;
  }
  // A part's feature, without a model node.
  int p = project.FindPart(model_name);
  if (p >= 0 && project.parts[p].FindFeature(frame)) return SourceKind::kFrame;
  return SourceKind::kNone;
}

std::vector<std::string> SourceNames(const Workflow& wf) {
  std::vector<std::string> names;
  for (const auto& p : wf.params) names.push_back(p.name);
  for (const auto& m : wf.models) names.push_back(m.name);
  return names;
}

}  // namespace

bool CheckWorkflow(const Workflow& wf, const model::Project& project, DiagnosticEngine& diags) {
  bool ok = true;
  std::string what = "workflow " + Quote(wf.name);

  // Names: flow parameters and models share one name space.
  std::map<std::string, SourceLoc> seen;
  for (const auto& p : wf.params) seen[p.name] = p.loc;
  for (const auto& m : wf.models) {
    auto it = seen.find(m.name);
    if (it != seen.end()) {
      Diagnostic& d = diags.Report(
          DiagCode::kDuplicateFlowParam, m.loc,
          what + " declares " + Quote(m.name) + " both as a flow parameter and as a model");
      d.notes.push_back({it->second, "the flow parameter"});
      ok = false;
    }
    if (!m.part.empty() && project.FindPart(m.part) < 0) {
      diags.Report(DiagCode::kUnknownPart, m.loc,
                   "model " + Quote(m.name) + " names unknown part " + Quote(m.part));
      ok = false;
    }
    if (!m.master.empty() && !project.FindMaster(m.master)) {
      diags.Report(DiagCode::kUnknownBinding, m.loc,
                   "model " + Quote(m.name) + " names unknown model master " + Quote(m.master));
      ok = false;
    }
  }

  // Structure.
  std::vector<FsmNode> nodes;
  for (const WorkflowNode& n : wf.nodes) {
    FsmNode f{n.name, n.loc, FsmNode::Kind::kOther};
    switch (n.kind) {
      case WorkflowNode::Kind::kInitial:
        f.kind = FsmNode::Kind::kInitial;
        break;
      case WorkflowNode::Kind::kFinal:
        f.kind = FsmNode::Kind::kFinal;
        break;
      case WorkflowNode::Kind::kDecision:
        f.kind = FsmNode::Kind::kDecision;
        break;
      case WorkflowNode::Kind::kMerge:
        f.kind = FsmNode::Kind::kMerge;
        break;
      default:
        break;
    }
    nodes.push_back(f);
  }
  std::vector<FsmEdge> edges;
  for (const model::WorkflowEdge& e : wf.edges) {
    std::string label = e.when == model::WorkflowEdge::When::kTrue    ? "true"
                        : e.when == model::WorkflowEdge::When::kFalse ? "false"
                                                                      : "";
    edges.push_back({e.from, e.to, label, e.loc});
  }
  FsmRules rules{what, /*implicit_initial=*/false, /*event_exits=*/false,
                 /*forbid_implicit_merge=*/true};
  ok &= CheckFsm(nodes, edges, rules, diags);

  // Flow scope for conditions.
  Scope scope;
  for (const auto& p : wf.params)
    scope.Add(p.name, model::Symbol{p.type, std::nullopt, false, "flow parameter"});
  scope.Add("_RESULT", model::Symbol{model::Type{model::ValueKind::kInt, {}, false}, std::nullopt,
                                     true, "result"});

  std::set<std::string> used;
  for (const WorkflowNode& n : wf.nodes) {
    switch (n.kind) {
      case WorkflowNode::Kind::kTask:
        if (!n.task.empty() && project.FindTask(n.task) < 0) {
          std::vector<std::string> names;
          for (const auto& t : project.tasks) names.push_back(t.name);
          std::string guess = ClosestMatch(n.task, names);
          diags.Report(DiagCode::kUnknownTask, n.ref_loc,
                       "node " + Quote(n.name) + " names unknown task " + Quote(n.task) +
                           (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
          ok = false;
        }
        if (!n.skill.empty() && !project.FindSkill(n.skill)) {
          std::vector<std::string> names;
          for (const auto& s : project.skills) names.push_back(s.name);
          std::string guess = ClosestMatch(n.skill, names);
          diags.Report(DiagCode::kUnknownSkill, n.ref_loc,
                       "node " + Quote(n.name) + " names unknown skill " + Quote(n.skill) +
                           (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
          ok = false;
        }
        break;
      case WorkflowNode::Kind::kSubworkflow:
        if (!project.FindWorkflow(n.workflow)) {
          std::vector<std::string> names;
          for (const auto& w : project.workflows) names.push_back(w.name);
          std::string guess = ClosestMatch(n.workflow, names);
          diags.Report(DiagCode::kUnknownNode, n.ref_loc,
                       "node " + Quote(n.name) + " names unknown workflow " + Quote(n.workflow) +
                           (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
          ok = false;
        }
        break;
      case WorkflowNode::Kind::kDecision: {
        model::Type b{model::ValueKind::kBool, {}, false};
        auto e = CheckIn(n.condition, scope, model::Dialect::kTcc, &b,
                         "condition of " + Quote(n.name), diags);
        if (!e) {
          ok = false;
        } else {
          std::vector<std::string> names;
          model::CollectNames(*e, &names);
          used.insert(names.begin(), names.end());
        }
        break;
      }
      default:
        break;
    }
    for (const std::vector<model::Binding>* list : {&n.bindings, &n.models}) {
      bool model_slots = list == &n.models;
      for (const model::Binding& b : *list) {
        SourceKind k = Classify(wf, project, b.source);
        if (k == SourceKind::kNone) {
          std::string guess = ClosestMatch(b.source, SourceNames(wf));
          Diagnostic& d = diags.Report(
              DiagCode::kUnknownBinding, b.loc,
              Quote(b.param) + " of node " + Quote(n.name) + " is bound to " + Quote(b.source) +
                  ", which is no flow parameter, model or model frame of " + what +
                  (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
          if (!guess.empty()) d.fix = FixHint{b.loc, guess};
          ok = false;
          continue;
        }
        used.insert(b.source);
        size_t dot = b.source.find('.');
        if (dot != std::string::npos) used.insert(b.source.substr(0, dot));
        if (model_slots && k != SourceKind::kModel) {
          diags.Report(DiagCode::kPortKindMismatch, b.loc,
                       "model " + Quote(b.param) + " of node " + Quote(n.name) +
                           " must be bound to a model, not to " +
                           (k == SourceKind::kFlowParam ? "the flow parameter " : "the frame ") +
                           Quote(b.source));
          ok = false;
        } else if (!model_slots && k == SourceKind::kModel &&
                   n.kind != WorkflowNode::Kind::kSubworkflow) {
          diags.Report(DiagCode::kPortKindMismatch, b.loc,
                       "parameter " + Quote(b.param) + " of node " + Quote(n.name) +
                           " is bound to the model " + Quote(b.source) +
                           "; bind models under 'models:', or a frame as '" + b.source +
                           ".<frame>'");
          ok = false;
        }
      }
    }
  }
  for (const model::FlowParam& p : wf.params) {
    if (!used.count(p.name)) {
      diags.Report(
          DiagCode::kUnboundFlowParam, p.loc,
          "flow parameter " + Quote(p.name) + " of " + what + " is bound to no task parameter");
    }
    if (p.value) {
      ok &= CheckIn(*p.value, Scope(), model::Dialect::kTcc, &p.type,
                    "value of flow parameter " + Quote(p.name), diags) != nullptr;
    }
  }
  return ok;
}

bool CheckSubworkflowCycles(const model::Project& project, DiagnosticEngine& diags) {
  // Depth-first search over "uses" edges; a back edge closes a cycle.
  std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
  bool ok = true;
  std::vector<const WorkflowNode*> path;
  std::function<void(const Workflow&)> visit = [&](const Workflow& wf) {
    state[wf.name] = 1;
    for (const WorkflowNode& n : wf.nodes) {
      if (n.kind != WorkflowNode::Kind::kSubworkflow) continue;
      const Workflow* sub = project.FindWorkflow(n.workflow);
      if (!sub) continue;
      if (state[sub->name] == 1) {
        Diagnostic& d = diags.Report(
            DiagCode::kSubworkflowCycle, n.ref_loc,
            "workflow " + Quote(wf.name) + " uses " + Quote(sub->name) + ", which uses it in turn");
        for (const WorkflowNode* p : path) d.notes.push_back({p->ref_loc, "used here"});
        ok = false;
        continue;
      }
      if (state[sub->name] == 2) continue;
      path.push_back(&n);
      visit(*sub);
      path.pop_back();
    }
    state[wf.name] = 2;
  };
  for (const Workflow& wf : project.workflows) {
    if (state[wf.name] == 0) visit(wf);
  }
  return ok;
}

}  // namespace tcc::resolve
