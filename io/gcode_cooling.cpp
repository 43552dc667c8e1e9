#include "io/gcode_cooling.hpp"

#include <algorithm>
#include <numeric>

namespace mlslice {

namespace {

// Bisection steps on the speed cap: 2^-40 of the speed range, far below a G-code F unit.
constexpr int kCapSteps = 40;

double total(const std::vector<PlannedMove>& moves, const MachineLimits& limits) {
  const std::vector<double> t = estimate_move_times(moves, limits);
  return std::accumulate(t.begin(), t.end(), 0.0);
}

// The moves with every extrusion faster than `cap` slowed to it (not below min_speed,
// and a move already slower than min_speed keeps its speed).
std::vector<PlannedMove> capped(const std::vector<PlannedMove>& moves, const std::vector<bool>& extrusion,
                                double cap, double min_speed) {
  std::vector<PlannedMove> out = moves;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (extrusion[i] && out[i].feedrate > cap) out[i].feedrate = std::max(cap, std::min(min_speed, out[i].feedrate));
  return out;
}

}  // namespace

double slow_down_layer(std::vector<PlannedMove>& moves, const std::vector<bool>& extrusion,
                       const CoolingSettings& c, const MachineLimits& limits) {
  const double now = total(moves, limits);
  if (!c.cooling || now >= c.slowdown_below_layer_time) return now;
  double fastest = 0.0;
  for (std::size_t i = 0; i < moves.size(); ++i)
    if (extrusion[i]) fastest = std::max(fastest, moves[i].feedrate);
  if (fastest <= c.min_print_speed) return now;
  // The layer's time falls as the cap rises: the largest cap that still takes long enough.
  double lo = c.min_print_speed, hi = fastest;
  if (total(capped(moves, extrusion, lo, c.min_print_speed), limits) < c.slowdown_below_layer_time) {
    hi = lo;  // even the slowest allowed speed is too fast: print at it
  } else {
    for (int step = 0; step < kCapSteps; ++step) {
      const double mid = 0.5 * (lo + hi);
      (total(capped(moves, extrusion, mid, c.min_print_speed), limits) >= c.slowdown_below_layer_time ? lo : hi) = mid;
    }
    hi = lo;
  }
  moves = capped(moves, extrusion, hi, c.min_print_speed);
  return total(moves, limits);
}

}  // namespace mlslice
