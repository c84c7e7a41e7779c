// The workflow sections of tcc YAML: `workflow:` and `workflows:` (spec/workflows.md).
#include "tcc/support/strings.h"

#include "format_keys.h"
#include "skill_reader.h"

namespace tcc::load {

namespace {

void ReadBindings(const Node& node, std::string_view what, std::vector<model::Binding>* out,
                  DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 std::string(what) + " must map parameters to flow parameters or model frames");
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    model::Binding b;
    b.param = node.keys[i].scalar;
    b.loc = node.items[i].loc;
    if (ReadString(node.items[i], what, &b.source, diags)) out->push_back(std::move(b));
  }
}

void ReadEdgeTarget(const Node& node, const std::string& from, model::WorkflowEdge::When when,
                    model::Workflow& wf, DiagnosticEngine& diags) {
  model::WorkflowEdge e;
  e.from = from;
  e.when = when;
  e.loc = node.loc;
  if (ReadString(node, "next", &e.to, diags)) wf.edges.push_back(std::move(e));
}

void ReadNode(const Node& key, const Node& node, model::Workflow& wf, DiagnosticEngine& diags) {
  model::WorkflowNode n;
  n.name = key.scalar;
  n.loc = key.loc;
  std::string what = "node " + Quote(n.name) + " of workflow " + Quote(wf.name);
  MapReader map(node, what, kWorkflowNodeKeys, diags);
  if (!map.ok()) return;
  map.ReportUnknownKeys();
  std::string kind;
  if (const Node* k = map.Get("kind"))
    ReadString(*k, "kind", &kind, diags);
  else if (map.Get("task") || map.Get("skill"))
    kind = "task";
  else if (map.Get("workflow"))
    kind = "workflow";
  if (kind == "initial")
    n.kind = model::WorkflowNode::Kind::kInitial;
  else if (kind == "final")
    n.kind = model::WorkflowNode::Kind::kFinal;
  else if (kind == "task")
    n.kind = model::WorkflowNode::Kind::kTask;
  else if (kind == "decision")
    n.kind = model::WorkflowNode::Kind::kDecision;
  else if (kind == "merge")
    n.kind = model::WorkflowNode::Kind::kMerge;
  else if (kind == "workflow")
    n.kind = model::WorkflowNode::Kind::kSubworkflow;
  else {
    diags.Report(DiagCode::kInvalidValue, map.Get("kind") ? map.Get("kind")->loc : key.loc,
                 what + (kind.empty() ? " needs 'task', 'skill', 'workflow' or a 'kind' (initial, "
                                        "final, decision, merge)"
                                      : " has unknown kind " + Quote(kind)));
    return;
  }
  if (const Node* t = map.Get("task")) {
    ReadString(*t, "task", &n.task, diags);
    n.ref_loc = t->loc;
  }
  if (const Node* s = map.Get("skill")) {
    ReadString(*s, "skill", &n.skill, diags);
    if (!map.Get("task")) n.ref_loc = s->loc;
  }
  if (const Node* w = map.Get("workflow")) {
    ReadString(*w, "workflow", &n.workflow, diags);
    n.ref_loc = w->loc;
  }
  if (const Node* c = map.Get("condition"))
    ReadValueExpr(*c, "condition of " + what, &n.condition, diags);
  if (n.kind == model::WorkflowNode::Kind::kDecision && n.condition.empty()) {
    diags.Report(DiagCode::kMissingField, key.loc, what + " is a decision without a 'condition'");
  }
  if (const Node* o = map.Get("outcome")) ReadString(*o, "outcome", &n.outcome, diags);
  if (const Node* b = map.Get("bind")) ReadBindings(*b, "bind of " + what, &n.bindings, diags);
  if (const Node* m = map.Get("models")) ReadBindings(*m, "models of " + what, &n.models, diags);
  if (const Node* p = map.Get("params")) ReadArguments(*p, "params of " + what, &n.params, diags);
  if (const Node* next = map.Get("next"))
    ReadEdgeTarget(*next, n.name, model::WorkflowEdge::When::kAlways, wf, diags);
  if (const Node* then = map.Get("then"))
    ReadEdgeTarget(*then, n.name, model::WorkflowEdge::When::kTrue, wf, diags);
  if (const Node* els = map.Get("else"))
    ReadEdgeTarget(*els, n.name, model::WorkflowEdge::When::kFalse, wf, diags);
  wf.nodes.push_back(std::move(n));
}

bool ReadWorkflow(const std::string& name, const SourceLoc& loc, const Node& node,
                  model::Workflow* wf, DiagnosticEngine& diags) {
  wf->name = name;
  wf->loc = loc;
  std::string what = "workflow " + Quote(name);
  MapReader map(node, what, kWorkflowKeys, diags);
  if (!map.ok()) return false;
  map.ReportUnknownKeys();
  if (const Node* d = map.Get("description"))
    ReadString(*d, "description", &wf->description, diags);
  if (const Node* ps = map.Get("params")) {
    if (!ps->is_mapping()) {
      diags.Report(DiagCode::kWrongType, ps->loc,
                   "params of " + what + " must map names to flow parameters");
    } else {
      for (size_t i = 0; i < ps->keys.size(); ++i) {
        model::FlowParam p;
        p.name = ps->keys[i].scalar;
        p.loc = ps->keys[i].loc;
        MapReader pm(ps->items[i], "flow parameter " + Quote(p.name), kFlowParamKeys, diags);
        if (!pm.ok()) continue;
        pm.ReportUnknownKeys();
        const Node* t = pm.Required("type", &p.loc);
        if (!t) continue;
        std::string type;
        if (!ReadString(*t, "type", &type, diags)) continue;
        if (!model::ParseValueKind(type, &p.type.kind)) {
          diags.Report(DiagCode::kInvalidValue, t->loc,
                       "unknown type " + Quote(type) +
                           "; expected bool, int, scalar, vec3, rotation, pose or string");
          continue;
        }
        if (const Node* u = pm.Get("unit")) {
          double scale;
          size_t off, len;
          if (ReadString(*u, "unit", &p.unit, diags) &&
              !model::ParseUnit(p.unit, &scale, &p.type.dim, &off, &len)) {
            diags.Report(DiagCode::kUnknownUnit, SubLoc(*u, off, len),
                         "unknown unit " + Quote(p.unit.substr(off, len)));
          }
        }
        if (const Node* v = pm.Get("value")) {
          model::ExprText e;
          if (ReadValueExpr(*v, "value of flow parameter " + Quote(p.name), &e, diags)) p.value = e;
        }
        wf->params.push_back(std::move(p));
      }
    }
  }
  if (const Node* ms = map.Get("models")) {
    if (!ms->is_mapping()) {
      diags.Report(DiagCode::kWrongType, ms->loc,
                   "models of " + what + " must map names to {part} or {master}");
    } else {
      for (size_t i = 0; i < ms->keys.size(); ++i) {
        model::FlowModel m;
        m.name = ms->keys[i].scalar;
        m.loc = ms->keys[i].loc;
        MapReader mm(ms->items[i], "model " + Quote(m.name), kFlowModelKeys, diags);
        if (!mm.ok()) continue;
        mm.ReportUnknownKeys();
        if (const Node* p = mm.Get("part")) ReadString(*p, "part", &m.part, diags);
        if (const Node* s = mm.Get("master")) ReadString(*s, "master", &m.master, diags);
        if (m.part.empty() == m.master.empty()) {
          diags.Report(DiagCode::kMissingField, m.loc,
                       "model " + Quote(m.name) + " needs exactly one of 'part' or 'master'");
        }
        wf->models.push_back(std::move(m));
      }
    }
  }
  if (const Node* nodes = map.Required("nodes", &loc)) {
    if (!nodes->is_mapping()) {
      diags.Report(DiagCode::kWrongType, nodes->loc,
                   "nodes of " + what + " must map node names to nodes");
    } else {
      for (size_t i = 0; i < nodes->keys.size(); ++i) {
        if (!IsIdentifier(nodes->keys[i].scalar)) {
          diags.Report(DiagCode::kInvalidName, nodes->keys[i].loc,
                       "node name " + Quote(nodes->keys[i].scalar) + " is not an identifier");
          continue;
        }
        ReadNode(nodes->keys[i], nodes->items[i], *wf, diags);
      }
    }
  }
  if (const Node* edges = map.Get("edges")) {
    if (!edges->is_sequence()) {
      diags.Report(DiagCode::kWrongType, edges->loc, "edges must be a list of {from, to, when}");
    } else {
      for (const Node& e : edges->items) {
        MapReader em(e, "edge", kEdgeKeys, diags);
        if (!em.ok()) continue;
        em.ReportUnknownKeys();
        model::WorkflowEdge edge;
        edge.loc = e.loc;
        const Node* f = em.Required("from");
        const Node* t = em.Required("to");
        if (!f || !t || !ReadString(*f, "from", &edge.from, diags) ||
            !ReadString(*t, "to", &edge.to, diags))
          continue;
        if (const Node* w = em.Get("when")) {
          bool b;
          if (ReadBool(*w, "when", &b, diags))
            edge.when = b ? model::WorkflowEdge::When::kTrue : model::WorkflowEdge::When::kFalse;
        }
        wf->edges.push_back(std::move(edge));
      }
    }
  }
  return true;
}

}  // namespace

void ReadMainWorkflow(const Node& node, model::Project& project, DiagnosticEngine& diags) {
  if (project.workflow) {
    Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, node.loc,
                                 "the main workflow is defined twice");
    d.notes.push_back({project.workflow->loc, "first defined here"});
    return;
  }
  model::Workflow wf;
  if (ReadWorkflow("main", node.loc, node, &wf, diags)) project.workflow = std::move(wf);
}

void ReadWorkflows(const Node& node, model::Project& project, DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc, "workflows must map names to workflows");
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!IsIdentifier(key.scalar)) {
      diags.Report(DiagCode::kInvalidName, key.loc,
                   "workflow name " + Quote(key.scalar) + " is not an identifier");
      continue;
    }
    if (const model::Workflow* existing = project.FindWorkflow(key.scalar)) {
      Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                                   "workflow " + Quote(key.scalar) + " is defined twice");
      d.notes.push_back({existing->loc, "first defined here"});
      continue;
    }
    model::Workflow wf;
    if (ReadWorkflow(key.scalar, key.loc, node.items[i], &wf, diags))
      project.workflows.push_back(std::move(wf));
  }
}

}  // namespace tcc::load
