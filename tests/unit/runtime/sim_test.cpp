// The simulator: motion profiles, the analytic peg/hole contact, the force-controlled
// insertion of seed 001, jamming, screwing, collisions, recognition, determinism.
#include <cmath>

#include <catch2/catch.hpp>

#include "../../../lib/runtime/contact.h"
#include "../../../lib/runtime/motion.h"
#include "run_util.h"

using namespace tcc::runtime;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime::test;  // NOLINT(google-build-using-namespace): test file
using tcc::model::Pose;
using tcc::model::Vec3;

namespace {

State* FindState(Bundle& b, const std::string& task, const std::string& state) {
  for (Task& t : b.tasks) {
    if (t.name != task) continue;
    for (State& s : t.fsm.states) {
      if (s.name == state) return &s;
    }
  }
  return nullptr;
}

void SetGoalZ(Bundle& b, const std::string& task, const std::string& state, double dx, double z) {
  State* s = FindState(b, task, state);
  REQUIRE(s);
  Pose& goal = s->config.at("goal").constant->pose;
  goal.position.x() += dx;
  goal.position.z() = z;
}

CylinderGeom Hole(double r, double depth, bool blind, double chamfer = 5e-4) {
  CylinderGeom h;
  h.frame = Pose{Vec3(0, 0, 0.2), Eigen::Quaterniond(0, 0, 1, 0)};  // z into the hole (down)
  h.radius = r;
  h.z0 = 0;
  h.z1 = depth;
  h.hole = true;
  h.blind = blind;
  h.chamfer = chamfer;
  return h;
}

CylinderGeom Peg(double r, double length) {
  CylinderGeom p;
  p.radius = r;
  p.z0 = 0;
  p.z1 = length;
  return p;
}

// The peg body's pose with its tip at height z and lateral offset (x, 0).
Pose PegAt(double x, double z) { return Pose{Vec3(x, 0, z), Eigen::Quaterniond::Identity()}; }

}  // namespace

TEST_CASE("motion: trapezoidal and triangular profiles respect the limits", "[runtime][sim]") {
  Trapezoid t = Trapezoid::Make(1.0, 0.25, 1.2);
  CHECK(t.v == Approx(0.25));
  CHECK(t.duration == Approx(1.0 / 0.25 + 0.25 / 1.2));
  CHECK(t.Position(t.duration) == Approx(1.0));
  CHECK(t.Speed(t.duration / 2) == Approx(0.25));
  Trapezoid tri = Trapezoid::Make(0.01, 0.25, 1.2);
  CHECK(tri.v < 0.25);
  CHECK(tri.duration == Approx(2 * std::sqrt(0.01 / 1.2)));
  CartesianMove m(Pose{}, Pose{Vec3(0.3, 0, 0), Eigen::Quaterniond::Identity()}, 0.1, 1.0, 1.5, 3);
  CHECK(m.At(m.duration()).position.x() == Approx(0.3));
  CHECK(m.Velocity(m.duration() / 2).norm() == Approx(0.1));
}

TEST_CASE("contact: the analytic peg/hole model (chamfer, walls, bottom, face, jam)",
          "[runtime][sim][contact]") {
  ContactParams params;
  const Pose housing{};
  CylinderGeom hole = Hole(0.0101, 0.05, true);
  CylinderGeom peg = Peg(0.01, 0.1);
  SECTION("above the hole: no contact") {
    MatingResult m = MateCylinders(peg, PegAt(0, 0.2015), hole, housing, params);
    CHECK(m.active);
    CHECK(m.points.empty());
  }
  SECTION("aligned inside: no wall contact, engaged, clearance 0.1 mm") {
    MatingResult m = MateCylinders(peg, PegAt(0, 0.18), hole, housing, params);
    CHECK(m.points.empty());
    CHECK(m.clearance == Approx(1e-4));
    CHECK(m.engaged == Approx(0.02 - 5e-4));
  }
  SECTION("off by 0.4 mm at the entry: the chamfer pushes it in and back up") {
    MatingResult m = MateCylinders(peg, PegAt(0.0004, 0.1998), hole, housing, params);
    REQUIRE(m.points.size() == 1);
    CHECK(m.points[0].normal.x() < 0);  // toward the axis
    CHECK(m.points[0].normal.z() > 0);  // out of the hole
  }
  SECTION("off by more than the clearance inside: a wall contact toward the axis") {
    MatingResult m = MateCylinders(peg, PegAt(0.0003, 0.18), hole, housing, params);
    REQUIRE_FALSE(m.points.empty());
    for (const ContactPoint& p : m.points) {
      CHECK(p.normal.x() == Approx(-1));
      CHECK(p.depth == Approx(0.0002));
    }
  }
  SECTION("at the bottom of a blind hole") {
    MatingResult m = MateCylinders(peg, PegAt(0, 0.2 - 0.0501), hole, housing, params);
    REQUIRE(m.points.size() == 1);
    CHECK(m.points[0].normal.z() == Approx(1));
    CHECK(m.points[0].depth == Approx(1e-4));
  }
  SECTION("beside the hole: the face holds it up") {
    MatingResult m = MateCylinders(peg, PegAt(0.015, 0.199), hole, housing, params);
    REQUIRE(m.points.size() == 1);
    CHECK(m.points[0].depth == Approx(0.001));
    CHECK(m.points[0].normal.z() == Approx(1));
  }
  SECTION("a peg larger than the hole jams in the chamfer") {
    MatingResult m = MateCylinders(Peg(0.0102, 0.1), PegAt(0, 0.199), hole, housing, params);
    REQUIRE(m.points.size() == 1);
    CHECK(m.points[0].depth > 0);
    CHECK(m.points[0].normal.z() > 0.99);  // symmetric: the ring pushes straight back
  }
  SECTION("tilted by 10 degrees: not mated analytically (the meshes take over)") {
    Pose tilted{Vec3(0, 0, 0.19), Eigen::Quaterniond(Eigen::AngleAxisd(0.17, Vec3::UnitX()))};
    CHECK_FALSE(MateCylinders(peg, tilted, hole, housing, params).active);
  }
}

TEST_CASE(
    "sim: the compressor's insertion is seed 001's damping force controller against the walls' "
    "friction: an entry spike, the plateau at the set-point when seated, the dither the walls take",
    "[runtime][sim][compressor]") {
  auto run = RunBundle("compressor/bundle.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  for (const char* task : {"insert_littlerotor", "insert_bigrotor"}) {
    const std::string approach = std::string(task) + "/approach";
    const std::string insert = std::string(task) + "/insert";
    // The rotor is aligned with its bore: the approach reaches the mouth without a force.
    CHECK(run->OutcomeOf(approach) == "reached");
    CHECK(run->OutcomeOf(insert) == "inserted");
    // The test bundle's set-points (seed 001 Tab. II, tests/runtime/make_bundles.py).
    const double commanded = std::string(task) == "insert_littlerotor" ? -31.1 : -33.5;
    const double dither = std::string(task) == "insert_littlerotor" ? 1.13 : 1.33;
    const double t0 = run->Of("enter", insert).front()->t;
    const double t1 = run->Of("exit", insert).front()->t;
    // Early (the first tenth of the time): short engagement, the walls press hard, friction
    // peaks; late (before seating): the long engagement takes the dither with small forces.
    double early = 0, late = 0, max_torque = 0, last_fz = 0, previous = 0;
    int slips = 0;  // early drops of the force by more than 0.5 N between samples (10 ms)
    for (const auto* s : run->Of("sample")) {
      if (s->t < t0 || s->t > t1) continue;
      const std::vector<double>& w = s->vector.at("wrench");
      REQUIRE(w.size() == 6);
      CHECK(w[2] <= 1e-9);  // the tool pushes down or not at all
      const double f = -w[2];
      if (s->t < t0 + 0.25 * (t1 - t0) && f < previous - 0.5) ++slips;
      previous = f;
      if (s->t < t0 + 0.1 * (t1 - t0)) early = std::max(early, f);
      if (s->t > t0 + 0.5 * (t1 - t0) && s->t < t1 - 0.3) late = std::max(late, f);
      max_torque = std::max(max_torque, std::hypot(w[3], w[4]));
      last_fz = w[2];
    }
    INFO(task << ": entry " << early << " N, late " << late << " N, at the seat " << last_fz
              << " N, dither measured " << max_torque << " N*m, " << slips << " slips");
    CHECK(early > 2 * late);                           // the entry spike
    CHECK(slips >= 3);                                 // stick-slip where the walls press hard
    CHECK(early < -commanded);                         // which the controller pushes through
    CHECK(last_fz == Approx(commanded).epsilon(0.1));  // seated: the plateau at the set-point
    CHECK(max_torque > 0.5);                           // the walls take the dither ...
    CHECK(max_torque <= dither + 1e-9);                // ... never more than the tool applies
  }
  CHECK(run->OutcomeOf("place_lid/place") == "contact");
  // Every part ends near its assembled pose.
  const std::string& errors = run->Of("end").front()->json.at("assembly_error");
  CHECK(errors.find("e-05") != std::string::npos);
}

TEST_CASE("sim: too much dither presses the walls so hard that the rotor jams at the entry",
          "[runtime][sim]") {
  // 4 N*m instead of 1.13: at a short engagement the walls' static friction is far above the
  // -31.1 N the controller pushes with, so the rotor sticks there until the timeout.
  auto run = RunBundle("compressor/bundle.json", {}, "", false, "", [](Bundle& b) {
    for (Task& t : b.tasks) {
      if (t.name != "insert_littlerotor") continue;
      for (Param& p : t.params) {
        if (p.name == "dither_amplitude" && p.value && p.value->constant)
          p.value->constant->s = 4.0;
      }
    }
  });
  REQUIRE(run->loaded);
  CHECK_FALSE(run->result.success);
  CHECK(run->OutcomeOf("insert_littlerotor/insert") == "timeout");
  // Jammed near the entry: the rotor went in a few millimetres, not its 192 mm, and the wrist
  // pushed with the set-point all along (a stuck part: the controller's force is its command).
  const double t0 = run->Of("enter", "insert_littlerotor/insert").front()->t;
  const auto samples = run->Of("sample");
  double z0 = 0, z1 = 0, fz = 0;
  for (const auto* s : samples) {
    if (s->t < t0) continue;
    if (z0 == 0) z0 = s->vector.at("pose")[2];
    if (s->t < t0 + 19.0) {
      z1 = s->vector.at("pose")[2];
      fz = s->vector.at("wrench")[2];
    }
  }
  CHECK(z0 - z1 < 0.03);
  CHECK(fz == Approx(-31.1).epsilon(0.05));
}

TEST_CASE("sim: a too-small clearance jams and ends on the timeout outcome", "[runtime][sim]") {
  RunOptions o;
  auto run = RunBundle("peg_in_hole/bundle.json", o, "", false, "", [](Bundle& b) {
    for (Part& p : b.parts) {
      for (Cylinder& c : p.cylinders) {
        if (c.hole) c.radius = 0.00994;  // smaller than the 9.95 mm peg
      }
    }
  });
  REQUIRE(run->loaded);
  CHECK_FALSE(run->result.success);
  // The guarded approach stops on the chamfer, the insertion cannot go on: timeout.
  CHECK(run->OutcomeOf("insert_peg/approach") == "contact");
  CHECK(run->OutcomeOf("insert_peg/insert") == "timeout");
  CHECK(run->result.outcome == "timeout");
  CHECK(run->Of("exit_handler", "insert_peg/insert").size() == 1);
}

TEST_CASE("sim: screw_in ramps its torque to the threshold", "[runtime][sim]") {
  auto run = RunBundle("screwing/bundle.json");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  const std::string screw = "screw_m4/screw_operation/screw";
  CHECK(run->OutcomeOf(screw) == "tightened");
  double t0 = run->Of("enter", screw).front()->t, t1 = run->Of("exit", screw).front()->t;
  double last = 0, peak = 0;
  bool monotonic = true;
  for (const auto* s : run->Of("sample")) {
    if (s->t <= t0 || s->t > t1) continue;
    double tz = std::abs(s->vector.at("wrench")[5]);
    if (tz + 1e-9 < last) monotonic = false;
    last = tz;
    peak = std::max(peak, tz);
  }
  CHECK(monotonic);
  CHECK(peak >= 2.5);  // the sample at the observer's cycle
  CHECK(peak <= 2.55);
}

TEST_CASE("sim: a collision with the environment stops the motion (collision outcome)",
          "[runtime][sim]") {
  SECTION("a rotor driven into the housing's top face (analytic)") {
    auto run = RunBundle("compressor/bundle.json", {}, "", false, "", [](Bundle& b) {
      SetGoalZ(b, "insert_littlerotor", "prehole", 0.03, 0.3);
      SetGoalZ(b, "insert_littlerotor", "above_hole", 0.03, 0.5);
    });
    REQUIRE(run->loaded);
    CHECK(run->OutcomeOf("insert_littlerotor/prehole") == "collision");
    CHECK(run->result.outcome == "collision");
    const auto* fired = run->Of("observer", "insert_littlerotor/prehole").front();
    CHECK(fired->Get("kind") == "safety");
    CHECK(fired->Get("reason").find("housing") != std::string::npos);
  }
  SECTION("the lid driven into the housing (meshes through FCL)") {
    auto run = RunBundle("compressor/bundle.json", {}, "", false, "",
                         [](Bundle& b) { SetGoalZ(b, "place_lid", "preplace", 0.0, 0.15); });
    REQUIRE(run->loaded);
    CHECK(run->OutcomeOf("place_lid/preplace") == "collision");
  }
}

TEST_CASE("sim: the gripper and wrist volumes collide with the cell", "[runtime][sim]") {
  SECTION("an empty gripper driven down beside the plate") {
    // The plate is 100 mm square, 40 mm high, at the origin. The TCP goes down 25 mm beside its
    // edge (x = 75 mm) to 10 mm above the table: nothing at the fingers, but the gripper's
    // body, 80 mm wide and from 20 mm behind the TCP, comes down onto the plate.
    auto run = RunBundle("peg_in_hole/bundle.json", {}, "", false, "",
                         [](Bundle& b) { SetGoalZ(b, "insert_peg", "pregrasp", -0.075, 0.01); });
    REQUIRE(run->loaded);
    CHECK(run->OutcomeOf("insert_peg/pregrasp") == "collision");
    const auto* fired = run->Of("observer", "insert_peg/pregrasp").front();
    CHECK(fired->Get("reason") == "collision with plate (the gripper or wrist)");
    // The tool stopped over the plate, its body not far into it.
    const std::string& robot = run->Of("end").front()->json.at("robot");
    CHECK(robot.find("\"holding\":\"\"") != std::string::npos);
  }
  SECTION("50 mm from the plate's edge, the same move is fine") {
    auto run = RunBundle("peg_in_hole/bundle.json", {}, "", false, "",
                         [](Bundle& b) { SetGoalZ(b, "insert_peg", "pregrasp", -0.05, 0.01); });
    REQUIRE(run->loaded);
    CHECK(run->OutcomeOf("insert_peg/pregrasp") == "reached");
  }
}

TEST_CASE("sim: recognize returns the world file's pose with seeded noise, or not_found",
          "[runtime][sim]") {
  std::string world = "parts:\n  pin: {pose: {position: [310 mm, 190 mm, 0 mm]}}\n";
  auto run = RunBundle("recognize_pick/bundle.json", {}, "", false, world);
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  const auto* result = run->Of("result", "find_pin/look").front();
  CHECK(result->Get("flow") == "pin_pose");
  CHECK(result->json.at("value").find("0.31") != std::string::npos);
  auto again = RunBundle("recognize_pick/bundle.json", {}, "", false, world);
  CHECK(again->Of("result").front()->json.at("value") == result->json.at("value"));  // seeded
  auto missing =
      RunBundle("recognize_pick/bundle.json", {}, "", false, "parts:\n  pin: {missing: true}\n");
  CHECK(missing->OutcomeOf("find_pin/look") == "not_found");
  CHECK_FALSE(missing->result.success);
}

TEST_CASE("sim: the same bundle gives the same run", "[runtime][sim]") {
  auto a = RunBundle("compressor/bundle.json");
  auto b = RunBundle("compressor/bundle.json");
  REQUIRE(a->events.size() == b->events.size());
  for (size_t i = 0; i < a->events.size(); ++i) {
    if (EventToJson(a->events[i]) != EventToJson(b->events[i])) {
      FAIL("event " << i << " differs: " << EventToJson(a->events[i]));
    }
  }
}

TEST_CASE("sim: a gripper closing on nothing closes; another hand holds a part where it is",
          "[runtime][sim]") {
  SECTION("nothing in reach: the call is done and nothing is held") {
    auto run = RunBundle("peg_in_hole/bundle.json", {}, "", false, "", [](Bundle& b) {
      for (Part& p : b.parts) {
        if (p.name == "peg") p.start.position.x() += 0.5;
      }
    });
    REQUIRE(run->loaded);
    auto calls = run->Of("call");
    REQUIRE_FALSE(calls.empty());
    CHECK(calls.front()->Get("result") == "done");
    CHECK(run->Of("end").front()->json.at("robot").find("\"holding\":\"\"") != std::string::npos);
  }
  SECTION("a task with hand 1 grips the peg for a second hand: it stays at its start") {
    auto run = RunBundle("peg_in_hole/bundle.json", {}, "", false, "", [](Bundle& b) {
      Param hand;
      hand.name = "hand";
      hand.type = tcc::model::Type{tcc::model::ValueKind::kInt, {}, false};
      BValue v;
      v.type = hand.type;
      v.constant = tcc::model::Value::Int(1);
      hand.value = v;
      b.tasks.front().params.push_back(hand);
    });
    REQUIRE(run->loaded);
    auto calls = run->Of("call");
    REQUIRE_FALSE(calls.empty());
    CHECK(calls.front()->Get("result") == "done");
    const std::string& error = run->Of("end").front()->json.at("assembly_error");
    CHECK(error.find("\"peg\":0.1503") != std::string::npos);  // |start - assembled|: never moved
  }
}
