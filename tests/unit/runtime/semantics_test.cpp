// Each rule of the action-block semantics (spec/runtime.md "Semantics") on a tiny FSM of
// tests/runtime/bundles/rules/.
#include <catch2/catch.hpp>

#include "run_util.h"

using namespace tcc::runtime;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime::test;  // NOLINT(google-build-using-namespace): test file

TEST_CASE("semantics: the first observer to fire preempts the activity; the exit handler stops it",
          "[runtime][semantics]") {
  auto run = RunBundle("rules/observer_preempts.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  CHECK(run->OutcomeOf("t/slow") == "too_slow");
  std::vector<std::string> expected = {"enter t/slow", "observer t/slow too_slow",
                                       "exit_handler t/slow", "exit t/slow too_slow"};
  std::vector<std::string> lines = run->Lines({"enter", "observer", "exit_handler", "exit"});
  REQUIRE(lines.size() >= 4);
  CHECK(std::vector<std::string>(lines.begin(), lines.begin() + 4) == expected);
  // The observer fired at 0.5 s; the exit handler brought the motion to rest before the exit.
  const Event* fired = run->Of("observer", "t/slow").front();
  const Event* exit = run->Of("exit", "t/slow").front();
  CHECK(fired->t == Approx(0.5).margin(1e-9));
  CHECK(exit->t > fired->t);
  CHECK(exit->t - fired->t < 0.05);
  // Samples after the exit show the TCP at rest.
  std::vector<double> last_pose;
  for (const Event* s : run->Of("sample")) {
    if (s->t < exit->t) continue;
    if (!last_pose.empty()) CHECK(s->vector.at("pose") == last_pose);
    last_pose = s->vector.at("pose");
  }
}

TEST_CASE(
    "semantics: observers run in parallel with their own outcomes; the earliest wins, ties by "
    "order",
    "[runtime][semantics]") {
  auto run = RunBundle("rules/first_observer.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  CHECK(run->OutcomeOf("t/slow") == "early");
  REQUIRE(run->Of("observer", "t/slow").size() == 1);
  CHECK(run->Of("observer", "t/slow").front()->number.at("monitor") == 1);
}

TEST_CASE("semantics: nested blocks preempt inside-out, innermost exit handler first",
          "[runtime][semantics]") {
  auto run = RunBundle("rules/nested.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  std::vector<std::string> lines = run->Lines({"observer", "preempt", "exit_handler", "exit"});
  std::vector<std::string> expected = {"observer t/outer outer_timeout",
                                       "preempt t/outer/middle/slow",
                                       "exit_handler t/outer/middle/slow",
                                       "exit t/outer/middle/slow preempted",
                                       "exit_handler t/outer/middle",
                                       "exit t/outer/middle preempted",
                                       "exit_handler t/outer",
                                       "exit t/outer outer_timeout"};
  REQUIRE(lines.size() >= expected.size());
  CHECK(std::vector<std::string>(lines.begin(), lines.begin() + 8) == expected);
}

TEST_CASE("semantics: the reserved outcome preempted can be wired to a handler",
          "[runtime][semantics]") {
  auto run = RunBundle("rules/wired_preempted.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  CHECK(run->OutcomeOf("t/outer/slow") == "preempted");
  CHECK(run->OutcomeOf("t/outer/retract") == "reached");  // the handler ran to its end
  CHECK(run->OutcomeOf("t/outer") == "stop");             // then the block left on its observer
  // The handler ran with the block's observers off: its timeout did not cut it short.
  CHECK(run->Of("exit", "t/outer/retract").front()->t > 0.3 + 0.1);
}

TEST_CASE("semantics: the reserved outcome aborted (an error) can be wired to a recovery",
          "[runtime][semantics]") {
  auto run = RunBundle("rules/wired_aborted.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  CHECK(run->OutcomeOf("t/bad") == "aborted");
  CHECK(run->Of("exit_handler", "t/bad").size() == 1);  // the exit handler runs on errors too
  CHECK(run->OutcomeOf("t/recover") == "reached");
  REQUIRE(run->Of("error", "t/bad").size() == 1);
  CHECK(run->Of("error", "t/bad").front()->Get("message").find("target") != std::string::npos);
}

TEST_CASE("semantics: pre- and postconditions are checked", "[runtime][semantics]") {
  auto run = RunBundle("rules/conditions.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  CHECK(run->OutcomeOf("t/needs_grip") == "not_holding");
  // The precondition failed before the activity: no motion, no config evaluated.
  CHECK(run->Of("config", "t/needs_grip").empty());
  CHECK(run->Of("exit_handler", "t/needs_grip").size() == 1);
  CHECK(run->OutcomeOf("t/leave") == "postcondition_failed");
}

TEST_CASE("semantics: user dialogs continue, repeat and abort", "[runtime][semantics]") {
  SECTION("auto gives the dialog's declared default (continue here)") {
    auto run = RunBundle("rules/dialog.json");
    CHECK(run->result.success);
    REQUIRE(run->Of("dialog").size() == 1);
    CHECK(run->Of("dialog")[0]->Get("answer") == "continue");
  }
  SECTION("auto aborts a dialog that declares no default") {
    auto run = RunBundle("rules/dialog.json", {}, "", false, "", [](Bundle& b) {
      for (State& s : b.tasks.front().fsm.states) s.dialog_default.clear();
    });
    REQUIRE(run->loaded);
    CHECK_FALSE(run->result.success);
    CHECK(run->result.outcome == "abort");
    REQUIRE(run->Of("dialog").size() == 1);
    CHECK(run->Of("dialog")[0]->Get("answer") == "abort");
    CHECK(run->Of("enter", "t/back").empty());  // nothing after the dialog ran
  }
  SECTION("repeat then continue from the answers file") {
    auto run = RunBundle("rules/dialog.json", {}, "dialogs: [repeat, continue]\n");
    REQUIRE(run->loaded);
    CHECK(run->result.success);
    REQUIRE(run->Of("dialog").size() == 2);
    CHECK(run->Of("dialog")[0]->Get("answer") == "repeat");
    CHECK(run->Of("enter", "t/work").size() == 2);
  }
  SECTION("abort ends the task on abort") {
    auto run = RunBundle("rules/dialog.json", {}, "dialogs: [abort]\n");
    REQUIRE(run->loaded);
    CHECK_FALSE(run->result.success);
    CHECK(run->result.outcome == "abort");
  }
  SECTION("an answers file without an answer aborts the run (nothing waits forever)") {
    auto run = RunBundle("rules/dialog.json", {}, "trials: [yes]\n");
    REQUIRE(run->loaded);
    CHECK_FALSE(run->result.success);
    CHECK(run->result.outcome == "aborted");
    CHECK(run->result.reason.find("no dialog answer") != std::string::npos);
  }
}

TEST_CASE("semantics: pause, resume and single-step", "[runtime][semantics]") {
  SECTION("a pause request at a run time, then resume") {
    auto run = RunBundle("rules/sequence.json", {}, "pauses: [{at: 0.7 s}]\nsteps: [resume]\n");
    REQUIRE(run->loaded);
    CHECK(run->result.success);
    REQUIRE(run->Of("pause").size() == 1);
    CHECK(run->Of("pause").front()->Get("path") == "t/b");
    CHECK(run->Of("resume").front()->t == run->Of("pause").front()->t);  // paused time does not run
  }
  SECTION("pause, then single-step the rest") {
    auto run = RunBundle("rules/sequence.json", {},
                         "pauses: [{state: t/b}]\nsteps: [step, step, step, continue]\n");
    REQUIRE(run->loaded);
    CHECK(run->result.success);
    CHECK(run->Of("step").size() == 3);  // at b (the pause answered step), c and done
  }
  SECTION("--step pauses before every state") {
    RunOptions o;
    o.step = true;
    auto run = RunBundle("rules/sequence.json", o);
    CHECK(run->result.success);
    CHECK(run->Of("step").size() == 4);  // a, b, c, done
  }
  SECTION("abort at a step prompt runs the exit handlers") {
    RunOptions o;
    o.step = true;
    auto run = RunBundle("rules/sequence.json", o, "steps: [step, abort]\n");
    REQUIRE(run->loaded);
    CHECK_FALSE(run->result.success);
    CHECK(run->result.outcome == "aborted");
    CHECK(run->OutcomeOf("t/a") == "reached");
    CHECK(run->Of("enter", "t/b").empty());
  }
}

TEST_CASE("semantics: teach-in asks where the value is needed, tries it and repeats until it works",
          "[runtime][semantics][teach]") {
  auto run = RunBundle(
      "rules/teach.json", {},
      "teach: ['pose([0.2 m, 0 m, 0.4 m], [180 deg, 0 deg, 0 deg])', 'along_z(tcp, -1 cm)']\n"
      "trials: [no, yes]\n",
      true);
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  REQUIRE(run->Of("teach").size() == 2);
  CHECK(run->Of("enter", "t/go").size() == 2);  // the trial ran twice
  REQUIRE(run->result.taught.size() == 1);
  const TaughtValue& t = run->result.taught.front();
  CHECK(t.param == "spot");
  // The second answer: 1 cm above where the first trial left the TCP (z 0.4).
  CHECK(t.value.pose.position.x() == Approx(0.2));
  CHECK(t.value.pose.position.z() == Approx(0.41));
}

TEST_CASE("semantics: a user abort leaves every level on aborted, exit handlers inside-out",
          "[runtime][semantics][faults]") {
  RunOptions o;
  Injection inj;
  REQUIRE(ParseInjection("user_abort@slow+0.2", &inj).empty());
  o.injections = {inj};
  auto run = RunBundle("rules/nested.json", o);
  REQUIRE(run->loaded);
  CHECK_FALSE(run->result.success);
  CHECK(run->result.outcome == "aborted");
  std::vector<std::string> lines = run->Lines({"exit_handler", "exit"});
  std::vector<std::string> expected = {"exit_handler t/outer/middle/slow",
                                       "exit t/outer/middle/slow aborted",
                                       "exit_handler t/outer/middle",
                                       "exit t/outer/middle aborted",
                                       "exit_handler t/outer",
                                       "exit t/outer aborted",
                                       "exit_handler t"};
  CHECK(lines == expected);
  const Event* end = run->Of("end").front();
  CHECK(end->Get("outcome") == "aborted");
  CHECK(end->json.at("robot").find("\"moving\":false") != std::string::npos);
}
