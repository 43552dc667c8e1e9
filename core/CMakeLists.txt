# core/: the MLS surface and the Morse analysis. Eigen and the standard library only;
# the layering test in tests/ fails if anything here includes CGAL, Clipper, io/ or toolpath/.
add_library(mlslice_core
  analytic_mesh.cpp
  analytic_shape.cpp
  bias_correction.cpp
  combinatorial_surface.cpp
  combinatorial_topology.cpp
  contour_march.cpp
  convex_hull.cpp
  critical_entities.cpp
  critical_points.cpp
  height_function.cpp
  integral_line.cpp
  loop_fragments.cpp
  loop_recovery.cpp
  mls_evaluate.cpp
  mls_surface.cpp
  morse_analysis.cpp
  mls_projection.cpp
  noise_estimate.cpp
  surface_fit.cpp
  sample_parts.cpp
  open_boundary.cpp
  planar_cut.cpp
  polygon_crossing.cpp
  print_path.cpp
  random.cpp
  rasterize.cpp
  reeb_graph.cpp
  saddle_contours.cpp
  sample_coverage.cpp
  slicer.cpp
  spatial_sort.cpp
  stray_samples.cpp
  uniform_grid_index.cpp
  validate_cloud.cpp
  winding_number.cpp
  zero_set_orientation.cpp
)
target_include_directories(mlslice_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mlslice_core PUBLIC Eigen3::Eigen)
