# toolpath/: contours to regions, perimeters, infill and hatches (Clipper).
# Filled by the G-code and SLS issues; until then it only holds the target so
# that the layering rules are enforced from the first commit.
add_library(mlslice_toolpath INTERFACE)
target_link_libraries(mlslice_toolpath INTERFACE mlslice_core)
