#include "core/saddle_contours.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace mlslice {

namespace {

// Where one branch of the figure-8 crosses the circle around its saddle.
struct Branch {
  PlanePoint at;
  bool leaving = false;  // t_p (sign +1) points away from the saddle
  int partner = -1;      // the branch the loops joins it to through the saddle
  bool used = false;
};

constexpr int kCircleSamples = 120;

// The four branches of a saddle on the circle of radius r around it, in angular order, and
// their pairing. Returns an empty vector (and says why) when the circle does not cut
// plane ∩ surface in exactly four points.
std::vector<Branch> find_branches(const MlsSurface& surface, const SlicePlane& plane, const PlaneSaddle& s, double r,
                                  std::string& why) {
  Eigen::Vector3d u, v;
  plane.f.frame(u, v);
  const Eigen::Vector3d& d = plane.f.d;
  std::vector<double> g(kCircleSamples);
  std::vector<Eigen::Vector3d> q(kCircleSamples);
  for (int j = 0; j < kCircleSamples; ++j) {
    const double a = 2.0 * M_PI * j / kCircleSamples;
    q[j] = plane.f.onto(s.x + r * (std::cos(a) * u + std::sin(a) * v), plane.height);
    const MlsSample e = surface.evaluate(q[j], MlsOrder::Value);
    if (e.status != MlsStatus::Ok) {
      why = "no MLS surface on the circle around the saddle";
      return {};
    }
    g[j] = e.g;
  }
  std::vector<Branch> branches;
  std::vector<int> sector_sign;  // sign of g after each crossing, going round
  for (int j = 0; j < kCircleSamples; ++j) {
    const int k = (j + 1) % kCircleSamples;
    if ((g[j] < 0) == (g[k] < 0)) continue;
    const double t = g[j] / (g[j] - g[k]);
    Branch b;
    b.at = refine_on_plane(surface, plane, q[j] + t * (q[k] - q[j]));
    const double dist = (b.at.x - s.x).norm();
    if (b.at.status != PlanePointStatus::Ok || dist < 0.5 * r || dist > 1.5 * r) {
      why = "a branch of the saddle could not be put on plane ∩ surface";
      return {};
    }
    b.leaving = d.cross(b.at.grad).dot(b.at.x - s.x) > 0;
    branches.push_back(b);
    sector_sign.push_back(g[k] < 0 ? -1 : 1);
  }
  if (branches.size() != 4) {
    why = "the circle around the saddle cuts plane ∩ surface " + std::to_string(branches.size()) +
          " times, not 4";
    return {};
  }
  // A sector of the plane where g has sign σ lies under (σ ∇g·d > 0) or over the surface
  // sector between the same branches, where f is above or below the saddle's height:
  // sign(f − z) = −σ sign(∇g·d). The loops join the two branches around each sector below
  // the saddle (a top saddle: the contours just below, about to merge) or above it (a
  // bottom saddle: the contours just split).
  const int side = s.normal.dot(d) > 0 ? 1 : -1;
  const int wanted = s.top ? -1 : 1;
  int pairs = 0;
  for (int c = 0; c < 4; ++c) {
    if (-sector_sign[static_cast<std::size_t>(c)] * side != wanted) continue;
    Branch& a = branches[static_cast<std::size_t>(c)];
    Branch& b = branches[static_cast<std::size_t>((c + 1) % 4)];
    if (a.leaving == b.leaving) {
      why = "two branches around a sector of the saddle run the same way";
      return {};
    }
    a.partner = (c + 1) % 4;
    b.partner = c;
    ++pairs;
  }
  if (pairs != 2) {
    why = "the sectors around the saddle do not alternate above and below it";
    return {};
  }
  return branches;
}

}  // namespace

SaddleContours march_through_saddles(const MlsSurface& surface, SlicePlane plane,
                                     const std::vector<PlaneSaddle>& saddles, const MarchOptions& march) {
  SaddleContours out;
  const double h = surface.h();
  const double s_min = std::min(march.chord_tol, 0.05 * h);
  // The circle must lie where the saddle's quadratic shape holds and miss the other
  // saddles' circles; 0.25 h first, then smaller and larger.
  double closest = INFINITY;
  for (std::size_t i = 0; i < saddles.size(); ++i)
    for (std::size_t j = i + 1; j < saddles.size(); ++j) closest = std::min(closest, (saddles[i].x - saddles[j].x).norm());
  std::vector<std::vector<Branch>> branches;
  for (double factor : {0.25, 0.15, 0.4}) {
    const double r = factor * h;
    if (2.5 * r > closest) continue;
    branches.clear();
    bool all = true;
    for (const PlaneSaddle& s : saddles) {
      branches.push_back(find_branches(surface, plane, s, r, out.failure));
      if (branches.back().empty()) {
        all = false;
        break;
      }
    }
    if (all) {
      out.radius = r;
      break;
    }
  }
  if (out.radius == 0.0) {
    if (out.failure.empty()) out.failure = "the saddles on the plane are closer than 0.4 h to each other";
    return out;
  }
  out.failure.clear();
  plane.saddles.clear();
  for (const PlaneSaddle& s : saddles) plane.saddles.push_back(s.x);
  out.stop_radius = 0.75 * out.radius;
  plane.stop_radius = out.stop_radius;
  out.pinch = plane.saddles;

  // Each loop starts on a leaving branch not yet used, marches (t_p, sign +1: outer
  // boundaries counter-clockwise) to the next saddle, passes through it to the partner of
  // the branch it arrived on, and goes on until it is back at its first branch.
  const std::size_t max_passes = 4 * saddles.size();
  for (std::size_t k0 = 0; k0 < saddles.size(); ++k0)
    for (int c0 = 0; c0 < 4; ++c0) {
      if (!branches[k0][static_cast<std::size_t>(c0)].leaving || branches[k0][static_cast<std::size_t>(c0)].used)
        continue;
      Contour loop;
      std::size_t k = k0;
      int c = c0;
      bool closed = false;
      for (std::size_t pass = 0; pass < max_passes; ++pass) {
        Branch& from = branches[k][static_cast<std::size_t>(c)];
        from.used = true;
        loop.points.push_back(from.at.x);
        std::vector<Eigen::Vector3d> piece;
        const MarchResult res = march_one_way(surface, plane, from.at, 1.0, march, piece);
        if (res.end != MarchEnd::AtSaddle) {
          out.failure = res.end == MarchEnd::Closed ? "a sub-contour closed without returning to a saddle"
                                                     : "a sub-contour from a saddle was lost before the next saddle";
          return out;
        }
        loop.points.insert(loop.points.end(), piece.begin(), piece.end());
        // The branch it arrives on: the arriving one nearest to the last vertex.
        const std::size_t k2 = static_cast<std::size_t>(res.saddle);
        int arrived = -1;
        double best = INFINITY;
        for (int b = 0; b < 4; ++b) {
          const Branch& br = branches[k2][static_cast<std::size_t>(b)];
          const double dist = (br.at.x - loop.points.back()).norm();
          if (!br.leaving && dist < best) {
            best = dist;
            arrived = b;
          }
        }
        Branch& in = branches[k2][static_cast<std::size_t>(arrived)];
        if (in.used) {
          out.failure = "two sub-contours arrive on the same branch of a saddle";
          return out;
        }
        in.used = true;
        // The crossing with the circle, unless marching already came closer than that.
        const Eigen::Vector3d& last = loop.points.back();
        if ((in.at.x - last).norm() > s_min && (last - saddles[k2].x).norm() > (in.at.x - saddles[k2].x).norm())
          loop.points.push_back(in.at.x);
        loop.points.push_back(saddles[k2].x);  // the sub-contours merge through the saddle
        k = k2;
        c = in.partner;
        if (k == k0 && c == c0) {
          closed = true;
          break;
        }
        if (branches[k][static_cast<std::size_t>(c)].used) {
          out.failure = "a loop through the saddles runs into a branch already used";
          return out;
        }
      }
      if (!closed) {
        out.failure = "a loop through the saddles did not close";
        return out;
      }
      loop.status = ContourStatus::Closed;
      for (std::size_t i = 0; i < loop.points.size(); ++i)
        loop.length += (loop.points[(i + 1) % loop.points.size()] - loop.points[i]).norm();
      out.loops.push_back(std::move(loop));
    }
  out.ok = true;
  return out;
}

}  // namespace mlslice
