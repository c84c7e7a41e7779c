// The one-pass JSON tree builder gives the same located trees as the YAML reader would (and
// reads surrogate pairs, which yaml-cpp rejects).
#include <catch2/catch.hpp>

#include "tcc/load/document.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

void Same(const model::Node& a, const model::Node& b) {
  INFO("at " << a.loc.path);
  REQUIRE(a.kind == b.kind);
  CHECK(a.scalar == b.scalar);
  CHECK(a.quoted == b.quoted);
  CHECK(a.loc.line == b.loc.line);
  CHECK(a.loc.column == b.loc.column);
  CHECK(a.loc.length == b.loc.length);
  CHECK(a.loc.path == b.loc.path);
  REQUIRE(a.items.size() == b.items.size());
  REQUIRE(a.keys.size() == b.keys.size());
  for (size_t i = 0; i < a.items.size(); ++i) Same(a.items[i], b.items[i]);
  for (size_t i = 0; i < a.keys.size(); ++i) Same(a.keys[i], b.keys[i]);
}

}  // namespace

TEST_CASE("JSON trees match the YAML reader's", "[load][json]") {
  const char* texts[] = {
      "{\"events\": [\"origin\", \"s1\"],\n \"constraints\": [{\"from\": \"s1\", \"to\": "
      "\"origin\","
      " \"min\": null, \"max\": -2.5e-3}]}",
      "[1, -0, 1E5, 2.50, true, false, null, \"\", {}, []]",
      "{\"a/b~c\": {\"x\": [[1], [2, {\"y\": \"z\"}]]}}",
      "\n\n  {\"tab\":\t\"t\\tq\\\"\\\\\\/\\n\", \"u\": \"caf\\u00e9\"}\n",
      "\"just a string\"",
      "42",
  };
  for (const char* text : texts) {
    INFO(text);
    SourceManager sm;
    testing::DiagCapture diags;
    FileId f = sm.AddBuffer("t.json", text);
    std::optional<model::Node> yaml = load::ParseYaml(sm, f, diags);
    std::optional<model::Node> json = load::ParseJson(sm, f, diags);
    REQUIRE(yaml);
    REQUIRE(json);
    Same(*yaml, *json);  // and diags, a DiagCapture, checks that neither reader reported
  }
}

TEST_CASE("JSON strings are decoded and duplicate keys keep the first", "[load][json]") {
  SourceManager sm;
  testing::DiagCapture diags;
  FileId f = sm.AddBuffer("t.json", "\xEF\xBB\xBF{\"k\": \"\\u00e9\\ud83d\\ude00\", \"k\": 2}");
  std::optional<model::Node> n = load::ParseJson(sm, f, diags);
  REQUIRE(n);
  REQUIRE(n->keys.size() == 1);
  CHECK(n->items[0].scalar == "\xC3\xA9\xF0\x9F\x98\x80");
  CHECK(diags.Expect(DiagCode::kDuplicateKey, "'k'").notes.size() == 1);
}

TEST_CASE("JSON nesting and size limits are diagnosed, not crashed on", "[load][json]") {
  SourceManager sm;
  testing::DiagCapture diags;
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  FileId f = sm.AddBuffer("deep.json", deep);
  CHECK(!load::ParseJson(sm, f, diags));
  diags.Expect(DiagCode::kNestingTooDeep);
  load::DocumentLimits limits;
  limits.max_nodes = 10;
  FileId g = sm.AddBuffer("big.json", "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]");
  CHECK(!load::ParseJson(sm, g, diags, limits));
  diags.Expect(DiagCode::kDocumentTooLarge, "more than 10 nodes");
}
