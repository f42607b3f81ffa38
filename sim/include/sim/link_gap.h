#pragma once
// Gap decision of a movement that yields, as SUMO 1.15 takes it at a link (MSLink::opened ->
// MSLink::blockedAtTime -> MSLink::blockedByFoe): every vehicle approaching a foe link registers
// the time window in which it expects to occupy that link (arrival at the stop line until its
// back has left the link), and the yielding vehicle goes only if its own window, lengthened by
// the link's look-ahead time, overlaps none of them. A vehicle that has waited long grows
// impatient and counts on foes braking for it (MSVehicle::getImpatience). Pure functions, so
// tests can call them.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/krauss.h"

namespace sasim::sim {

/// MSLink::myLookaheadTime: the safety margin behind the own leave time (1 s).
inline constexpr double kLinkLookahead_s = 1.0;
/// MSLink::myFoeVisibilityDistance's default for a minor link (netconvert's 4.5 m): nearer than
/// this to the line a yielding vehicle sees all foes and need not slow down for them.
inline constexpr double kFoeVisibility_m = 4.5;

/// --time-to-impatience's default in SUMO 1.15 (MSGlobals::gTimeToImpatience).
inline constexpr double kTimeToImpatience_s = 180.0;

/// SUMO keeps times in integer milliseconds (TIME2STEPS rounds to the nearest).
inline double time_to_steps_s(double t_s) { return std::floor(t_s * 1000.0 + 0.5) / 1000.0; }

/// A time in SUMO's integer milliseconds (the sasim times here are already whole milliseconds).
inline std::int64_t to_ms(double t_s) { return std::llround(t_s * 1000.0); }

/// MSVehicle::getImpatience for a vType impatience of 0: the time the vehicle has been halting
/// without a break (getWaitingTime) over --time-to-impatience, at most 1; 0 when that is off.
inline double impatience(double waiting_s, double time_to_impatience_s = kTimeToImpatience_s) {
  if (time_to_impatience_s <= 0.0) return 0.0;
  return std::clamp(static_cast<double>(to_ms(waiting_s)) / static_cast<double>(to_ms(time_to_impatience_s)), 0.0,
                    1.0);
}

/// Least time to cover `dist_m` from `speed_mps`, arriving at `arrival_speed_mps`: accelerate
/// (or brake) to the arrival speed at once, then hold it (MSCFModel::getMinimalArrivalTime).
inline double minimal_arrival_time_s(double dist_m, double speed_mps, double arrival_speed_mps, double accel_mps2,
                                     double decel_mps2) {
  if (dist_m <= 0.0) return 0.0;
  arrival_speed_mps = std::max(0.0, arrival_speed_mps);
  const double accel = arrival_speed_mps >= speed_mps ? accel_mps2 : -decel_mps2;
  const double accel_time = accel == 0.0 ? 0.0 : (arrival_speed_mps - speed_mps) / accel;
  const double accel_way = accel_time * (arrival_speed_mps + speed_mps) * 0.5;
  if (dist_m >= accel_way) {
    const double non_accel_speed = std::max({speed_mps, arrival_speed_mps, kHaltingSpeed_mps});
    return time_to_steps_s(accel_time + (dist_m - accel_way) / non_accel_speed);
  }
  return time_to_steps_s(-(speed_mps - std::sqrt(speed_mps * speed_mps + 2.0 * accel * dist_m)) / accel);
}

/// Speed after `dist_m` accelerating at `accel_mps2` from `speed_mps`, at most `max_speed_mps`
/// (MSCFModel::estimateSpeedAfterDistance, as planMoveInternal's estimatedLeaveSpeed uses it).
inline double speed_after_distance_mps(double dist_m, double speed_mps, double accel_mps2, double max_speed_mps) {
  return std::min(max_speed_mps, std::sqrt(std::max(0.0, 2.0 * dist_m * accel_mps2 + speed_mps * speed_mps)));
}

/// When the back of a vehicle of `vehicle_length_m` has left a link of `link_length_m` (the via's
/// length; 0 without one), entering it at `arrival_s` (MSLink::getLeaveTime).
inline double link_leave_time_s(double arrival_s, double arrival_speed_mps, double leave_speed_mps,
                                double link_length_m, double vehicle_length_m) {
  return arrival_s + time_to_steps_s((link_length_m + vehicle_length_m) /
                                     std::max(0.5 * (arrival_speed_mps + leave_speed_mps), kNumericalEps));
}

/// What a vehicle approaching a link registers there (MSLink::ApproachingVehicleInformation).
struct LinkWindow {
  double arrival_s = 0.0;   ///< expected arrival at the stop line
  double leave_s = 0.0;     ///< expected time its back has left the link
  bool will_pass = true;    ///< it requests the link this step (setRequest)
  double dist_m = 0.0;      ///< its distance to the line (dist)
  double decel_mps2 = 4.5;  ///< its maximum deceleration, for an impatient vehicle's reckoning
  double leave_speed_mps = 0.0;  ///< the speed it expects to leave the link at
};

/// The window a vehicle registers at its next link, `dist_m` ahead, from planMoveInternal:
/// `speed_mps` is the speed planned so far this step (SUMO's v), `pass_speed_mps` the speed it
/// may pass the link with (vLinkPass), `leave_max_mps` the speed limit beyond the line (the via's,
/// for this driver). A vehicle without priority that is farther than kFoeVisibility_m from the
/// line and can still stop before it plans to arrive no faster than it could after braking to a
/// stop at the visibility point and accelerating again (the slowedDownForMinor branch).
inline LinkWindow approach_window(double dist_m, double speed_mps, double pass_speed_mps, double old_speed_mps,
                                  bool has_priority, double link_length_m, double leave_max_mps,
                                  double vehicle_length_m, const KraussParams& kp, double dt_s) {
  double arrival_speed = pass_speed_mps;
  if (!has_priority && dist_m > kFoeVisibility_m && brake_gap_m(old_speed_mps, kp.decel_mps2, 0.0, dt_s) < dist_m) {
    const double at_visibility = max_safe_stop_speed_mps(kFoeVisibility_m, kp.decel_mps2, 0.0, dt_s);
    arrival_speed = std::min(
        pass_speed_mps, speed_after_distance_mps(kFoeVisibility_m, at_visibility, kp.max_accel_mps2, kp.max_speed_mps));
  }
  LinkWindow w;
  w.arrival_s = minimal_arrival_time_s(dist_m, speed_mps, arrival_speed, kp.max_accel_mps2, kp.decel_mps2);
  const double leave_speed = speed_after_distance_mps(link_length_m, arrival_speed, kp.max_accel_mps2, leave_max_mps);
  w.leave_s = link_leave_time_s(w.arrival_s, arrival_speed, leave_speed, link_length_m, vehicle_length_m);
  w.leave_speed_mps = leave_speed;
  w.will_pass = speed_mps > 0.0;
  w.dist_m = dist_m;
  w.decel_mps2 = kp.decel_mps2;
  return w;
}

/// When foe `foe` would reach its link if it braked from the own arrival `arrival_s` on at
/// `impatience` times its maximum deceleration (MSLink::computeFoeArrivalTimeBraking): 30 s
/// after its planned arrival when it could stop short of the line, its planned arrival when both
/// arrive within the same step. Times count from the start of the step (SUMO's SIMSTEP − DELTA_T:
/// SIMSTEP is the step's end), in steps of `dt_s`.
inline double foe_arrival_braking_s(double arrival_s, const LinkWindow& foe, double impatience, double dt_s) {
  const std::int64_t step = to_ms(dt_s);
  const std::int64_t own = to_ms(arrival_s);
  const std::int64_t foe_arrival = to_ms(foe.arrival_s);
  if (own - own % step == foe_arrival - foe_arrival % step) return foe.arrival_s;
  // SUMO 1.15 leaves the own arrival where it is (the line moving it onto a step is commented
  // out in MSLink::computeFoeArrivalTimeBraking), so the way the foe has to stop in is counted
  // from SIMSTEP back to the own arrival: an arrival early in the step lengthens it.
  const double m = foe.decel_mps2 * impatience;
  const double dt = static_cast<double>(foe_arrival - own) / 1000.0;
  const double d = dt * m;
  const double a = dt * d / 2.0;
  // The foe's mean speed to the line, and the way it has left at the own arrival, counted
  // from SIMSTEP (a step in).
  const double v = foe.dist_m / (static_cast<double>(foe_arrival) / 1000.0);
  const double dist2 = foe.dist_m - v * (static_cast<double>(own - step) / 1000.0);
  if (0.5 * v * v / m <= dist2) return static_cast<double>(foe_arrival) / 1000.0 + 30.0;
  // The time x past its planned arrival at which the braking foe has covered the same distance.
  const double x = (std::sqrt(4.0 * (v - d) * (v - d) - 8.0 * m * a) * -0.5 - d + v) / m;
  // SUMO would cast a NaN (no real root) to a time; sasim keeps the planned arrival then.
  if (std::isnan(x)) return foe.arrival_s;
  return static_cast<double>(foe_arrival + to_ms(time_to_steps_s(x))) / 1000.0;
}

/// Whether foe window `foe` blocks a vehicle that would occupy a crossing (not merging) link from
/// `arrival_s` to `leave_s` (MSLink::blockedByFoe, for foes bound to another lane): a foe that has
/// left before the own arrival does not; one that arrives later than the own leave time plus the
/// look-ahead does not; any other overlaps. An impatient vehicle that arrives first takes the
/// foe's arrival part of the way (by its impatience) towards the one if the foe braked for it.
/// `step_start_s` is the simulation time the windows count from: SUMO mixes absolute times.
struct Impatience {
  double level = 0.0;         ///< impatience(): 0 patient … 1
  double step_start_s = 0.0;  ///< time at the start of the step
};
inline bool blocked_by_foe(const LinkWindow& foe, double arrival_s, double leave_s, Impatience imp = {},
                           double lookahead_s = kLinkLookahead_s, double dt_s = 1.0) {
  if (!foe.will_pass) return false;
  if (foe.leave_s < arrival_s) return false;
  double foe_arrival_s = foe.arrival_s;
  if (imp.level > 0.0 && arrival_s < foe.arrival_s) {
    const double braking_s = foe_arrival_braking_s(arrival_s, foe, imp.level, dt_s);
    // (SUMOTime) of the mix of absolute times truncates to whole milliseconds.
    const std::int64_t base = to_ms(imp.step_start_s);
    const std::int64_t mixed = static_cast<std::int64_t>(
        (1.0 - imp.level) * static_cast<double>(base + to_ms(foe.arrival_s)) +
        imp.level * static_cast<double>(base + to_ms(braking_s)));
    foe_arrival_s = static_cast<double>(mixed - base) / 1000.0;
  }
  return !(foe_arrival_s > leave_s + lookahead_s);
}

}  // namespace sasim::sim
