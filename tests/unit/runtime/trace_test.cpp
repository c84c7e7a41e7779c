// Traces (write, read back, tolerate a truncated line, print), the plot, the taught-values
// file, answers files, injections and robot URLs.
#include <catch2/catch.hpp>

#include "tcc/runtime/plot.h"
#include "tcc/runtime/taught.h"
#include "tcc/runtime/ur_backend.h"

#include "run_util.h"

using namespace tcc::runtime;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime::test;  // NOLINT(google-build-using-namespace): test file

TEST_CASE("trace: events round-trip through JSON lines with sorted keys", "[runtime][trace]") {
  Event e(1.25, "exit");
  e.Text("path", "t/insert")
      .Text("outcome", "inserted")
      .Number("monitor", 0)
      .Flag("injected", true);
  e.vector["wrench"] = {0, 0, -15.5, 0.1, -1, 0};
  e.vector["pose"] = {};
  e.json["config"] = "{\"a\":1}";
  std::string line = EventToJson(e);
  CHECK(line ==
        "{\"config\":{\"a\":1},\"ev\":\"exit\",\"injected\":true,\"monitor\":0,\"outcome\":"
        "\"inserted\","
        "\"path\":\"t/insert\",\"pose\":null,\"t\":1.25,\"wrench\":[0,0,-15.5,0.1,-1,0]}");
  TraceReadResult r = ReadTrace(line + "\n" + line.substr(0, 20));
  REQUIRE(r.events.size() == 1);
  CHECK(r.bad_lines.size() == 1);
  CHECK(r.bad_lines.front().first == 2);
  CHECK(EventToJson(r.events.front()) == line);
  CHECK(FormatEvent(r.events.front()) == "    1.250    < t/insert: inserted");
}

TEST_CASE("trace: a whole run replays to the same text", "[runtime][trace]") {
  auto run = RunBundle("rules/nested.json");
  REQUIRE(run->loaded);
  std::string jsonl, live, replayed;
  for (const Event& e : run->events) {
    jsonl += EventToJson(e) + "\n";
    live += FormatEvent(e) + "\n";
  }
  TraceReadResult r = ReadTrace(jsonl);
  CHECK(r.bad_lines.empty());
  for (const Event& e : r.events) replayed += FormatEvent(e) + "\n";
  CHECK(replayed == live);
}

TEST_CASE("plot: a self-contained SVG of forces and torques with state boundaries",
          "[runtime][plot]") {
  auto run = RunBundle("peg_in_hole/bundle.json");
  REQUIRE(run->loaded);
  PlotOptions o;
  o.task = "insert_peg";
  std::string svg = RenderForcePlot(run->events, o);
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(svg.find("insert_peg/approach") == std::string::npos);  // labels drop the task
  CHECK(svg.find(">approach<") != std::string::npos);
  CHECK(svg.find(">Fz<") != std::string::npos);
  CHECK(svg.find("href") == std::string::npos);  // nothing external
  CHECK(RenderForcePlot({}, o).empty());
}

TEST_CASE("taught: values in the workflow's YAML form, with units", "[runtime][teach]") {
  Bundle b;
  b.name = "screwing";
  std::vector<TaughtValue> taught = {
      {"screw_m4", "torque", "N*m", tcc::model::Value::Scalar(2.5, tcc::model::dim::kTorque)},
      {"screw_m4", "screw_pose", "",
       tcc::model::Value::MakePose(
           tcc::model::Pose{tcc::model::Vec3(0.4, 0.1, 0.05), Eigen::Quaterniond(0, 1, 0, 0)})}};
  std::string yaml = RenderTaught(b, taught);
  CHECK(yaml.find("tasks:\n  screw_m4:\n    params:\n      screw_pose: {position: [0.4 m, 0.1 m, "
                  "0.05 m], quaternion: [1, 0, 0, 0]}\n"
                  "      torque: 2.5 N*m\n") != std::string::npos);
}

TEST_CASE("answers: lists per question kind, matched in order", "[runtime][operator]") {
  std::string path = TempFile(
      "dialogs: [repeat, {answer: continue, state: ask}]\ntrials: [no, yes]\n"
      "pauses: [{at: 1.5 s}, {state: t/b}]\n",
      ".yaml");
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  std::optional<AnswersFile> a = tcc::pipeline::LoadAnswers(path, sources, diags);
  REQUIRE(a);
  CHECK(a->dialogs.size() == 2);
  CHECK(a->trials.front().answer == "no");
  REQUIRE(a->pauses.size() == 2);
  CHECK(*a->pauses[0].at == Approx(1.5));
  ScriptedOperator op(*a, nullptr);
  Question q;
  q.kind = Question::Kind::kDialog;
  q.path = "t/ask";
  CHECK(op.Ask(q).choice == "repeat");
  CHECK(op.Ask(q).choice == "continue");
  CHECK_FALSE(op.Ask(q).error.empty());  // none left
  std::string bad = TempFile("dialogs: [maybe]\n", ".yaml");
  CHECK_FALSE(tcc::pipeline::LoadAnswers(bad, sources, diags));
  CHECK(diags.Sorted().back().message.find("'maybe' is not one of continue, repeat, abort") !=
        std::string::npos);
  diags.Expect(tcc::DiagCode::kRunnerInputInvalid, "'maybe' is not one of continue, repeat, abort");
}

TEST_CASE("inject: KIND@STATE[+SECONDS]", "[runtime][faults]") {
  Injection i;
  CHECK(ParseInjection("timeout@insert", &i).empty());
  CHECK(i.kind == FaultKind::kTimeout);
  CHECK(i.state == "insert");
  CHECK(i.delay == Approx(0.01));
  CHECK(ParseInjection("force_spike@insert_bigrotor/approach+0.5s", &i).empty());
  CHECK(i.state == "insert_bigrotor/approach");
  CHECK(i.delay == Approx(0.5));
  CHECK(ParseInjection("timout@x", &i).find("did you mean 'timeout'") != std::string::npos);
  CHECK_FALSE(ParseInjection("timeout", &i).empty());
  CHECK_FALSE(ParseInjection("timeout@x+soon", &i).empty());
  CHECK(PathMatches("a/b/insert", "insert"));
  CHECK(PathMatches("a/b/insert", "b/insert"));
  CHECK_FALSE(PathMatches("a/b/reinsert", "insert"));
}

TEST_CASE("ur: robot URLs", "[runtime][robot]") {
  UrTarget t;
  CHECK(ParseUrUrl("ur://10.0.0.5", &t).empty());
  CHECK(t.host == "10.0.0.5");
  CHECK(t.port == 30002);
  CHECK(ParseUrUrl("ur://robot.local:30003/", &t).empty());
  CHECK(t.port == 30003);
  CHECK(ParseUrUrl("ur://[::1]:4000", &t).empty());
  CHECK(t.host == "::1");
  CHECK_FALSE(ParseUrUrl("http://x", &t).empty());
  CHECK_FALSE(ParseUrUrl("ur://x:99999", &t).empty());
  CHECK_FALSE(ParseUrUrl("ur://:1", &t).empty());
}
