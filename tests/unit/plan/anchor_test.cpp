// Anchoring: ontology is-a, the assignment against brute force on random instances, the
// unserved report, and grid placement (non-overlap, clearance, capacity).
#include "tcc/plan/anchor.h"

#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

#include "../diag_capture.h"
#include "stn_test_util.h"

using namespace tcc;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::plan;  // NOLINT(google-build-using-namespace): test file
using model::Anchoring;
using model::Footprint;
using model::Location;
using model::Vec3;

namespace {

// part -> {connector -> {rj45, usb_a, hdmi}, gear -> {red, blue}}
model::Ontology TestOntology() {
  model::Ontology o;
  auto add = [&](const char* name, int parent) {
    int index = static_cast<int>(o.nodes.size());
    o.nodes.push_back({name, {}, parent, {}});
    if (parent >= 0) o.nodes[parent].children.push_back(index);
    return index;
  };
  int part = add("part", -1);
  int connector = add("connector", part);
  add("rj45", connector);
  add("usb_a", connector);
  add("hdmi", connector);
  int gear = add("gear", part);
  add("red", gear);
  add("blue", gear);
  return o;
}

Location Area(double cx, double cy, double sx, double sy, double clearance = 0) {
  Location l;
  l.kind = Location::Kind::kArea;
  l.center = Vec3(cx, cy, 0);
  l.size = Vec3(sx, sy, 0);
  l.clearance = clearance;
  return l;
}

struct Brute {
  bool complete = false;
  double cost = kForbidden;
  int max_served = 0;
};

Brute BruteForce(const CostMatrix& m) {
  Brute out;
  std::vector<char> used(m.cols, 0);
  std::function<void(int, double, int)> go = [&](int r, double cost, int served) {
    if (r == m.rows) {
      out.max_served = std::max(out.max_served, served);
      if (served == m.rows && cost < out.cost) {
        out.cost = cost;
        out.complete = true;
      }
      return;
    }
    go(r + 1, cost, served);
    for (int c = 0; c < m.cols; ++c) {
      if (used[c] || m(r, c) == kForbidden) continue;
      used[c] = 1;
      go(r + 1, cost + m(r, c), served + 1);
      used[c] = 0;
    }
  };
  go(0, 0.0, 0);
  return out;
}

model::PerceivedPart Perceived(const char* name, const char* type, Vec3 position) {
  model::PerceivedPart p;
  p.name = name;
  p.type = type;
  p.pose.position = position;
  return p;
}

}  // namespace

TEST_CASE("ontology is-a and leaves", "[plan][anchor]") {
  model::Ontology o = TestOntology();
  int part = o.Find("part"), connector = o.Find("connector"), rj45 = o.Find("rj45");
  int red = o.Find("red"), gear = o.Find("gear");
  CHECK(o.IsA(rj45, rj45));
  CHECK(o.IsA(rj45, connector));
  CHECK(o.IsA(rj45, part));
  CHECK_FALSE(o.IsA(connector, rj45));
  CHECK_FALSE(o.IsA(red, connector));
  CHECK(o.IsA(red, gear));
  CHECK(o.IsLeaf(rj45));
  CHECK_FALSE(o.IsLeaf(gear));
  CHECK(o.LeavesUnder(connector) == std::vector<std::string>{"rj45", "usb_a", "hdmi"});
  CHECK(o.LeavesUnder(part).size() == 5);
  CHECK(o.Find("nothing") == -1);
}

TEST_CASE("satisfies: type and location", "[plan][anchor]") {
  model::Ontology o = TestOntology();
  Location bench = Area(0, 0, 1, 1);
  CHECK(Satisfies(o, o.Find("rj45"), Vec3(0.4, -0.4, 5), o.Find("connector"), bench) ==
        PairFit::kFits);
  CHECK(Satisfies(o, o.Find("rj45"), Vec3(0.6, 0, 0), o.Find("connector"), bench) ==
        PairFit::kOutside);
  CHECK(Satisfies(o, o.Find("red"), Vec3(0, 0, 0), o.Find("connector"), bench) ==
        PairFit::kWrongType);
  Location pose;
  pose.kind = Location::Kind::kPose;
  CHECK(Satisfies(o, o.Find("red"), Vec3(100, 0, 0), o.Find("gear"), pose) == PairFit::kFits);
  Location box;
  box.kind = Location::Kind::kVolume;
  box.size = Vec3(1, 1, 0.2);
  CHECK(box.Contains(Vec3(0, 0, 0.1)));
  CHECK_FALSE(box.Contains(Vec3(0, 0, 0.2)));
}

TEST_CASE("anchoring equals brute force on random instances", "[plan][anchor][property]") {
  plan::testing::Rng rng{2026};
  model::Ontology o = TestOntology();
  std::vector<std::string> leaves = o.LeavesUnder(0);
  int complete = 0, incomplete = 0;
  for (int trial = 0; trial < 400; ++trial) {
    model::Project project;
    project.ontology = o;
    int templates = rng.Int(0, 6), perceived = rng.Int(0, 8);
    for (int i = 0; i < templates; ++i) {
      model::PartTemplate t;
      t.name = "t" + std::to_string(i);
      t.type = o.nodes[rng.Int(0, static_cast<int>(o.nodes.size()) - 1)].name;
      if (rng.Chance(30)) {
        t.location.kind = Location::Kind::kPose;
        t.location.pose.position = Vec3(rng.Int(0, 10) * 0.1, rng.Int(0, 10) * 0.1, 0);
      } else {
        t.location = Area(rng.Int(0, 10) * 0.1, rng.Int(0, 10) * 0.1, rng.Int(1, 8) * 0.1,
                          rng.Int(1, 8) * 0.1);
      }
      project.templates.push_back(t);
    }
    model::WorldModel world;
    for (int j = 0; j < perceived; ++j) {
      model::PerceivedPart p;
      p.name = "p" + std::to_string(j);
      p.type = leaves[rng.Int(0, static_cast<int>(leaves.size()) - 1)];
      p.pose.position = Vec3(rng.Int(0, 20) * 0.05, rng.Int(0, 20) * 0.05, 0);
      world.parts.push_back(p);
    }
    CostMatrix costs = AnchorCosts(o, project.templates, world);
    Brute brute = BruteForce(costs);
    tcc::testing::DiagCapture diags;
    std::optional<Anchoring> a = Anchor(project, world, diags);
    REQUIRE(a);
    REQUIRE(a->complete == brute.complete);
    if (a->complete) {
      ++complete;
      CHECK(a->cost == Approx(brute.cost).margin(1e-9));
      CHECK(diags.error_count() == 0);
      std::vector<char> used(perceived, 0);
      double sum = 0;
      for (int i = 0; i < templates; ++i) {
        int j = a->templates[i].perceived;
        REQUIRE(j >= 0);
        CHECK_FALSE(used[j]);
        used[j] = 1;
        REQUIRE(costs(i, j) != kForbidden);
        sum += costs(i, j);
      }
      CHECK(sum == Approx(a->cost).margin(1e-9));
    } else {
      ++incomplete;
      CHECK(a->shortfall == templates - brute.max_served);
      CHECK(static_cast<int>(a->unserved.size()) >= a->shortfall);
      CHECK(diags.error_count() == a->unserved.size());
      for (int i : a->unserved) {
        diags.Expect(DiagCode::kAnchorIncomplete,
                     "template 't" + std::to_string(i) + "' cannot be served");
      }
      // Each unserved template together with its group can use too few parts.
      CHECK(static_cast<int>(a->usable.size()) ==
            static_cast<int>(a->unserved.size()) - a->shortfall);
    }
  }
  CHECK(complete > 50);
  CHECK(incomplete > 50);
}

TEST_CASE("anchoring prefers the nearest of equal candidates and reports what is missing",
          "[plan][anchor]") {
  model::Project project;
  project.ontology = TestOntology();
  model::PartTemplate t;
  t.name = "plug";
  t.type = "connector";
  t.location = Area(0, 0, 1, 1);
  project.templates.push_back(t);
  t.name = "gear";
  t.type = "red";
  project.templates.push_back(t);
  model::WorldModel world;
  world.parts.push_back(Perceived("far", "hdmi", Vec3(0.4, 0, 0)));
  world.parts.push_back(Perceived("near", "rj45", Vec3(0.1, 0, 0)));
  world.parts.push_back(Perceived("red_out", "red", Vec3(2, 0, 0)));
  tcc::testing::DiagCapture diags;
  std::optional<Anchoring> a = Anchor(project, world, diags);
  REQUIRE(a);
  CHECK_FALSE(a->complete);
  REQUIRE(a->unserved == std::vector<int>{1});
  REQUIRE(diags.error_count() == 1);
  Diagnostic d = diags.Expect(DiagCode::kAnchorIncomplete, "template 'gear'");
  CHECK(d.message ==
        "template 'gear' cannot be served: no perceived part of type 'red' lies inside its area");
  REQUIRE(d.notes.size() == 3);
  CHECK(d.notes[0].message.find("'red_out' (red) was perceived 2 m away: outside its area") == 0);

  world.parts[2].pose.position = Vec3(0.3, 0.3, 0);
  tcc::testing::DiagCapture ok;
  a = Anchor(project, world, ok);
  REQUIRE(a);
  CHECK(a->complete);
  CHECK(a->templates[0].perceived == 1);
  CHECK(a->cost == Approx(0.1 + std::sqrt(0.18)));
}

TEST_CASE("grid placement: footprints do not overlap and keep the clearance",
          "[plan][anchor][property]") {
  plan::testing::Rng rng{7};
  int placed = 0, full = 0;
  for (int trial = 0; trial < 300; ++trial) {
    double c = rng.Int(0, 4) * 0.005;
    Location area = Area(rng.Int(-5, 5) * 0.1, rng.Int(-5, 5) * 0.1, rng.Int(2, 30) * 0.01,
                         rng.Int(2, 30) * 0.01, c);
    int n = rng.Int(1, 12);
    std::vector<Footprint> fp;
    for (int k = 0; k < n; ++k) fp.push_back({rng.Int(5, 40) * 0.001, rng.Int(5, 40) * 0.001});
    std::optional<GridPlacement> g = PlaceOnGrid(area, fp);
    if (!g) {
      ++full;
      std::optional<GridPlacement> empty = PlaceOnGrid(area, {});
      REQUIRE(empty);
      continue;
    }
    ++placed;
    REQUIRE(g->positions.size() == fp.size());
    const double eps = 1e-9;
    for (int k = 0; k < n; ++k) {
      const Vec3& p = g->positions[k];
      CHECK(p.x() - fp[k].x / 2 >= area.center.x() - area.size.x() / 2 + c - eps);
      CHECK(p.x() + fp[k].x / 2 <= area.center.x() + area.size.x() / 2 - c + eps);
      CHECK(p.y() - fp[k].y / 2 >= area.center.y() - area.size.y() / 2 + c - eps);
      CHECK(p.y() + fp[k].y / 2 <= area.center.y() + area.size.y() / 2 - c + eps);
      for (int l = 0; l < k; ++l) {
        const Vec3& q = g->positions[l];
        double gap_x = std::abs(p.x() - q.x()) - (fp[k].x + fp[l].x) / 2;
        double gap_y = std::abs(p.y() - q.y()) - (fp[k].y + fp[l].y) / 2;
        CHECK(std::max(gap_x, gap_y) >= c - eps);
      }
    }
    // Deterministic: the same input gives the same grid.
    CHECK(PlaceOnGrid(area, fp)->positions == g->positions);
  }
  CHECK(placed > 50);
  CHECK(full > 20);
}

TEST_CASE("grid placement: exact fit and a volume's floor", "[plan][anchor]") {
  // 3 cells of 0.02 with 0.01 clearance need 3 * 0.02 + 4 * 0.01 = 0.1.
  Location area = Area(0, 0, 0.1, 0.04, 0.01);
  std::optional<GridPlacement> g = PlaceOnGrid(area, {{0.02, 0.02}, {0.02, 0.02}, {0.01, 0.01}});
  REQUIRE(g);
  CHECK(g->columns == 3);
  CHECK(g->rows == 1);
  CHECK(g->positions[0].x() == Approx(-0.03));
  CHECK(g->positions[2].x() == Approx(0.03));
  CHECK_FALSE(PlaceOnGrid(area, std::vector<Footprint>(4, {0.02, 0.02})));
  Location box = area;
  box.kind = Location::Kind::kVolume;
  box.center = Vec3(0, 0, 0.5);
  box.size = Vec3(0.1, 0.04, 0.2);
  g = PlaceOnGrid(box, {{0.02, 0.02}});
  REQUIRE(g);
  CHECK(g->positions[0].z() == Approx(0.4));
}
