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

#include <numbers>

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

/// The model of one body on one slope, with what depends on them alone worked out once, for
/// loops that evaluate it many times (a step's vehicles, a plan's fuel quadrature). Every rate is
/// the functions' above to the last bit: the same operations on the same values, in SUMO's order
/// (PollutantsInterface::Helper::getCoastingDecel, HelpersHBEFA3::compute).
class Hbefa3Model {
 public:
  explicit Hbefa3Model(double slope_deg = 0.0, const BodyParams& body = {})
      : inertia_(kPiQuarter * body.width_m * body.height_m / body.mass_kg * -9.05337017 - 0.00017774),
        mass_term_(0.00001066 * body.mass_kg),
        inertia_term_(20.0 * inertia_),
        slope_term_(9.81 * slope_deg / 100.0),
        decel_at_min_(at(kSpeedDcelMin_mps)) {}

  double coasting_decel_mps2(double speed_mps) const {
    if (speed_mps >= kSpeedDcelMin_mps) return at(speed_mps);
    return speed_mps / kSpeedDcelMin_mps * decel_at_min_;
  }

  /// Whether HBEFA3 cuts every rate to zero: moving, and decelerating harder than coasting.
  bool cut_off(double v, double a) const { return v > kZeroSpeedAccuracy_mps && a < coasting_decel_mps2(v); }

  /// The polynomial, clamped at zero, before any cut-off.
  static double polynomial_mgps(Pollutant what, double v, double a) {
    const double* f = kCoeff[static_cast<int>(what)];
    double e = ((((f[0] + f[1] * a * v) + f[2] * a * a * v) + f[3] * v) + f[4] * v * v) + f[5] * v * v * v;
    e /= 3.6;
    return e < 0.0 ? 0.0 : e;  // std::max(e, 0.0), NaN and -0 included
  }

  double rate_mgps(Pollutant what, double v, double a) const {
    if (cut_off(v, a)) return 0.0;
    return polynomial_mgps(what, v, a);
  }

  /// Fuel in mg/s under every cut-off rule at once, indexed by FuelCutoff (one polynomial
  /// evaluation; entry `coasting` is fuel_mgps to the last bit).
  std::array<double, kFuelCutoffs> fuel_rates_mgps(double v, double a) const {
    const double e = polynomial_mgps(Pollutant::fuel, v, a);
    std::array<double, kFuelCutoffs> out{};
    out[static_cast<std::size_t>(FuelCutoff::coasting)] = cut_off(v, a) ? 0.0 : e;
    out[static_cast<std::size_t>(FuelCutoff::any_deceleration)] = a < 0.0 ? 0.0 : e;
    return out;
  }

  double fuel_mgps(double speed_mps, double accel_mps2) const {
    return rate_mgps(Pollutant::fuel, speed_mps, accel_mps2);
  }

 private:
  static constexpr double kPiQuarter = std::numbers::pi / 4.0;
  static constexpr double kZeroSpeedAccuracy_mps = 0.5;  // below this the car counts as standing
  static constexpr double kSpeedDcelMin_mps = 10.0 / 3.6;
  // f0..f5 of PC_G_EU4 for E = f0 + f1*a*v + f2*a*a*v + f3*v + f4*v*v + f5*v*v*v (units: per
  // hour, divided by 3.6 to mg/s), read from SUMO 1.15's HelpersHBEFA3 table.
  static constexpr double kCoeff[6][6] = {
      {9449, 938.4, 0, -467.1, 28.26, 0},          // CO2
      {593.2, 19.32, 0, -73.25, 2.086, 0},         // CO
      {2.923, 0.1113, 0, -0.3476, 0.01032, 0},     // HC
      {3014, 299.3, 0, -149, 9.014, 0},            // fuel
      {4.336, 0.4428, 0, -0.3204, 0.01371, 0},     // NOx
      {0.2375, 0.0245, 0, -0.03251, 0.001325, 0},  // PMx
  };

  double at(double v) const {
    const double d = inertia_ * v + mass_term_ - 0.38347107 - inertia_term_ - slope_term_;
    return d < 0.0 ? d : 0.0;  // std::min(0.0, d)
  }

  double inertia_, mass_term_, inertia_term_, slope_term_, decel_at_min_;
};

}  // namespace sasim::sim
