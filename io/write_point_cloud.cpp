#include "io/write_point_cloud.hpp"

#include <cstring>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace mlslice {

namespace {

void write_text_rows(std::ostream& out, const PointCloud& cloud, bool normals) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    write_shortest(out, p.x()), out << ' ', write_shortest(out, p.y()), out << ' ', write_shortest(out, p.z());
    if (normals) {
      const auto& n = cloud.normals[i];
      out << ' ', write_shortest(out, n.x()), out << ' ', write_shortest(out, n.y()), out << ' ',
          write_shortest(out, n.z());
    }
    out << '\n';
  }
}

template <class Scalar>
void write_ply(std::ostream& out, const PointCloud& cloud) {
  const bool normals = cloud.has_normals();
  const char* type = sizeof(Scalar) == 4 ? "float" : "double";
  out << "ply\nformat binary_little_endian 1.0\ncomment written by mlslice\nelement vertex " << cloud.size() << "\n";
  for (const char* p : {"x", "y", "z", "nx", "ny", "nz"}) {
    if (!normals && p[0] == 'n') break;
    out << "property " << type << " " << p << "\n";
  }
  out << "end_header\n";
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "binary_little_endian is written by copying");
  std::vector<char> row((normals ? 6 : 3) * sizeof(Scalar));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    Scalar v[6] = {0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      v[k] = static_cast<Scalar>(cloud.points[i][k]);
      if (normals) v[3 + k] = static_cast<Scalar>(cloud.normals[i][k]);
    }
    std::memcpy(row.data(), v, row.size());
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

}  // namespace

void write_point_cloud(const PointCloud& cloud, const std::string& path, PointFormat format, PlyScalar ply_scalar) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  switch (format) {
    case PointFormat::Ply:
      if (ply_scalar == PlyScalar::Float)
        write_ply<float>(out, cloud);
      else
        write_ply<double>(out, cloud);
      break;
    case PointFormat::Xyz:
      write_text_rows(out, cloud, cloud.has_normals());
      break;
    case PointFormat::Pwn:
      if (!cloud.has_normals()) throw InputError(path + ": PWN needs normals, the cloud has none");
      write_text_rows(out, cloud, true);
      break;
    case PointFormat::Off:
      out << (cloud.has_normals() ? "NOFF\n" : "OFF\n") << cloud.size() << " 0 0\n";
      write_text_rows(out, cloud, cloud.has_normals());
      break;
  }
  file.commit();
}

}  // namespace mlslice
