// Which side of a part's cylindrical features its material is on: a hole or a shaft, and
// whether a hole is blind. The bundle carries these to the simulator (spec/bundle.md).
#pragma once

#include <vector>

#include "tcc/model/geometry.h"
#include "tcc/model/part.h"

namespace tcc::geometry {

/// The part's cylinder features that lie along their own frame's z axis with a positive
/// length. With a closed \p mesh each gets its side (probed just outside and inside the
/// surface, halfway along); one whose two probes agree is no mating surface and is left out.
/// Without a mesh, or with an open one, the side stays unknown.
std::vector<model::FeatureCylinder> FeatureCylinders(const model::Part& part,
                                                     const model::Mesh* mesh);

}  // namespace tcc::geometry
