# io/: everything that touches files, and the only place CGAL is included. CGAL stays in
# three translation units (read_point_cloud.cpp, point_cloud_normals.cpp,
# cgal_kd_tree_index.cpp); no CGAL type appears in a header here.
find_package(CGAL REQUIRED)

add_library(mlslice_io
  atomic_file.cpp
  cgal_kd_tree_index.cpp
  encode_png.cpp
  gcode_cooling.cpp
  gcode_fan.cpp
  gcode_macro.cpp
  gcode_time_estimate.cpp
  json_writer.cpp
  layer_file_stats.cpp
  number_text.cpp
  ply_header.cpp
  point_cloud_normals.cpp
  point_format.cpp
  read_layers.cpp
  read_point_cloud.cpp
  render_thumbnail.cpp
  sha256.cpp
  write_gcode.cpp
  write_graph_ply.cpp
  write_toolpath_svg.cpp
  write_layers.cpp
  text_records.cpp
  write_png_layers.cpp
  write_point_cloud.cpp
  write_sl1.cpp
  write_stl.cpp
  write_zip.cpp
)
target_include_directories(mlslice_io PUBLIC ${PROJECT_SOURCE_DIR})
find_package(PNG REQUIRED)
# Debian's libzip CMake package names tools (zipcmp ...) that live in another package;
# pkg-config finds the library alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
target_link_libraries(mlslice_io PUBLIC mlslice_core PRIVATE CGAL::CGAL TBB::tbb PNG::PNG PkgConfig::LIBZIP)
target_compile_definitions(mlslice_io PRIVATE CGAL_LINKED_WITH_TBB)
