# tcc-run: the runner. Thin: argv -> options -> pipeline (load) + runtime (run) -> exit code.
add_executable(tcc-run main.cpp run_command.cpp terminal.cpp)
target_link_libraries(tcc-run PRIVATE tcc::pipeline tcc::runtime tcc_warnings CLI11::CLI11)
tcc_use_pch(tcc-run)
