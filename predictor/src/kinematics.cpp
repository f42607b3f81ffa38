#include "predictor/kinematics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sasim::predictor {

double travel_time_s(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2,
                     OverspeedTravel overspeed) {
  if (!(speed_limit_mps > 0.0)) throw std::invalid_argument("travel_time_s: speed limit must be positive");
  if (!(max_accel_mps2 > 0.0)) throw std::invalid_argument("travel_time_s: acceleration must be positive");
  if (distance_m <= 0.0) return 0.0;
  const double v = std::max(speed_mps, 0.0);
  if (v >= speed_limit_mps) {
    // The paper's formula would add (SL - v)^2 / (2 a SL) here, i.e. a vehicle above the limit
    // would take longer than one at the limit; instead it cruises.
    return distance_m / (overspeed == OverspeedTravel::own_speed ? v : speed_limit_mps);
  }
  const double accel_distance_m = (speed_limit_mps * speed_limit_mps - v * v) / (2.0 * max_accel_mps2);
  if (distance_m < accel_distance_m) {
    // d = v t + a t^2 / 2, solved as 2d / (v + sqrt(v^2 + 2ad)) to avoid cancellation at small d.
    return 2.0 * distance_m / (v + std::sqrt(v * v + 2.0 * max_accel_mps2 * distance_m));
  }
  return (speed_limit_mps - v) / max_accel_mps2 + (distance_m - accel_distance_m) / speed_limit_mps;
}

Label full_speed_label(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2,
                       double green_start_s, double green_length_s, double now_s, OverspeedTravel overspeed) {
  const double arrival_s = now_s + travel_time_s(distance_m, speed_mps, speed_limit_mps, max_accel_mps2, overspeed);
  return arrival_s <= green_start_s + green_length_s ? Label::pass : Label::wait;
}

}  // namespace sasim::predictor
