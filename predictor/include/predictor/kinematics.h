#pragma once
// Full-speed travel times shared by the predictors (Burov, Arcak, Kurzhanskiy, Sec. II-D, step 1).
#include <cstdint>

#include "predictor/label.h"

namespace sasim::predictor {

/// What a vehicle already at or above the speed limit is assumed to do. (reading)
enum class OverspeedTravel : std::uint8_t {
  own_speed,    ///< keeps its measured speed: d / v (a vehicle above SL is at its own desired speed)
  speed_limit,  ///< is credited with the limit only: d / SL (never earlier than a law-abiding vehicle)
};

/// Time to cover `distance_m` from `speed_mps`, accelerating at `max_accel_mps2` up to the limit and
/// then cruising; when the distance ends before the limit is reached, the pure-acceleration time.
double travel_time_s(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2,
                     OverspeedTravel overspeed = OverspeedTravel::own_speed);

/// PASS iff a vehicle `distance_m` before the stop line at `now_s`, driving at full speed (as in
/// travel_time_s), reaches it no later than the green that started at `green_start_s` and lasts
/// `green_length_s` ends.
Label full_speed_label(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2,
                       double green_start_s, double green_length_s, double now_s,
                       OverspeedTravel overspeed = OverspeedTravel::own_speed);

}  // namespace sasim::predictor
