// The plan fuel quadrature skips first segments that HBEFA3 cuts to zero all along; the sum must
// stay exactly the term-by-term midpoint rule, bit for bit, whatever the plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sas/trajectory.h"
#include "sim/fuel.h"

namespace sasim::sas {
namespace {

/// The midpoint rule written out, every term evaluated (the definition the shortcut must keep).
double reference_fuel_mg(const Trajectory& t, double until_s, const SasParams& p) {
  double fuel_mg = 0.0;
  const double len1_s = std::max(0.0, std::min(t.t_switch_s, until_s) - t.t0_s);
  if (len1_s > 0.0) {
    const int n = std::max(1, static_cast<int>(std::ceil(len1_s / p.fuel_quadrature_step_s)));
    const double h_s = len1_s / n;
    for (int k = 0; k < n; ++k)
      fuel_mg += sim::fuel_rate_mgps(std::max(0.0, t.v0_mps + t.rate_mps2 * (k + 0.5) * h_s), t.rate_mps2) * h_s;
  }
  const double len2_s = std::max(0.0, until_s - std::max(t.t_switch_s, t.t0_s));
  if (len2_s > 0.0) fuel_mg += sim::fuel_rate_mgps(t.v_cruise_mps, 0.0) * len2_s;
  return fuel_mg;
}

TEST(PlanFuel, EqualsTheTermByTermMidpointRule) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(0.0, 20.0), rate(-4.5, 3.0), len(0.0, 40.0), u(0.0, 1.0);
  const SasParams p;
  int skipped = 0;
  for (int i = 0; i < 20000; ++i) {
    Trajectory t;
    t.t0_s = 100.0 * u(rng);
    t.v0_mps = speed(rng);
    // Rates near the coasting cut-off (about -0.1 to -0.35 m/s^2) are where the ends can differ.
    t.rate_mps2 = i % 2 ? rate(rng) : -0.05 - 0.4 * u(rng);
    const double len1_s = len(rng);
    t.t_switch_s = t.t0_s + len1_s;
    t.v_cruise_mps = std::max(0.0, t.v0_mps + t.rate_mps2 * len1_s);
    const double until_s = t.t_switch_s + len(rng) * (i % 3 == 0 ? 0.0 : 1.0);
    const double got = trajectory_fuel_mg(t, until_s, p), want = reference_fuel_mg(t, until_s, p);
    ASSERT_EQ(std::signbit(got), std::signbit(want)) << i;
    ASSERT_EQ(got, want) << "plan " << i << ": v0 " << t.v0_mps << ", rate " << t.rate_mps2 << ", " << len1_s << " s";
    const sim::Hbefa3Model model;
    skipped += model.cut_off(t.v0_mps, t.rate_mps2) && model.cut_off(t.v_cruise_mps, t.rate_mps2);
  }
  EXPECT_GT(skipped, 1000);  // the shortcut was exercised, not only the full loop
}

}  // namespace
}  // namespace sasim::sas
