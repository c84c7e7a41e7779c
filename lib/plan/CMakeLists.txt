tcc_add_library(plan
  SOURCES allocation.cpp anchor.cpp apsp.cpp assignment.cpp bellman_ford.cpp dispatch.cpp
          dispatch_replay.cpp dispatchable.cpp distance_graph.cpp grid_placement.cpp schedule_build.cpp
          schedule_stn.cpp sequence.cpp stn_execution.cpp stn_solver.cpp stn_time.cpp
  PUBLIC_DEPS tcc::model tcc::support)
