# lib/geometry: collision geometry of the assembled state. The trees, triangle tests and the
# broad phase are lib/collision's (the only library that links FCL).
find_package(Threads REQUIRED)
tcc_add_library(geometry
  SOURCES assembly.cpp feature_cylinders.cpp scene.cpp solid_mesh.cpp sweep.cpp
  PUBLIC_DEPS tcc::model
  PRIVATE_DEPS tcc::collision Threads::Threads)
