# tcc_add_library(<stage> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates tcc_<stage> with the alias tcc::<stage>. Public headers live in
# lib/<stage>/include/tcc/<stage>/; everything else in lib/<stage>/ is private.
# tcc_use_pch(<target>): the target's files start from the precompiled <Eigen/Geometry> of
# tcc_pch (top-level CMakeLists.txt); nothing when TCC_PCH is off.
function(tcc_use_pch target)
  if(TARGET tcc_pch)
    target_precompile_headers(${target} REUSE_FROM tcc_pch)
  endif()
endfunction()

function(tcc_add_library stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tcc_${stage} STATIC ${ARG_SOURCES})
  add_library(tcc::${stage} ALIAS tcc_${stage})
  target_include_directories(tcc_${stage}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tcc_${stage} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE tcc_warnings ${ARG_PRIVATE_DEPS})
  tcc_use_pch(tcc_${stage})
endfunction()
