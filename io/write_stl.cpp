#include "io/write_stl.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>

#include "io/atomic_file.hpp"

namespace mlslice {

namespace {
void put_f32(std::ostream& o, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);  // little-endian hosts only (x86-64, arm64)
  o.write(b, 4);
}
}  // namespace

void write_stl(const std::string& path, const TriangleMesh& mesh) {
  AtomicFile file(path);
  auto& o = file.stream();
  char header[80] = {};
  std::strncpy(header, "binary STL written by mlslice", sizeof header - 1);
  o.write(header, 80);
  const auto n = static_cast<std::uint32_t>(mesh.faces.size());
  o.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(f[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(f[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(f[2])];
    const Eigen::Vector3d nrm = (b - a).cross(c - a).normalized();
    for (const Eigen::Vector3d* v : {&nrm, &a, &b, &c})
      for (int k = 0; k < 3; ++k) put_f32(o, (*v)[k]);
    const std::uint16_t attr = 0;
    o.write(reinterpret_cast<const char*>(&attr), 2);
  }
  file.commit();
}

}  // namespace mlslice
