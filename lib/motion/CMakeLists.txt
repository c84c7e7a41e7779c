# lib/motion: the transfer motions between tasks (spec/motion.md), planned with OMPL in the
# cell as it is at each step; validity from lib/collision. OMPL is linked here and nowhere
# else; its headers stay in planner.cpp.
find_package(ompl REQUIRED)
tcc_add_library(motion
  SOURCES cell_checker.cpp planner.cpp transfers.cpp
  PUBLIC_DEPS tcc::model tcc::support tcc::collision
  PRIVATE_DEPS ${OMPL_LIBRARIES})
target_include_directories(tcc_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
