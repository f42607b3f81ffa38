// Bit-exact mode: every exact case (validation/exact.h) run by SUMO 1.15 and by sasim in
// --rng sumo / MergeModel::none mode agrees on trajectories, switches, loop crossings and fuel.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "sim/io/sumo_export.h"
#include "validation/exact.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

bool have_sumo() { return sim::io::program_on_path("sumo") && sim::io::program_on_path("netconvert"); }

}  // namespace

void PrintTo(const ExactCase& c, std::ostream* os) { *os << c.name(); }

namespace {

class ExactMode : public ::testing::TestWithParam<ExactCase> {};

TEST_P(ExactMode, SasimMatchesSumo) {
  if (!have_sumo()) GTEST_SKIP() << "sumo or netconvert is not on PATH: exact-mode check skipped";
  const ExactCase& c = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("sasim-exact-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                                   c.scenario_label + "-" + c.demand + "-" + std::to_string(c.seed));
  const ExactResult r = run_exact_case(c, dir);
  // SUMO's files stay for a look when the case fails.
  std::error_code ec;
  if (r.passed({}))
    fs::remove_all(dir, ec);
  else
    std::cerr << "SUMO files kept in " << dir << '\n';
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_GT(r.compared_rows, 500) << "too little traffic to compare";
  EXPECT_EQ(r.missing_rows, 0) << r.first_difference;
  EXPECT_EQ(r.sasim_rows, r.compared_rows) << r.first_difference;
  EXPECT_EQ(r.lane_mismatches, 0) << r.first_difference;
  EXPECT_LE(r.max_pos_err_m, 1e-6) << r.first_difference;
  EXPECT_LE(r.max_speed_err_mps, 1e-6) << r.first_difference;
  EXPECT_GT(r.sumo_trips, 0);
  EXPECT_EQ(r.trip_mismatches, 0) << r.first_difference;
  EXPECT_LE(r.max_fuel_rel, 1e-6) << r.first_difference;
  EXPECT_GT(r.sumo_switches, 3);
  EXPECT_EQ(r.switch_mismatches, 0) << r.first_difference;
  EXPECT_GT(r.sumo_crossings, 0);
  EXPECT_EQ(r.crossing_mismatches, 0) << r.first_difference;
  EXPECT_LE(r.max_crossing_err_s, 1e-6) << r.first_difference;
}

INSTANTIATE_TEST_SUITE_P(Cases, ExactMode,
                         ::testing::ValuesIn(exact_cases(fs::path(SASIM_VALIDATION_DIR) / "scenarios", true)),
                         [](const ::testing::TestParamInfo<ExactCase>& i) {
                           std::string n =
                               i.param.scenario_label + "_" + i.param.demand + "_seed" + std::to_string(i.param.seed);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace sasim::validation
