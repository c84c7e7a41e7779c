// Real third-party files from ../shared/data (ARBench exports made with FreeCAD, meshes of
// public assemblies). They are never copied into the repository; the tests skip without them.
#include <filesystem>

#include <catch2/catch.hpp>

#include "tcc/load/arbench.h"
#include "tcc/load/mesh.h"
#include "tcc/support/file_system.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file
namespace fs = std::filesystem;

namespace {
const std::string kData = TCC_SHARED_DATA;

bool Present(const std::string& rel) {
  if (fs::exists(kData + "/" + rel)) return true;
  WARN("skipped: " << kData << "/" << rel << " is not present");
  return false;
}

std::optional<load::ArbenchPart> LoadPart(const std::string& rel, SourceManager& sm,
                                          DiagnosticEngine& diags) {
  RealFileSystem real;
  FileId f = sm.AddBuffer(rel, real.ReadFile(kData + "/" + rel).contents);
  return load::LoadArbenchPart(sm, f, diags);
}

SourceLoc Ref() {
  SourceLoc l;
  l.file = 1;
  l.line = 1;
  return l;
}
}  // namespace

TEST_CASE("real ARBench exports load without diagnostics", "[load][shared]") {
  if (!Present("arbench/generated/plate.json")) return;
  SourceManager sm;
  testing::DiagCapture diags;
  auto plate = LoadPart("arbench/generated/plate.json", sm, diags);
  auto peg = LoadPart("arbench/generated/peg.json", sm, diags);
  REQUIRE(plate);
  REQUIRE(peg);
  CHECK(plate->features.size() == 6);
  CHECK(peg->features.size() == 4);
  // The peg is placed at x = 200 mm: its cylinder centre comes out part-local.
  for (const auto& f : peg->features) {
    if (f.name == "peg_axis_tip") {
      CHECK(f.primitive.kind == model::PrimitiveKind::kCylinder);
      CHECK(f.primitive.center.norm() == Approx(0).margin(1e-9));
      CHECK(f.primitive.radius == Approx(0.00495));
    }
  }
  CHECK(peg->info.symmetry_axis);
  CHECK(peg->info.principal_axes[2].z() == Approx(1).margin(1e-6));
}

TEST_CASE("real ARBench meshes and placements load", "[load][shared]") {
  if (!Present("arbench/generated/meshes/plate/full.stl")) return;
  RealFileSystem real;
  testing::DiagCapture diags;
  for (const char* name : {"plate", "peg"}) {
    auto mesh = load::LoadMesh(real, kData + "/arbench/generated/meshes/" + name + "/full.stl",
                               1e-3, Ref(), diags);
    REQUIRE(mesh);
    CHECK(mesh->closed());
    SourceManager sm;
    FileId f = sm.AddBuffer(
        "placements.csv",
        real.ReadFile(kData + "/arbench/generated/meshes/" + name + "/placements.csv").contents);
    auto rows = load::LoadPlacementsCsv(sm, f, diags);
    REQUIRE(rows);
    CHECK(rows->count(name) == 1);
  }
}

TEST_CASE("meshes of public assemblies load", "[load][shared]") {
  if (!Present("assemblies")) return;
  RealFileSystem real;
  size_t loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kData + "/assemblies")) {
    std::string ext = entry.path().extension().string();
    if (ext != ".obj" && ext != ".stl") continue;
    testing::DiagCapture diags;
    auto mesh = load::LoadMesh(real, entry.path().string(), 1e-3, Ref(), diags);
    INFO(entry.path().string());
    REQUIRE(mesh);
    CHECK(mesh->triangles.size() > 10);
    // Third-party meshes may be open or have zero-area triangles: warnings, never errors.
    for (const Diagnostic& d : diags.TakeAll()) CHECK(d.severity < Severity::kError);
    ++loaded;
  }
  CHECK(loaded >= 10);
}
