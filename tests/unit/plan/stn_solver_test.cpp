// STN consistency and schedules: the worked examples, Cranfield, and Bellman–Ford against
// Floyd–Warshall on seeded random networks.
#include "tcc/plan/stn_solver.h"

#include <catch2/catch.hpp>

#include "tcc/plan/apsp.h"

#include "../diag_capture.h"
#include "stn_test_util.h"

using namespace tcc;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::plan;  // NOLINT(google-build-using-namespace): test file
using plan::testing::Sec;

namespace {

// reference/planning.md §4: s1,e1 in [2,4]; s2 >= e1; e2 - s2 in [3,5]; e2 <= deadline; s1 >= 0.
model::Stn WorkedExample(double deadline) {
  model::Stn stn;
  for (const char* name : {"origin", "s1", "e1", "s2", "e2"}) stn.AddEvent(name);
  stn.AddConstraint(1, 2, 2, 4);
  stn.AddConstraint(2, 3, 0, model::kStnUnbounded);
  stn.AddConstraint(3, 4, 3, 5);
  stn.AddConstraint(0, 4, -model::kStnUnbounded, deadline);
  stn.AddConstraint(0, 1, 0, model::kStnUnbounded);
  return stn;
}

std::vector<double> Seconds(const std::vector<Ticks>& t) {
  std::vector<double> out;
  for (Ticks x : t) out.push_back(TicksToSeconds(x));
  return out;
}

// The cycle's edges exist in the graph, chain head to tail, and sum to a negative weight.
void CheckCycle(const DistanceGraph& graph, const NegativeCycle& cycle) {
  REQUIRE(!cycle.edges.empty());
  Ticks sum = 0;
  for (size_t i = 0; i < cycle.edges.size(); ++i) {
    const DistanceEdge& e = cycle.edges[i];
    CHECK(e.to == cycle.edges[(i + 1) % cycle.edges.size()].from);
    bool found = false;
    for (const DistanceEdge& g : graph.Out(e.from)) {
      found = found || (g.to == e.to && g.weight == e.weight && g.constraint == e.constraint &&
                        g.upper == e.upper);
    }
    CHECK(found);
    sum += e.weight;
  }
  CHECK(sum == cycle.weight);
  CHECK(cycle.weight < 0);
  for (const DistanceEdge& e : cycle.edges) CHECK(cycle.edges.front().from <= e.from);
}

}  // namespace

TEST_CASE("planning.md worked example: earliest and latest times", "[plan][stn]") {
  tcc::testing::DiagCapture diags;
  std::optional<StnSolveResult> r = SolveStn(WorkedExample(10), {}, diags);
  REQUIRE(r);
  CHECK(diags.size() == 0);
  REQUIRE(r->schedule.consistent);
  CHECK(Seconds(r->schedule.earliest) == std::vector<double>{0, 0, 2, 2, 5});
  CHECK(Seconds(r->schedule.latest) == std::vector<double>{0, 5, 7, 7, 10});
}

TEST_CASE("planning.md inconsistent variant: the cycle of weight -1", "[plan][stn]") {
  tcc::testing::DiagCapture diags;
  model::Stn stn = WorkedExample(4);
  std::optional<StnSolveResult> r = SolveStn(stn, {}, diags);
  REQUIRE(r);
  REQUIRE(!r->schedule.consistent);
  const NegativeCycle& cycle = r->schedule.cycle;
  CheckCycle(r->graph, cycle);
  // X0 -> e2 (4), e2 -> s2 (-3), s2 -> e1 (0), e1 -> s1 (-2), s1 -> X0 (0).
  CHECK(cycle.Events() == std::vector<int>{0, 4, 3, 2, 1});
  CHECK(cycle.weight == Sec(-1));
  std::vector<int> constraints;
  for (const DistanceEdge& e : cycle.edges) constraints.push_back(e.constraint);
  CHECK(constraints == std::vector<int>{3, 2, 1, 0, 4});
  REQUIRE(diags.error_count() == 1);
  Diagnostic d = diags.Expect(DiagCode::kStnInconsistent, "around the cycle");
  CHECK(d.code == DiagCode::kStnInconsistent);
  CHECK(d.notes.size() == 5);
  CHECK(d.notes[0].message == "t(e2) - t(origin) <= 4 s");
  CHECK(d.notes[1].message == "t(e2) - t(s2) >= 3 s");
}

TEST_CASE("seed 003 Cranfield subset: two square pegs independent, both before the separator",
          "[plan][stn]") {
  // Steps 1 and 2 insert the square pegs, step 3 puts the separator on them. Durations from
  // the seed's defaults: robot (20 s, 30 s) for steps 1 and 3, human (10 s, 20 s) for step 2.
  model::Stn stn;
  for (const char* name : {"origin", "s1", "e1", "s2", "e2", "s3", "e3"}) stn.AddEvent(name);
  stn.AddConstraint(1, 2, 20, 30, "duration of step 1 (robot)");
  stn.AddConstraint(3, 4, 10, 20, "duration of step 2 (human)");
  stn.AddConstraint(5, 6, 20, 30, "duration of step 3 (robot)");
  stn.AddConstraint(2, 5, 0, model::kStnUnbounded, "step 1 before step 3");
  stn.AddConstraint(4, 5, 0, model::kStnUnbounded, "step 2 before step 3");
  stn.AddConstraint(0, 1, 0, model::kStnUnbounded);
  stn.AddConstraint(0, 3, 0, model::kStnUnbounded);
  tcc::testing::DiagCapture diags;
  SECTION("no deadline: latest times are unbounded") {
    std::optional<StnSolveResult> r = SolveStn(stn, {}, diags);
    REQUIRE(r);
    REQUIRE(r->schedule.consistent);
    CHECK(Seconds(r->schedule.earliest) == std::vector<double>{0, 0, 20, 0, 10, 20, 40});
    for (int v = 1; v < 7; ++v) CHECK(r->schedule.latest[v] == kInfinity);
  }
  SECTION("deadline 60 s on the separator") {
    stn.AddConstraint(0, 6, -model::kStnUnbounded, 60, "deadline");
    std::optional<StnSolveResult> r = SolveStn(stn, {}, diags);
    REQUIRE(r);
    REQUIRE(r->schedule.consistent);
    CHECK(Seconds(r->schedule.earliest) == std::vector<double>{0, 0, 20, 0, 10, 20, 40});
    CHECK(Seconds(r->schedule.latest) == std::vector<double>{0, 20, 40, 30, 40, 40, 60});
  }
  SECTION("deadline 35 s: the separator cannot be done in time") {
    stn.AddConstraint(0, 6, -model::kStnUnbounded, 35, "deadline");
    std::optional<StnSolveResult> r = SolveStn(stn, {}, diags);
    REQUIRE(r);
    REQUIRE(!r->schedule.consistent);
    CheckCycle(r->graph, r->schedule.cycle);
    // origin -> e3 (35), e3 -> s3 (-20), s3 -> e1 (0), e1 -> s1 (-20), s1 -> origin (0).
    CHECK(r->schedule.cycle.Events() == std::vector<int>{0, 6, 5, 2, 1});
    CHECK(r->schedule.cycle.weight == Sec(-5));
    Diagnostic d = diags.Expect(DiagCode::kStnInconsistent, "around the cycle");
    REQUIRE_FALSE(d.notes.empty());
    CHECK(d.notes[0].message == "deadline: t(e3) - t(origin) <= 35 s");
  }
}

TEST_CASE("unbounded windows, isolated events and cycles away from the origin", "[plan][stn]") {
  SECTION("an event with no constraints may be anywhere") {
    TickConstraint none[] = {{0, 1, Sec(1), Sec(2)}};
    DistanceGraph g(3, none);
    StnSchedule s = SolveSchedule(g);
    REQUIRE(s.consistent);
    CHECK(s.earliest[2] == -kInfinity);
    CHECK(s.latest[2] == kInfinity);
    CHECK(s.earliest[1] == Sec(1));
    CHECK(s.latest[1] == Sec(2));
  }
  SECTION("a negative cycle neither reachable from nor reaching the origin") {
    TickConstraint c[] = {{1, 2, Sec(5), Sec(4)}};  // min > max on events 1 and 2 only
    DistanceGraph g(3, c);
    StnSchedule s = SolveSchedule(g);
    REQUIRE(!s.consistent);
    CheckCycle(g, s.cycle);
    CHECK(s.cycle.Events() == std::vector<int>{1, 2});
  }
  SECTION("a negative self loop") {
    TickConstraint c[] = {{0, 1, Sec(0), kInfinity}, {1, 1, Sec(1), kInfinity}};
    DistanceGraph g(2, c);
    StnSchedule s = SolveSchedule(g);
    REQUIRE(!s.consistent);
    REQUIRE(s.cycle.edges.size() == 1);
    CHECK(s.cycle.edges[0].constraint == 1);
    CHECK(s.cycle.weight == Sec(-1));
  }
  SECTION("a zero-weight (rigid) cycle of decimals is consistent") {
    // 0.1 + 0.2 == 0.3 exactly in ticks; in doubles the cycle would weigh -2.8e-17.
    model::Stn stn;
    for (const char* name : {"a", "b", "c"}) stn.AddEvent(name);
    stn.AddConstraint(0, 1, 0.1, 0.1);
    stn.AddConstraint(1, 2, 0.2, 0.2);
    stn.AddConstraint(0, 2, 0.3, 0.3);
    tcc::testing::DiagCapture diags;
    std::optional<StnSolveResult> r = SolveStn(stn, {}, diags);
    REQUIRE(r);
    CHECK(r->schedule.consistent);
    CHECK(diags.size() == 0);
  }
}

TEST_CASE("bounds are converted to exact ticks", "[plan][stn]") {
  Ticks t = 0;
  CHECK(SecondsToTicks(0.1, &t) == TickConversion::kExact);
  CHECK(t == 100000);
  CHECK(SecondsToTicks(-31.25, &t) == TickConversion::kExact);
  CHECK(t == -31250000);
  CHECK(SecondsToTicks(1e-7, &t) == TickConversion::kRounded);
  CHECK(t == 0);
  CHECK(SecondsToTicks(1e13, &t) == TickConversion::kOutOfRange);
  CHECK(SecondsToTicks(std::nan(""), &t) == TickConversion::kOutOfRange);
  CHECK(SecondsToTicks(-HUGE_VAL, &t) == TickConversion::kExact);
  CHECK(t == -kInfinity);
  CHECK(TicksToSeconds(100000) == 0.1);
  CHECK(TicksToSeconds(-kInfinity) == -HUGE_VAL);

  model::Stn stn;
  stn.AddEvent("a");
  stn.AddEvent("b");
  stn.AddConstraint(0, 1, 1e-7, HUGE_VAL);
  tcc::testing::DiagCapture diags;
  REQUIRE(ConvertStn(stn, diags));
  CHECK(diags.warning_count() == 1);
  diags.Expect(DiagCode::kStnBoundRounded, "not a whole number of microseconds");
  stn.AddConstraint(0, 1, HUGE_VAL, HUGE_VAL);  // min = +inf can never hold
  CHECK(!ConvertStn(stn, diags));
  CHECK(diags.error_count() == 1);
  diags.Expect(DiagCode::kStnTimeOutOfRange, "outside the range of exact STN times");
  // The first constraint is converted again, and rounded again.
  diags.Expect(DiagCode::kStnBoundRounded, "not a whole number of microseconds");
  model::Stn big;
  big.AddEvent("a");
  for (int i = 0; i < 3; ++i) big.AddConstraint(0, 0, -1e12, 1e12);
  tcc::testing::DiagCapture big_diags;
  CHECK(!ConvertStn(big, big_diags));  // each fits, their sum does not
  CHECK(big_diags.error_count() == 1);
  big_diags.Expect(DiagCode::kStnTimeOutOfRange, "sum to more than");
}

TEST_CASE("Bellman–Ford agrees with Floyd–Warshall on random networks", "[plan][stn][property]") {
  plan::testing::Rng rng{20240601};
  int consistent = 0, inconsistent = 0;
  for (int round = 0; round < 3000; ++round) {
    plan::testing::Network net = plan::testing::RandomNetwork(rng, round < 2000 ? 8 : 40);
    DistanceGraph g(net.events, net.constraints);
    StnSchedule s = SolveSchedule(g);
    std::optional<DistanceMatrix> fw = FloydWarshall(g);
    INFO("round " << round);
    REQUIRE(s.consistent == fw.has_value());
    if (!s.consistent) {
      ++inconsistent;
      CheckCycle(g, s.cycle);
      continue;
    }
    ++consistent;
    for (int v = 0; v < net.events; ++v) {
      CHECK(s.latest[v] == (*fw)(0, v));
      Ticks back = (*fw)(v, 0);
      CHECK(s.earliest[v] == (back == kInfinity ? -kInfinity : -back));
      ShortestPaths single = BellmanFord(g, v, SearchDirection::kForward);
      REQUIRE(!single.cycle);
      for (int w = 0; w < net.events; ++w) CHECK(single.distance[w] == (*fw)(v, w));
    }
  }
  // Both kinds occur often enough for the comparison to mean something.
  CHECK(consistent > 500);
  CHECK(inconsistent > 500);
}
