// The plan of an assembly from model data alone: the sequence, the schedule with seed 003's
// default durations, the STN, and execution events replayed on it.
#include "tcc/plan/assembly_plan.h"

#include <catch2/catch.hpp>

#include "tcc/load/project_loader.h"

#include "../diag_capture.h"
#include "../load_in_memory.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

// Two pegs on a plate; the precedence graph of the tests puts peg_1 first.
const char* kWorkflow = R"(tcc: 1
name: t
parts:
  plate: {fixed: true, features: {top: {frame: {position: [0, 0, 0]}}}}
  peg_1: {features: {bottom: {frame: {position: [0, 0, 0]}}}}
  peg_2: {features: {bottom: {frame: {position: [0, 0, 0]}}}}
tasks:
  place_1: {type: place, part: peg_1.bottom, onto: plate.top}
  place_2: {type: place, part: peg_2.bottom, onto: plate.top}
)";

struct Fixture {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project;
  model::PrecedenceGraph precedence;

  Fixture() {
    project = testing::LoadInMemory(kWorkflow, sources, diags);
    REQUIRE(project);
    REQUIRE(diags.error_count() == 0);
    precedence.tasks = {0, 1};
    model::PrecedenceEdge e;
    e.before = 0;
    e.after = 1;
    precedence.edges.push_back(e);
  }
};

model::DispatchEvent Done(const std::string& task, double time) {
  model::DispatchEvent e;
  e.kind = "done";
  e.task = task;
  e.agent = "robot";
  e.time = time;
  return e;
}

}  // namespace

TEST_CASE("plan orders the tasks by precedence without a schedule", "[plan][assembly]") {
  Fixture f;
  plan::PlanOptions options;
  options.cost = plan::SequenceObjective::kNone;
  options.schedule = false;
  std::optional<model::Plan> p = plan::BuildPlan(*f.project, f.precedence, {}, options, f.diags);
  REQUIRE(p);
  CHECK(p->sequence.order == std::vector<int>{0, 1});
  CHECK(p->sequence.method == "topological");
  CHECK(p->schedule.tasks.empty());
  CHECK(p->stn.events.empty());
}

TEST_CASE("plan schedules one implicit robot with the default durations", "[plan][assembly]") {
  Fixture f;
  std::optional<model::Plan> p = plan::BuildPlan(*f.project, f.precedence, {}, {}, f.diags);
  REQUIRE(p);
  CHECK(f.diags.error_count() == 0);
  REQUIRE(p->agents.size() == 1);
  CHECK(p->agents[0].name == "robot");
  CHECK(p->allowed == std::vector<char>{1, 1});
  CHECK(p->stn.events.size() == 5);  // origin, then each task's start and end
  REQUIRE(p->schedule.tasks.size() == 2);
  CHECK(p->schedule.makespan_min == Approx(40));
  CHECK(p->schedule.makespan_max == Approx(60));
  CHECK(p->schedule.tasks[1].earliest_start == Approx(20));
}

TEST_CASE("plan replays events and skips those that do not fit", "[plan][assembly]") {
  Fixture f;
  std::optional<model::Plan> p = plan::BuildPlan(*f.project, f.precedence, {}, {}, f.diags);
  REQUIRE(p);
  std::vector<model::DispatchEvent> events = {Done("place_1", 25), Done("place_3", 30),
                                              Done("place_2", 26)};
  std::optional<std::vector<model::DispatchStep>> steps =
      plan::ReplayDispatch(*f.project, *p, events, f.diags);
  REQUIRE(steps);
  REQUIRE(steps->size() == 2);  // the unknown task is reported and skipped
  CHECK((*steps)[0].accepted);
  CHECK((*steps)[0].tasks[1].earliest_start == Approx(25));
  // place_2 cannot end 1 s after it could start: refused, nothing changes.
  CHECK_FALSE((*steps)[1].accepted);
  CHECK((*steps)[1].tasks[1].earliest_start == Approx(25));
  CHECK(f.diags.error_count() == 2);
  f.diags.Expect(DiagCode::kDispatchBadEvent, "unknown task 'place_3'");
  f.diags.Expect(DiagCode::kDispatchRefused, "event 'done' of 'place_2'");
}
