// Post-conditions (spec/runtime.md "Goals"): after a task ends on success, and after the
// workflow does, the runner measures how far each part is from its assembled pose, and a run
// reports success only when every part the program assembles is there. What the backend cannot
// measure (a robot without part tracking) is not checked, and the end event says so.
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "tcc/runtime/bundle.h"

namespace tcc::runtime {

inline constexpr double kPositionTolerance = 1e-3;                   // m
inline constexpr double kAngleTolerance = std::numbers::pi / 180.0;  // rad (1 degree)

/// How far a part is from where the program assembles it.
struct PartError {
  double position = 0;  // m
  /// rad; rotation about the part's own shaft axis (a round part turned in place, a screw
  /// driven home) does not count.
  double angle = 0;
};

/// The error of \p part at \p now against its assembled pose.
PartError MeasurePart(const Part& part, const model::Pose& now);

/// The axis (part frame) about which a part is round: the first shaft among its cylinders,
/// else the line from its `tip` frame to its `head` frame; nullopt when it has neither.
std::optional<model::Vec3> ShaftAxis(const Part& part);

/// How deep the part's shaft is in the target's hole (m from the hole's entry) with both at the
/// given poses; nullopt when no shaft of one mates a hole of the other there.
std::optional<double> SeatedDepth(const Part& part, const model::Pose& part_pose,
                                  const Part& target, const model::Pose& target_pose);

/// "12.3 mm and 4.5°" for messages.
std::string DescribeError(const PartError& e);

/// The index in bundle.tasks of the last task that names \p part as its part: the one whose
/// goal is the part's assembled pose (earlier tasks may leave it on the way, as a pick before a
/// press does).
int LastTaskOf(const Bundle& bundle, const std::string& part);

}  // namespace tcc::runtime
