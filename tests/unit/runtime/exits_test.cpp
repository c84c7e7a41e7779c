// Exit handlers always run (spec/runtime.md "Semantics"): on an abort of the run (from a pause,
// injected, the run-time limit, an interrupt) and after every injected fault, innermost first,
// with the state's exit calls run to their end; a failing exit call ends its state on aborted.
// Pacing (--realtime) is a callback the library calls and never changes the run.
#include <atomic>
#include <csignal>

#include <catch2/catch.hpp>

#include "run_util.h"

using namespace tcc::runtime;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime::test;  // NOLINT(google-build-using-namespace): test file

namespace {

// The state at \p path ("task/state", "task/block/state") of a bundle being edited.
State* FindPath(Bundle& b, const std::string& path) {
  size_t slash = path.find('/');
  for (Task& t : b.tasks) {
    if (t.name != path.substr(0, slash)) continue;
    Fsm* fsm = &t.fsm;
    std::string rest = path.substr(slash + 1);
    while (fsm) {
      size_t next = rest.find('/');
      std::string name = rest.substr(0, next);
      State* found = nullptr;
      for (State& s : fsm->states) {
        if (s.name == name) found = &s;
      }
      if (!found || next == std::string::npos) return found;
      fsm = found->fsm.get();
      rest = rest.substr(next + 1);
    }
  }
  return nullptr;
}

Call Gripper(const std::string& action) {
  Call c;
  c.call = "gripper";
  CallArg a;
  a.text = action;
  c.args["action"] = a;
  return c;
}

constexpr const char* kInsert = "insert_littlerotor/insert";

// The compressor with the small rotor's release moved from the transition out of the insertion
// into the insertion's exit handler: however the insertion ends, the gripper lets go.
void ReleaseOnExit(Bundle& b) {
  State* insert = FindPath(b, kInsert);
  REQUIRE(insert);
  insert->exit_calls = {Gripper("open")};
  for (Task& t : b.tasks) {
    for (Transition& tr : t.fsm.transitions) {
      if (t.name == "insert_littlerotor" && tr.from == "insert") tr.calls.clear();
    }
  }
}

// The exit calls of \p path (call events the exit handler ran).
std::vector<const Event*> ExitCalls(const Run& run, const std::string& path) {
  std::vector<const Event*> out;
  for (const Event* e : run.Of("call", path)) {
    if (e->flag.count("exit_handler") && e->flag.at("exit_handler")) out.push_back(e);
  }
  return out;
}

std::string EndRobot(const Run& run) {
  REQUIRE(!run.Of("end").empty());
  return run.Of("end").front()->json.at("robot");
}

// After the run was aborted in the insertion: the exit handler stopped the force control,
// then really opened the gripper, before the insertion's exit; the cell is at rest, open and
// holds nothing.
void CheckReleasedOnAbort(const Run& run, const std::string& reason) {
  CHECK_FALSE(run.result.success);
  CHECK(run.result.outcome == "aborted");
  CHECK(run.result.reason.find(reason) != std::string::npos);
  CHECK(run.OutcomeOf(kInsert) == "aborted");
  std::vector<const Event*> calls = ExitCalls(run, kInsert);
  REQUIRE(calls.size() == 1);
  CHECK(calls.front()->Get("result") == "done");
  const Event* handler = run.Of("exit_handler", kInsert).front();
  const Event* exit = run.Of("exit", kInsert).front();
  CHECK(handler->t <= calls.front()->t);
  CHECK(calls.front()->t <= exit->t);
  CHECK(calls.front()->t - handler->t >= 0.25 - 1e-9);  // the gripper's own time, not skipped
  std::string robot = EndRobot(run);
  CHECK(robot.find("\"gripper\":\"open\"") != std::string::npos);
  CHECK(robot.find("\"holding\":\"\"") != std::string::npos);
  CHECK(robot.find("\"moving\":false") != std::string::npos);
  CHECK(robot.find("\"force_mode\":false") != std::string::npos);
  CHECK(run.Of("end").front()->Get("reason").find(reason) != std::string::npos);
}

// When the insertion runs: its entry time in a run without faults.
double InsertEntered() {
  auto run = RunBundle("compressor/bundle.json", {}, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  REQUIRE(run->result.success);
  return run->Of("enter", kInsert).front()->t;
}

}  // namespace

TEST_CASE("exits: an exit call runs when its state ends normally, and the run goes on",
          "[runtime][exits]") {
  auto run = RunBundle("compressor/bundle.json", {}, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  REQUIRE(ExitCalls(*run, kInsert).size() == 1);
  CHECK(ExitCalls(*run, kInsert).front()->Get("result") == "done");
  CHECK(run->OutcomeOf(kInsert) == "inserted");
  // The rotor was let go in the hole: the retreat left it there, assembled.
  const std::string errors = run->Of("end").front()->json.at("assembly_error");
  const std::string key = "\"small_rotor\":";
  REQUIRE(errors.find(key) != std::string::npos);
  CHECK(std::stod(errors.substr(errors.find(key) + key.size())) < 1e-3);
  CHECK(EndRobot(*run).find("\"holding\":\"\"") != std::string::npos);
}

TEST_CASE("exits: an abort from a pause runs the exit calls to their end (the gripper opens)",
          "[runtime][exits]") {
  const double t = InsertEntered() + 1;
  auto run = RunBundle("compressor/bundle.json", {},
                       "pauses: [{at: " + std::to_string(t) + " s}]\nsteps: [abort]\n", false, "",
                       ReleaseOnExit);
  REQUIRE(run->loaded);
  REQUIRE(run->Of("pause").size() == 1);
  CHECK(run->Of("pause").front()->Get("path") == kInsert);
  CheckReleasedOnAbort(*run, "aborted by the user while paused");
  // Innermost first: the insertion's exit handler, then the task's.
  std::vector<std::string> lines = run->Lines({"exit_handler", "exit"});
  REQUIRE(lines.size() >= 3);
  CHECK(std::vector<std::string>(lines.end() - 3, lines.end()) ==
        std::vector<std::string>{"exit_handler " + std::string(kInsert),
                                 "exit " + std::string(kInsert) + " aborted",
                                 "exit_handler insert_littlerotor"});
}

TEST_CASE("exits: the run-time limit (--max-time) runs the exit calls", "[runtime][exits]") {
  RunOptions o;
  o.max_time = InsertEntered() + 1;
  auto run = RunBundle("compressor/bundle.json", o, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  CheckReleasedOnAbort(*run, "--max-time");
  CHECK(run->Of("end").front()->t > o.max_time);  // the exit handler ran beyond the limit
}

TEST_CASE("exits: an interrupt (SIGINT in tcc-run) aborts the run in order",
          "[runtime][exits][interrupt]") {
  const double t = InsertEntered() + 1;
  std::atomic<int> interrupt{0};
  RunOptions o;
  o.interrupt = &interrupt;
  // The "signal" arrives at a simulated time; a second one during the exit handler changes
  // nothing in the library (tcc-run is killed by it).
  o.pace = [&](double sim_time) {
    if (sim_time >= t) interrupt.store(SIGINT);
  };
  auto run = RunBundle("compressor/bundle.json", o, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  CheckReleasedOnAbort(*run, "interrupted by SIGINT");
  CHECK(run->Of("end").front()->Get("outcome") == "aborted");
}

TEST_CASE("exits: an interrupt at a question aborts there", "[runtime][exits][interrupt]") {
  std::atomic<int> interrupt{SIGTERM};
  RunOptions o;
  o.interrupt = &interrupt;
  auto run = RunBundle("rules/dialog.json", o);
  REQUIRE(run->loaded);
  CHECK(run->result.outcome == "aborted");
  CHECK(run->result.reason == "interrupted by SIGTERM");
  CHECK(run->Of("dialog").empty());
}

TEST_CASE("exits: an injected user abort runs the exit calls", "[runtime][exits][faults]") {
  RunOptions o;
  Injection inj;
  REQUIRE(ParseInjection("user_abort@insert_littlerotor/insert+1", &inj).empty());
  o.injections = {inj};
  auto run = RunBundle("compressor/bundle.json", o, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  CheckReleasedOnAbort(*run, "user abort (injected)");
}

TEST_CASE("exits: the exit handler and its calls run after every injected fault",
          "[runtime][exits][faults]") {
  for (const char* kind :
       {"timeout", "collision", "force_spike", "sensor_dropout", "user_abort", "gripper_fail"}) {
    CAPTURE(kind);
    RunOptions o;
    Injection inj;
    REQUIRE(ParseInjection(std::string(kind) + "@insert_littlerotor/insert+1", &inj).empty());
    o.injections = {inj};
    auto run = RunBundle("compressor/bundle.json", o, "", false, "", ReleaseOnExit);
    REQUIRE(run->loaded);
    bool injected = false;
    for (const Event* e : run->Of("inject")) injected |= !e->flag.count("expired");
    CHECK(injected);
    REQUIRE(run->Of("exit_handler", kInsert).size() == 1);
    std::vector<const Event*> calls = ExitCalls(*run, kInsert);
    REQUIRE(calls.size() == 1);
    CHECK(calls.front()->t <= run->Of("exit", kInsert).front()->t);
    std::string robot = EndRobot(*run);
    CHECK(robot.find("\"moving\":false") != std::string::npos);
    CHECK(robot.find("\"force_mode\":false") != std::string::npos);
    if (std::string(kind) == "gripper_fail") {
      CHECK(calls.front()->Get("result") == "failed");
      CHECK(robot.find("\"gripper\":\"failed\"") != std::string::npos);
    } else {
      CHECK(calls.front()->Get("result") == "done");
      CHECK(robot.find("\"holding\":\"\"") != std::string::npos);
    }
  }
}

TEST_CASE("exits: a failing exit call ends its state on aborted though the activity succeeded",
          "[runtime][exits][faults]") {
  RunOptions o;
  Injection inj;
  REQUIRE(ParseInjection("gripper_fail@insert_littlerotor/insert", &inj).empty());
  o.injections = {inj};
  auto run = RunBundle("compressor/bundle.json", o, "", false, "", ReleaseOnExit);
  REQUIRE(run->loaded);
  // The insertion itself worked: its observer fired.
  REQUIRE(run->Of("observer", kInsert).size() == 1);
  CHECK(run->Of("observer", kInsert).front()->Get("event") == "inserted");
  REQUIRE(ExitCalls(*run, kInsert).size() == 1);
  CHECK(ExitCalls(*run, kInsert).front()->Get("result") == "failed");
  CHECK(run->OutcomeOf(kInsert) == "aborted");
  const std::string why =
      "the exit call gripper action=open of " + std::string(kInsert) + " failed (failed)";
  REQUIRE(run->Of("error", kInsert).size() == 1);
  CHECK(run->Of("error", kInsert).front()->Get("message") == why);
  CHECK(run->Of("exit", kInsert).front()->Get("reason") == why);
  CHECK_FALSE(run->result.success);
  CHECK(run->result.outcome == "aborted");
  CHECK(run->result.reason == why);
  CHECK(run->Of("enter", "insert_littlerotor/retreat").empty());
  CHECK(EndRobot(*run).find("\"holding\":\"small_rotor\"") != std::string::npos);
}

TEST_CASE("exits: a rejected exit call fails its state; later exit calls still run",
          "[runtime][exits]") {
  auto run = RunBundle("rules/sequence.json", {}, "", false, "", [](Bundle& b) {
    State* a = FindPath(b, "t/a");
    REQUIRE(a);
    a->exit_calls = {Gripper("wiggle"), Gripper("close")};
  });
  REQUIRE(run->loaded);
  std::vector<const Event*> calls = ExitCalls(*run, "t/a");
  REQUIRE(calls.size() == 2);
  CHECK(calls[0]->Get("result").rfind("error: ", 0) == 0);
  CHECK(calls[1]->Get("result") == "done");
  CHECK(run->OutcomeOf("t/a") == "aborted");
  CHECK(run->result.outcome == "aborted");
  CHECK(run->result.reason.find("the exit call gripper action=wiggle of t/a failed (error: ") == 0);
  CHECK(EndRobot(*run).find("\"gripper\":\"closed\"") != std::string::npos);
  CHECK(run->Of("enter", "t/b").empty());
}

TEST_CASE("exits: on a user abort nested exit calls run innermost first", "[runtime][exits]") {
  RunOptions o;
  Injection inj;
  REQUIRE(ParseInjection("user_abort@slow+0.2", &inj).empty());
  o.injections = {inj};
  auto run = RunBundle("rules/nested.json", o, "", false, "", [](Bundle& b) {
    for (const char* path : {"t/outer", "t/outer/middle/slow"}) {
      State* s = FindPath(b, path);
      REQUIRE(s);
      s->exit_calls = {Gripper("open")};
    }
  });
  REQUIRE(run->loaded);
  CHECK(run->result.outcome == "aborted");
  std::vector<std::string> lines = run->Lines({"exit_handler", "call", "exit"});
  std::vector<std::string> expected = {"exit_handler t/outer/middle/slow",
                                       "call t/outer/middle/slow",
                                       "exit t/outer/middle/slow aborted",
                                       "exit_handler t/outer/middle",
                                       "exit t/outer/middle aborted",
                                       "exit_handler t/outer",
                                       "call t/outer",
                                       "exit t/outer aborted",
                                       "exit_handler t"};
  CHECK(lines == expected);
  for (const Event* c : run->Of("call")) CHECK(c->Get("result") == "done");
}

TEST_CASE("exits: pacing is called every pace_every cycles and does not change the run",
          "[runtime][realtime]") {
  auto plain = RunBundle("rules/sequence.json");
  REQUIRE(plain->loaded);
  std::vector<double> times;
  RunOptions o;
  o.pace = [&](double sim_time) { times.push_back(sim_time); };
  auto paced = RunBundle("rules/sequence.json", o);
  REQUIRE(paced->loaded);
  CHECK(paced->result.success);
  REQUIRE(paced->events.size() == plain->events.size());
  for (size_t i = 0; i < plain->events.size(); ++i) {
    CHECK(paced->events[i].kind == plain->events[i].kind);
    CHECK(paced->events[i].t == plain->events[i].t);
  }
  REQUIRE(times.size() > 100);
  for (size_t i = 1; i < times.size(); ++i) {
    CHECK(times[i] - times[i - 1] == Approx(0.01).margin(1e-9));
  }
  CHECK(times.back() >= paced->Of("end").front()->t - 0.0101);
}

TEST_CASE("exits: an abort at a step prompt runs the enclosing blocks' exit calls",
          "[runtime][exits]") {
  RunOptions o;
  o.step = true;
  auto run =
      RunBundle("rules/nested.json", o, "steps: [step, step, abort]\n", false, "", [](Bundle& b) {
        for (const char* path : {"t/outer", "t/outer/middle"}) {
          State* s = FindPath(b, path);
          REQUIRE(s);
          s->exit_calls = {Gripper("close")};
        }
      });
  REQUIRE(run->loaded);
  CHECK(run->result.outcome == "aborted");
  CHECK(run->result.reason == "aborted by the user before t/outer/middle/slow");
  CHECK(run->Of("enter", "t/outer/middle/slow").empty());
  std::vector<std::string> lines = run->Lines({"exit_handler", "call", "exit"});
  std::vector<std::string> expected = {"exit_handler t/outer/middle",
                                       "call t/outer/middle",
                                       "exit t/outer/middle aborted",
                                       "exit_handler t/outer",
                                       "call t/outer",
                                       "exit t/outer aborted",
                                       "exit_handler t"};
  CHECK(lines == expected);
  for (const Event* c : run->Of("call")) CHECK(c->Get("result") == "done");
  CHECK(EndRobot(*run).find("\"gripper\":\"closed\"") != std::string::npos);
}
