// The lib/collision types geometry uses unqualified (functions on them are found by argument-
// dependent lookup).
#pragma once

#include "tcc/collision/broad_phase.h"
#include "tcc/collision/primitives.h"
#include "tcc/collision/triangle_bvh.h"

namespace tcc::geometry {

using collision::Box;
using collision::BroadPhase;
using collision::kInfinity;
using collision::Tri;
using collision::TriangleBvh;
using collision::Triangles;
using model::Vec3;

}  // namespace tcc::geometry
