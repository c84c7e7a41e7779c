// The workflow as the bundle runs it: a frame per sub-workflow call, the task instances in
// run order, and the flat workflow with every call inlined (spec/workflows.md "Resolution").
#include <functional>

#include "resolver.h"

namespace tcc::resolve::resolver {

namespace {

using When = model::WorkflowEdge::When;
using NodeKind = model::WorkflowNode::Kind;

// The nodes in the order the workflow runs them: along the edges from the initial node
// (then-branches before else-branches), unreachable ones last in the order written.
std::vector<const model::WorkflowNode*> RunOrder(const model::Workflow& wf) {
  std::vector<const model::WorkflowNode*> order;
  std::set<std::string> seen;
  std::vector<std::string> stack;
  for (const auto& n : wf.nodes) {
    if (n.kind == NodeKind::kInitial) stack.push_back(n.name);
  }
  while (!stack.empty()) {
    std::string name = stack.back();
    stack.pop_back();
    if (!seen.insert(name).second) continue;
    if (const model::WorkflowNode* n = wf.FindNode(name)) order.push_back(n);
    std::vector<std::string> next;
    for (const auto& e : wf.edges) {
      if (e.from == name) next.push_back(e.to);
    }
    for (auto it = next.rbegin(); it != next.rend(); ++it) stack.push_back(*it);
  }
  for (const auto& n : wf.nodes) {
    if (!seen.count(n.name)) order.push_back(&n);
  }
  return order;
}

std::string Next(const model::Workflow& wf, const std::string& from, When when) {
  for (const auto& e : wf.edges) {
    if (e.from == from && e.when == when) return e.to;
  }
  return "";
}

// The bundle node that running \p name in \p f starts at: sub-workflow calls enter the
// sub-workflow, finals of a sub-workflow continue after the call, initials pass through.
std::string FlatTarget(const ResolverState& s, const Frame& f, const std::string& name,
                       int depth = 0) {
  const model::WorkflowNode* n = f.wf->FindNode(name);
  if (!n || depth > 64) return f.prefix + name;
  switch (n->kind) {
    case NodeKind::kInitial:
      return FlatTarget(s, f, Next(*f.wf, name, When::kAlways), depth + 1);
    case NodeKind::kFinal:
      if (f.call)
        return FlatTarget(s, *f.parent, Next(*f.parent->wf, f.call->name, When::kAlways),
                          depth + 1);
      return f.prefix + name;
    case NodeKind::kSubworkflow: {
      auto it = s.children.find({&f, name});
      if (it == s.children.end()) return f.prefix + name;
      return EntryOf(s, *it->second, depth + 1);
    }
    default:
      return f.prefix + name;
  }
}

// Flow parameters inside a sub-workflow are named by their path in the bundle.
std::string RenameCondition(const ResolverState& s, const Frame& f, const model::ExprText& text) {
  DiagnosticEngine quiet;  // checked with the workflow already
  auto e = model::ParsedExpr(text, quiet);
  if (!e) return text.text;
  std::function<void(model::Expr&)> rename = [&](model::Expr& x) {
    if (x.kind == model::Expr::Kind::kVariable && x.name != "_RESULT") {
      Target t = Follow(s, f, x.name);
      if (t.kind == Target::kFlow) x.name = t.path;
    }
    for (auto& a : x.args) rename(*a);
  };
  rename(*e);
  return e->ToString();
}

}  // namespace

const Frame& NewFrame(ResolverState& s, Frame f) {
  s.frames.push_back(std::make_unique<Frame>(std::move(f)));
  return *s.frames.back();
}

void Expand(ResolverState& s, const Frame& f) {
  for (const model::WorkflowNode* np : RunOrder(*f.wf)) {
    const model::WorkflowNode& n = *np;
    if (n.kind == NodeKind::kTask) {
      const model::Task* task = nullptr;
      if (!n.task.empty()) {
        int i = s.project.FindTask(n.task);
        if (i < 0) continue;  // reported by the checks
        task = &s.project.tasks[i];
      }
      Instantiate(s, &f, &n, task, f.prefix + n.name);
    } else if (n.kind == NodeKind::kSubworkflow) {
      const model::Workflow* sub = s.project.FindWorkflow(n.workflow);
      if (!sub || s.depth > 32) continue;  // unknown, or a cycle (reported by the checks)
      const Frame& frame =
          NewFrame(s, Frame{sub, f.prefix + n.name + "/", f.flow_prefix + n.name + ".", &f, &n});
      s.children[{&f, n.name}] = &frame;
      ++s.depth;
      DeclareFlow(s, frame);
      Expand(s, frame);
      --s.depth;
    }
  }
}

std::string EntryOf(const ResolverState& s, const Frame& f, int depth) {
  for (const auto& n : f.wf->nodes) {
    if (n.kind == NodeKind::kInitial) return FlatTarget(s, f, n.name, depth);
  }
  return "";
}

void Flatten(ResolverState& s, const Frame& f) {
  for (const model::WorkflowNode& n : f.wf->nodes) {
    model::FlatNode out;
    out.name = f.prefix + n.name;
    auto next = [&](When w) {
      std::string to = Next(*f.wf, n.name, w);
      return to.empty() ? std::string() : FlatTarget(s, f, to);
    };
    switch (n.kind) {
      case NodeKind::kTask:
        out.kind = model::FlatNode::Kind::kTask;
        out.instance = f.prefix + n.name;
        out.next = next(When::kAlways);
        break;
      case NodeKind::kDecision:
        out.kind = model::FlatNode::Kind::kDecision;
        out.condition = RenameCondition(s, f, n.condition);
        out.then_node = next(When::kTrue);
        out.else_node = next(When::kFalse);
        break;
      case NodeKind::kMerge:
        out.kind = model::FlatNode::Kind::kMerge;
        out.next = next(When::kAlways);
        break;
      case NodeKind::kFinal:
        if (f.call) continue;  // a sub-workflow's end continues after its call
        out.kind = model::FlatNode::Kind::kFinal;
        out.outcome = n.outcome;
        break;
      case NodeKind::kSubworkflow: {
        auto it = s.children.find({&f, n.name});
        if (it != s.children.end()) Flatten(s, *it->second);
        continue;
      }
      case NodeKind::kInitial:
        continue;
    }
    s.flat.nodes.push_back(std::move(out));
  }
}

}  // namespace tcc::resolve::resolver
