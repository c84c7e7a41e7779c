// PlanTransfer on OMPL (spec/motion.md "Planning"): the straight line when it is free, else
// RRT-Connect in SE(3) and OMPL's path simplifier. Every random number comes from generators
// seeded here (the sampler, the planner, the simplifier), and the planner stops after a
// number of iterations, so the same problem and seed give the same path on any machine.
#include "tcc/motion/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "cell_checker.h"

namespace tcc::motion {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using model::Pose;
using model::Vec3;
using Se3 = ob::SE3StateSpace::StateType;

// The longest step between two checks of a move (m), where nothing is near.
constexpr double kLookAhead = 0.1;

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

// How far any point of the body moves at most from \p a to \p b.
double Travel(const Pose& a, const Pose& b, double radius) {
  return (b.position - a.position).norm() + a.rotation.angularDistance(b.rotation) * radius;
}

Pose Interpolate(const Pose& a, const Pose& b, double t) {
  return Pose{a.position + t * (b.position - a.position), a.rotation.slerp(t, b.rotation)};
}

// Whether the straight move from \p a to \p b keeps the margin. Poses are checked exactly
// (CellChecker::Valid) one after the other; the next one is as far on as the cheap clearance
// bound allows (no point of the body moves more than the bound less the margin, so nothing
// comes within the margin in between), and at least the margin: a surface crossed between
// two checks would be within half the margin of the nearer one. \p t_valid: how far (0..1)
// the move is known to be free.
bool MoveFree(const Pose& a, const Pose& b, CellChecker& checker, double margin, double* t_valid,
              double min_step = -1) {
  if (min_step < 0) min_step = margin;
  const double total = Travel(a, b, checker.radius());
  *t_valid = 0;
  if (total <= 0) return checker.Valid(b);
  double t = 0;
  while (true) {
    const Pose at = Interpolate(a, b, t);
    if (!checker.Valid(at)) return false;
    *t_valid = t;
    if (t >= 1) return true;
    const double bound = checker.ClearanceBound(at, kLookAhead + margin);
    t = std::min(1.0, t + std::max(bound - margin, min_step) / total);
  }
}

// The sampler: positions uniform in the bounds; orientations turn the start's or the goal's
// tilt (a blend of the two) about the up axis, so the carried part stays as upright as it is
// at its ends (a robot does not turn a part over to carry it).
class TransferSampler : public ob::StateSampler {
 public:
  TransferSampler(const ob::StateSpace* space, unsigned seed, const Eigen::Quaterniond& from,
                  const Eigen::Quaterniond& to)
      : ob::StateSampler(space), from_(from), to_(to) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const ob::RealVectorBounds& b = space_->as<ob::SE3StateSpace>()->getBounds();
    Vec3 p(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]),
           rng_.uniformReal(b.low[2], b.high[2]));
    Eigen::Quaterniond tilt = from_.slerp(rng_.uniform01(), to_);
    double yaw = rng_.uniformReal(-std::numbers::pi, std::numbers::pi);
    FromPose(Pose{p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * tilt}, state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    Pose n = ToPose(near);
    Vec3 d(rng_.uniformReal(-distance, distance), rng_.uniformReal(-distance, distance),
           rng_.uniformReal(-distance, distance));
    double yaw = rng_.uniformReal(-distance, distance);
    FromPose(Pose{n.position + d,
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * n.rotation},
             state);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    Pose m = ToPose(mean);
    Vec3 d(rng_.gaussian(0, stddev), rng_.gaussian(0, stddev), rng_.gaussian(0, stddev));
    double yaw = rng_.gaussian(0, stddev);
    FromPose(Pose{m.position + d,
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * m.rotation},
             state);
    space_->enforceBounds(state);
  }

 private:
  Eigen::Quaterniond from_, to_;
};

// Motions are checked pose by pose at the spacing Steps gives (OMPL's discrete validator
// spaces by a fraction of the space's extent, which says nothing about the body's size).
class MarginMotionValidator : public ob::MotionValidator {
 public:
  MarginMotionValidator(const ob::SpaceInformationPtr& si, CellChecker& checker, double margin)
      : ob::MotionValidator(si), checker_(checker), margin_(margin) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0};
    return Check(s1, s2, unused);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    return Check(s1, s2, last_valid);
  }

 private:
  bool Check(const ob::State* s1, const ob::State* s2,
             std::pair<ob::State*, double>& last_valid) const {
    double t = 0;
    if (MoveFree(ToPose(s1), ToPose(s2), checker_, margin_, &t)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    last_valid.second = t;
    if (last_valid.first) FromPose(Interpolate(ToPose(s1), ToPose(s2), t), last_valid.first);
    return false;
  }
  CellChecker& checker_;
  double margin_;
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, unsigned seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

double PathLength(const std::vector<Pose>& poses) {
  double l = 0;
  for (size_t i = 1; i < poses.size(); ++i) l += (poses[i].position - poses[i - 1].position).norm();
  return l;
}

// Everything the straight line from start to goal runs into (checked every half margin).
std::vector<std::string> StraightHits(const TransferProblem& p, CellChecker& checker,
                                      double margin) {
  std::vector<std::string> hits;
  const double total = Travel(p.start, p.goal, checker.radius());
  const int n = std::max(1, static_cast<int>(std::ceil(total / (margin / 2))));
  for (int i = 0; i <= n; ++i)
    checker.Valid(Interpolate(p.start, p.goal, static_cast<double>(i) / n), &hits);
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return hits;
}

// The sampler turns the body about the up axis at random, and the simplifier keeps what it
// does not need to change: where the path stays free, each via pose takes the orientation
// that turns evenly from the start's to the goal's along the path instead.
void SteadyTurn(std::vector<Pose>& poses, CellChecker& checker, double margin) {
  std::vector<double> along(poses.size(), 0);
  for (size_t i = 1; i < poses.size(); ++i)
    along[i] = along[i - 1] + (poses[i].position - poses[i - 1].position).norm();
  const double total = along.back();
  if (total <= 0) return;
  double t_valid = 0;
  for (size_t i = 1; i + 1 < poses.size(); ++i) {
    Pose even = poses[i];
    even.rotation = poses.front().rotation.slerp(along[i] / total, poses.back().rotation);
    if (MoveFree(poses[i - 1], even, checker, margin, &t_valid) &&
        MoveFree(even, poses[i + 1], checker, margin, &t_valid))
      poses[i] = even;
  }
}

}  // namespace

StraightMove CheckStraightMove(const TransferProblem& problem, const PlannerOptions& options,
                               std::vector<std::string>* hits) {
  CellChecker checker(problem, options.margin);
  if (!checker.Valid(problem.start) || !checker.Valid(problem.goal))
    return StraightMove::kNotChecked;
  double free_to = 0;
  if (MoveFree(problem.start, problem.goal, checker, options.margin, &free_to))
    return StraightMove::kFree;
  *hits = StraightHits(problem, checker, options.margin);
  return StraightMove::kBlocked;
}

std::vector<std::string> ContactMoveHits(TransferProblem problem) {
  // Touching is allowed (the table under a part set down on it; the parts the move is for are
  // not among the obstacles); crossing is not. Checked every millimetre where anything is near.
  constexpr double kTouch = 1e-4, kStep = 1e-3;
  problem.table_height -= 2 * kTouch;
  CellChecker checker(problem, kTouch);
  double free_to = 0;
  std::vector<std::string> hits;
  if (MoveFree(problem.start, problem.goal, checker, kTouch, &free_to, kStep)) return hits;
  // What is crossed: from the last free pose on, step by step, the first pose that crosses.
  const double total = Travel(problem.start, problem.goal, checker.radius());
  const double dt = total > 0 ? kStep / total : 1.0;
  for (double t = free_to; hits.empty(); t = std::min(1.0, t + dt)) {
    checker.Valid(Interpolate(problem.start, problem.goal, t), &hits);
    if (t >= 1) break;
  }
  return hits;
}

TransferPath PlanTransfer(const TransferProblem& problem, const PlannerOptions& options) {
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  const auto clock_start = std::chrono::steady_clock::now();
  TransferPath out;
  CellChecker checker(problem, options.margin);
  out.straight_length = (problem.goal.position - problem.start.position).norm();
  auto finish = [&]() {
    out.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    out.checks = checker.checks();
    out.length = PathLength(out.poses);
    return out;
  };
  if (!checker.Valid(problem.start, &out.blocking)) {
    out.status = TransferPath::Status::kStartBlocked;
    return finish();
  }
  if (!checker.Valid(problem.goal, &out.blocking)) {
    out.status = TransferPath::Status::kGoalBlocked;
    return finish();
  }
  double free_to = 0;
  if (MoveFree(problem.start, problem.goal, checker, options.margin, &free_to)) {
    out.status = TransferPath::Status::kFound;
    out.straight = true;
    out.poses = {problem.start, problem.goal};
    return finish();
  }

  auto space = std::make_shared<ob::SE3StateSpace>();
  // The search box: around the ends and the obstacles, from the table up to some headroom.
  collision::Box box = checker.obstacle_bounds();
  box.Add(problem.start.position);
  box.Add(problem.goal.position);
  const double reach = checker.radius() + 0.1;
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.lo[i] - reach);
    bounds.setHigh(i, box.hi[i] + reach);
  }
  bounds.setLow(2, std::max(box.lo.z() - reach, problem.table_height));
  bounds.setHigh(2, box.hi.z() + reach + options.headroom);
  space->setBounds(bounds);
  // Distances in metres of travel: a turn by angle a moves the body's far points about
  // a * radius (OMPL's SO(3) distance is half the angle).
  space->setSubspaceWeight(1, 2 * std::max(checker.radius(), 0.01));
  const unsigned seed = options.seed;
  const Eigen::Quaterniond from = problem.start.rotation, to = problem.goal.rotation;
  space->setStateSamplerAllocator([seed, from, to](const ob::StateSpace* s) {
    return std::make_shared<TransferSampler>(s, seed, from, to);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker](const ob::State* s) { return checker.Valid(ToPose(s)); });
  si->setMotionValidator(std::make_shared<MarginMotionValidator>(si, checker, options.margin));
  si->setup();

  ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
  FromPose(problem.start, start.get());
  FromPose(problem.goal, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  SeededRrtConnect planner(si, seed);
  planner.setProblemDefinition(pdef);
  planner.setup();
  int iterations = 0;
  const int max_iterations = options.max_iterations;
  ob::PlannerTerminationCondition ptc(
      [&iterations, max_iterations] { return ++iterations > max_iterations; });
  ob::PlannerStatus status = planner.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->getSolutionPath()) {
    out.status = TransferPath::Status::kNoPath;
    out.blocking = StraightHits(problem, checker, options.margin);
    return finish();
  }
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  SeededSimplifier simplifier(si, seed);
  simplifier.simplifyMax(path);
  out.status = TransferPath::Status::kFound;
  for (size_t i = 0; i < path.getStateCount(); ++i) out.poses.push_back(ToPose(path.getState(i)));
  // The path ends exactly where the problem says (OMPL copies states; keep the given values).
  out.poses.front() = problem.start;
  out.poses.back() = problem.goal;
  SteadyTurn(out.poses, checker, options.margin);
  return finish();
}

}  // namespace tcc::motion
