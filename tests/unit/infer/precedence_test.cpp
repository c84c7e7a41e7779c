#include <catch2/catch.hpp>

#include "tcc/infer/assembly_graphs.h"
#include "tcc/support/diagnostic_engine.h"

#include "../diag_capture.h"

using namespace tcc;

namespace {

// A project of n parts, each placed by one task `t<i>` (part `p<i>`), and facts in which
// task i's sweep is blocked by the parts in blocked_by[i].
struct Fixture {
  model::Project project;
  std::vector<model::TaskMotion> motions;
  model::GeometryFacts facts;

  explicit Fixture(int n) {
    for (int i = 0; i < n; ++i) {
      model::Part part;
      part.name = "p" + std::to_string(i);
      project.parts.push_back(part);
      model::Task task;
      task.name = "t" + std::to_string(i);
      task.moving.part = part.name;
      task.moving.part_index = i;
      project.tasks.push_back(task);
      model::TaskMotion m;
      m.task = i;
      m.moving_part = i;
      m.candidates.push_back({});
      motions.push_back(m);
      model::TaskSweepFacts s;
      s.task = i;
      s.swept = true;
      s.sweeps.push_back({});
      s.sweeps.back().feasible = true;
      s.chosen = 0;
      facts.tasks.push_back(s);
    }
  }
  void Block(int task, int part, double travel = 0) {
    facts.tasks[task].sweeps[0].blocking.push_back(part);
    facts.tasks[task].sweeps[0].blocked_at.push_back(travel);
  }
  void After(int task, int before) {
    model::TaskDependency dep;
    dep.task = project.tasks[before].name;
    dep.task_index = before;
    project.tasks[task].after.push_back(dep);
  }
  model::PrecedenceGraph Graph(DiagnosticEngine& diags) {
    return infer::BuildPrecedenceGraph(project, motions, facts, diags);
  }
};

bool HasEdge(const model::PrecedenceGraph& g, int a, int b) {
  for (const auto& e : g.edges) {
    if (e.before == a && e.after == b) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a part that blocks a task's sweep is assembled after it") {
  Fixture f(3);
  f.Block(0, 2);  // the lid (p2) blocks the rotor (t0)
  f.Block(1, 2);
  testing::DiagCapture diags;
  model::PrecedenceGraph g = f.Graph(diags);
  CHECK(g.acyclic());
  CHECK(g.edges.size() == 2);
  CHECK(HasEdge(g, 0, 2));
  CHECK(HasEdge(g, 1, 2));
  CHECK_FALSE(HasEdge(g, 0, 1));  // the rotors are independent
  CHECK(*infer::CountSequences(g) == "2");
  CHECK(diags.size() == 0);
}

TEST_CASE("user constraints are merged and marked; implied edges are found") {
  Fixture f(3);
  f.Block(0, 1);
  f.Block(1, 2);
  f.Block(0, 2);
  f.After(2, 0);  // the user also says t2 after t0
  testing::DiagCapture diags;
  model::PrecedenceGraph g = f.Graph(diags);
  REQUIRE(g.edges.size() == 3);
  const model::PrecedenceEdge& e02 = g.edges[1];
  CHECK(e02.before == 0);
  CHECK(e02.after == 2);
  REQUIRE(e02.reasons.size() == 2);
  CHECK(e02.reasons[0].kind == model::PrecedenceReason::Kind::kBlocking);
  CHECK(e02.reasons[1].kind == model::PrecedenceReason::Kind::kUser);
  CHECK(e02.implied);
  CHECK_FALSE(g.edges[0].implied);
  CHECK(*infer::CountSequences(g) == "1");
}

TEST_CASE("a cycle is an error that names its tasks and each edge's reason") {
  Fixture f(3);
  f.Block(0, 1);
  f.Block(1, 0);
  testing::DiagCapture diags;
  model::PrecedenceGraph g = f.Graph(diags);
  CHECK_FALSE(g.acyclic());
  REQUIRE(g.cycles.size() == 1);
  CHECK(g.cycles[0] == std::vector<int>{0, 1});
  REQUIRE(diags.size() == 1);
  Diagnostic d = diags.Expect(DiagCode::kPrecedenceCycle, "'t0', 't1'");
  CHECK(d.code == DiagCode::kPrecedenceCycle);
  CHECK(d.message.find("'t0', 't1'") != std::string::npos);
  REQUIRE(d.notes.size() == 2);
  CHECK(d.notes[0].message.find("part 'p1' (placed by 't1') blocks the removal of 'p0'") !=
        std::string::npos);
  CHECK_FALSE(infer::CountSequences(g));
}

TEST_CASE("a user constraint against the geometry closes a cycle") {
  Fixture f(2);
  f.Block(0, 1);  // t0 before t1 by geometry
  f.After(0, 1);  // the user writes t0 after t1
  testing::DiagCapture diags;
  model::PrecedenceGraph g = f.Graph(diags);
  REQUIRE(diags.size() == 1);
  Diagnostic d = diags.Expect(DiagCode::kPrecedenceCycle, "'t0', 't1'");
  REQUIRE(d.notes.size() == 2);
  CHECK(d.notes[1].message == "'t0' is written to come after 't1'");
}

TEST_CASE("fixed parts and parts without a task give no edges") {
  Fixture f(2);
  model::Part fixture;
  fixture.name = "table";
  fixture.fixed = true;
  f.project.parts.push_back(fixture);
  f.Block(0, 2);  // (a feasible sweep never lists one, but if it did: no task places it)
  testing::DiagCapture diags;
  CHECK(f.Graph(diags).edges.empty());
}

TEST_CASE("sequence counts") {
  testing::DiagCapture diags;
  SECTION("an antichain of 5 tasks has 5! orders") {
    Fixture f(5);
    CHECK(*infer::CountSequences(f.Graph(diags)) == "120");
  }
  SECTION("the Cranfield benchmark: 840 orders") {
    // back(0) < sq1(1), sq2(2), r1(3), r2(4), shaft(5); sq1, sq2 < sep(6); shaft < pend(7);
    // sep, pend, r1, r2 < front(8).
    Fixture f(9);
    for (int p : {1, 2, 3, 4, 5}) f.Block(0, p);
    f.Block(1, 6);
    f.Block(2, 6);
    f.Block(5, 7);
    for (int p : {6, 7, 3, 4}) f.Block(p, 8);
    CHECK(*infer::CountSequences(f.Graph(diags)) == "840");
  }
  SECTION("the 10-part Cranfield variants (planning.md): 3080 and 2240") {
    Fixture f(10);  // 9: the pendulum head, after the pendulum
    for (int p : {1, 2, 3, 4, 5}) f.Block(0, p);
    f.Block(1, 6);
    f.Block(2, 6);
    f.Block(5, 7);
    for (int p : {6, 7, 3, 4}) f.Block(p, 8);
    f.Block(7, 9);
    CHECK(*infer::CountSequences(f.Graph(diags)) == "3080");
    f.Block(9, 8);  // the head also before the front faceplate
    CHECK(*infer::CountSequences(f.Graph(diags)) == "2240");
  }
  SECTION("25 independent tasks are counted exactly, 26 are not counted") {
    Fixture f(25);
    CHECK(*infer::CountSequences(f.Graph(diags)) == "15511210043330985984000000");
    Fixture g(26);
    CHECK_FALSE(infer::CountSequences(g.Graph(diags)));
  }
  SECTION("a chain has one order; a star-and-antichain poset is counted by dynamic programming") {
    Fixture chain(20);
    for (int i = 0; i + 1 < 20; ++i) chain.Block(i, i + 1);
    CHECK(*infer::CountSequences(chain.Graph(diags)) == "1");
    // Two chains of 3 crossing at one task (no task comparable with all): 0<1<2, 3<1<4.
    Fixture x(5);
    x.Block(0, 1);
    x.Block(1, 2);
    x.Block(3, 1);
    x.Block(1, 4);
    CHECK(*infer::CountSequences(x.Graph(diags)) == "4");
    // Two independent chains of 2 and a zig-zag 0<1>2<3: known small counts.
    Fixture z(4);
    z.Block(0, 1);
    z.Block(2, 1);
    z.Block(2, 3);
    CHECK(*infer::CountSequences(z.Graph(diags)) == "5");
  }
}
