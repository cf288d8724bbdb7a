add_executable(mps main.cxx run_command.cxx list_command.cxx particles_command.cxx progress_line.cxx run_summary.cxx
  probe_sampler.cxx run_checkpoints.cxx stop_signal.cxx malloc_policy.cxx)
target_link_libraries(mps PRIVATE MPS::Filters mps_core mps_geometry VTK::IOXML)
target_compile_options(mps PRIVATE -Wall -Wextra)
