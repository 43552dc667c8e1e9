#pragma once
// Binary STL of a triangle mesh (80-byte header, uint32 count, 50 bytes a facet).
#include <string>

#include "core/analytic_mesh.hpp"

namespace mlslice {

// Written to a temporary name and renamed when complete.
void write_stl(const std::string& path, const TriangleMesh& mesh);

}  // namespace mlslice
