// The gripper and wrist volumes of tcc's default tool (spec/motion.md "The moving body"), in
// the tool frame: boxes behind the tool centre point (z of the tool points into the part).
// One definition for the transfer planner (lib/motion) and the simulator (lib/runtime).
#pragma once

#include "tcc/model/part.h"

namespace tcc::collision {

struct ToolVolumes {
  model::Mesh gripper, wrist;
};
const ToolVolumes& DefaultToolVolumes();

}  // namespace tcc::collision
