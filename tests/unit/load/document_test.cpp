#include "tcc/load/document.h"

#include <catch2/catch.hpp>

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {
struct Parsed {
  SourceManager sm;
  testing::DiagCapture diags;
  std::optional<model::Node> node;
};
std::unique_ptr<Parsed> Yaml(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  FileId f = p->sm.AddBuffer("t.yaml", text);
  p->node = load::ParseYaml(p->sm, f, p->diags);
  return p;
}
std::unique_ptr<Parsed> Json(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  FileId f = p->sm.AddBuffer("t.json", text);
  p->node = load::ParseJson(p->sm, f, p->diags);
  return p;
}
}  // namespace

TEST_CASE("yaml nodes carry 1-based positions, key paths and lengths", "[load]") {
  auto p = Yaml("a: 1\nparts:\n  housing: {cad: \"x.json\"}\n");
  REQUIRE(p->node);
  const model::Node* cad = p->node->Find("parts")->Find("housing")->Find("cad");
  REQUIRE(cad);
  CHECK(cad->loc.line == 3);
  CHECK(cad->loc.column == 18);
  CHECK(cad->loc.length == 8);  // with the quotes
  CHECK(cad->quoted);
  CHECK(cad->loc.path == "/parts/housing/cad");
  const model::Node& key = p->node->keys[1];
  CHECK(key.scalar == "parts");
  CHECK(key.loc.line == 2);
  CHECK(key.loc.column == 1);
}

TEST_CASE("duplicate keys are errors with a note at the first", "[load]") {
  auto p = Yaml("a: 1\nb: 2\na: 3\n");
  REQUIRE(p->node);
  Diagnostic d = p->diags.Expect(DiagCode::kDuplicateKey, "'a'");
  CHECK(d.loc.line == 3);
  REQUIRE(d.notes.size() == 1);
  CHECK(d.notes[0].loc.line == 1);
  CHECK(p->node->Find("a")->scalar == "1");
}

TEST_CASE("yaml syntax errors have a position", "[load]") {
  auto p = Yaml("a: [1, 2\nb: 3\n");
  CHECK_FALSE(p->node);
  CHECK(p->diags.Expect(DiagCode::kYamlSyntax).loc.line >= 1);
}

TEST_CASE("alias expansion is bounded", "[load]") {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  const char* names = "abcdefghij";
  for (int i = 1; i < 10; ++i) {
    bomb += std::string(1, names[i]) + ": &" + names[i] + " [";
    for (int k = 0; k < 10; ++k) bomb += std::string(k ? ", *" : "*") + names[i - 1];
    bomb += "]\n";
  }
  auto p = Yaml(bomb);
  CHECK_FALSE(p->node);
  p->diags.Expect(DiagCode::kDocumentTooLarge);
}

TEST_CASE("deep nesting is a diagnostic, not a stack overflow", "[load]") {
  auto p = Yaml(std::string(100000, '[') + std::string(100000, ']'));
  CHECK_FALSE(p->node);
  p->diags.Expect(DiagCode::kNestingTooDeep);
}

TEST_CASE("strict json: NaN, trailing commas and comments are errors at their position", "[load]") {
  auto p = Json("{\n  \"a\": NaN\n}\n");
  CHECK_FALSE(p->node);
  CHECK(p->diags.Expect(DiagCode::kJsonSyntax, "NaN").loc.line == 2);
  auto trailing = Json("[1, 2,]");
  CHECK_FALSE(trailing->node);
  trailing->diags.Expect(DiagCode::kJsonSyntax, "trailing comma");
  auto comment = Json("// c\n{}");
  CHECK_FALSE(comment->node);
  comment->diags.Expect(DiagCode::kJsonSyntax, "unexpected '/'");
  auto after = Json("{\"a\": 1} x");
  CHECK_FALSE(after->node);
  after->diags.Expect(DiagCode::kJsonSyntax, "after the document's value");
}

TEST_CASE("json is read into a located tree with quoted strings", "[load]") {
  auto p = Json("{\"label\": \"peg\",\n \"volume\": 2.3e-06, \"n\": [1, -0.0]}");
  REQUIRE(p->node);
  CHECK(p->node->Find("label")->quoted);
  CHECK_FALSE(p->node->Find("volume")->quoted);
  CHECK(p->node->Find("volume")->loc.line == 2);
  CHECK(p->node->Find("n")->size() == 2);
}

TEST_CASE("json duplicate keys are reported", "[load]") {
  auto p = Json("{\"a\": 1, \"a\": 2}");
  REQUIRE(p->node);
  p->diags.Expect(DiagCode::kDuplicateKey, "'a'");
}
