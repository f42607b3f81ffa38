#pragma once
// The paper's Table I phase 0 with exactly representable geometry, shared by Algorithm A's tests:
// SL 12.5 m/s, counter 125 m before the actuator (10 s at SL), actuator 75 m before the stop line
// (T_a-i 6 s, so T_th = 33 s and the first window is [33, 36]); two approaches.
#include "predictor/algorithm_a.h"

namespace sasim::predictor::table1 {

inline constexpr double kSl = 12.5;
inline constexpr double kGreenStart = 100.0;
inline constexpr double kTravelAtSl = 10.0;

inline ActuatedPhase table1_phase() {
  ActuatedPhase spec;
  spec.gap = sim::TimeGapParams{39.0, 48.0, 3.0, sim::GreenEndRule::last_vehicle_clears};
  spec.cycle_s = 90.0;
  spec.approaches = {{0, 125.0, 75.0, kSl}, {1, 125.0, 75.0, kSl}};
  return spec;
}

}  // namespace sasim::predictor::table1
