// The STN read without a tree (ReadWellFormedStn) is the one ReadStn reads from the tree, and
// every document it declines is one where ReadStn has something to say (or reads the events
// after the constraints).
#include <catch2/catch.hpp>

#include "tcc/load/document.h"
#include "tcc/load/stn.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

void SameLoc(const SourceLoc& a, const SourceLoc& b) {
  CHECK(a.file == b.file);
  CHECK(a.line == b.line);
  CHECK(a.column == b.column);
  CHECK(a.length == b.length);
  CHECK(a.path == b.path);
}

void Same(const model::Stn& a, const model::Stn& b) {
  REQUIRE(a.events.size() == b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    CHECK(a.events[i].name == b.events[i].name);
    SameLoc(a.events[i].loc, b.events[i].loc);
  }
  REQUIRE(a.constraints.size() == b.constraints.size());
  for (size_t i = 0; i < a.constraints.size(); ++i) {
    const model::StnConstraint& x = a.constraints[i];
    const model::StnConstraint& y = b.constraints[i];
    INFO("constraint " << i);
    CHECK(x.from == y.from);
    CHECK(x.to == y.to);
    CHECK(x.min == y.min);
    CHECK(x.max == y.max);
    CHECK(x.origin == y.origin);
    SameLoc(x.loc, y.loc);
    SameLoc(x.min_loc, y.min_loc);
    SameLoc(x.max_loc, y.max_loc);
  }
}

}  // namespace

TEST_CASE("a well-formed STN is read without a tree, as ReadStn reads it", "[load][stn]") {
  const char* texts[] = {
      "{\"events\": [\"origin\", \"s1\", \"e1\"],\n \"constraints\": [\n"
      "  {\"from\": \"s1\", \"to\": \"e1\", \"min\": 2, \"max\": 4.5e0},\n"
      "  {\"to\": \"s1\", \"from\": \"origin\", \"max\": null},\n"
      "  {\"from\": \"e1\", \"to\": \"e1\"},\n"
      "  {\"from\": \"origin\", \"to\": \"e1\", \"min\": -1E-3, \"max\": 1000000000000}]}",
      "\xEF\xBB\xBF{\"events\": [\"o\"]}",
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\", \"to\": \"o\", \"min\": 1e-999}]}",
      "{\"events\": [\"o\", \"caf\\u00e9\", \"a/b~c\"], \"constraints\": []}",
      "{\"events\": [\"o\", \"x\"], \"constraints\": [{\"from\": \"caf\\u0065\", \"to\": \"x\"}],"
      " \"events2\": 1}",
  };
  for (const char* text : texts) {
    INFO(text);
    SourceManager sm;
    testing::DiagCapture diags;
    FileId f = sm.AddBuffer("t.json", text);
    std::optional<model::Node> root = load::ParseJson(sm, f, diags);
    REQUIRE(root);
    std::optional<model::Stn> tree = load::ReadStn(*root, diags);
    std::optional<model::Stn> direct = load::ReadWellFormedStn(sm, f);
    if (diags.size() > 0) {  // the last text: an unknown event and an unknown key
      CHECK(!direct);
      diags.Expect(DiagCode::kStnUnknownEvent);
      diags.Expect(DiagCode::kUnknownKey);
      continue;
    }
    REQUIRE(tree);
    REQUIRE(direct);
    Same(*tree, *direct);
  }
}

TEST_CASE("an STN with anything to report is left to ReadStn", "[load][stn]") {
  const char* texts[] = {
      "{\"events\": [\"o\"], \"events\": [\"p\"]}",                   // duplicate key
      "{\"events\": [\"o\", \"o\"]}",                                 // duplicate event
      "{\"events\": []}",                                             // no events
      "{\"events\": [\"o\", \"\"]}",                                  // empty name
      "{\"events\": [\"o\", 1]}",                                     // not a string
      "{\"constraints\": []}",                                        // no events
      "[\"o\"]",                                                      // not an object
      "{\"events\": [\"o\"], \"constraints\": {}}",                   // not a list
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\"}]}",  // no "to"
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\", \"to\": \"o\", \"min\": \"1\"}]}",
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\", \"to\": \"o\", \"max\": true}]}",
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\", \"to\": \"o\", \"mx\": 1}]}",
      "{\"events\": [\"o\"], \"constraints\": [[\"o\", \"o\"]]}",
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": \"o\", \"to\": \"o\", \"to\": \"o\"}]}",
      "{\"events\": [\"o\"], \"constraints\": [{\"from\": [\"o\"], \"to\": \"o\"}]}",
      "{\"events\": [\"o\"]",  // syntax error
  };
  for (const char* text : texts) {
    INFO(text);
    SourceManager sm;
    FileId f = sm.AddBuffer("t.json", text);
    CHECK(!load::ReadWellFormedStn(sm, f));
    DiagnosticEngine diags;
    std::optional<model::Node> root = load::ParseJson(sm, f, diags);
    if (root) (void)load::ReadStn(*root, diags);
    CHECK(diags.size() > 0);
  }
  // Constraints before the events are well-formed but left to ReadStn, which needs no order.
  SourceManager sm;
  FileId f = sm.AddBuffer("t.json", "{\"constraints\": [], \"events\": [\"o\"]}");
  CHECK(!load::ReadWellFormedStn(sm, f));
}
