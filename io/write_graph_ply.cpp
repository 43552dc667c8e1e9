#include "io/write_graph_ply.hpp"

#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace mlslice {

void write_graph_ply(const std::string& path, const std::vector<GraphPlyVertex>& vertices,
                     const std::vector<std::pair<int, int>>& edges) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "ply\nformat ascii 1.0\ncomment mlslice analyze: critical points and Reeb graph arcs\n"
      << "element vertex " << vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element edge " << edges.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (const GraphPlyVertex& v : vertices) {
    write_shortest(out, v.position.x()), out << ' ', write_shortest(out, v.position.y()), out << ' ',
        write_shortest(out, v.position.z());
    out << ' ' << int(v.r) << ' ' << int(v.g) << ' ' << int(v.b) << '\n';
  }
  for (const auto& [a, b] : edges) out << a << ' ' << b << '\n';
  file.commit();
}

}  // namespace mlslice
