add_executable(mps main.cxx run_command.cxx list_command.cxx progress_line.cxx run_summary.cxx)
target_link_libraries(mps PRIVATE MPS::Filters mps_core)
target_compile_options(mps PRIVATE -Wall -Wextra)
