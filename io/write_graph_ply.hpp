#pragma once
// Writes critical points and Reeb-graph arcs as an ASCII PLY of vertices and edges, with
// a colour per vertex (critical points: max magenta, saddles green/yellow, min white, as
// in the paper's figures; arc vertices grey), for viewing in MeshLab or CloudCompare.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mlslice {

struct GraphPlyVertex {
  Eigen::Vector3d position;
  unsigned char r, g, b;
};

// `edges` index `vertices`. Written atomically; throws InputError on an unwritable path.
void write_graph_ply(const std::string& path, const std::vector<GraphPlyVertex>& vertices,
                     const std::vector<std::pair<int, int>>& edges);

}  // namespace mlslice
