# The only library that includes more than one stage: it composes them.
tcc_add_library(pipeline
  SOURCES anchor_project.cpp check.cpp compile.cpp fuzzy.cpp infer.cpp plan.cpp resolve.cpp run.cpp
          schedule.cpp stn_solve.cpp contexts.cpp teaching.cpp transfers.cpp
  PUBLIC_DEPS tcc::emit tcc::geometry tcc::infer tcc::load tcc::model tcc::motion tcc::plan tcc::resolve tcc::runtime
              tcc::support)
