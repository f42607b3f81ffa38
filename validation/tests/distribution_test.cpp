// The reduced distribution check CI runs: 5 seeds per side at the three demands on the simple
// network with the SUMO-style actuated program; tolerances as stated or 3 standard errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "sim/io/sumo_export.h"
#include "validation/distribution.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

TEST(Distribution, FiveSeedsPerSideAgreeWithSumo) {
  if (!sim::io::program_on_path("sumo") || !sim::io::program_on_path("netconvert"))
    GTEST_SKIP() << "sumo or netconvert is not on PATH: distribution check skipped";
  DistributionOptions o;
  o.scenario = fs::path(SASIM_VALIDATION_DIR) / "scenarios" / "simple-intersection-sumo-actuated.toml";
  o.seeds = 5;
  o.noise_sigmas = 3.0;
  o.compare_other_merge = false;
  o.jobs = 2;
  o.work_dir = fs::temp_directory_path() / ("sasim-distribution-" + std::to_string(::getpid()));
  const std::vector<DemandResult> r = run_distribution_check(o);
  std::error_code ec;
  fs::remove_all(o.work_dir, ec);
  ASSERT_EQ(r.size(), 3u);
  for (const DemandResult& d : r) {
    ASSERT_EQ(d.sumo.size(), 5u);
    ASSERT_EQ(d.sasim.size(), 5u);
    for (const MetricCheck& c : d.checks)
      EXPECT_TRUE(c.pass) << d.demand.name << " " << c.metric << ": sasim " << c.sasim.mean << ", SUMO " << c.sumo.mean
                          << ", difference " << c.difference << ", tolerance " << c.tolerance;
    // The coordinated program holds the 90 s cycle on both sides: 40 greens an hour.
    for (const RunMetrics& m : d.sumo) EXPECT_EQ(m.greens, 40) << d.demand.name;
    for (const RunMetrics& m : d.sasim) EXPECT_EQ(m.greens, 40) << d.demand.name;
  }
  // Saturation: the E-W green maxes out almost every cycle at high demand, never at low.
  EXPECT_GT(r[2].checks[4].sumo.mean, 80.0);
  EXPECT_GT(r[2].checks[4].sasim.mean, 80.0);
  EXPECT_EQ(r[0].checks[4].sumo.mean, 0.0);
}

TEST(Statistics, WelchTestAndIncompleteBeta) {
  // I_x(a, 1) = x^a and I_0.5(a, a) = 0.5.
  EXPECT_NEAR(incomplete_beta(0.3, 2.0, 1.0), 0.09, 1e-12);
  EXPECT_NEAR(incomplete_beta(0.5, 3.5, 3.5), 0.5, 1e-12);
  // Two-sided p of t = 2.0 with 10 degrees of freedom is 0.0734 (t tables).
  EXPECT_NEAR(incomplete_beta(10.0 / (10.0 + 4.0), 5.0, 0.5), 0.07339, 1e-4);
  EXPECT_DOUBLE_EQ(welch_p_value({1, 1, 1}, {1, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(welch_p_value({1, 1, 1}, {2, 2, 2}), 0.0);
  EXPECT_LT(welch_p_value({1, 2, 3, 4, 5}, {11, 12, 13, 14, 15}), 1e-4);
  EXPECT_GT(welch_p_value({1, 2, 3, 4, 5}, {1.5, 2.5, 3.5, 4.5, 5.5}), 0.5);
}

TEST(Statistics, NoiseAllowanceWidensOnlyWhenSeedsAreFew) {
  std::vector<RunMetrics> a(5), b(5);
  for (int i = 0; i < 5; ++i) {
    a[static_cast<std::size_t>(i)].mean_travel_time_s = 100.0 + i;
    b[static_cast<std::size_t>(i)].mean_travel_time_s = 104.5 + i;  // 4.3 % lower on the sasim side
  }
  const std::vector<MetricSpec> metrics{default_metrics().front()};
  EXPECT_FALSE(compare_runs(a, b, metrics).front().pass);
  const MetricCheck wide = compare_runs(a, b, metrics, 10.0).front();
  EXPECT_TRUE(wide.noise_limited);
  EXPECT_TRUE(wide.pass);
}

}  // namespace
}  // namespace sasim::validation
