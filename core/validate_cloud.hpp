#pragma once
// Checks that a point cloud can define a closed MLS surface, before any work is done on
// it. Throws InputError with a message that starts with `source` and names the record.
#include <string>

#include "core/point_cloud.hpp"

namespace mlslice {

// Fewer points than this cannot give a closed surface with stable normals (a normal fit
// needs a neighbourhood, and the MLS support about 100 samples per 3h ball).
constexpr std::size_t kMinSurfacePoints = 16;
// Coordinates beyond this (in mm, after scaling) are rejected: squared distances of
// larger values lose all precision and 1e300 would overflow.
constexpr double kMaxCoordinate = 1e9;

// Point k is reported 1-based ("point 17 of 200").
void validate_cloud(const PointCloud& cloud, const std::string& source);

}  // namespace mlslice
