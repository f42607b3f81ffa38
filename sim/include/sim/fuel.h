#pragma once
// HBEFA3 emission model for the class PC_G_EU4 (gasoline passenger car, Euro 4), exactly as
// SUMO 1.15 evaluates it (HelpersHBEFA3::compute): a cubic in speed plus acceleration terms,
// cut to zero while the car decelerates harder than it would when coasting.
//
// SUMO changed that cut-off in 1.14.0 (12.07.2022, "Coasting decelerations have been implemented
// for HBEFA models", SUMO issues #2110 and #4019; #7733 was closed as its duplicate). Up to
// 1.13.0, HelpersHBEFA3::compute returned zero for any negative acceleration, at any speed. Work
// done with an earlier SUMO counted a gentle glide as free; FuelCutoff::any_deceleration
// reproduces that accounting, the default the one of 1.15.

#include <array>
#include <cstdint>

namespace sasim::sim {

/// Which deceleration makes the HBEFA3 model report zero emissions.
enum class FuelCutoff : std::uint8_t {
  coasting = 0,          ///< SUMO >= 1.14: harder than the coasting deceleration, while faster than 0.5 m/s
  any_deceleration = 1,  ///< SUMO <= 1.13: any negative acceleration, at any speed
};
inline constexpr std::size_t kFuelCutoffs = 2;
const char* to_string(FuelCutoff c);

/// Vehicle body data the coasting cut-off depends on (SUMO's defaults for a passenger car).
struct BodyParams {
  double mass_kg = 1500.0;
  double width_m = 1.8;
  double height_m = 1.5;
};

/// Pollutants of the HBEFA3 model, in SUMO's coefficient-table order.
enum class Pollutant { co2, co, hc, fuel, nox, pmx };

/// Deceleration of a coasting car at `speed_mps` on a road of `slope_deg` (a negative number, or 0).
double coasting_decel_mps2(double speed_mps, double slope_deg = 0.0, const BodyParams& body = {});

/// Emission rate of `what` in mg/s for speed `speed_mps` and acceleration `accel_mps2`
/// (the acceleration over the step that ended at this speed).
double hbefa3_pc_g_eu4_rate_mgps(Pollutant what, double speed_mps, double accel_mps2, double slope_deg = 0.0,
                                 const BodyParams& body = {});

/// The same under the earlier cut-off (FuelCutoff::any_deceleration).
double hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant what, double speed_mps, double accel_mps2);

/// Fuel rate in mg/s under every cut-off rule at once, indexed by FuelCutoff (one polynomial
/// evaluation; entry `coasting` is bit-identical to fuel_rate_mgps).
std::array<double, kFuelCutoffs> fuel_rates_mgps(double speed_mps, double accel_mps2, double slope_deg = 0.0,
                                                 const BodyParams& body = {});

/// Fuel rate in mg/s (SUMO's default, non-volumetric unit).
inline double fuel_rate_mgps(double speed_mps, double accel_mps2, double slope_deg = 0.0, const BodyParams& body = {}) {
  return hbefa3_pc_g_eu4_rate_mgps(Pollutant::fuel, speed_mps, accel_mps2, slope_deg, body);
}

}  // namespace sasim::sim
