#include "motion.h"

#include <algorithm>
#include <cmath>

namespace tcc::runtime {

Trapezoid Trapezoid::Make(double distance, double v_max, double a_max) {
  Trapezoid p;
  p.distance = distance;
  p.a = a_max;
  if (distance <= 0 || v_max <= 0 || a_max <= 0) return p;
  double t_acc = v_max / a_max;
  double d_acc = 0.5 * a_max * t_acc * t_acc;
  if (2 * d_acc >= distance) {  // triangular: never reaches v_max
    t_acc = std::sqrt(distance / a_max);
    p.v = a_max * t_acc;
    p.t_acc = t_acc;
    p.t_flat = 0;
  } else {
    p.v = v_max;
    p.t_acc = t_acc;
    p.t_flat = (distance - 2 * d_acc) / v_max;
  }
  p.duration = 2 * p.t_acc + p.t_flat;
  return p;
}

double Trapezoid::Position(double t) const {
  if (duration <= 0) return distance;
  t = std::clamp(t, 0.0, duration);
  if (t < t_acc) return 0.5 * a * t * t;
  double d_acc = 0.5 * a * t_acc * t_acc;
  if (t < t_acc + t_flat) return d_acc + v * (t - t_acc);
  double td = duration - t;
  return distance - 0.5 * a * td * td;
}

double Trapezoid::Speed(double t) const {
  if (duration <= 0 || t <= 0 || t >= duration) return 0;
  if (t < t_acc) return a * t;
  if (t < t_acc + t_flat) return v;
  return a * (duration - t);
}

CartesianMove::CartesianMove(const model::Pose& start, const model::Pose& goal, double v_max,
                             double a_max, double w_max, double alpha_max)
    : start_(start), goal_(goal) {
  double distance = (goal.position - start.position).norm();
  double angle = start.rotation.angularDistance(goal.rotation);
  Trapezoid linear = Trapezoid::Make(distance, v_max, a_max);
  Trapezoid angular = Trapezoid::Make(angle, w_max, alpha_max);
  if (angular.duration > linear.duration) {
    profile_ = angular;
    scale_ = angle;
  } else {
    profile_ = linear;
    scale_ = distance;
  }
  duration_ = profile_.duration;
}

double CartesianMove::Fraction(double t) const {
  if (scale_ <= 0 || duration_ <= 0) return 1;
  return std::clamp(profile_.Position(t) / scale_, 0.0, 1.0);
}

double CartesianMove::FractionRate(double t) const {
  if (scale_ <= 0 || duration_ <= 0) return 0;
  return profile_.Speed(t) / scale_;
}

model::Pose CartesianMove::At(double t) const {
  double s = Fraction(t);
  model::Pose p;
  p.position = start_.position + s * (goal_.position - start_.position);
  p.rotation = start_.rotation.slerp(s, goal_.rotation).normalized();
  return p;
}

model::Vec3 CartesianMove::Velocity(double t) const {
  return FractionRate(t) * (goal_.position - start_.position);
}

PathMove::PathMove(const model::Pose& start, const std::vector<model::Pose>& via,
                   const model::Pose& goal, double v_max, double a_max, double w_max,
                   double alpha_max) {
  model::Pose from = start;
  auto add = [&](const model::Pose& to) {
    starts_.push_back(duration_);
    legs_.emplace_back(from, to, v_max, a_max, w_max, alpha_max);
    duration_ += legs_.back().duration();
    from = to;
  };
  for (const model::Pose& p : via) add(p);
  add(goal);
}

size_t PathMove::Leg(double t) const {
  size_t i = 0;
  while (i + 1 < legs_.size() && t >= starts_[i + 1]) ++i;
  return i;
}

model::Pose PathMove::At(double t) const {
  if (legs_.empty()) return model::Pose{};
  size_t i = Leg(t);
  return legs_[i].At(t - starts_[i]);
}

model::Vec3 PathMove::Velocity(double t) const {
  if (legs_.empty()) return model::Vec3::Zero();
  size_t i = Leg(t);
  return legs_[i].Velocity(t - starts_[i]);
}

}  // namespace tcc::runtime
