// The transfer paths in the glTF scene and the HTML report (spec/report.md): one unlit line
// node per path with its points (repeats dropped, a path of one point left out), a material
// per kind of move, and a Transfers table and drawing with escaped names.
#include <cstdint>
#include <cstring>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tcc/emit/gltf_writer.h"
#include "tcc/emit/report_writer.h"

#include "../test_meshes.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

model::Project TwoBoxes() {
  model::Project p;
  p.name = "two boxes";
  p.meshes.push_back(testing::MakeBox(0.1, 0.1, 0.05));
  for (const char* name : {"base", "block"}) {
    model::Part part;
    part.name = name;
    part.mesh.emplace();
    part.mesh->mesh_index = 0;
    p.parts.push_back(part);
  }
  p.parts[1].pose.position = model::Vec3(0, 0, 0.05);
  p.parts[1].start = model::Pose{model::Vec3(0.3, 0, 0), Eigen::Quaterniond::Identity()};
  return p;
}

nlohmann::json GlbJson(const std::string& glb) {
  REQUIRE(glb.size() > 20);
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  REQUIRE(glb.compare(16, 4, "JSON") == 0);
  return nlohmann::json::parse(glb.substr(20, length));
}

const nlohmann::json* Node(const nlohmann::json& doc, const std::string& name) {
  for (const nlohmann::json& n : doc["nodes"])
    if (n.value("name", "") == name) return &n;
  return nullptr;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("scene.glb draws each transfer path as a line of its points") {
  model::Project p = TwoBoxes();
  std::vector<emit::PathLine> paths = {
      {"transfer put/pregrasp", false, {{0, 0, 0.4}, {0.3, 0, 0.4}, {0.3, 0, 0.4}, {0.3, 0, 0.1}}},
      {"transfer put/above_place", true, {{0.3, 0, 0.1}, {0.15, 0.2, 0.3}, {0, 0, 0.2}}},
      {"transfer put/nowhere", true, {{0.1, 0.1, 0.1}, {0.1, 0.1, 0.1}}},
  };
  std::string error;
  nlohmann::json doc = GlbJson(emit::WriteGlb(p, paths, &error));
  REQUIRE(error.empty());
  const nlohmann::json* group = Node(doc, "transfers");
  REQUIRE(group);
  CHECK((*group)["children"].size() == 2);  // the path of one distinct point is left out
  CHECK_FALSE(Node(doc, "transfer put/nowhere"));
  std::vector<int> materials;
  for (auto [name, points] :
       {std::pair{"transfer put/pregrasp", 3}, {"transfer put/above_place", 3}}) {
    const nlohmann::json* n = Node(doc, name);
    REQUIRE(n);
    const nlohmann::json& prim = doc["meshes"][(*n)["mesh"].get<int>()]["primitives"][0];
    CHECK(prim["mode"] == 1);  // LINES
    const nlohmann::json& pos = doc["accessors"][prim["attributes"]["POSITION"].get<int>()];
    CHECK(pos["count"] == points);  // the repeated point is dropped
    CHECK(pos.contains("min"));
    CHECK(doc["accessors"][prim["indices"].get<int>()]["count"] == 2 * (points - 1));
    materials.push_back(prim["material"]);
    const nlohmann::json& m = doc["materials"][prim["material"].get<int>()];
    CHECK(m["extensions"].contains("KHR_materials_unlit"));
  }
  CHECK(materials[0] != materials[1]);  // empty and carrying differ
  CHECK(doc["materials"].size() == 2 + 2);

  // Without paths: no group, no path materials.
  nlohmann::json bare = GlbJson(emit::WriteGlb(p, {}, &error));
  CHECK_FALSE(Node(bare, "transfers"));
  CHECK(bare["materials"].size() == 2);
}

TEST_CASE("report.html lists the transfers and draws the found paths") {
  model::Project p = TwoBoxes();
  model::ResolvedProgram program;
  emit::ReportInput in;
  in.project = &p;
  in.program = &program;
  SECTION("none") {
    std::string html = emit::WriteReportHtml(in);
    CHECK(html.find("<h2 id=\"transfers\">Transfers</h2>\n<p class=\"muted\">no transfers</p>") !=
          std::string::npos);
  }
  SECTION("straight, planned and not planned") {
    emit::ReportTransfer straight{1,
                                  "put<1>",
                                  "pregrasp",
                                  "",
                                  emit::ReportTransfer::Kind::kStraight,
                                  0,
                                  0.3,
                                  0.3,
                                  {{0, 0, 0.4}, {0.3, 0, 0.4}}};
    emit::ReportTransfer planned{1,
                                 "put<1>",
                                 "above_place",
                                 "block",
                                 emit::ReportTransfer::Kind::kPlanned,
                                 1,
                                 0.52,
                                 0.3162,
                                 {{0.3, 0, 0.1}, {0.15, 0.2, 0.3}, {0, 0, 0.2}}};
    emit::ReportTransfer unknown{2, "look", "pregrasp", "",
                                 emit::ReportTransfer::Kind::kNotPlanned};
    in.transfers = {straight, planned, unknown};
    std::string html = emit::WriteReportHtml(in);
    CHECK(html.find("<tr><td>1</td><td>put&lt;1&gt;</td><td>pregrasp</td><td>—</td><td>straight</"
                    "td><td>0</td><td>300.0</td><td>300.0</td></tr>") != std::string::npos);
    CHECK(html.find("<tr><td>1</td><td>put&lt;1&gt;</td><td>above_place</td><td>block</td><td>"
                    "planned</td><td>1</td><td>520.0</td><td>316.2</td></tr>") !=
          std::string::npos);
    CHECK(html.find("<td>look</td><td>pregrasp</td><td>—</td><td>not planned") !=
          std::string::npos);
    CHECK(html.find("put<1>") == std::string::npos);  // escaped everywhere, the SVG's titles too
    size_t svg = html.find("<svg", html.find("id=\"transfers\""));
    REQUIRE(svg != std::string::npos);
    std::string drawing = html.substr(svg, html.find("</svg>", svg) - svg);
    CHECK(Count(drawing, "<polyline ") == 4);  // two paths, two views
    // Footprints: base and block assembled, block at its start.
    CHECK(Count(drawing, "assembled</title></rect>") == 2 * 2);
    CHECK(Count(drawing, "at its start</title></rect>") == 1 * 2);
  }
}
