#pragma once
// Writes a point cloud (with normals when it has them), atomically.
#include <string>

#include "core/point_cloud.hpp"
#include "io/point_format.hpp"

namespace mlslice {

enum class PlyScalar { Float, Double };

// PLY is written binary little-endian with x y z [nx ny nz] as float or double; XYZ/PWN
// as text with the shortest digits that read back exactly; OFF as "OFF"/"NOFF" with no
// faces. Throws InputError on an unwritable target.
void write_point_cloud(const PointCloud& cloud, const std::string& path, PointFormat format,
                       PlyScalar ply_scalar = PlyScalar::Double);

}  // namespace mlslice
