tcc_add_library(resolve
  SOURCES check_skills.cpp check_workflows.cpp fsm_check.cpp lookup.cpp resolve.cpp scope.cpp
  PUBLIC_DEPS tcc::model tcc::support)
