// Times lib/motion's transfer planning for bench/motion_bench.py, and OMPL's standard setup on
// the same problems (the baseline). Two modes, each printing one JSON document on stdout:
//
//   tcc_motion_bench project WORKFLOW   CheckProject on the workflow: every transfer as the
//       pipeline planned it (its time, checks, lengths), then each transfer's problem (the
//       cell as it was at that step, motion::Transfer::problem) planned again with PlanTransfer
//       (which must count the same checks: it is deterministic) and with the baseline.
//   tcc_motion_bench clutter            a synthetic cell: fixed boxes and pillars of varied
//       sizes on the table between the carried parts' starts and their targets; transfers
//       carrying a part across and going back empty, each planned with PlanTransfer and with
//       the baseline.
//
// The baseline is what a user of OMPL writes: ompl::geometric::SimpleSetup over the SE(3)
// space with the same bounds, RRTConnect, the default DiscreteMotionValidator at its default
// resolution, simplifySolution(), and the same validity test (lib/motion's CellChecker, with
// the margin). It gets the same iteration budget as tcc's planner (and a time cap). Both
// planners' paths are then checked densely (every 1 mm of travel of the body's farthest
// point): whether they come within the margin anywhere, and whether they touch anything.
//
// OMPL's headers stay in this file (and lib/motion/planner.cpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "tcc/motion/planner.h"
#include "tcc/motion/transfers.h"
#include "tcc/pipeline/check.h"

#include "cell_checker.h"  // lib/motion's private header: the validity test both planners use

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using tcc::model::Pose;
using tcc::model::Vec3;
using tcc::motion::CellChecker;
using tcc::motion::PlannerOptions;
using tcc::motion::TransferPath;
using tcc::motion::TransferProblem;
using Json = nlohmann::json;
using Se3 = ob::SE3StateSpace::StateType;

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Pose ToPose(const ob::State* s) {
  const auto* st = s->as<Se3>();
  const auto& r = st->rotation();
  return Pose{Vec3(st->getX(), st->getY(), st->getZ()),
              Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized()};
}

void FromPose(const Pose& p, ob::State* s) {
  auto* st = s->as<Se3>();
  st->setXYZ(p.position.x(), p.position.y(), p.position.z());
  Eigen::Quaterniond q = p.rotation.normalized();
  st->rotation().x = q.x();
  st->rotation().y = q.y();
  st->rotation().z = q.z();
  st->rotation().w = q.w();
}

double PathLength(const std::vector<Pose>& poses) {
  double l = 0;
  for (size_t i = 1; i < poses.size(); ++i) l += (poses[i].position - poses[i - 1].position).norm();
  return l;
}

const char* StatusName(TransferPath::Status s) {
  switch (s) {
    case TransferPath::Status::kFound:
      return "found";
    case TransferPath::Status::kStartBlocked:
      return "start_blocked";
    case TransferPath::Status::kGoalBlocked:
      return "goal_blocked";
    case TransferPath::Status::kNoPath:
      return "no_path";
  }
  return "?";
}

// ---- the dense check of a path -------------------------------------------------------------

struct Dense {
  bool within_margin = false;  // some pose of the path is within the margin of something
  bool touches = false;        // some pose of the path touches or crosses something
};

Dense CheckDensely(const TransferProblem& problem, const std::vector<Pose>& poses, double margin) {
  Dense out;
  if (poses.size() < 2) return out;
  CellChecker with_margin(problem, margin), touching(problem, 1e-9);
  const double radius = with_margin.radius();
  for (size_t i = 1; i < poses.size(); ++i) {
    const Pose& a = poses[i - 1];
    const Pose& b = poses[i];
    const double travel =
        (b.position - a.position).norm() + a.rotation.angularDistance(b.rotation) * radius;
    const int n = std::max(1, static_cast<int>(std::ceil(travel / 0.001)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      Pose at{a.position + t * (b.position - a.position), a.rotation.slerp(t, b.rotation)};
      if (!with_margin.Valid(at)) {
        out.within_margin = true;
        if (!touching.Valid(at)) {
          out.touches = true;
          return out;
        }
      }
    }
  }
  return out;
}

// ---- the baseline: OMPL's standard setup ---------------------------------------------------

struct BaselineOptions {
  int max_iterations = 1000;
  double max_seconds = 5;
};

Json Baseline(const TransferProblem& problem, const PlannerOptions& planner,
              const BaselineOptions& options) {
  const auto start_clock = std::chrono::steady_clock::now();
  CellChecker checker(problem, planner.margin);
  auto space = std::make_shared<ob::SE3StateSpace>();
  // The same search box as lib/motion/planner.cpp's.
  tcc::collision::Box box = checker.obstacle_bounds();
  box.Add(problem.start.position);
  box.Add(problem.goal.position);
  const double reach = checker.radius() + 0.1;
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.lo[i] - reach);
    bounds.setHigh(i, box.hi[i] + reach);
  }
  bounds.setLow(2, std::max(box.lo.z() - reach, problem.table_height));
  bounds.setHigh(2, box.hi.z() + reach + planner.headroom);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&checker](const ob::State* s) { return checker.Valid(ToPose(s)); });
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
  FromPose(problem.start, start.get());
  FromPose(problem.goal, goal.get());
  ss.setStartAndGoalStates(start, goal);
  int iterations = 0;
  const auto solve_clock = std::chrono::steady_clock::now();
  ob::PlannerTerminationCondition ptc([&] {
    return ++iterations > options.max_iterations || Since(solve_clock) > options.max_seconds;
  });
  ob::PlannerStatus status = ss.solve(ptc);
  Json out;
  const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  std::vector<Pose> poses;
  if (solved) {
    ss.simplifySolution();
    const og::PathGeometric& path = ss.getSolutionPath();
    for (size_t i = 0; i < path.getStateCount(); ++i) poses.push_back(ToPose(path.getState(i)));
  }
  out["seconds"] = Since(start_clock);
  out["solved"] = solved;
  out["checks"] = checker.checks();
  out["iterations"] = iterations;
  out["length"] = PathLength(poses);
  out["waypoints"] = poses.size();
  Dense d = CheckDensely(problem, poses, planner.margin);
  out["within_margin"] = d.within_margin;
  out["touches"] = d.touches;
  return out;
}

// What the checker costs to set up (CellChecker's constructor: the meshes from the cache, and
// how many of them it had to prepare anew) and
// what one check costs, in its two queries, at poses along the straight line (after
// one warm-up call, so the meshes' trees are built): Valid (the state test, a distance capped
// at the margin) and ClearanceBound (the box bound MoveFree steps by).
Json CheckCost(const TransferProblem& problem, const PlannerOptions& planner) {
  const size_t builds = tcc::collision::MeshCache::Shared().builds();
  const auto setup_clock = std::chrono::steady_clock::now();
  CellChecker checker(problem, planner.margin);
  const double setup = Since(setup_clock);
  const size_t setup_builds = tcc::collision::MeshCache::Shared().builds() - builds;
  checker.Valid(problem.start);
  checker.ClearanceBound(problem.start, planner.margin + 0.1);
  constexpr int kPoses = 11;
  double valid = 0, clearance = 0;
  auto along = [&problem](int i) {
    const double t = static_cast<double>(i) / (kPoses - 1);
    return Pose{problem.start.position + t * (problem.goal.position - problem.start.position),
                problem.start.rotation.slerp(t, problem.goal.rotation)};
  };
  for (int i = 0; i < kPoses; ++i) {
    const Pose at = along(i);
    auto clock = std::chrono::steady_clock::now();
    checker.Valid(at);
    valid += Since(clock);
    clock = std::chrono::steady_clock::now();
    checker.ClearanceBound(at, planner.margin + 0.1);
    clearance += Since(clock);
  }
  Json out{{"setup_s", setup},
           {"setup_mesh_builds", setup_builds},
           {"valid_s", valid / kPoses},
           {"clearance_s", clearance / kPoses}};
  // Where a slow Valid spends its time: the obstacle that costs most alone, at the same
  // poses.
  if (valid / kPoses > 0.001) {
    double worst = -1;
    for (const tcc::motion::Obstacle& o : problem.obstacles) {
      TransferProblem alone = problem;
      alone.obstacles = {o};
      CellChecker one(alone, planner.margin);
      one.Valid(problem.start);
      const auto clock = std::chrono::steady_clock::now();
      for (int i = 0; i < kPoses; ++i) one.Valid(along(i));
      const double s = Since(clock) / kPoses;
      if (s > worst) {
        worst = s;
        out["slowest_obstacle"] = o.name;
        out["slowest_obstacle_clearance_s"] = s;
      }
    }
  }
  return out;
}

Json Tcc(const TransferProblem& problem, const PlannerOptions& planner) {
  TransferPath path = tcc::motion::PlanTransfer(problem, planner);
  Json out;
  out["check_cost"] = CheckCost(problem, planner);
  out["status"] = StatusName(path.status);
  out["straight"] = path.straight;
  out["seconds"] = path.seconds;
  out["checks"] = path.checks;
  out["length"] = path.length;
  out["straight_length"] = path.straight_length;
  out["waypoints"] = path.poses.size();
  Dense d = CheckDensely(problem, path.poses, planner.margin);
  out["within_margin"] = d.within_margin;
  out["touches"] = d.touches;
  return out;
}

// \p repeats checks of the project: each transfer's time is the median of its times (the
// planner is deterministic: the same transfers, the same checks, every time).
int RunProject(const std::string& workflow, int repeats, const BaselineOptions& baseline,
               bool with_baseline) {
  tcc::SourceManager sources;
  tcc::DiagnosticEngine diags;
  tcc::pipeline::CheckOptions options;
  std::vector<double> check_times;
  std::vector<std::vector<double>> transfer_times;
  auto record = [&](const tcc::pipeline::CheckedProject& checked, double seconds) {
    check_times.push_back(seconds);
    transfer_times.resize(checked.transfers.size());
    for (size_t i = 0; i < checked.transfers.size(); ++i)
      transfer_times[i].push_back(checked.transfers[i].path.seconds);
  };
  const size_t builds = tcc::collision::MeshCache::Shared().builds();
  auto clock = std::chrono::steady_clock::now();
  tcc::pipeline::CheckedProject c = tcc::pipeline::CheckProject(workflow, options, sources, diags);
  record(c, Since(clock));
  const size_t check_builds = tcc::collision::MeshCache::Shared().builds() - builds;
  for (int r = 1; r < repeats; ++r) {
    tcc::SourceManager run_sources;
    tcc::DiagnosticEngine run_diags;
    clock = std::chrono::steady_clock::now();
    tcc::pipeline::CheckedProject again =
        tcc::pipeline::CheckProject(workflow, options, run_sources, run_diags);
    record(again, Since(clock));
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  const double check_s = median(check_times);
  Json out;
  out["repeats"] = repeats;
  out["mesh_builds"] = check_builds;  // meshes prepared for collision queries while checking
  out["meshes"] = c.project() ? c.project()->meshes.size() : 0;
  out["workflow"] = workflow;
  out["check_seconds"] = check_s;
  out["errors"] = c.errors;
  out["tasks"] = c.order.size();
  Json transfers = Json::array();
  for (size_t i = 0; i < c.transfers.size(); ++i) {
    const tcc::motion::Transfer& t = c.transfers[i];
    Json j;
    j["task"] = t.task;
    j["state"] = t.state;
    j["part"] = t.part;
    j["step"] = t.step;
    j["planned"] = t.planned;
    if (t.planned) {
      j["status"] = StatusName(t.path.status);
      j["straight"] = t.path.straight;
      j["seconds"] = median(transfer_times[i]);
      j["checks"] = t.path.checks;
      j["length"] = t.path.length;
      j["straight_length"] = t.path.straight_length;
      j["waypoints"] = t.path.poses.size();
      {
        // The problem the pipeline planned, planned again on its own.
        const TransferProblem& p = t.problem;
        Json again = Tcc(p, options.planner);
        again["same_problem"] = again["checks"] == j["checks"];
        j["tcc_again"] = again;
        if (with_baseline) j["baseline"] = Baseline(p, options.planner, baseline);
      }
    }
    transfers.push_back(j);
  }
  out["transfers"] = transfers;
  std::cout << out.dump() << "\n";
  return 0;
}

// ---- the synthetic cluttered cell ----------------------------------------------------------

// A closed box of 12 triangles (what a box exported to STL is), centred on the origin.
tcc::model::Mesh BoxMesh(const Vec3& size) {
  tcc::model::Mesh m;
  const Vec3 h = size / 2;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.min = -h;
  m.max = h;
  return m;
}

struct ClutterOptions {
  int obstacles = 60;
  int transfers = 12;  // each a carry across and a return with the empty gripper
  unsigned seed = 1;
};

int RunClutter(const ClutterOptions& clutter, const BaselineOptions& baseline, bool with_baseline) {
  std::mt19937 rng(clutter.seed);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  // Obstacles: boxes and pillars on a jittered grid over x in [-0.3, 0.3], y in [-0.3, 0.3]:
  // footprints 2 to 8 cm, heights 3 to 40 cm, turned about the vertical.
  std::vector<tcc::model::Mesh> obstacle_meshes;
  std::vector<Pose> obstacle_poses;
  const int columns = static_cast<int>(std::ceil(std::sqrt(clutter.obstacles)));
  const int rows = (clutter.obstacles + columns - 1) / columns;
  const double pitch_x = 0.6 / columns, pitch_y = 0.6 / rows;
  for (int i = 0; i < clutter.obstacles; ++i) {
    const int cx = i % columns, cy = i / columns;
    Vec3 size(uniform(0.02, 0.08), uniform(0.02, 0.08), uniform(0.03, 0.40));
    const double x = -0.3 + (cx + 0.5) * pitch_x + uniform(-0.25, 0.25) * pitch_x;
    const double y = -0.3 + (cy + 0.5) * pitch_y + uniform(-0.25, 0.25) * pitch_y;
    obstacle_meshes.push_back(BoxMesh(size));
    obstacle_poses.push_back(Pose::FromAxisAngle(Vec3(x, y, size.z() / 2), Vec3::UnitZ(),
                                                 uniform(-std::numbers::pi, std::numbers::pi)));
  }
  // Carried parts: a cube, a bar, a plate, a tall block.
  const std::vector<Vec3> part_sizes = {Vec3(0.04, 0.04, 0.04), Vec3(0.10, 0.03, 0.02),
                                        Vec3(0.06, 0.06, 0.012), Vec3(0.03, 0.03, 0.10)};
  std::vector<tcc::model::Mesh> part_meshes;
  for (const Vec3& s : part_sizes) part_meshes.push_back(BoxMesh(s));
  const Eigen::Quaterniond down(Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()));
  const tcc::motion::ToolVolumes& tool = tcc::motion::DefaultToolVolumes();
  const double lift = 0.05;  // a transfer starts and ends with the part this far above the table
  PlannerOptions planner;
  Json out;
  out["obstacles"] = clutter.obstacles;
  out["seed"] = clutter.seed;
  Json transfers = Json::array();
  Pose tool_at = Pose{Vec3(-0.5, -0.3, 0.3), down};  // where the empty gripper waits
  for (int k = 0; k < clutter.transfers; ++k) {
    const int which = k % static_cast<int>(part_meshes.size());
    const Vec3& size = part_sizes[which];
    // From the left of the clutter to its right, at a random y and turned about the vertical.
    const double y0 = uniform(-0.28, 0.28), y1 = uniform(-0.28, 0.28);
    Pose part_start = Pose::FromAxisAngle(Vec3(-0.45, y0, lift + size.z() / 2), Vec3::UnitZ(),
                                          uniform(-0.5, 0.5));
    Pose part_goal =
        Pose::FromAxisAngle(Vec3(0.45, y1, lift + size.z() / 2), Vec3::UnitZ(), uniform(-0.5, 0.5));
    // The tool holds the part 5 mm inside its top, pointing down.
    const Pose grip{Vec3(0, 0, size.z() / 2 - 0.005), Eigen::Quaterniond::Identity()};
    auto tool_over = [&](const Pose& part) {
      const Pose top = part * grip;
      return Pose{top.position, top.rotation * down};
    };
    const Pose pick = tool_over(part_start), place = tool_over(part_goal);
    const Pose in_tool = pick.Inverse() * part_start;
    for (int leg = 0; leg < 2; ++leg) {
      TransferProblem p;
      p.table_height = 0;
      p.body.push_back({"the gripper", &tool.gripper, Pose{}});
      p.body.push_back({"the wrist", &tool.wrist, Pose{}});
      for (size_t i = 0; i < obstacle_meshes.size(); ++i)
        p.obstacles.push_back(
            {"obstacle" + std::to_string(i), &obstacle_meshes[i], obstacle_poses[i]});
      if (leg == 0) {  // empty, from where the tool is to over the next part
        p.start = tool_at;
        p.goal = pick;
      } else {  // carrying the part across
        p.body.push_back({"part" + std::to_string(which), &part_meshes[which], in_tool});
        p.start = pick;
        p.goal = place;
      }
      Json j;
      j["task"] = "transfer" + std::to_string(k + 1);
      j["part"] = leg == 0 ? "" : "part" + std::to_string(which);
      j["planned"] = true;
      Json t = Tcc(p, planner);
      for (auto& [key, value] : t.items()) j[key] = value;
      if (with_baseline) j["baseline"] = Baseline(p, planner, baseline);
      transfers.push_back(j);
    }
    tool_at = place;
  }
  out["transfers"] = transfers;
  std::cout << out.dump() << "\n";
  return 0;
}

int Usage() {
  std::fprintf(stderr,
               "usage: tcc_motion_bench project WORKFLOW [--repeat N] [options]\n"
               "       tcc_motion_bench clutter [--obstacles N] [--transfers N] [--seed S] "
               "[options]\n"
               "options: --no-baseline, --baseline-iterations N, --baseline-seconds S\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);  // the baseline's random numbers: the same run, the same figures
  const std::string mode = argv[1];
  BaselineOptions baseline;
  ClutterOptions clutter;
  bool with_baseline = true;
  int repeats = 1;
  std::string workflow;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--no-baseline") {
      with_baseline = false;
    } else if (a == "--baseline-iterations" && has_value) {
      baseline.max_iterations = std::atoi(argv[++i]);
    } else if (a == "--baseline-seconds" && has_value) {
      baseline.max_seconds = std::atof(argv[++i]);
    } else if (a == "--repeat" && has_value) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--obstacles" && has_value) {
      clutter.obstacles = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--transfers" && has_value) {
      clutter.transfers = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--seed" && has_value) {
      clutter.seed = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (mode == "project" && workflow.empty() && a[0] != '-') {
      workflow = a;
    } else {
      return Usage();
    }
  }
  if (mode == "project" && !workflow.empty())
    return RunProject(workflow, repeats, baseline, with_baseline);
  if (mode == "clutter") return RunClutter(clutter, baseline, with_baseline);
  return Usage();
}
