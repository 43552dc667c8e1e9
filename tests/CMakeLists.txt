find_package(Catch2 2.13 REQUIRED)
include(Catch)
# Every entry fails when its test case makes no assertion: a test that checks nothing
# cannot pass. (Catch2 2.13 takes one --warn only; a filter that matches no test case is
# ruled out by the count check at the end of this file.)
set(catch_warnings --warn NoAssertions)

add_library(mlslice_test_main OBJECT support/catch_main.cpp support/temp_dir.cpp)
target_link_libraries(mlslice_test_main PUBLIC Catch2::Catch2 Eigen3::Eigen)
target_include_directories(mlslice_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})

# core/: pure maths, no files.
add_executable(mlslice_core_tests
  core/analytic_mesh_test.cpp
  core/analytic_shape_test.cpp
  core/bias_correction_test.cpp
  core/combinatorial_topology_test.cpp
  core/contour_march_test.cpp
  core/convex_hull_test.cpp
  core/critical_entities_test.cpp
  core/integral_line_test.cpp
  core/loop_fragments_test.cpp
  core/loop_recovery_test.cpp
  core/mls_evaluate_test.cpp
  core/mls_kernel_test.cpp
  core/mls_surface_test.cpp
  core/mls_projection_test.cpp
  core/morse_analysis_test.cpp
  core/noise_estimate_test.cpp
  core/open_boundary_test.cpp
  core/polygon_crossing_test.cpp
  core/rasterize_test.cpp
  core/reeb_graph_test.cpp
  core/saddle_contours_test.cpp
  core/sample_coverage_test.cpp
  core/slicer_test.cpp
  core/spatial_sort_test.cpp
  core/surface_fit_test.cpp
  core/uniform_grid_index_test.cpp
  core/validate_cloud_test.cpp
  core/winding_number_test.cpp
  core/zero_set_orientation_test.cpp
)
target_link_libraries(mlslice_core_tests PRIVATE mlslice_core mlslice_test_main)
catch_discover_tests(mlslice_core_tests TEST_PREFIX "core: " EXTRA_ARGS ${catch_warnings})

# io/: readers, writers, normals, the CGAL kd-tree.
add_executable(mlslice_io_tests
  io/atomic_file_test.cpp
  io/cgal_kd_tree_index_test.cpp
  io/gcode_fan_test.cpp
  io/gcode_macro_test.cpp
  io/gcode_time_estimate_test.cpp
  io/json_writer_test.cpp
  io/point_cloud_normals_test.cpp
  io/read_point_cloud_test.cpp
  io/write_gcode_test.cpp
  io/write_hatches_test.cpp
  io/write_layers_test.cpp
)
target_link_libraries(mlslice_io_tests PRIVATE mlslice_io mlslice_test_main)
target_compile_definitions(mlslice_io_tests PRIVATE MLSLICE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
catch_discover_tests(mlslice_io_tests TEST_PREFIX "io: " EXTRA_ARGS ${catch_warnings})

# toolpath/: regions, offsets, perimeters, infill, solid layers (Clipper).
add_executable(mlslice_toolpath_tests
  toolpath/bridges_test.cpp
  toolpath/fdm_toolpaths_test.cpp
  toolpath/hatching_test.cpp
  toolpath/infill_cubic_test.cpp
  toolpath/infill_gyroid_test.cpp
  toolpath/infill_test.cpp
  toolpath/overhangs_test.cpp
  toolpath/perimeters_test.cpp
  toolpath/polygon_ops_test.cpp
  toolpath/seam_test.cpp
  toolpath/solid_layers_test.cpp
  toolpath/vertical_shells_test.cpp
)
target_link_libraries(mlslice_toolpath_tests PRIVATE mlslice_toolpath mlslice_test_main)
catch_discover_tests(mlslice_toolpath_tests TEST_PREFIX "toolpath: " EXTRA_ARGS ${catch_warnings})

# apps/: the command line, run as a user runs it.
add_executable(mlslice_cli_tests
  apps/cli_bad_input_test.cpp
  apps/cli_bad_corpus_test.cpp
  apps/cli_batch_test.cpp
  apps/cli_commands_test.cpp
  apps/cli_corpus_test.cpp
  apps/cli_cut_test.cpp
  apps/cli_gcode_test.cpp
  apps/cli_sl1_test.cpp
  apps/cli_sls_test.cpp
  apps/cli_stray_test.cpp
  support/run_command.cpp
)
target_link_libraries(mlslice_cli_tests PRIVATE mlslice_core mlslice_test_main)
target_compile_definitions(mlslice_cli_tests PRIVATE MLSLICE_BINARY="$<TARGET_FILE:mlslice>"
                                                     MLSLICE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                     MLSLICE_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                                     MLSLICE_CORPUS_TOOL="$<TARGET_FILE:mlslice_corpus>")
add_dependencies(mlslice_cli_tests mlslice mlslice_corpus)
catch_discover_tests(mlslice_cli_tests TEST_PREFIX "cli: " EXTRA_ARGS ${catch_warnings})

# The layering rules of docs/architecture.md ("Layering rules"), checked on the sources.
add_test(NAME "layering: core, io, toolpath include only what they may, and test names"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# Every Catch2 test case is exactly one ctest entry (a ';' in a name would split it into
# entries that run nothing): tests/check_test_count.cmake.
add_test(NAME "test count: every Catch2 test case runs as one ctest entry"
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 "-DBINARIES=$<TARGET_FILE:mlslice_core_tests>|$<TARGET_FILE:mlslice_io_tests>|$<TARGET_FILE:mlslice_toolpath_tests>|$<TARGET_FILE:mlslice_cli_tests>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_count.cmake)
