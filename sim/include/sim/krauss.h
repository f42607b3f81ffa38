#pragma once
// Krauss car following with SUMO 1.15's semi-implicit Euler update at a fixed step
// (MSCFModel / MSCFModel_Krauss). Every function is pure so tests can check it against SUMO's
// own numbers, and every expression keeps SUMO's operation order so results match bit for bit.

namespace sasim::sim {

/// Car-following parameters of one vehicle (SUMO's defaults for a passenger car).
struct KraussParams {
  double max_accel_mps2 = 2.6;        ///< maximum acceleration (SUMO vType accel)
  double decel_mps2 = 4.5;            ///< comfortable (maximum planned) deceleration
  double emergency_decel_mps2 = 9.0;  ///< the hardest braking physically possible
  double apparent_decel_mps2 = 4.5;   ///< deceleration followers assume this vehicle can do
  double sigma = 0.5;                 ///< driver imperfection (dawdling), in [0, 1]
  double tau_s = 1.0;                 ///< desired time headway
  double max_speed_mps = 55.56;       ///< vehicle's top speed
};

/// SUMO's slack subtracted from gaps (NUMERICAL_EPS).
inline constexpr double kNumericalEps = 0.001;
/// SUMO's POSITION_EPS.
inline constexpr double kPositionEps_m = 0.1;
/// Speed under which a vehicle counts as waiting (SUMO_const_haltingSpeed).
inline constexpr double kHaltingSpeed_mps = 0.1;
/// Factor on the emergency deceleration estimate (EMERGENCY_DECEL_AMPLIFIER).
inline constexpr double kEmergencyDecelAmplifier = 1.2;

/// Distance needed to stop from `speed_mps` braking `decel_mps2` per step, plus `headway_s` of travel.
double brake_gap_m(double speed_mps, double decel_mps2, double headway_s, double dt_s);

/// Largest speed that still allows stopping within `gap_m` (MSCFModel::maximumSafeStopSpeedEuler).
double max_safe_stop_speed_mps(double gap_m, double decel_mps2, double headway_s, double dt_s);

/// Braking rate needed to avoid a collision given the gap (MSCFModel::calculateEmergencyDeceleration).
double emergency_decel_needed_mps2(const KraussParams& p, double gap_m, double ego_speed_mps, double pred_speed_mps,
                                   double pred_decel_mps2, double dt_s);

/// Safe speed behind a leader (MSCFModel::maximumSafeFollowSpeed, with the emergency correction).
double max_safe_follow_speed_mps(const KraussParams& p, double gap_m, double ego_speed_mps, double pred_speed_mps,
                                 double pred_decel_mps2, double dt_s);

/// Highest speed reachable in one step (acceleration and top-speed bound).
inline double max_next_speed_mps(const KraussParams& p, double speed_mps, double dt_s) {
  const double v = speed_mps + p.max_accel_mps2 * dt_s;
  return v < p.max_speed_mps ? v : p.max_speed_mps;
}

/// Lowest speed reachable in one step at comfortable braking.
inline double min_next_speed_mps(const KraussParams& p, double speed_mps, double dt_s) {
  const double v = speed_mps - p.decel_mps2 * dt_s;
  return v > 0.0 ? v : 0.0;
}

/// Lowest speed reachable in one step at emergency braking.
inline double min_next_speed_emergency_mps(const KraussParams& p, double speed_mps, double dt_s) {
  const double v = speed_mps - p.emergency_decel_mps2 * dt_s;
  return v > 0.0 ? v : 0.0;
}

/// Krauss follow speed: the safe speed capped by what one step of acceleration allows.
double follow_speed_mps(const KraussParams& p, double speed_mps, double gap_m, double pred_speed_mps,
                        double pred_decel_mps2, double dt_s);

/// Krauss stop speed for a standing obstacle `gap_m` ahead, with one step as headway.
double stop_speed_mps(const KraussParams& p, double speed_mps, double gap_m, double dt_s);

/// Speed from which the vehicle can still slow to `target_speed_mps` within `dist_m` (MSCFModel::freeSpeed, Euler).
double free_speed_mps(double decel_mps2, double dist_m, double target_speed_mps, bool on_insertion, double dt_s);

/// Dawdling (MSCFModel_Krauss::dawdle2): reduces `speed_mps` by a random share of sigma.
/// `uniform01` is the step's draw in [0, 1).
double dawdle_mps(const KraussParams& p, double speed_mps, double uniform01, double dt_s);

/// Bounds finalize_speed applies around the dawdled speed.
struct SpeedBounds {
  double min_mps;  ///< slowest allowed next speed (emergency braking only if the safe speed demands it)
  double max_mps;  ///< fastest allowed next speed before dawdling
};

/// MSCFModel::finalizeSpeed without the dawdle draw: `safe_mps` is the safe speed from planning,
/// `lane_max_mps` the vehicle's limit on its lane (lane limit times speed factor, capped).
SpeedBounds speed_bounds(const KraussParams& p, double old_speed_mps, double safe_mps, double lane_max_mps,
                         double dt_s);

/// The next speed: bounds, then dawdling, then the lower bound again.
double finalize_speed_mps(const KraussParams& p, double old_speed_mps, double safe_mps, double lane_max_mps,
                          double uniform01, double dt_s);

}  // namespace sasim::sim
