#pragma once
// Gap decision of a movement that yields, as SUMO 1.15 takes it at a link (MSLink::opened ->
// MSLink::blockedAtTime -> MSLink::blockedByFoe): every vehicle approaching a foe link registers
// the time window in which it expects to occupy that link (arrival at the stop line until its
// back has left the link), and the yielding vehicle goes only if its own window, lengthened by
// the link's look-ahead time, overlaps none of them. Pure functions, so tests can call them.
#include <algorithm>
#include <cmath>

#include "sim/krauss.h"

namespace sasim::sim {

/// MSLink::myLookaheadTime: the safety margin behind the own leave time (1 s).
inline constexpr double kLinkLookahead_s = 1.0;
/// MSLink::myFoeVisibilityDistance's default for a minor link (netconvert's 4.5 m): nearer than
/// this to the line a yielding vehicle sees all foes and need not slow down for them.
inline constexpr double kFoeVisibility_m = 4.5;

/// SUMO keeps times in integer milliseconds (TIME2STEPS rounds to the nearest).
inline double time_to_steps_s(double t_s) { return std::floor(t_s * 1000.0 + 0.5) / 1000.0; }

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
  double arrival_s = 0.0;  ///< expected arrival at the stop line
  double leave_s = 0.0;    ///< expected time its back has left the link
  bool will_pass = true;   ///< it requests the link this step (setRequest)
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
  w.will_pass = speed_mps > 0.0;
  return w;
}

/// Whether foe window `foe` blocks a vehicle that would occupy a crossing (not merging) link from
/// `arrival_s` to `leave_s` (MSLink::blockedByFoe without impatience, for foes bound to another
/// lane): a foe that has left before the own arrival does not; one that arrives later than the
/// own leave time plus the look-ahead does not; any other overlaps.
inline bool blocked_by_foe(const LinkWindow& foe, double arrival_s, double leave_s,
                           double lookahead_s = kLinkLookahead_s) {
  if (!foe.will_pass) return false;
  if (foe.leave_s < arrival_s) return false;
  return !(foe.arrival_s > leave_s + lookahead_s);
}

}  // namespace sasim::sim
