# lib/runtime: the runner behind tcc-run (spec/runtime.md): bundle validation, the action-block
# executor, the contact simulation (its mesh queries are lib/collision's), the UR robot backend,
# traces and plots.
tcc_add_library(runtime
  SOURCES
    bundle_check.cpp
    bundle_read.cpp
    call_observers.cpp
    fsm_read.cpp
    node_read.cpp
    operator.cpp
    run_scope.cpp
    contact.cpp
    cycles.cpp
    executor.cpp
    executor_state.cpp
    executor_goals.cpp
    goals.cpp
    inject.cpp
    json_text.cpp
    motion.cpp
    plot.cpp
    scope.cpp
    sim_backend.cpp
    sim_sensors.cpp
    taught.cpp
    skills.cpp
    trace.cpp
    ur_backend.cpp
  PUBLIC_DEPS tcc::model tcc::support
  PRIVATE_DEPS tcc::collision nlohmann_json::nlohmann_json)
