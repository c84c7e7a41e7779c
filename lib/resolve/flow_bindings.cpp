// Flow parameters and bindings: the flow parameters each workflow frame declares, what a
// bound name finally stands for across sub-workflow calls, and the value a binding gives a
// skill parameter (spec/workflows.md).
#include "tcc/support/strings.h"

#include "resolver.h"

namespace tcc::resolve::resolver {

using model::ResolvedParam;
using model::Value;
using model::ValueKind;

namespace {

bool BindingTypesMatch(const model::Type& param, const model::Type& flow) {
  if (param.kind != flow.kind) return param.Accepts(flow);
  if (param.kind == ValueKind::kScalar || param.kind == ValueKind::kVec3)
    return param.dim == flow.dim;
  return true;
}

}  // namespace

void DeclareFlow(ResolverState& s, const Frame& f) {
  for (const model::FlowParam& p : f.wf->params) {
    // Interface parameters bound at the call site are the caller's; the rest are local.
    if (f.call && FindBinding(f.call->bindings, p.name)) continue;
    FlowState fs;
    fs.type = p.type;
    fs.unit = p.unit;
    fs.loc = p.loc;
    if (p.value) {
      auto e = CheckIn(*p.value, Scope(), model::Dialect::kTcc, &p.type,
                       "value of flow parameter " + Quote(p.name), s.diags);
      if (e) {
        std::optional<Value> v = model::EvalExpr(*e, Scope().Lookup(), model::Dialect::kTcc);
        Value c;
        if (v && model::CoerceValue(*v, p.type, model::Dialect::kTcc, &c)) fs.value = c;
      }
    }
    s.flow[f.flow_prefix + p.name] = fs;
  }
}

const model::Binding* FindBinding(const std::vector<model::Binding>& list, std::string_view name) {
  for (const auto& b : list) {
    if (b.param == name) return &b;
  }
  return nullptr;
}

// Follows a name through sub-workflow call bindings to what it finally stands for. A part's
// frames are where the part is at that point of the workflow: its start pose until a task
// has assembled it (\p placed), its assembled pose after.
Target Follow(const ResolverState& s, const Frame& f, const std::string& name,
              const std::set<std::string>& placed) {
  if (f.call) {
    if (const model::Binding* b = FindBinding(f.call->bindings, name))
      return Follow(s, *f.parent, b->source, placed);
    if (const model::Binding* b = FindBinding(f.call->models, name))
      return Follow(s, *f.parent, b->source, placed);
  }
  Target t;
  if (f.wf->FindParam(name)) {
    t.kind = Target::kFlow;
    t.path = f.flow_prefix + name;
    return t;
  }
  for (const model::FlowModel& m : f.wf->models) {
    if (m.name != name) continue;
    t.kind = m.part.empty() ? Target::kMaster : Target::kPart;
    t.path = m.part.empty() ? m.master : m.part;
    return t;
  }
  size_t dot = name.find('.');
  if (dot != std::string::npos) {
    Target base = Follow(s, f, name.substr(0, dot), placed);
    std::string frame = name.substr(dot + 1);
    if (base.kind == Target::kNone && s.project.FindPart(name.substr(0, dot)) >= 0) {
      base.kind = Target::kPart;
      base.path = name.substr(0, dot);
    }
    if (base.kind == Target::kPart) {
      const model::Part& part = s.project.parts[s.project.FindPart(base.path)];
      model::Pose at = part.start && !placed.count(part.name) ? *part.start : part.pose;
      if (frame == "origin") return Target{Target::kFrame, name, at};
      if (const model::Feature* feat = part.FindFeature(frame))
        return Target{Target::kFrame, name, at * feat->frame};
    }
  }
  return t;
}

void NoteFlowUse(ResolverState& s, const Pending& p, const Frame& f,
                 const model::WorkflowNode& node) {
  for (const model::Binding& b : node.bindings) {
    const model::ParamDecl* decl = p.skill->FindParam(b.param);
    Target t = Follow(s, f, b.source);
    if (t.kind != Target::kFlow) continue;
    auto it = s.flow.find(t.path);
    if (it == s.flow.end()) continue;
    std::string who = p.instance.path + "." + b.param;
    if (decl && decl->output) {
      it->second.writers.push_back(who);
      it->second.runtime = true;
    } else {
      it->second.readers.push_back(who);
    }
  }
}

void SetFromBinding(ResolverState& s, ResolvedParam& r, const model::ParamDecl& d,
                    const model::Binding& b, const Frame& f, const std::set<std::string>& placed) {
  Target t = Follow(s, f, b.source, placed);
  r.binding = b.source;
  r.loc = b.loc;
  r.source = "flow:" + b.source;
  if (t.kind == Target::kFrame) {
    r.state = ResolvedParam::State::kValue;
    r.value = Value::MakePose(*t.pose);
    return;
  }
  if (t.kind != Target::kFlow) {
    r.state = ResolvedParam::State::kValue;  // reported by the checks
    return;
  }
  auto it = s.flow.find(t.path);
  if (it == s.flow.end()) return;
  const FlowState& fs = it->second;
  if (!BindingTypesMatch(d.type, fs.type)) {
    r.state = ResolvedParam::State::kValue;  // reported by CheckBindingType
    return;
  }
  r.source = "flow:" + t.path;
  if (fs.runtime && !d.output) {
    r.state = ResolvedParam::State::kRuntime;
    r.expr = t.path;
  } else if (fs.value) {
    r.state = ResolvedParam::State::kValue;
    r.value = fs.value;
  }
}

void CheckBindingType(ResolverState& s, const model::ParamDecl& d, const model::Binding& b,
                      const Frame& f, const std::set<std::string>& placed) {
  Target t = Follow(s, f, b.source, placed);
  model::Type source_type;
  if (t.kind == Target::kFrame) {
    source_type = model::Type{ValueKind::kPose, {}, false};
  } else if (t.kind == Target::kFlow) {
    auto it = s.flow.find(t.path);
    if (it == s.flow.end()) return;
    source_type = it->second.type;
  } else {
    return;
  }
  if (BindingTypesMatch(d.type, source_type)) return;
  s.diags.Report(DiagCode::kBindingTypeMismatch, b.loc,
                 "parameter " + Quote(d.name) + " is " + WithArticle(d.type.ToString()) + ", but " +
                     (t.kind == Target::kFrame ? "the frame " : "flow parameter ") +
                     Quote(b.source) + " is " + WithArticle(source_type.ToString()));
}

}  // namespace tcc::resolve::resolver
