// The models a task instance's skill works on: which part or master each node binds, and
// whether consecutive tasks agree on where a shared model is.
#include <cmath>

#include "tcc/support/strings.h"

#include "resolver.h"

namespace tcc::resolve::resolver {

using model::Value;
using model::ValueKind;

void ResolveModels(ResolverState& s, Pending& p) {
  if (!p.node || !p.frame) return;
  for (const model::Binding& b : p.node->models) {
    if (!p.skill->FindModel(b.param)) {
      s.diags.Report(DiagCode::kUnknownBinding, b.loc,
                     "skill " + Quote(p.skill->name) + " has no model " + Quote(b.param));
      continue;
    }
    Target t = Follow(s, *p.frame, b.source);
    p.instance.models.push_back({b.param, t.path.empty() ? b.source : t.path});
  }
}

// Consecutive tasks that share a model must agree on where it is: where one leaves it
// (`end_pose`) is where the next expects it (`pose`), when both are known when compiling.
void CheckModelPoses(ResolverState& s, const Pending& p, const Scope& scope,
                     model::Dialect dialect) {
  for (const model::ResolvedModel& rm : p.instance.models) {
    const model::ModelInstance* m = p.skill->FindModel(rm.name);
    if (!m) continue;
    const model::Binding* binding = FindBinding(p.node->models, rm.name);
    SourceLoc at = binding ? binding->loc : p.instance.loc;
    auto eval = [&](const model::ExprText& e) -> std::optional<model::Pose> {
      if (e.empty()) return std::nullopt;
      DiagnosticEngine quiet;  // already checked with the skill
      model::Type pose{ValueKind::kPose, {}, false};
      auto x = CheckIn(e, scope, dialect, &pose, "pose", quiet);
      if (!x) return std::nullopt;
      std::optional<Value> v = model::EvalExpr(*x, scope.Lookup(), dialect);
      if (!v || v->type.kind != ValueKind::kPose) return std::nullopt;
      return v->pose;
    };
    if (std::optional<model::Pose> expected = eval(m->pose)) {
      auto it = s.model_end.find(rm.bound);
      if (it != s.model_end.end()) {
        const model::Pose& left = it->second.pose;
        double dist = (left.position - expected->position).norm();
        double angle = left.rotation.angularDistance(expected->rotation);
        if (dist > 1e-3 || angle > M_PI / 180) {
          Diagnostic& d =
              s.diags.Report(DiagCode::kModelPoseMismatch, at,
                             Quote(p.instance.path) + " expects " + Quote(rm.bound) + " " +
                                 FormatSignificant(dist * 1000, 4) + " mm and " +
                                 FormatSignificant(angle * 180 / M_PI, 4) +
                                 " deg away from where " + Quote(it->second.by) + " leaves it");
          d.notes.push_back({it->second.loc, Quote(it->second.by) + " leaves it here"});
        }
      }
    }
    if (std::optional<model::Pose> end = eval(m->end_pose))
      s.model_end[rm.bound] = ModelEnd{*end, p.instance.path, at};
  }
}

}  // namespace tcc::resolve::resolver
