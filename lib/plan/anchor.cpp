// Anchoring (seed 002, spec/anchor.md): feasible pairs, the exact assignment, the report of
// what cannot be served, and the placement of area goals.
#include "tcc/plan/anchor.h"

#include <algorithm>
#include <numeric>

#include "tcc/support/strings.h"

namespace tcc::plan {

using model::Anchoring;
using model::Footprint;
using model::Location;
using model::PartTemplate;

PairFit Satisfies(const model::Ontology& ontology, int perceived_type, const model::Vec3& position,
                  int template_type, const Location& location) {
  if (perceived_type < 0 || template_type < 0 || !ontology.IsA(perceived_type, template_type))
    return PairFit::kWrongType;
  return location.Contains(position) ? PairFit::kFits : PairFit::kOutside;
}

CostMatrix AnchorCosts(const model::Ontology& ontology, const std::vector<PartTemplate>& templates,
                       const model::WorldModel& world) {
  int rows = static_cast<int>(templates.size());
  int cols = static_cast<int>(world.parts.size());
  CostMatrix costs(rows, cols, kForbidden);
  std::vector<int> types(cols);
  for (int j = 0; j < cols; ++j) types[j] = ontology.Find(world.parts[j].type);
  for (int i = 0; i < rows; ++i) {
    const PartTemplate& t = templates[i];
    int type = ontology.Find(t.type);
    model::Vec3 ref = t.location.Reference();
    for (int j = 0; j < cols; ++j) {
      const model::Vec3& p = world.parts[j].pose.position;
      if (Satisfies(ontology, types[j], p, type, t.location) == PairFit::kFits)
        costs(i, j) = (p - ref).norm();
    }
  }
  return costs;
}

namespace {

std::string Meters(double d) { return FormatSignificant(d, 3) + " m"; }

std::string WhereText(const Location& loc) {
  std::string kind = loc.kind == Location::Kind::kVolume ? "volume" : "area";
  if (!loc.layout_name.empty()) return kind + " " + Quote(loc.layout_name);
  return "its " + kind;
}

std::string QuotedList(const std::vector<std::string>& names) {
  std::vector<std::string> q;
  for (const std::string& n : names) q.push_back(Quote(n));
  if (q.size() <= 1) return q.empty() ? "" : q[0];
  std::string last = q.back();
  q.pop_back();
  return Join(q, ", ") + " and " + last;
}

// Notes on the perceived parts nearest to template \p row and why each does (not) serve it.
void AddNearbyNotes(Diagnostic& d, const model::Project& project, const model::WorldModel& world,
                    int row, const CostMatrix& costs) {
  const PartTemplate& t = project.templates[row];
  if (world.parts.empty()) {
    d.notes.push_back({world.loc, "the world file " + Quote(world.path) + " perceives no parts"});
    return;
  }
  model::Vec3 ref = t.location.Reference();
  std::vector<int> order(world.parts.size());
  std::iota(order.begin(), order.end(), 0);
  auto dist = [&](int j) { return (world.parts[j].pose.position - ref).norm(); };
  int type = project.ontology.Find(t.type);
  // Parts of a fitting type first (they say where the template looked), then by distance.
  auto wrong_type = [&](int j) {
    const model::PerceivedPart& p = world.parts[j];
    return Satisfies(project.ontology, project.ontology.Find(p.type), p.pose.position, type,
                     t.location) == PairFit::kWrongType;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    bool wa = wrong_type(a), wb = wrong_type(b);
    return wa != wb ? wb : dist(a) < dist(b);
  });
  constexpr size_t kMaxNotes = 3;
  for (size_t k = 0; k < order.size() && k < kMaxNotes; ++k) {
    const model::PerceivedPart& p = world.parts[order[k]];
    std::string why;
    if (costs(row, order[k]) != kForbidden) {
      why = "it fits, but another template needs it";
    } else if (wrong_type(order[k])) {
      why = "not of type " + Quote(t.type);
    } else {
      why = "outside " + WhereText(t.location);
    }
    d.notes.push_back({p.loc, Quote(p.name) + " (" + p.type + ") was perceived " +
                                  Meters(dist(order[k])) + " away: " + why});
  }
}

void ReportUnserved(const model::Project& project, const model::WorldModel& world,
                    const CostMatrix& costs, const Anchoring& a, DiagnosticEngine& diags) {
  std::vector<std::string> group, usable;
  for (int i : a.unserved) group.push_back(project.templates[i].name);
  for (int j : a.usable) usable.push_back(world.parts[j].name);
  for (int i : a.unserved) {
    const PartTemplate& t = project.templates[i];
    bool any = false;
    for (size_t j = 0; j < world.parts.size(); ++j)
      any |= costs(i, static_cast<int>(j)) != kForbidden;
    std::string msg = "template " + Quote(t.name) + " cannot be served: ";
    if (!any) {
      msg += "no perceived part of type " + Quote(t.type);
      msg += t.location.is_region() ? " lies inside " + WhereText(t.location) : " was perceived";
    } else {
      msg += "templates " + QuotedList(group) + " can use only " + std::to_string(usable.size()) +
             " perceived part" + (usable.size() == 1 ? "" : "s") + " (" + QuotedList(usable) +
             "), so " + std::to_string(a.shortfall) + " of them " +
             (a.shortfall == 1 ? "goes" : "go") + " without a part";
    }
    Diagnostic& d = diags.Report(DiagCode::kAnchorIncomplete, t.loc, msg);
    AddNearbyNotes(d, project, world, i, costs);
  }
}

bool CheckWorldTypes(const model::Ontology& ontology, const model::WorldModel& world,
                     DiagnosticEngine& diags) {
  std::vector<std::string> names;
  for (const model::OntologyNode& n : ontology.nodes) names.push_back(n.name);
  bool ok = true;
  for (const model::PerceivedPart& p : world.parts) {
    int type = ontology.Find(p.type);
    if (type < 0) {
      std::string guess = ClosestMatch(p.type, names);
      diags.Report(DiagCode::kUnknownPartType, p.type_loc,
                   "perceived part " + Quote(p.name) + " has type " + Quote(p.type) +
                       ", which is not in the ontology" +
                       (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      ok = false;
    } else if (!ontology.IsLeaf(type)) {
      Diagnostic& d = diags.Report(
          DiagCode::kPerceivedTypeNotLeaf, p.type_loc,
          "perceived part " + Quote(p.name) + " has the generic type " + Quote(p.type) +
              "; a perceived part has a concrete type: " + QuotedList(ontology.LeavesUnder(type)));
      d.notes.push_back({ontology.nodes[type].loc, Quote(p.type) + " is defined here"});
      ok = false;
    }
  }
  return ok;
}

// The footprint of a template's part: given, else its mesh's or CAD bounding box.
std::optional<Footprint> FootprintOf(const model::Project& project, const PartTemplate& t) {
  if (t.footprint_x > 0) return Footprint{t.footprint_x, t.footprint_y};
  int index = project.FindPart(t.part);
  if (index < 0) return std::nullopt;
  const model::Part& part = project.parts[index];
  if (part.mesh && part.mesh->mesh_index >= 0) {
    const model::Mesh& m = project.meshes[part.mesh->mesh_index];
    model::Vec3 e = m.max - m.min;
    if (e.x() > 0 && e.y() > 0) return Footprint{e.x(), e.y()};
  }
  if (part.cad.present) {
    const auto& bb = part.cad.bounding_box;
    if (bb[1] > bb[0] && bb[3] > bb[2]) return Footprint{bb[1] - bb[0], bb[3] - bb[2]};
  }
  return std::nullopt;
}

bool SameRegion(const Location& a, const Location& b) {
  return a.kind == b.kind && a.center == b.center && a.size == b.size && a.clearance == b.clearance;
}

// Goal poses: precise goals as given; area and volume goals from the grid planner, one grid
// per region (templates in definition order).
bool PlaceGoals(const model::Project& project, Anchoring& a, DiagnosticEngine& diags) {
  bool ok = true;
  std::vector<bool> done(project.templates.size(), false);
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const PartTemplate& t = project.templates[i];
    if (!t.goal || done[i]) continue;
    if (t.goal->kind == Location::Kind::kPose) {
      a.templates[i].goal = t.goal->pose;
      continue;
    }
    if (!t.goal->is_region()) continue;
    std::vector<size_t> members;
    std::vector<Footprint> footprints;
    for (size_t k = i; k < project.templates.size(); ++k) {
      const PartTemplate& o = project.templates[k];
      if (done[k] || !o.goal || !SameRegion(*o.goal, *t.goal)) continue;
      done[k] = true;
      std::optional<Footprint> f = FootprintOf(project, o);
      if (!f) {
        diags.Report(DiagCode::kNoFootprint, o.goal->loc,
                     "template " + Quote(o.name) + " goes to " + WhereText(*o.goal) +
                         ", but part " + Quote(o.part) +
                         " has no mesh or CAD bounding box; give 'footprint: [x, y]'");
        ok = false;
        continue;
      }
      members.push_back(k);
      footprints.push_back(*f);
      a.templates[k].footprint = *f;
    }
    std::optional<GridPlacement> grid = PlaceOnGrid(*t.goal, footprints);
    if (!grid) {
      double cx = 0, cy = 0;
      for (const Footprint& f : footprints) cx = std::max(cx, f.x), cy = std::max(cy, f.y);
      double c = t.goal->clearance;
      int nx = std::max(0, static_cast<int>((t.goal->size.x() - c) / (cx + c) + 1e-9));
      int ny = std::max(0, static_cast<int>((t.goal->size.y() - c) / (cy + c) + 1e-9));
      diags.Report(
          DiagCode::kPlacementAreaFull, t.goal->loc,
          std::to_string(footprints.size()) + " parts go to " + WhereText(*t.goal) + ", but " +
              (nx * ny == 0
                   ? "none fits"
                   : "only " + std::to_string(nx * ny) + (nx * ny == 1 ? " fits" : " fit")) +
              ": cells of " + Meters(cx) + " x " + Meters(cy) + " (the largest footprint), " +
              Meters(c) + " apart and from the border");
      ok = false;
      continue;
    }
    for (size_t m = 0; m < members.size(); ++m) {
      model::Pose pose;
      pose.position = grid->positions[m];
      a.templates[members[m]].goal = pose;
    }
  }
  return ok;
}

}  // namespace

std::optional<Anchoring> Anchor(const model::Project& project, const model::WorldModel& world,
                                DiagnosticEngine& diags) {
  if (!CheckWorldTypes(project.ontology, world, diags)) return std::nullopt;
  Anchoring a;
  int rows = static_cast<int>(project.templates.size());
  int cols = static_cast<int>(world.parts.size());
  a.templates.resize(rows);
  CostMatrix costs = AnchorCosts(project.ontology, project.templates, world);
  // More templates than parts: forbidden padding columns make the rows the side that must be
  // covered, so the report names templates.
  int padded = std::max(rows, cols);
  CostMatrix square(rows, padded, kForbidden);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) square(i, j) = costs(i, j);
  AssignmentResult r = SolveAssignment(square);
  if (r.status == AssignmentStatus::kOptimal) {
    a.complete = true;
    a.cost = r.cost;
    for (int i = 0; i < rows; ++i) {
      a.templates[i].perceived = r.row_to_col[i];
      a.templates[i].distance = costs(i, r.row_to_col[i]);
    }
  } else {
    a.unserved = r.deficient;
    for (int j : r.reachable)
      if (j < cols) a.usable.push_back(j);
    a.shortfall = r.shortfall;
    ReportUnserved(project, world, costs, a, diags);
  }
  PlaceGoals(project, a, diags);
  return a;
}

model::Project ApplyAnchoring(const model::Project& project, const model::WorldModel& world,
                              const Anchoring& anchoring) {
  model::Project out = project;
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const model::PartTemplate& t = project.templates[i];
    const model::TemplateAnchor& ta = anchoring.templates[i];
    int index = out.FindPart(t.part);
    if (index < 0) continue;
    model::Part& part = out.parts[index];
    if (ta.perceived >= 0) {
      const model::PerceivedPart& p = world.parts[ta.perceived];
      part.start = p.pose;
      part.start_loc = p.pose_loc;
    }
    if (ta.goal) {
      part.pose = *ta.goal;
      part.pose_loc = t.goal->loc;
    }
  }
  return out;
}

}  // namespace tcc::plan
