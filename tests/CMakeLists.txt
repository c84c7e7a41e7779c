find_package(Catch2 2 REQUIRED)
include(Catch)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_library(tcc_catch_main OBJECT unit/catch_main.cpp)
target_link_libraries(tcc_catch_main PUBLIC Catch2::Catch2)

# tcc_unit_test(<stage> sources...): one executable per stage, cases registered with CTest.
function(tcc_unit_test stage)
  add_executable(tcc_${stage}_tests ${ARGN} $<TARGET_OBJECTS:tcc_catch_main>)
  target_link_libraries(tcc_${stage}_tests PRIVATE tcc::${stage} Catch2::Catch2 tcc_warnings)
  target_compile_definitions(tcc_${stage}_tests PRIVATE
    TCC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TCC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  tcc_use_pch(tcc_${stage}_tests)
  catch_discover_tests(tcc_${stage}_tests TEST_PREFIX "${stage}: ")
endfunction()

tcc_unit_test(support
  unit/support/diagnostic_engine_test.cpp
  unit/support/diag_capture_test.cpp
  unit/support/render_test.cpp
  unit/support/strings_test.cpp
  unit/support/text_out_test.cpp)
tcc_unit_test(model
  unit/model/units_test.cpp
  unit/model/node_test.cpp
  unit/model/expr_test.cpp)
tcc_unit_test(load
  unit/load/document_test.cpp
  unit/load/json_tree_test.cpp
  unit/load/stn_reader_test.cpp
  unit/load/arbench_test.cpp
  unit/load/mesh_test.cpp
  unit/load/mesh_repair_test.cpp
  unit/load/project_loader_test.cpp
  unit/load/shared_data_test.cpp
  unit/load/fuzzy_reader_test.cpp
  unit/load/teaching_reader_test.cpp
  unit/load/world_test.cpp)
target_link_libraries(tcc_load_tests PRIVATE tcc::support tcc::collision)
tcc_unit_test(resolve unit/resolve/resolve_test.cpp unit/resolve/robot_limits_test.cpp)
target_link_libraries(tcc_resolve_tests PRIVATE tcc::load)
tcc_unit_test(plan
  unit/plan/anchor_test.cpp
  unit/plan/anchoring_test.cpp
  unit/plan/allocation_test.cpp
  unit/plan/assembly_plan_test.cpp
  unit/plan/assignment_test.cpp
  unit/plan/dispatch_test.cpp
  unit/plan/sequence_test.cpp
  unit/plan/stn_solver_test.cpp)
# The anchoring and plan tests read their workflows (and world files) with lib/load.
target_link_libraries(tcc_plan_tests PRIVATE tcc::load)
target_link_libraries(tcc_support_tests PRIVATE nlohmann_json::nlohmann_json)
tcc_unit_test(collision
  unit/collision/collision_test.cpp)
tcc_unit_test(geometry
  unit/geometry/sweep_test.cpp
  unit/geometry/feature_cylinders_test.cpp)
target_link_libraries(tcc_geometry_tests PRIVATE tcc::support tcc::load)
tcc_unit_test(infer
  unit/infer/fuzzy_terms_test.cpp
  unit/infer/fuzzy_defuzzify_test.cpp
  unit/infer/fuzzy_engine_test.cpp
  unit/infer/precedence_test.cpp
  unit/infer/task_context_test.cpp)
target_link_libraries(tcc_infer_tests PRIVATE tcc::load)
tcc_unit_test(emit
  unit/emit/fuzzy_writer_test.cpp
  unit/emit/teaching_writer_test.cpp
  unit/emit/transfer_pictures_test.cpp
  unit/emit/urscript_writer_test.cpp)
# The URScript test reads and resolves its program through the public load and resolve API.
target_link_libraries(tcc_emit_tests PRIVATE tcc::load tcc::infer tcc::resolve)

# End-to-end tests drive the built tcc binary through Python scripts (Debian's python3).
set(TCC_PY /usr/bin/python3)
set(TCC_BIN $<TARGET_FILE:tcc>)
# The setup installs every program the tests, scripts and Makefile call (issue 18).
add_test(NAME "setup: every program called is installed by scripts/packages.txt" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/external_programs.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME "errors: every case" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_error_cases.py --tcc ${TCC_BIN} --cases ${CMAKE_CURRENT_SOURCE_DIR}/errors)
# Formatting is checked on the whole tree, so a clean clone of main is checked as a checkout is.
add_test(NAME "format: every C++ file is clang-formatted" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_format.py --root ${PROJECT_SOURCE_DIR})
set_tests_properties("format: every C++ file is clang-formatted" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "errors: every code documented and tested" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_codes.py --root ${PROJECT_SOURCE_DIR})
# One test per golden entry, so a failure names its file and the entries run in parallel.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/golden/manifest.txt)
file(STRINGS ${PROJECT_SOURCE_DIR}/golden/manifest.txt golden_lines REGEX "^[^# ]")
foreach(line IN LISTS golden_lines)
  string(REGEX MATCH "^[^ ]+" golden_name "${line}")
  add_test(NAME "golden: ${golden_name}" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_golden.py
           --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR} --only ${golden_name})
  set_tests_properties("golden: ${golden_name}" PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
add_test(NAME "schema: readers and schemas allow the same keys" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_schema_keys.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME "schema: examples validate" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/validate_schema.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "sarif: valid 2.1.0" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/validate_sarif.sh ${TCC_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME "robustness: hostile inputs" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/hostile_inputs.py --tcc ${TCC_BIN})
add_test(NAME "examples: generator reproduces examples" COMMAND ${TCC_PY} ${PROJECT_SOURCE_DIR}/examples/generate.py --check)
add_test(NAME "cli: exit codes and help" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/cli_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "check: runs every check of compile" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_compile_agree.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "compile: every example" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compile_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "robots: every example within reach and limits" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/robot_reach_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "bench: precedence generator gives the expected graph" COMMAND ${TCC_PY} ${PROJECT_SOURCE_DIR}/bench/precedence_bench.py --tcc ${TCC_BIN} --sizes 13 --repeat 1)
add_test(NAME "assembly: examples, Cranfield and real meshes" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/assembly_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "fuzzy: fuzzylite examples reproduce their FLD" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/fuzzy_examples.py --tcc ${TCC_BIN} --rulebase ${PROJECT_SOURCE_DIR}/spec/std/rulebases/peg_in_hole.fll)
set_tests_properties("fuzzy: fuzzylite examples reproduce their FLD" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "teaching: round trip of the plugin's files" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/teaching_roundtrip.py --tcc ${TCC_BIN} --data ${PROJECT_SOURCE_DIR}/../shared/data --examples ${PROJECT_SOURCE_DIR}/examples/teaching)
add_test(NAME "teaching: export writes YAML as PyYAML does" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/teaching_yaml_style.py --tcc ${TCC_BIN} --data ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties("teaching: round trip of the plugin's files" PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties("schema: examples validate" "cli: exit codes and help" PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
tcc_unit_test(runtime
  unit/runtime/blocks_test.cpp
  unit/runtime/bundle_test.cpp
  unit/runtime/bundle_roundtrip_test.cpp
  unit/runtime/exits_test.cpp
  unit/runtime/semantics_test.cpp
  unit/runtime/sim_test.cpp
  unit/runtime/trace_test.cpp)
target_link_libraries(tcc_runtime_tests PRIVATE tcc::pipeline)
# tcc-run end to end: bundles, faults, traces, teach-in, the UR backend on loopback, the schema.
add_test(NAME "runtime: end to end" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/runtime_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
# Real meshes from ../shared/data annotated as a user would: check, compile, run, and mistakes.
add_test(NAME "motion: the order whose transfers are feasible" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/transfer_orders_test.py --tcc ${TCC_BIN} --tcc-run $<TARGET_FILE:tcc-run>)
add_test(NAME "runtime: truthful runs — success means assembled, the false successes fail" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/truthful_runs_test.py --tcc ${TCC_BIN} --tcc-run $<TARGET_FILE:tcc-run> --root ${PROJECT_SOURCE_DIR})
add_test(NAME "assembly: real assemblies check, compile and run assembled" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/real_assemblies_test.py --tcc ${TCC_BIN} --tcc-run $<TARGET_FILE:tcc-run> --data ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties("assembly: real assemblies check, compile and run assembled" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "runtime: test bundles are generated" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/runtime/make_bundles.py --check)
add_test(NAME "infer: Table II from the compressor" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/infer_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "compile: HTML report" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/report_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
add_test(NAME "plan: sequences, schedules, STN and dispatch" COMMAND ${TCC_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plan_test.py --tcc ${TCC_BIN} --root ${PROJECT_SOURCE_DIR})
