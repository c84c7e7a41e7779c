// Parts that instantiate a model master (`master:`) take the master's frames, as features,
// and its mesh unless they give their own (spec/skills.md "Model masters").
#include <algorithm>

#include "tcc/model/expr_lang.h"
#include "tcc/support/strings.h"

#include "loader_state.h"

namespace tcc::load::loader {

namespace {

// teachingPlugin frames: "origin + [x, y, z, R, P, Y]" (metres, degrees).
bool EvalMasterFrame(LoaderState& s, const model::MasterFrame& f, model::Pose* out) {
  auto e = model::ParseExpr(f.value, s.diags);
  if (!e) return false;
  model::Symbol origin{model::Type{model::ValueKind::kPose, {}, false},
                       model::Value::MakePose(model::Pose{}), false, "origin"};
  model::SymbolLookup lookup = [&](std::string_view n) -> const model::Symbol* {
    return n == "origin" ? &origin : nullptr;
  };
  model::CheckOptions o;
  o.dialect = model::Dialect::kTeaching;
  o.known_names = {"origin"};
  if (!model::CheckExpr(*e, f.value, lookup, o, s.diags)) return false;
  std::optional<model::Value> v = model::EvalExpr(*e, lookup, model::Dialect::kTeaching);
  if (!v || v->type.kind != model::ValueKind::kPose) {
    s.diags.Report(DiagCode::kExprTypeMismatch, f.value.loc,
                   "frame " + Quote(f.name) + " must be a pose");
    return false;
  }
  *out = v->pose;
  return true;
}

}  // namespace

void ApplyMasters(LoaderState& s) {
  for (model::Part& part : s.project.parts) {
    if (part.master.empty()) continue;
    const model::ModelMaster* master = s.project.FindMaster(part.master);
    if (!master) {
      std::vector<std::string> names;
      for (const auto& m : s.project.masters) names.push_back(m.name);
      std::string guess = ClosestMatch(part.master, names);
      s.diags.Report(DiagCode::kUnknownBinding, part.master_loc,
                     "part " + Quote(part.name) + " instantiates unknown model master " +
                         Quote(part.master) +
                         (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      continue;
    }
    if (part.features.empty()) {
      for (const model::MasterFrame& f : master->frames) {
        model::Feature feat;
        feat.name = f.name;
        feat.loc = f.loc;
        if (f.value.literal && f.value.literal->type.kind == model::ValueKind::kPose) {
          feat.frame = f.value.literal->pose;
        } else if (!EvalMasterFrame(s, f, &feat.frame)) {
          continue;
        }
        part.features.push_back(std::move(feat));
      }
      std::sort(part.features.begin(), part.features.end(),
                [](const model::Feature& a, const model::Feature& b) { return a.name < b.name; });
    }
    if (!part.mesh && !master->file.empty()) {
      Node ref;
      ref.kind = Node::Kind::kScalar;
      ref.scalar = master->file;
      ref.loc = master->loc;
      ReadMeshRef(s, ref, part, master->loc.file);
    }
  }
}

}  // namespace tcc::load::loader
