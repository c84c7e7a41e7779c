// Reading and validating bundles: every problem is reported with its JSON pointer and line.
#include <memory>

#include <catch2/catch.hpp>

#include "tcc/load/document.h"
#include "tcc/runtime/bundle_reader.h"

#include "../diag_capture.h"

using namespace tcc;           // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime;  // NOLINT(google-build-using-namespace): test file

namespace {

// A valid one-task bundle; tests replace pieces of it.
std::string Base(const std::string& states, const std::string& transitions,
                 const std::string& params = "[]") {
  return R"({"bundle": 1, "name": "t", "parts": [{"name": "peg", "start": {"position": [0, 0, 0], "quaternion": [0, 0, 0, 1]}}],
  "workflow": {"initial": "s", "nodes": [{"name": "s", "kind": "initial", "next": "n"},
                                         {"name": "n", "kind": "task", "task": "t", "next": "e"},
                                         {"name": "e", "kind": "final"}]},
  "tasks": [{"name": "t", "part": "peg", "parameters": )" +
         params + R"(, "fsm": {"initial": "a", "states": )" + states + R"(, "transitions": )" +
         transitions + "}}]}";
}

const char* kMove =
    R"({"name": "a", "skill": "move_cartesian", "config": {"goal": {"position": [0, 0, 0.3], "quaternion": [1, 0, 0, 0]}}})";
const char* kFinal = R"({"name": "done", "kind": "final"})";

// The diagnostics are checked when a Checked goes away: each must have been found by Has.
struct Checked {
  std::optional<Bundle> bundle;
  std::unique_ptr<testing::DiagCapture> diags = std::make_unique<testing::DiagCapture>();
};

Checked Check(const std::string& json, bool teach = false) {
  SourceManager sources;
  Checked c;
  FileId f = sources.AddBuffer("bundle.json", json);
  std::optional<model::Node> root = load::ParseJson(sources, f, *c.diags);
  if (root) {
    BundleReadOptions o;
    o.teach = teach;
    c.bundle = ReadBundle(*root, o, *c.diags);
  }
  return c;
}

// Whether a diagnostic with \p code and \p text was reported; consumes it if so.
bool Has(const Checked& c, DiagCode code, const std::string& text) {
  for (const Diagnostic& d : c.diags->Unconsumed()) {
    if (d.code == code && d.message.find(text) != std::string::npos) {
      c.diags->Expect(code, text);
      return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("bundle: a valid bundle reads without diagnostics", "[runtime][bundle]") {
  Checked c = Check(Base(std::string("[") + kMove + "," + kFinal + "]",
                         R"([{"from": "a", "on": "reached", "to": "done"}])"));
  CHECK(c.diags->size() == 0);
  REQUIRE(c.bundle);
  CHECK(c.bundle->tasks.at(0).fsm.states.size() == 2);
}

TEST_CASE("bundle: schema-level problems name the JSON pointer", "[runtime][bundle]") {
  Checked v = Check(R"({"bundle": 2, "name": "x"})");
  CHECK(Has(v, DiagCode::kBundleVersion, "version '2' is not supported"));
  Checked m = Check(R"({"bundle": 1, "name": "x", "parts": [], "tasks": []})");
  CHECK(Has(m, DiagCode::kBundleMissingField, "missing field 'workflow'"));
  Checked t = Check(Base(R"([{"name": 3, "skill": "move_cartesian"}])", "[]"));
  CHECK(Has(t, DiagCode::kBundleWrongType, "/tasks/0/fsm/states/0/name: expected a string"));
  Checked k = Check(Base(R"([{"name": "a", "skil": "move_cartesian"}])", "[]"));
  CHECK(Has(k, DiagCode::kBundleUnknownKey, "unknown key 'skil'; did you mean 'skill'?"));
  CHECK(Has(k, DiagCode::kBundleMissingField, "/tasks/0/fsm/states/0: missing field 'skill'"));
  REQUIRE(k.diags->size() > 0);
  CHECK(k.diags->Sorted().front().loc.line > 0);  // located in the file
}

TEST_CASE("bundle: decision and command states are read, and refused before anything runs",
          "[runtime][bundle]") {
  Checked d = Check(Base(
      std::string("[") + kMove + "," + kFinal +
          R"(, {"name": "q", "kind": "decision", "condition": "true", "then": "a", "else": "done"}])",
      R"([{"from": "a", "on": "reached", "to": "done"}])"));
  CHECK(Has(d, DiagCode::kBundleInvalidValue,
            "tcc-run does not execute decision states inside a skill yet"));
  CHECK(Has(d, DiagCode::kBundleUnreachableState, "no transition leads to state 'q' from 'a'"));
  CHECK_FALSE(d.bundle);
  Checked c = Check(
      Base(std::string("[") + kMove + "," + kFinal +
               R"(, {"name": "q", "kind": "command", "command": "set_digital_out", "args": {}}])",
           R"([{"from": "a", "on": "reached", "to": "done"}])"));
  CHECK(Has(c, DiagCode::kBundleInvalidValue,
            "tcc-run does not execute command states inside a skill yet"));
  CHECK(Has(c, DiagCode::kBundleUnreachableState, "no transition leads to state 'q' from 'a'"));
}

TEST_CASE("bundle: semantic checks", "[runtime][bundle]") {
  std::string states = std::string("[") + kMove + "," + kFinal + "]";
  SECTION("unknown state in a transition, with a suggestion") {
    Checked c = Check(Base(states, R"([{"from": "a", "on": "reached", "to": "dnoe"}])"));
    CHECK(Has(c, DiagCode::kBundleUnknownState,
              "unknown state 'dnoe' in 'to'; did you mean 'done'?"));
    // The transition leads nowhere, so nothing leads to 'done'.
    CHECK(Has(c, DiagCode::kBundleUnreachableState, "state 'done' from 'a'"));
    CHECK_FALSE(c.bundle);
  }
  SECTION("unknown atomic skill") {
    Checked c = Check(Base(R"([{"name": "a", "skill": "move_cartesain"}])", "[]"));
    CHECK(Has(c, DiagCode::kBundleUnknownSkill,
              "/tasks/0/fsm/states/0: unknown atomic skill 'move_cartesain'; did you mean "
              "'move_cartesian'?"));
  }
  SECTION("missing configuration value") {
    Checked c = Check(Base(R"([{"name": "a", "skill": "move_cartesian"}])", "[]"));
    CHECK(Has(c, DiagCode::kBundleMissingConfig, "has no configuration value 'goal'"));
  }
  SECTION("a configuration value given by every incoming transition is not missing") {
    Checked c = Check(Base(
        std::string("[") + kMove + R"(, {"name": "b", "skill": "move_cartesian"}])",
        R"([{"from": "a", "on": "reached", "to": "b", "configure": {"goal": {"position": [0, 0, 0.2], "quaternion": [1, 0, 0, 0]}}}])"));
    CHECK_FALSE(Has(c, DiagCode::kBundleMissingConfig, ""));
  }
  SECTION("bad expressions: syntax, unknown names, types") {
    Checked c = Check(Base(
        R"([{"name": "a", "skill": "move_cartesian", "config": {"goal": {"type": "pose", "expr": "along_z(peg.graps, 1 cm"}}}])",
        "[]"));
    CHECK(Has(c, DiagCode::kBundleBadExpression, "bad expression"));
    Checked u = Check(Base(
        R"([{"name": "a", "skill": "move_cartesian", "config": {"goal": {"type": "pose", "expr": "peg.psoe"}}}])",
        "[]"));
    CHECK(Has(u, DiagCode::kBundleBadExpression, "peg.pose"));
    Checked t = Check(Base(
        R"j([{"name": "a", "skill": "move_cartesian", "config": {"goal": {"type": "pose", "expr": "xyz(peg.pose)"}}}])j",
        "[]"));
    CHECK(Has(t, DiagCode::kBundleBadExpression, "expected a pose"));
  }
  SECTION("reserved outcomes cannot be monitor events") {
    Checked c = Check(Base(
        R"([{"name": "a", "skill": "move_cartesian", "config": {"goal": {"position": [0, 0, 0.3], "quaternion": [1, 0, 0, 0]}},
                               "monitors": [{"event": "preempted", "kind": "timeout", "seconds": 1}]}])",
        "[]"));
    CHECK(Has(c, DiagCode::kBundleReservedOutcome, "reserved outcome"));
  }
  SECTION("two transitions on the same outcome") {
    Checked c = Check(Base(
        states,
        R"([{"from": "a", "on": "reached", "to": "done"}, {"from": "a", "on": "reached", "to": "a"}])"));
    CHECK(Has(c, DiagCode::kBundleDuplicateTransition, "ambiguous"));
  }
  SECTION("a parameter taught at run time needs --teach") {
    std::string params = R"([{"name": "spot", "type": "pose", "teach": true}])";
    Checked plain = Check(Base(states, "[]", params));
    CHECK(Has(plain, DiagCode::kTeachRequired, "run with --teach"));
    CHECK(
        Has(plain, DiagCode::kBundleUnreachableState, "state 'done' from 'a'"));  // no transitions
    Checked teach = Check(Base(states, "[]", params), true);
    CHECK_FALSE(Has(teach, DiagCode::kTeachRequired, ""));
    CHECK(Has(teach, DiagCode::kBundleUnreachableState, "state 'done' from 'a'"));
  }
  SECTION("unknown references and duplicate names") {
    Checked c = Check(Base(
        R"([{"name": "a", "skill": "recognize", "config": {"part": "pge"}}, {"name": "a", "kind": "final"}])",
        "[]"));
    CHECK(Has(c, DiagCode::kBundleUnknownReference, "unknown part 'pge'; did you mean 'peg'?"));
    CHECK(Has(c, DiagCode::kBundleDuplicateName, "state 'a' is defined twice"));
  }
  SECTION("warnings: unreachable states, outcomes never produced, force states without a timeout") {
    Checked c = Check(
        Base(std::string("[") + kMove + "," + kFinal + R"(, {"name": "press", "skill": "press",
       "config": {"task_frame": {"position": [0, 0, 0], "quaternion": [0, 0, 0, 1]}, "force": -5}}])",
             R"([{"from": "a", "on": "reachd", "to": "done"}])"));
    CHECK(c.bundle);  // warnings only
    CHECK(Has(c, DiagCode::kBundleUnreachableState, "state 'press'"));
    CHECK(Has(c, DiagCode::kBundleUnknownOutcome, "did you mean 'reached'?"));
    CHECK(Has(c, DiagCode::kBundleStateNeverEnds, "no timeout"));
  }
}
