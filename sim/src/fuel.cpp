#include "sim/fuel.h"

#include <algorithm>
#include <numbers>

namespace sasim::sim {
namespace {

// f0..f5 of PC_G_EU4 for E = f0 + f1*a*v + f2*a*a*v + f3*v + f4*v*v + f5*v*v*v (units: per hour,
// divided by 3.6 to mg/s), read from SUMO 1.15's HelpersHBEFA3 table.
constexpr double kCoeff[6][6] = {
    {9449, 938.4, 0, -467.1, 28.26, 0},          // CO2
    {593.2, 19.32, 0, -73.25, 2.086, 0},         // CO
    {2.923, 0.1113, 0, -0.3476, 0.01032, 0},     // HC
    {3014, 299.3, 0, -149, 9.014, 0},            // fuel
    {4.336, 0.4428, 0, -0.3204, 0.01371, 0},     // NOx
    {0.2375, 0.0245, 0, -0.03251, 0.001325, 0},  // PMx
};

constexpr double kZeroSpeedAccuracy_mps = 0.5;  // below this the car counts as standing
constexpr double kSpeedDcelMin_mps = 10.0 / 3.6;

/// The polynomial, clamped at zero, before any cut-off.
double polynomial_mgps(Pollutant what, double v, double a) {
  const double* f = kCoeff[static_cast<int>(what)];
  // Same association order as SUMO so results match to the last bit.
  double e = ((((f[0] + f[1] * a * v) + f[2] * a * a * v) + f[3] * v) + f[4] * v * v) + f[5] * v * v * v;
  e /= 3.6;
  return std::max(e, 0.0);
}

}  // namespace

const char* to_string(FuelCutoff c) {
  switch (c) {
    case FuelCutoff::coasting: return "coasting";
    case FuelCutoff::any_deceleration: return "any_deceleration";
  }
  return "?";
}

double coasting_decel_mps2(double speed_mps, double slope_deg, const BodyParams& body) {
  // Rolling and air resistance of a car rolling out (PollutantsInterface::Helper::getCoastingDecel).
  const double inertia = (std::numbers::pi / 4.0 * body.width_m * body.height_m) / body.mass_kg * -9.05337017 - 0.00017774;
  auto at = [&](double v) {
    return std::min(0.0, inertia * v + 0.00001066 * body.mass_kg - 0.38347107 - 20.0 * inertia - 9.81 * slope_deg / 100.0);
  };
  if (speed_mps >= kSpeedDcelMin_mps) return at(speed_mps);
  return speed_mps / kSpeedDcelMin_mps * at(kSpeedDcelMin_mps);
}

double hbefa3_pc_g_eu4_rate_mgps(Pollutant what, double v, double a, double slope_deg, const BodyParams& body) {
  if (v > kZeroSpeedAccuracy_mps && a < coasting_decel_mps2(v, slope_deg, body)) return 0.0;
  return polynomial_mgps(what, v, a);
}

double hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant what, double v, double a) {
  // SUMO <= 1.13 (HelpersHBEFA3::compute): `if (a < 0.) return 0.;` before the polynomial.
  if (a < 0.0) return 0.0;
  return polynomial_mgps(what, v, a);
}

std::array<double, kFuelCutoffs> fuel_rates_mgps(double v, double a, double slope_deg, const BodyParams& body) {
  const double e = polynomial_mgps(Pollutant::fuel, v, a);
  std::array<double, kFuelCutoffs> out{};
  out[static_cast<std::size_t>(FuelCutoff::coasting)] =
      v > kZeroSpeedAccuracy_mps && a < coasting_decel_mps2(v, slope_deg, body) ? 0.0 : e;
  out[static_cast<std::size_t>(FuelCutoff::any_deceleration)] = a < 0.0 ? 0.0 : e;
  return out;
}

}  // namespace sasim::sim
