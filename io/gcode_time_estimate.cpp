#include "io/gcode_time_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace mlslice {
namespace {

// A previous move slower than this (mm/s) does not take part in a junction: PrusaSlicer's
// PREVIOUS_FEEDRATE_THRESHOLD, which keeps a stopped predecessor from dividing by ~0.
constexpr double kPreviousFeedrateThreshold = 1e-4;
// When both sides' own safe speeds exceed 99 % of the jerk-limited junction speed, the
// printer is treated as stopping and restarting anyway and the junction gets the entering
// move's safe speed (PrusaSlicer's 0.99 factor, Marlin's "not coasting" case).
constexpr double kNotCoastingFraction = 0.99;

constexpr std::size_t kAxes = 4;  // X, Y, Z, E
using AxisValues = std::array<double, kAxes>;

enum class MoveKind { Extrude, Travel, Retract };

// One move as the planner sees it.
struct Block {
  double length = 0;            // mm
  double acceleration = 0;      // mm/s²
  double requested = 0;         // mm/s: the feed rate after the minimum rates, before the axis caps
  double nominal = 0;           // mm/s: the cruise speed after the axis caps
  double safe = 0;              // mm/s: the speed at which every axis is within its max_jerk
  double max_entry = 0;         // mm/s: the junction speed with the previous move
  double entry = 0;             // mm/s: the planned entry speed
  bool nominal_length = false;  // long enough to reach `nominal` from `safe`
  AxisValues axis_speed{};      // mm/s, signed, after the axis caps
};

AxisValues axis_deltas(const PlannedMove& m) { return {m.dx, m.dy, m.dz, m.de}; }
AxisValues max_feedrates(const MachineLimits& l) {
  return {l.max_feedrate_x, l.max_feedrate_y, l.max_feedrate_z, l.max_feedrate_e};
}
AxisValues max_accelerations(const MachineLimits& l) {
  return {l.max_acceleration_x, l.max_acceleration_y, l.max_acceleration_z, l.max_acceleration_e};
}
AxisValues max_jerks(const MachineLimits& l) { return {l.max_jerk_x, l.max_jerk_y, l.max_jerk_z, l.max_jerk_e}; }

bool is_zero_length(const PlannedMove& m) { return m.dx == 0 && m.dy == 0 && m.dz == 0 && m.de == 0; }

// PrusaSlicer's move types as far as they choose the acceleration.
MoveKind move_kind(const PlannedMove& m) {
  const bool xy = m.dx != 0 || m.dy != 0;
  const bool xyz = xy || m.dz != 0;
  if (m.wipe) return MoveKind::Extrude;
  if (!xyz) return MoveKind::Retract;  // retract or unretract only
  if (m.de > 0 && xy) return MoveKind::Extrude;
  return MoveKind::Travel;  // de == 0, de < 0 while moving, de > 0 with Z only
}

// The acceleration of the move's kind (M204's value capped at its limit), then cut to an
// axis limit wherever that axis's share would exceed it (Marlin legacy: set, not scaled).
double move_acceleration(const PlannedMove& m, const AxisValues& d, double length, const MachineLimits& l) {
  const MoveKind kind = move_kind(m);
  const double limit = kind == MoveKind::Extrude  ? l.max_acceleration_extruding
                       : kind == MoveKind::Travel ? l.max_acceleration_travel
                                                  : l.max_acceleration_retracting;
  const double in_force = kind == MoveKind::Extrude  ? m.acceleration
                          : kind == MoveKind::Travel ? m.travel_acceleration
                                                     : 0;
  double a = in_force > 0 ? std::min(in_force, limit) : limit;
  const AxisValues axis_max = max_accelerations(l);
  for (std::size_t i = 0; i < kAxes; ++i)
    if (a * std::abs(d[i]) / length > axis_max[i]) a = axis_max[i];
  return a;
}

// The highest speed at which a move of `length` can still be left at `target` (or reached
// from it) with acceleration `a`, mm/s.
double reachable_speed(double target, double a, double length) {
  return std::sqrt(std::max(0.0, target * target + 2 * a * length));
}

Block make_block(const PlannedMove& m, const MachineLimits& l) {
  const AxisValues d = axis_deltas(m);
  Block b;
  const double xyz = std::sqrt(m.dx * m.dx + m.dy * m.dy + m.dz * m.dz);
  b.length = xyz > 0 ? xyz : std::abs(m.de);
  b.requested = std::max(m.feedrate, m.de == 0 ? l.min_travel_rate : l.min_extruding_rate);
  const AxisValues axis_max = max_feedrates(l);
  double factor = 1;
  for (std::size_t i = 0; i < kAxes; ++i) {
    b.axis_speed[i] = b.requested * d[i] / b.length;
    const double v = std::abs(b.axis_speed[i]);
    if (v > 0 && axis_max[i] > 0) factor = std::min(factor, axis_max[i] / v);
  }
  b.nominal = factor * b.requested;
  for (double& v : b.axis_speed) v *= factor;
  b.acceleration = move_acceleration(m, d, b.length, l);
  b.safe = b.nominal;
  const AxisValues jerk = max_jerks(l);
  for (std::size_t i = 0; i < kAxes; ++i)
    if (std::abs(b.axis_speed[i]) > jerk[i]) b.safe = std::min(b.safe, jerk[i]);
  return b;
}

// The speed change an axis sees between leaving at v_exit and entering at v_entry: the
// difference when it keeps its direction (coasting), the larger magnitude when it
// reverses (the two agree when one side is 0).
double axis_jerk(double v_exit, double v_entry) {
  if (v_exit > v_entry) return (v_entry > 0 || v_exit < 0) ? v_exit - v_entry : std::max(v_exit, -v_entry);
  return (v_entry < 0 || v_exit > 0) ? v_entry - v_exit : std::max(-v_exit, v_entry);
}

// Marlin's jerk junction as PrusaSlicer computes it: start from the smaller nominal speed
// (the previous move's requested rate against this move's capped one), scale the faster
// side's axis speeds down to it, then shrink by max_jerk / jerk for each axis over its
// limit in turn, X, Y, Z, E, the shrink so far applied to both sides of later axes.
double junction_speed(const Block& prev, const Block& curr, const MachineLimits& l) {
  const bool prev_faster = prev.requested > curr.nominal;
  const double prev_scale = prev_faster ? curr.nominal / prev.requested : 1.0;
  double junction = prev_faster ? curr.nominal : prev.requested;
  const AxisValues max_jerk = max_jerks(l);
  double v_factor = 1;
  for (std::size_t i = 0; i < kAxes; ++i) {
    const double v_exit = prev.axis_speed[i] * prev_scale * v_factor;
    const double v_entry = curr.axis_speed[i] * v_factor;
    const double jerk = axis_jerk(v_exit, v_entry);
    if (jerk > max_jerk[i]) v_factor *= max_jerk[i] / jerk;
  }
  junction *= v_factor;
  const double threshold = kNotCoastingFraction * junction;
  if (prev.safe > threshold && curr.safe > threshold) junction = curr.safe;
  return junction;
}

// Entry speeds before the passes: the junction, capped where the move could not slow
// down to its own safe speed within its length.
void set_initial_entries(std::vector<Block>& blocks, const MachineLimits& l) {
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    Block& b = blocks[i];
    const bool has_prev = i > 0 && blocks[i - 1].requested > kPreviousFeedrateThreshold;
    b.max_entry = has_prev ? junction_speed(blocks[i - 1], b, l) : b.safe;
    const double allowable = reachable_speed(b.safe, b.acceleration, b.length);
    b.entry = std::min(b.max_entry, allowable);
    b.nominal_length = b.nominal <= allowable;
  }
}

// PrusaSlicer's order: forward (cap an entry at what the previous move can reach), then
// backward (raise each entry back to its junction speed unless the move must slow down
// to the next entry within its length).
void plan_passes(std::vector<Block>& blocks) {
  for (std::size_t i = 1; i < blocks.size(); ++i) {
    const Block& prev = blocks[i - 1];
    Block& curr = blocks[i];
    if (!prev.nominal_length && prev.entry < curr.entry)
      curr.entry = std::min(curr.entry, reachable_speed(prev.entry, prev.acceleration, prev.length));
  }
  for (std::size_t i = blocks.size(); i-- > 1;) {
    Block& curr = blocks[i - 1];
    const Block& next = blocks[i];
    if (curr.entry == curr.max_entry) continue;
    const bool must_slow = !curr.nominal_length && curr.max_entry > next.entry;
    curr.entry = must_slow ? std::min(curr.max_entry, reachable_speed(next.entry, curr.acceleration, curr.length))
                           : curr.max_entry;
  }
}

// Time of an accelerate / cruise / decelerate profile over `length` from `entry` to `exit`
// with top speed `cruise`; when both ramps do not fit, the triangle meeting at the point
// where the two ramps cross (kept within the move). Sets `peak` to the top speed reached.
double profile_time(double length, double a, double entry, double cruise, double exit, double& peak) {
  peak = cruise;
  if (a <= 0) return cruise > 0 ? length / cruise : 0.0;  // no ramps, as PrusaSlicer with a = 0
  double accel_d = std::max(0.0, (cruise * cruise - entry * entry) / (2 * a));
  const double decel_d = std::max(0.0, (cruise * cruise - exit * exit) / (2 * a));
  double cruise_d = length - accel_d - decel_d;
  if (cruise_d < 0) {
    accel_d = std::clamp((2 * a * length - entry * entry + exit * exit) / (4 * a), 0.0, length);
    cruise_d = 0;
    peak = reachable_speed(entry, a, accel_d);
  }
  const double ramp_down = length - accel_d - cruise_d;
  const double t_accel = (reachable_speed(entry, a, accel_d) - entry) / a;
  const double t_cruise = peak > 0 ? cruise_d / peak : 0.0;
  const double t_decel = (peak - std::sqrt(std::max(0.0, peak * peak - 2 * a * ramp_down))) / a;
  return t_accel + t_cruise + t_decel;
}

}  // namespace

std::vector<MoveProfile> plan_moves(const std::vector<PlannedMove>& moves, const MachineLimits& limits) {
  std::vector<Block> blocks;
  std::vector<std::size_t> index;  // blocks[k] is moves[index[k]]
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (is_zero_length(moves[i])) continue;
    blocks.push_back(make_block(moves[i], limits));
    index.push_back(i);
  }
  set_initial_entries(blocks, limits);
  plan_passes(blocks);

  std::vector<MoveProfile> out(moves.size());
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    MoveProfile& p = out[index[k]];
    p.length = b.length;
    p.acceleration = b.acceleration;
    p.entry = b.entry;
    p.exit = k + 1 < blocks.size() ? blocks[k + 1].entry : b.safe;  // the last move ends at its safe speed
    if (b.nominal > 0) p.time = profile_time(b.length, b.acceleration, b.entry, b.nominal, p.exit, p.peak);
  }
  return out;
}

std::vector<double> estimate_move_times(const std::vector<PlannedMove>& moves, const MachineLimits& limits) {
  std::vector<double> times;
  times.reserve(moves.size());
  for (const MoveProfile& p : plan_moves(moves, limits)) times.push_back(p.time);
  return times;
}

}  // namespace mlslice
