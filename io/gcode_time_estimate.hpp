#pragma once
// Printing-time estimate of a G-code move sequence with the model PrusaSlicer 2.5's
// GCodeProcessor uses (a Marlin-style planner), so that the footer's "estimated printing
// time" and the M73 progress match PrusaSlicer's for the same moves.
//
// Per move: the requested feed rate is raised to the minimum rate and cut so that no axis
// exceeds its maximum feed rate; the acceleration of the move's kind is cut to an axis
// maximum where that axis would exceed it; the speed profile is a trapezoid (or a
// triangle). Junction speeds come from Marlin's jerk rule: the largest common speed at
// which no axis changes its speed by more than its max_jerk, computed axis by axis as
// PrusaSlicer does. Then a forward and a backward pass, then the trapezoids.
//
// Departures from PrusaSlicer (deliberate, with their reasons):
// - The whole sequence is planned at once. PrusaSlicer queues blocks and plans 256 at a
//   time, keeping the newest 64 as look-ahead; the result differs only where a
//   deceleration would have to reach back more than 64 moves, which it never does at
//   printing speeds (100 mm/s stops within 5 mm at 1000 mm/s²).
// - Doubles instead of floats (differences of the order of 1e-7 relative).
// - A sequence of one move is timed; PrusaSlicer's planner skips a queue of one block
//   (it times it only with the next block, or never at the end of the file).
// - No flow override (M221) on the E speed; no tool-change load / unload time; no second
//   (stealth) machine: call again with the silent-mode limits for that.
// Kept on purpose although it is not Marlin's: PrusaSlicer runs the forward pass before the
// backward pass, so the backward pass may restore an entry speed the forward pass had cut
// (chains of short moves after a stop come out slightly fast). We reproduce it because the
// point is to agree with PrusaSlicer's numbers.
//
// Checked once by hand: PrusaSlicer 2.5's own MK3S G-code (a 20 mm cube, two cubes, a
// 5 mm cube), re-timed with this model, gives 28m 58s for its 28m 57s, 39m 58s for
// 39m 55s and 2m 31s for 2m 30s (within 0.2 %).
//
// "Starts and ends at rest" means what it means to Marlin and PrusaSlicer: the first move
// may start at its jerk-safe speed (the speed at which no axis exceeds its max_jerk, the
// instantaneous change Marlin allows from a standstill), and the last move ends at it. With
// all max_jerk = 0 the sequence starts and ends at exactly 0 mm/s.
//
// Calling it: one call per run of moves the printer plans without a stop. In PrusaSlicer
// the planner is flushed (the next move starts from its safe speed, no junction with the
// previous one) by M1, G92 without E, a tool change and a pause / colour change; split the
// sequence there. G4 (dwell), M109 / M190 (wait for temperature), G80 and M400 add NO time
// in PrusaSlicer (it has no handlers for them), so they are not moves here. G28 counts as a
// move to 0 on the named axes (all if none). M204 sets the accelerations in force, as
// PrusaSlicer reads it: S<a> (Marlin legacy, Klipper) the print and the travel one, P<a>
// the print one only, T<a> the travel one; pass them per move in PlannedMove::acceleration
// and travel_acceleration (a retraction keeps the retracting limit: mlslice writes no R).
#include <vector>

namespace mlslice {

// PrusaSlicer's machine limits (its key names: machine_max_acceleration_extruding ...),
// mm/s and mm/s². An axis max_feedrate of 0 means "no limit" as in PrusaSlicer.
struct MachineLimits {
  double max_acceleration_extruding = 1250, max_acceleration_retracting = 1250, max_acceleration_travel = 1250;
  double max_acceleration_x = 1000, max_acceleration_y = 1000, max_acceleration_z = 200, max_acceleration_e = 5000;
  double max_feedrate_x = 200, max_feedrate_y = 200, max_feedrate_z = 12, max_feedrate_e = 120;
  double max_jerk_x = 8, max_jerk_y = 8, max_jerk_z = 0.4, max_jerk_e = 4.5;
  double min_extruding_rate = 0, min_travel_rate = 0;
};  // defaults: the Original Prusa MK3S profile's normal mode (marlin legacy: travel = extruding)

struct PlannedMove {
  double dx = 0, dy = 0, dz = 0, de = 0;  // mm (de: filament; < 0 retracting)
  double feedrate = 0;                    // requested, mm/s (G1 F / 60)
  // The accelerations in force (M204), mm/s²; 0: the limit of the move's kind.
  // `acceleration` times an extruding move (or a wipe), `travel_acceleration` a travel; a
  // retraction or unretraction runs at the retracting limit. Capped at the kind's limit
  // either way, as PrusaSlicer caps M204's values.
  double acceleration = 0, travel_acceleration = 0;
  // Inside PrusaSlicer's ;WIPE_START ... ;WIPE_END: timed with the extruding acceleration
  // although de < 0 (PrusaSlicer does so).
  bool wipe = false;
};

// How one move was planned (all 0 for a zero-length move).
struct MoveProfile {
  double length = 0;        // mm: XYZ length, or |de| for an E-only move
  double acceleration = 0;  // mm/s², after the per-axis caps
  double entry = 0;         // mm/s at the start
  double peak = 0;          // mm/s: the cruise speed, or the top of a triangle
  double exit = 0;          // mm/s at the end (the next move's entry)
  double time = 0;          // s
};

// The planned profile of every move, moves[i] -> result[i].
std::vector<MoveProfile> plan_moves(const std::vector<PlannedMove>& moves, const MachineLimits& limits);

// Seconds each move takes: trapezoidal speed profiles under the axis limits, junction speeds
// from Marlin's jerk rule, forward and backward passes over the whole sequence (see the
// departures above). moves[i] of zero length (dx = dy = dz = de = 0) takes 0 s and does not
// break the junction between its neighbours (PrusaSlicer drops such lines). A move with
// feedrate <= 0 (after the minimum rates) takes 0 s, as in PrusaSlicer.
std::vector<double> estimate_move_times(const std::vector<PlannedMove>& moves, const MachineLimits& limits);

}  // namespace mlslice
