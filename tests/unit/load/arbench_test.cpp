#include "tcc/load/arbench.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "tcc/load/document.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {
// A part placed at x = 0.2 m, as in ARBench's generated peg.json: the primitive attributes
// include the placement, the featureplacement does not.
const char* kPeg = R"({
 "label": "peg",
 "placement": {"origin": [0.2, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
 "boundingbox": [-0.005, 0.005, -0.005, 0.005, 0.0, 0.03],
 "volume": 2.3e-06,
 "centerofmass": [0.0, 0.0, 0.015],
 "principalproperties": {"symmetryaxis": true, "symmetrypoint": false, "moments": [1, 1, 2],
   "firstaxisofinertia": [0.001, 0.0, 0.0], "secondaxisofinertia": [0.0, 0.001, 0.0],
   "thirdaxisofinertia": [0.0, 0.0, 0.001], "radiusofgyration": [9.0, 9.0, 3.5]},
 "features": {
  "tip": {"label": "tip", "placement": {"origin": [0.0, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "axis": [0.0, 0.0, 1.0], "radius": 0.005, "center": [0.2, 0.0, 0.0], "parameterrange": [0.0, 6.283, 0.0, 0.03],
   "part": "peg", "featureplacement": {"origin": [0.0, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "shapetype": "Face", "positioning": "PointOnCenterline"},
  "edge": {"label": "edge", "placement": {"origin": [0.0, 0.0, 0.01], "rotation": {"axis": [1.0, 0.0, 0.0], "angle": 3.141592653589793}},
   "radius": 0.005, "center": [0.2, 0.0, 0.0], "axis": [0.0, 0.0, 1.0], "paramerrange": [0.0, 6.283],
   "part": "peg", "featureplacement": {"origin": [0.0, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "shapetype": "Edge", "positioning": "Center"},
  "top": {"label": "top", "placement": {"origin": [0.0, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "axis": [0.0, 0.0, 1.0], "position": [0.2, 0.0, 0.03], "parameterrange": [-0.005, 0.005, -0.005, 0.005],
   "part": "peg", "featureplacement": {"origin": [0.0, 0.0, 0.03], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "shapetype": "Face", "positioning": "Center"},
  "corner": {"label": "corner", "placement": {"origin": [0.0, 0.0, 0.0], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "part": "peg", "featureplacement": {"origin": [0.0, 0.0, 0.03], "rotation": {"axis": [0.0, 0.0, 1.0], "angle": 0.0}},
   "shapetype": "Vertex", "positioning": "PickedPoint"}
 }
})";

struct Loaded {
  SourceManager sm;
  testing::DiagCapture diags;
  std::optional<load::ArbenchPart> part;
};

std::unique_ptr<Loaded> Load(const std::string& text) {
  auto l = std::make_unique<Loaded>();
  FileId f = l->sm.AddBuffer("p.json", text);
  l->part = load::LoadArbenchPart(l->sm, f, l->diags);
  return l;
}

const model::Feature* Find(const load::ArbenchPart& p, const std::string& name) {
  for (const auto& f : p.features) {
    if (f.name == name) return &f;
  }
  return nullptr;
}
}  // namespace

TEST_CASE("arbench: primitives are inferred from the keys present", "[load]") {
  auto l = Load(kPeg);
  REQUIRE(l->part);
  CHECK(Find(*l->part, "tip")->primitive.kind == model::PrimitiveKind::kCylinder);
  CHECK(Find(*l->part, "edge")->primitive.kind == model::PrimitiveKind::kCircle);
  CHECK(Find(*l->part, "top")->primitive.kind == model::PrimitiveKind::kPlane);
  CHECK(Find(*l->part, "corner")->primitive.kind == model::PrimitiveKind::kNone);
}

TEST_CASE("arbench: attributes are made part-local; featureplacement already is", "[load]") {
  auto l = Load(kPeg);
  REQUIRE(l->part);
  CHECK(l->part->placement.position.x() == Approx(0.2));
  const model::Feature* tip = Find(*l->part, "tip");
  CHECK(tip->primitive.center.norm() == Approx(0).margin(1e-12));
  CHECK(tip->primitive.radius == Approx(0.005));
  CHECK(tip->primitive.parameter_range.size() == 4);
  CHECK(Find(*l->part, "top")->primitive.position.z() == Approx(0.03));
  CHECK(Find(*l->part, "top")->frame.position.z() == Approx(0.03));
}

TEST_CASE("arbench: the frame is featureplacement * placement", "[load]") {
  auto l = Load(kPeg);
  const model::Feature* edge = Find(*l->part, "edge");
  CHECK(edge->frame.position.z() == Approx(0.01));
  // placement rotates pi about x: the frame's z points down.
  CHECK(edge->frame.ApplyDirection(model::Vec3::UnitZ()).z() == Approx(-1));
  CHECK(edge->primitive.parameter_range.size() == 2);  // read from 'paramerrange'
}

TEST_CASE("arbench: principal axes are normalised (the 1e-3 bug)", "[load]") {
  auto l = Load(kPeg);
  CHECK(l->part->info.principal_axes[2].norm() == Approx(1));
  CHECK(l->part->info.symmetry_axis);
  CHECK(l->part->info.bounding_box[5] == Approx(0.03));
}

TEST_CASE("arbench: features are sorted by name", "[load]") {
  auto l = Load(kPeg);
  REQUIRE(l->part->features.size() == 4);
  CHECK(l->part->features[0].name == "corner");
  CHECK(l->part->features[3].name == "top");
}

TEST_CASE("arbench: structural errors point at the offending key", "[load]") {
  auto l = Load(
      R"({"label": "x", "placement": {"origin": [0, 0], "rotation": {"axis": [0,0,1], "angle": 0}}, "features": {}})");
  CHECK(l->diags.Expect(DiagCode::kArbenchWrongType, "3 numbers, not 2").loc.column == 40);
}

TEST_CASE("placements.csv rows become poses", "[load]") {
  SourceManager sm;
  testing::DiagCapture diags;
  FileId f = sm.AddBuffer(
      "placements.csv",
      "Label,x [m],y [m],z "
      "[m],axis_x,axis_y,axis_z,angle\r\npeg,0.2,0.0,0.0,0.0,0.0,1.0,1.5707963267948966\r\n");
  auto rows = load::LoadPlacementsCsv(sm, f, diags);
  REQUIRE(rows);
  REQUIRE(rows->count("peg"));
  CHECK(rows->at("peg").position.x() == Approx(0.2));
  CHECK(rows->at("peg").ApplyDirection(model::Vec3::UnitX()).y() == Approx(1));
}
