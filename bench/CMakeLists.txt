# Benchmark helpers: small binaries the bench/*.py scripts time against their baselines.
add_executable(tcc_assign_bench assign_bench.cpp)
target_link_libraries(tcc_assign_bench PRIVATE tcc::plan tcc_warnings)
add_executable(tcc_sequence_bench sequence_bench.cpp)
target_link_libraries(tcc_sequence_bench PRIVATE tcc::plan nlohmann_json::nlohmann_json tcc_warnings)
# Transfer planning (lib/motion) against OMPL's standard setup; the baseline reuses lib/motion's
# validity test through its private header, and OMPL's headers stay in this one file.
find_package(ompl REQUIRED)
add_executable(tcc_motion_bench motion_bench.cpp)
target_include_directories(tcc_motion_bench PRIVATE ${PROJECT_SOURCE_DIR}/lib/motion)
target_include_directories(tcc_motion_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tcc_motion_bench PRIVATE tcc::pipeline tcc::motion tcc::collision
  ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json tcc_warnings)
