# toolpath/: contours to regions, perimeters, infill and solid layers (Clipper, from
# Debian's libpolyclipping-dev). Depends on core/ types; never on io/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)

add_library(mlslice_toolpath
  bridge_direction.cpp
  bridges.cpp
  fdm_toolpaths.cpp
  hatching.cpp
  infill.cpp
  infill_cubic.cpp
  infill_gyroid.cpp
  overhangs.cpp
  layer_regions.cpp
  path_order.cpp
  perimeters.cpp
  polygon_ops.cpp
  polygon_set.cpp
  seam.cpp
  solid_layers.cpp
  vertical_shells.cpp
)
target_link_libraries(mlslice_toolpath PUBLIC mlslice_core PRIVATE PkgConfig::POLYCLIPPING)
