# lib/collision: the collision queries of the other libraries (spec/geometry.md section 4):
# triangle trees and exact triangle tests, distances, containment, sweeps, penetration
# contacts, the broad phase, and the cache of prepared meshes. FCL is linked here and nowhere
# else; its headers stay in broad_phase.cpp and penetration.cpp.
find_package(fcl REQUIRED)
find_package(Threads REQUIRED)
tcc_add_library(collision
  SOURCES broad_phase.cpp collision_mesh.cpp penetration.cpp primitives.cpp tool_volumes.cpp
    triangle_bvh.cpp
  PUBLIC_DEPS tcc::model
  PRIVATE_DEPS fcl Threads::Threads)
