#include "io/gcode_time_estimate.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <vector>

using namespace mlslice;

namespace {

// Relative tolerance for closed-form checks: the planner's arithmetic is the formula's up
// to double rounding, so anything looser would hide a wrong ramp or junction.
constexpr double kClosedForm = 1e-9;
constexpr double kPi = 3.14159265358979323846;

double total(const std::vector<double>& t) { return std::accumulate(t.begin(), t.end(), 0.0); }

PlannedMove move(double dx, double dy, double dz, double de, double feedrate) {
  PlannedMove m;
  m.dx = dx, m.dy = dy, m.dz = dz, m.de = de, m.feedrate = feedrate;
  return m;
}

MachineLimits without_jerk() {
  MachineLimits l;
  l.max_jerk_x = l.max_jerk_y = l.max_jerk_z = l.max_jerk_e = 0;
  return l;
}

// Time of a trapezoid over L from speed j up to v and back down to j with acceleration a.
double ramped_time(double length, double v, double j, double a) { return length / v + (v - j) * (v - j) / (a * v); }

}  // namespace

TEST_CASE("A long move from rest to rest is a trapezoid, L over v plus v over a", "[gcode-time]") {
  // Travel along X: the travel acceleration 1250 is cut to the X limit, 1000 mm/s².
  const std::vector<PlannedMove> moves{move(100, 0, 0, 0, 50)};
  const auto plan = plan_moves(moves, without_jerk());
  CHECK(plan[0].acceleration == 1000);
  CHECK(plan[0].entry == 0);
  CHECK(plan[0].exit == 0);
  CHECK(plan[0].peak == 50);
  CHECK(estimate_move_times(moves, without_jerk())[0] == Approx(100.0 / 50 + 50.0 / 1000).epsilon(kClosedForm));
  // With the MK3S jerk the move starts and ends at its jerk-safe speed, 8 mm/s.
  CHECK(estimate_move_times(moves, MachineLimits{})[0] == Approx(ramped_time(100, 50, 8, 1000)).epsilon(kClosedForm));
}

TEST_CASE("A short move that never reaches its feed rate is a triangle, 2 sqrt(L over a)", "[gcode-time]") {
  const std::vector<PlannedMove> moves{move(1, 0, 0, 0, 100)};
  const auto plan = plan_moves(moves, without_jerk());
  CHECK(plan[0].peak == Approx(std::sqrt(1000.0)).epsilon(kClosedForm));
  CHECK(plan[0].time == Approx(2 * std::sqrt(1.0 / 1000)).epsilon(kClosedForm));
}

TEST_CASE("A Z move asked for 100 mm/s runs at max_feedrate_z and the Z acceleration", "[gcode-time]") {
  const std::vector<PlannedMove> moves{move(0, 0, 2, 0, 100)};
  const MachineLimits mk3s;
  const auto plan = plan_moves(moves, mk3s);
  CHECK(plan[0].peak == Approx(12).epsilon(kClosedForm));
  CHECK(plan[0].acceleration == 200);
  CHECK(plan[0].entry == Approx(0.4).epsilon(kClosedForm));  // max_jerk_z
  CHECK(plan[0].time == Approx(ramped_time(2, 12, 0.4, 200)).epsilon(kClosedForm));
}

TEST_CASE("Collinear moves do not stop between them, a corner slows to the jerk speed", "[gcode-time]") {
  const MachineLimits mk3s;
  const double a = 1000, v = 50, jerk = 8;  // X / Y acceleration cap, feed rate, max_jerk_x and _y
  const auto straight = plan_moves({move(20, 0, 0, 0, v), move(20, 0, 0, 0, v)}, mk3s);
  CHECK(straight[0].exit == Approx(v).epsilon(kClosedForm));  // no axis changes its speed
  const double straight_time = straight[0].time + straight[1].time;
  CHECK(straight_time == Approx(ramped_time(40, v, jerk, a)).epsilon(kClosedForm));

  const double stopped_time = 2 * estimate_move_times({move(20, 0, 0, 0, v)}, mk3s)[0];
  CHECK(straight_time < stopped_time);

  // 90°: X goes from 50 to 0 (a reversal counts the larger speed, 50 > 8, factor 8 / 50),
  // Y then from 0 to 8: the junction is 8 mm/s, the same as a stop.
  const auto corner = plan_moves({move(20, 0, 0, 0, v), move(0, 20, 0, 0, v)}, mk3s);
  CHECK(corner[0].exit == Approx(jerk).epsilon(kClosedForm));
  CHECK(corner[0].time + corner[1].time == Approx(stopped_time).epsilon(kClosedForm));

  // 10°: X coasts from 50 to 50 cos 10° (0.76 < 8), Y jumps to 50 sin 10° = 8.68 > 8, so the
  // junction is 50 · 8 / 8.68 = 8 / sin 10° = 46.07 mm/s.
  const double t = 10 * kPi / 180;
  const auto shallow = plan_moves({move(20, 0, 0, 0, v), move(20 * std::cos(t), 20 * std::sin(t), 0, 0, v)}, mk3s);
  CHECK(shallow[0].exit == Approx(jerk / std::sin(t)).epsilon(kClosedForm));
  CHECK(shallow[1].entry == shallow[0].exit);
}

TEST_CASE("A retraction uses the retract acceleration and the E feed rate limit", "[gcode-time]") {
  MachineLimits l;
  l.max_acceleration_retracting = 2500;  // distinct from extruding and travel (1250), under E's 5000
  const std::vector<PlannedMove> moves{move(0, 0, 0, -20, 200)};
  const auto plan = plan_moves(moves, l);
  CHECK(plan[0].length == 20);
  CHECK(plan[0].acceleration == 2500);
  CHECK(plan[0].peak == Approx(120).epsilon(kClosedForm));   // max_feedrate_e
  CHECK(plan[0].entry == Approx(4.5).epsilon(kClosedForm));  // max_jerk_e
  CHECK(plan[0].time == Approx(ramped_time(20, 120, 4.5, 2500)).epsilon(kClosedForm));
  // The unretraction is timed the same way, a retraction while moving as a travel.
  CHECK(estimate_move_times({move(0, 0, 0, 20, 200)}, l)[0] == Approx(plan[0].time).epsilon(kClosedForm));
  CHECK(plan_moves({move(10, 0, 0, -1, 50)}, l)[0].acceleration == 1000);
}

TEST_CASE("A 20 mm square at 50 mm/s with the MK3S limits takes 1.74112 s", "[gcode-time]") {
  // By hand: acceleration 1250 cut to 1000 by X / Y; every side starts and ends at 8 mm/s
  // (the first and last at the jerk-safe speed, the corners as above). A side: ramps
  // 8 -> 50 -> 8 take 2 · 0.042 s over 2 · 1.218 mm, cruise 17.564 mm / 50 = 0.35128 s,
  // so 0.43528 s, and the loop 4 · 0.43528 = 1.74112 s. E (0.0339 mm/mm, 1.7 mm/s) is far
  // under its jerk and changes nothing.
  const double e = 20 * 0.033849;
  const std::vector<PlannedMove> square{move(20, 0, 0, e, 50), move(0, 20, 0, e, 50), move(-20, 0, 0, e, 50),
                                        move(0, -20, 0, e, 50)};
  const auto times = estimate_move_times(square, MachineLimits{});
  REQUIRE(times.size() == 4);
  for (double t : times) CHECK(t == Approx(0.43528).epsilon(kClosedForm));
  CHECK(total(times) == Approx(1.74112).epsilon(kClosedForm));
}

TEST_CASE("Zero-length moves cost nothing and do not break a junction", "[gcode-time]") {
  const MachineLimits mk3s;
  CHECK(estimate_move_times({PlannedMove{}}, mk3s) == std::vector<double>{0});
  CHECK(estimate_move_times({}, mk3s).empty());
  const auto with_gap = estimate_move_times({move(20, 0, 0, 0, 50), move(0, 0, 0, 0, 50), move(20, 0, 0, 0, 50)}, mk3s);
  REQUIRE(with_gap.size() == 3);
  CHECK(with_gap[1] == 0);
  CHECK(total(with_gap) == Approx(ramped_time(40, 50, 8, 1000)).epsilon(kClosedForm));
  // A move without a feed rate takes 0 s too, as in PrusaSlicer.
  CHECK(estimate_move_times({move(10, 0, 0, 0, 0)}, mk3s)[0] == 0);
}

TEST_CASE("M204's accelerations: the print one times extrusions, the travel one travels, retractions neither",
          "[gcode-time]") {
  MachineLimits l;  // extruding, retracting, travel 1250; X, Y 1000
  PlannedMove extrude = move(10, 0, 0, 0.5, 50), travel = move(10, 0, 0, 0, 50), retract = move(0, 0, 0, -1, 35);
  for (PlannedMove* m : {&extrude, &travel, &retract}) m->acceleration = 500, m->travel_acceleration = 700;
  CHECK(plan_moves({extrude}, l)[0].acceleration == 500);
  CHECK(plan_moves({travel}, l)[0].acceleration == 700);
  CHECK(plan_moves({retract}, l)[0].acceleration == 1250);
  // Above the kind's limit: capped at it (then at the axis limit), as PrusaSlicer caps M204.
  extrude.acceleration = 5000;
  CHECK(plan_moves({extrude}, l)[0].acceleration == 1000);
  // A lower acceleration takes longer.
  extrude.acceleration = 300;
  const double slow = estimate_move_times({extrude}, l)[0];
  extrude.acceleration = 0;  // the limit
  CHECK(slow > estimate_move_times({extrude}, l)[0]);
}
