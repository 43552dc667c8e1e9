# apps/: the mlslice command line. The only place that parses argv, prints and picks
# exit codes; it wires io/ (files, CGAL) to core/ (the maths).
add_executable(mlslice
  main.cpp
  command_analyze.cpp
  command_bench.cpp
  command_inspect.cpp
  command_slice.cpp
  command_info.cpp
  command_sample.cpp
  analysis_options.cpp
  fdm_options.cpp
  input_options.cpp
  output_names.cpp
  profile.cpp
  progress.cpp
  resin_options.cpp
  timer.cpp
)
target_link_libraries(mlslice PRIVATE mlslice_core mlslice_io mlslice_toolpath Boost::program_options
                      Threads::Threads)
target_compile_definitions(mlslice PRIVATE MLSLICE_VERSION="${PROJECT_VERSION}")
install(TARGETS mlslice RUNTIME DESTINATION bin)
