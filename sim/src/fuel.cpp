#include "sim/fuel.h"

namespace sasim::sim {

const char* to_string(FuelCutoff c) {
  switch (c) {
    case FuelCutoff::coasting:
      return "coasting";
    case FuelCutoff::any_deceleration:
      return "any_deceleration";
  }
  return "?";
}

double coasting_decel_mps2(double speed_mps, double slope_deg, const BodyParams& body) {
  return Hbefa3Model(slope_deg, body).coasting_decel_mps2(speed_mps);
}

double hbefa3_pc_g_eu4_rate_mgps(Pollutant what, double v, double a, double slope_deg, const BodyParams& body) {
  return Hbefa3Model(slope_deg, body).rate_mgps(what, v, a);
}

double hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant what, double v, double a) {
  // SUMO <= 1.13 (HelpersHBEFA3::compute): `if (a < 0.) return 0.;` before the polynomial.
  if (a < 0.0) return 0.0;
  return Hbefa3Model::polynomial_mgps(what, v, a);
}

std::array<double, kFuelCutoffs> fuel_rates_mgps(double v, double a, double slope_deg, const BodyParams& body) {
  return Hbefa3Model(slope_deg, body).fuel_rates_mgps(v, a);
}

}  // namespace sasim::sim
