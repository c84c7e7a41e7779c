// A glTF 2.0 binary scene (assimp's glb2 exporter) of the parts, in the start layout and
// assembled side by side, and the robot's transfer paths as lines (spec/report.md); metres,
// Y-up (converted from the CAD's Z-up).
#pragma once

#include <string>
#include <vector>

#include "tcc/model/pose.h"
#include "tcc/model/project.h"

namespace tcc::emit {

/// One transfer's path: the tool positions (cell frame) from its start to its goal.
struct PathLine {
  std::string name;       // the node's name, e.g. "transfer attach_leg2/above_place"
  bool carrying = false;  // the gripper holds a part (drawn in another colour)
  std::vector<model::Vec3> points;
};

/// The .glb bytes, or an empty string with \p error set when assimp cannot export. \p paths
/// are drawn in the start layout's frame (where the parts start and the fixed parts stand);
/// a path of fewer than two distinct points is left out.
std::string WriteGlb(const model::Project& project, const std::vector<PathLine>& paths,
                     std::string* error);

}  // namespace tcc::emit
