#include <gtest/gtest.h>

#include "sim/fuel.h"

namespace sasim::sim {
namespace {

TEST(Fuel, IdleRateMatchesSumo) {
  // SUMO 1.15 at v = a = 0: fuel 3014/3.6 and CO2 9449/3.6 mg/s.
  EXPECT_NEAR(fuel_rate_mgps(0.0, 0.0), 837.2222, 1e-4);
  EXPECT_NEAR(hbefa3_pc_g_eu4_rate_mgps(Pollutant::co2, 0.0, 0.0), 2624.7222, 1e-4);
}

TEST(Fuel, CoastingDecelCoefficient) {
  // I = (pi/4 * 1.8 * 1.5) / 1500 * -9.05337017 - 0.00017774 = -0.0129772 for the default body;
  // at 10 km/h and above a_coast(v) = I*v + 1.066e-5*m - 0.38347107 - 20*I.
  const double inertia = -0.0129772;
  const double v = 13.89;
  EXPECT_NEAR(coasting_decel_mps2(v), inertia * v + 1.066e-5 * 1500 - 0.38347107 - 20 * inertia,
              1e-5);  // I quoted to 7 digits
  // Below 10 km/h it scales linearly to zero.
  EXPECT_NEAR(coasting_decel_mps2(10.0 / 3.6 / 2), coasting_decel_mps2(10.0 / 3.6) / 2, 1e-12);
}

TEST(Fuel, HardBrakingEmitsNothingMildBrakingDoes) {
  const double v = 13.7;
  EXPECT_EQ(fuel_rate_mgps(v, -1.0), 0.0);
  EXPECT_GT(fuel_rate_mgps(v, -0.25), 0.0);
  // Standing still never cuts off even with a "deceleration" reading.
  EXPECT_GT(fuel_rate_mgps(0.4, -2.0), 0.0);
}

TEST(Fuel, CruiseRateFollowsPolynomial) {
  const double v = 13.89;
  EXPECT_DOUBLE_EQ(fuel_rate_mgps(v, 0.0), (3014 - 149 * v + 9.014 * v * v) / 3.6);
}

TEST(Fuel, EarlierRuleCutsEveryDeceleration) {
  // SUMO <= 1.13: zero for any negative acceleration, also where 1.15 still burns fuel (a glide
  // milder than coasting) and at walking pace; otherwise the same polynomial.
  const double v = 13.7;
  EXPECT_GT(fuel_rate_mgps(v, -0.15), 0.0);
  EXPECT_EQ(hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant::fuel, v, -0.15), 0.0);
  EXPECT_EQ(hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant::fuel, 0.4, -2.0), 0.0);
  EXPECT_EQ(hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant::fuel, v, 0.5), fuel_rate_mgps(v, 0.5));
}

TEST(Fuel, RatesOfBothRulesMatchTheSingleRuleFunctions) {
  for (double v : {0.0, 0.3, 2.0, 8.0, 13.89})
    for (double a : {-3.0, -0.5, -0.2, -0.05, 0.0, 0.7, 2.5}) {
      const auto r = fuel_rates_mgps(v, a);
      EXPECT_EQ(r[static_cast<std::size_t>(FuelCutoff::coasting)], fuel_rate_mgps(v, a)) << v << ' ' << a;
      EXPECT_EQ(r[static_cast<std::size_t>(FuelCutoff::any_deceleration)],
                hbefa3_pc_g_eu4_rate_before_1_14_mgps(Pollutant::fuel, v, a))
          << v << ' ' << a;
    }
}

}  // namespace
}  // namespace sasim::sim
