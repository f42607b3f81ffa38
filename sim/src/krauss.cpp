#include "sim/krauss.h"

#include <algorithm>
#include <cmath>

namespace sasim::sim {

double brake_gap_m(double speed_mps, double decel_mps2, double headway_s, double dt_s) {
  // Braking decel*dt per step covers dt*(n*v - s*n(n+1)/2) over n = int(v/s) whole steps.
  const double speed_reduction = decel_mps2 * dt_s;
  const int steps = static_cast<int>(speed_mps / speed_reduction);
  return dt_s * (steps * speed_mps - speed_reduction * steps * (steps + 1) / 2) + speed_mps * headway_s;
}

double max_safe_stop_speed_mps(double gap_m, double decel_mps2, double headway_s, double dt_s) {
  // Slack so that an exact stop does not overshoot the line by rounding.
  const double g = gap_m - kNumericalEps;
  if (g < 0.0) return 0.0;
  const double b = decel_mps2 * dt_s;
  const double t = headway_s;
  const double s = dt_s;
  // n whole braking steps cover h = n(n-1)/2 * b * s + n * b * t; solve h <= g for the largest n,
  // then spread the remainder (g - h) over the n steps plus the headway.
  const double n =
      std::floor(.5 - ((t + (std::sqrt(((s * s) + (4.0 * ((s * (2.0 * g / b - t)) + (t * t))))) * -0.5)) / s));
  const double h = 0.5 * n * (n - 1) * b * s + n * b * t;
  const double r = (g - h) / (n * s + t);
  return n * b + r;
}

double emergency_decel_needed_mps2(const KraussParams& p, double gap_m, double ego_speed_mps, double pred_speed_mps,
                                   double pred_decel_mps2, double dt_s) {
  // Case 1: stopping behind a leader that brakes at its own rate needs b1 <= predDecel.
  const double pred_brake_dist = 0.5 * pred_speed_mps * pred_speed_mps / pred_decel_mps2;
  const double b1 = 0.5 * ego_speed_mps * ego_speed_mps / (gap_m + pred_brake_dist);
  if (b1 <= pred_decel_mps2) return b1;
  // Case 2: the leader is assumed to brake as hard as we must.
  if (gap_m <= 0.0) return -(p.emergency_decel_mps2 * dt_s);
  return 0.5 * (ego_speed_mps * ego_speed_mps - pred_speed_mps * pred_speed_mps) / gap_m;
}

double max_safe_follow_speed_mps(const KraussParams& p, double gap_m, double ego_speed_mps, double pred_speed_mps,
                                 double pred_decel_mps2, double dt_s) {
  // The leader's stopping distance is taken at no less than our own deceleration, so the two
  // trajectories cannot cross before both stand.
  const double leader_brake = brake_gap_m(pred_speed_mps, std::max(p.decel_mps2, pred_decel_mps2), 0.0, dt_s);
  double x = max_safe_stop_speed_mps(gap_m + leader_brake, p.decel_mps2, p.tau_s, dt_s);
  if (p.decel_mps2 != p.emergency_decel_mps2) {
    const double orig_safe_decel = (ego_speed_mps - x) / dt_s;
    if (orig_safe_decel > p.decel_mps2 + kNumericalEps) {
      double safe_decel = kEmergencyDecelAmplifier *
                          emergency_decel_needed_mps2(p, gap_m, ego_speed_mps, pred_speed_mps, pred_decel_mps2, dt_s);
      safe_decel = std::max(safe_decel, p.decel_mps2);
      safe_decel = std::min(safe_decel, orig_safe_decel);
      x = ego_speed_mps - safe_decel * dt_s;
      x = std::max(x, 0.0);
    }
  }
  return x;
}

double follow_speed_mps(const KraussParams& p, double speed_mps, double gap_m, double pred_speed_mps,
                        double pred_decel_mps2, double dt_s) {
  const double vsafe = max_safe_follow_speed_mps(p, gap_m, speed_mps, pred_speed_mps, pred_decel_mps2, dt_s);
  return std::min(vsafe, max_next_speed_mps(p, speed_mps, dt_s));
}

double stop_speed_mps(const KraussParams& p, double speed_mps, double gap_m, double dt_s) {
  // SUMO uses the action step (= dt) as headway here, not tau, so stops are approached evenly.
  return std::min(max_safe_stop_speed_mps(gap_m, p.decel_mps2, dt_s, dt_s), max_next_speed_mps(p, speed_mps, dt_s));
}

double free_speed_mps(double decel_mps2, double dist_m, double target_speed_mps, bool on_insertion, double dt_s) {
  // Braking for y steps covers g = (y^2 + y)/2 * b + y * v, with the target speed v in the last step.
  const double v = target_speed_mps * dt_s;
  if (dist_m < v) return target_speed_mps;
  const double b = decel_mps2 * dt_s * dt_s;
  const double y = std::max(0.0, ((std::sqrt((b + 2.0 * v) * (b + 2.0 * v) + 8.0 * b * dist_m) - b) * 0.5 - v) / b);
  const double y_full = std::floor(y);
  const double exact_gap = (y_full * y_full + y_full) * 0.5 * b + y_full * v + (y > y_full ? v : 0.0);
  const double full_speed_gain = (y_full + (on_insertion ? 1. : 0.)) * (decel_mps2 * dt_s);
  return (std::max(0.0, dist_m - exact_gap) / (y_full + 1)) / dt_s + full_speed_gain + target_speed_mps;
}

double dawdle_mps(const KraussParams& p, double speed_mps, double uniform01, double dt_s) {
  // A starting vehicle loses at most a share of its own speed, so dawdling never keeps it standing.
  if (speed_mps < p.max_accel_mps2) {
    speed_mps -= (p.sigma * speed_mps * uniform01) * dt_s;
  } else {
    speed_mps -= (p.sigma * p.max_accel_mps2 * uniform01) * dt_s;
  }
  return std::max(0.0, speed_mps);
}

SpeedBounds speed_bounds(const KraussParams& p, double old_speed_mps, double safe_mps, double lane_max_mps,
                         double dt_s) {
  const double v_min_emergency = min_next_speed_emergency_mps(p, old_speed_mps, dt_s);
  // Braking beyond decel is allowed only as far as the safe speed demands it.
  const double v_min = std::min(min_next_speed_mps(p, old_speed_mps, dt_s), std::max(safe_mps, v_min_emergency));
  const double a_max = std::max(0.0, (lane_max_mps - old_speed_mps) / dt_s);
  double v_max = std::min({old_speed_mps + a_max * dt_s, max_next_speed_mps(p, old_speed_mps, dt_s), safe_mps});
  v_max = std::max(v_min, v_max);
  return {v_min, v_max};
}

double finalize_speed_mps(const KraussParams& p, double old_speed_mps, double safe_mps, double lane_max_mps,
                          double uniform01, double dt_s) {
  const SpeedBounds b = speed_bounds(p, old_speed_mps, safe_mps, lane_max_mps, dt_s);
  return std::max(b.min_mps, dawdle_mps(p, b.max_mps, uniform01, dt_s));
}

}  // namespace sasim::sim
