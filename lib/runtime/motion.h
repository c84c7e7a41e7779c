// Cartesian motion: straight-line moves with a trapezoidal velocity profile (velocity and
// acceleration limits), rotations interpolated on the same normalised profile.
#pragma once

#include <vector>

#include "tcc/model/pose.h"

namespace tcc::runtime {

/// A trapezoidal (or triangular) profile over a distance.
struct Trapezoid {
  double distance = 0, v = 0, a = 0;
  double t_acc = 0, t_flat = 0, duration = 0;

  static Trapezoid Make(double distance, double v_max, double a_max);
  /// Distance covered at time t (clamped to [0, duration]) and the speed then.
  double Position(double t) const;
  double Speed(double t) const;
};

/// A move from `start` to `goal`: the slower of the linear and the angular profile sets the
/// duration; both follow it.
class CartesianMove {
 public:
  CartesianMove() = default;
  CartesianMove(const model::Pose& start, const model::Pose& goal, double v_max, double a_max,
                double w_max, double alpha_max);
  model::Pose At(double t) const;
  /// Linear velocity at time t (cell frame).
  model::Vec3 Velocity(double t) const;
  double duration() const { return duration_; }
  const model::Pose& goal() const { return goal_; }

 private:
  double Fraction(double t) const;  // 0..1
  double FractionRate(double t) const;
  model::Pose start_, goal_;
  Trapezoid profile_;
  double scale_ = 1;  // the profile's distance per unit of fraction
  double duration_ = 0;
};

/// A move through planned via poses to a goal (a transfer, spec/motion.md): one CartesianMove
/// per leg, each starting where the last one stopped. Without via poses, one CartesianMove.
class PathMove {
 public:
  PathMove() = default;
  PathMove(const model::Pose& start, const std::vector<model::Pose>& via, const model::Pose& goal,
           double v_max, double a_max, double w_max, double alpha_max);
  model::Pose At(double t) const;
  model::Vec3 Velocity(double t) const;
  double duration() const { return duration_; }

 private:
  size_t Leg(double t) const;  // the leg that runs at time t
  std::vector<CartesianMove> legs_;
  std::vector<double> starts_;  // each leg's start time
  double duration_ = 0;
};

}  // namespace tcc::runtime
