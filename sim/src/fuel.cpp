#include "sim/fuel.h"

namespace sasim::sim {

double coasting_decel_mps2(double speed_mps, double slope_deg, const BodyParams& body) {
  return Hbefa3Model(slope_deg, body).coasting_decel_mps2(speed_mps);
}

double hbefa3_pc_g_eu4_rate_mgps(Pollutant what, double v, double a, double slope_deg, const BodyParams& body) {
  return Hbefa3Model(slope_deg, body).rate_mgps(what, v, a);
}

}  // namespace sasim::sim
