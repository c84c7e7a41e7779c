// Post-conditions: a part's error against its assembled pose, how deep its shaft sits in a
// hole, and which task is the one that must leave it assembled.
#include "goals.h"

#include <cmath>

#include "tcc/support/number_format.h"

#include "contact.h"

namespace tcc::runtime {

std::optional<model::Vec3> ShaftAxis(const Part& part) {
  for (const Cylinder& c : part.cylinders) {
    if (c.hole) continue;
    auto f = part.features.find(c.feature);
    model::Pose frame = f != part.features.end() ? f->second : model::Pose{};
    return frame.rotation * model::Vec3::UnitZ();
  }
  // A screw (or a pin) given by its tip and head frames is round about the line through them.
  auto tip = part.features.find("tip"), head = part.features.find("head");
  if (tip != part.features.end() && head != part.features.end()) {
    model::Vec3 d = head->second.position - tip->second.position;
    if (d.norm() > 1e-9) return model::Vec3(d.normalized());
  }
  return std::nullopt;
}

PartError MeasurePart(const Part& part, const model::Pose& now) {
  PartError e;
  e.position = (now.position - part.assembled.position).norm();
  // The rotation from the assembled pose to the current one, in the part's frame.
  Eigen::Quaterniond d = (part.assembled.rotation.conjugate() * now.rotation).normalized();
  if (std::optional<model::Vec3> axis = ShaftAxis(part)) {
    // Swing-twist: take out the twist about the shaft, keep the swing (a tilt of the shaft).
    model::Vec3 v(d.x(), d.y(), d.z());
    model::Vec3 along = axis->dot(v) * *axis;
    Eigen::Quaterniond twist(d.w(), along.x(), along.y(), along.z());
    if (twist.norm() > 1e-12) {
      twist.normalize();
      d = (d * twist.conjugate()).normalized();
    }
  }
  e.angle = 2 * std::atan2(model::Vec3(d.x(), d.y(), d.z()).norm(), std::abs(d.w()));
  return e;
}

std::optional<double> SeatedDepth(const Part& part, const model::Pose& part_pose,
                                  const Part& target, const model::Pose& target_pose) {
  ContactParams params;
  for (const Cylinder& a : part.cylinders) {
    for (const Cylinder& b : target.cylinders) {
      if (a.hole == b.hole) continue;
      const Cylinder& peg = a.hole ? b : a;
      const Cylinder& hole = a.hole ? a : b;
      const Part& peg_part = a.hole ? target : part;
      const Part& hole_part = a.hole ? part : target;
      const model::Pose& peg_pose = a.hole ? target_pose : part_pose;
      const model::Pose& hole_pose = a.hole ? part_pose : target_pose;
      std::optional<double> d = PegDepth(CylinderOf(peg_part, peg, params), peg_pose,
                                         CylinderOf(hole_part, hole, params), hole_pose, params);
      if (d) return d;
    }
  }
  return std::nullopt;
}

std::string DescribeError(const PartError& e) {
  std::string out = FormatFixed(e.position * 1e3, 2) + " mm";
  const double degrees = e.angle * 180 / std::numbers::pi;
  if (degrees >= 0.005) out += " and " + FormatFixed(degrees, 2) + " deg";
  return out;
}

int LastTaskOf(const Bundle& bundle, const std::string& part) {
  int last = -1;
  for (size_t i = 0; i < bundle.tasks.size(); ++i) {
    if (bundle.tasks[i].part == part) last = static_cast<int>(i);
  }
  return last;
}

}  // namespace tcc::runtime
