tcc_add_library(resolve
  SOURCES check_blocks.cpp check_skills.cpp check_workflows.cpp flow_bindings.cpp fsm_check.cpp lookup.cpp model_bindings.cpp
          param_values.cpp resolve.cpp robot_limits.cpp scope.cpp task_fsm.cpp task_instances.cpp workflow_flatten.cpp
  PUBLIC_DEPS tcc::model tcc::support)
