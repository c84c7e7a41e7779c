add_executable(tcc main.cpp diag_output.cpp cmd_anchor.cpp cmd_check.cpp cmd_compile.cpp cmd_fuzzy.cpp cmd_infer.cpp cmd_plan.cpp
               cmd_resolve.cpp cmd_schema.cpp cmd_stn.cpp cmd_teaching.cpp)
target_link_libraries(tcc PRIVATE tcc::pipeline tcc_warnings CLI11::CLI11)
tcc_use_pch(tcc)
