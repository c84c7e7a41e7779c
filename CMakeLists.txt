cmake_minimum_required(VERSION 3.25)
project(tcc VERSION 0.1.0 LANGUAGES CXX)

# One library per pipeline stage (spec: DESIGN.md section 3). Third-party libraries are linked
# PRIVATE to the one stage that needs them, so CMake enforces the layering.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TCC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TCC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TCC_TESTS "Build the tests" ON)
option(TCC_BENCH "Build the benchmark helpers (bench/)" ON)
option(TCC_PCH "Precompile <Eigen/Geometry> once for the libraries, tools and unit tests" ON)

if(TCC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TCC_FUZZ)
  # Every library is instrumented for coverage; only the fuzz targets link the fuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(tcc_warnings INTERFACE)
target_compile_options(tcc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

include(cmake/TccLibrary.cmake)
include(cmake/Embed.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)

# lib/model's pose.h includes <Eigen/Geometry>, and most files include pose.h: parsing Eigen is
# about 0.9 s of every such file's compile. One target precompiles it; the others reuse that
# header (tcc_use_pch), so they must keep the same compile options (tcc_warnings, the build type).
if(TCC_PCH)
  add_library(tcc_pch OBJECT cmake/pch.cpp)
  target_link_libraries(tcc_pch PRIVATE Eigen3::Eigen tcc_warnings)
  target_precompile_headers(tcc_pch PRIVATE <Eigen/Geometry>)
endif()

add_subdirectory(lib/support)
add_subdirectory(lib/model)
add_subdirectory(lib/load)
add_subdirectory(lib/collision)
add_subdirectory(lib/geometry)
add_subdirectory(lib/infer)
add_subdirectory(lib/resolve)
add_subdirectory(lib/plan)
add_subdirectory(lib/motion)
add_subdirectory(lib/runtime)
add_subdirectory(lib/emit)
add_subdirectory(lib/pipeline)
add_subdirectory(tools/tcc)
add_subdirectory(tools/tcc-run)
if(TCC_BENCH)
  add_subdirectory(bench)
endif()

if(TCC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TCC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
