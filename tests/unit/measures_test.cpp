// The measures a study compares: where vehicles arrive (ATSPM arrival on green), fuel marks
// along the route under both HBEFA3 cut-off rules, and the SPaT broadcasts of the predictors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <unistd.h>

#include "simple_network.h"
#include "study/study.h"
#include "study/twin.h"

namespace sasim::study {
namespace {

using sasim::testing::simple_network;

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

TEST(Arrivals, FirstStopOrStopLine) {
  const sim::Scenario sc = simple_network(0.1);
  sim::RunOptions ro;
  ro.duration_s = 1800;
  sim::Simulation s(sc, ro);
  s.run();
  int stopped = 0, crossings = 0;
  for (const sim::TripRecord& t : s.trips()) {
    for (const sim::SignalCrossing& x : t.crossings) {
      ++crossings;
      ASSERT_TRUE(std::isfinite(x.arrival_s));
      EXPECT_LE(x.arrival_s, x.time_s);
      EXPECT_GE(x.arrival_s, t.depart_s);
      // A vehicle that never halted arrives where it crosses.
      if (t.waiting_count == 0) {
        EXPECT_EQ(x.arrival_s, x.time_s);
      }
      stopped += x.arrival_s < x.time_s;
    }
  }
  EXPECT_GT(crossings, 500);
  EXPECT_GT(stopped, 50) << "no vehicle queued: the first-stop rule was not exercised";
}

TEST(Arrivals, AdviceRaisesArrivalOnGreenNotTheProjection) {
  // At low demand advised vehicles time their arrival to the green; the projected undelayed
  // arrival at the counter cannot see that.
  const sim::Scenario sc = simple_network(1.0 / 40);
  TwinConfig cfg;
  cfg.seed = 5;
  cfg.penetration = 1.0;
  const TwinMeasures m = run_twin(sc, cfg);
  const SignalMeasures& s = m.signals.at(0);
  ASSERT_FALSE(s.pog.empty());
  ASSERT_FALSE(s.pog_off.empty());
  EXPECT_GT(mean(s.pog), mean(s.pog_off) + 20.0);
  EXPECT_NEAR(mean(s.pog_projected), mean(s.pog_projected_off), 3.0);
}

TEST(FuelMarks, SegmentsNestAndTheEarlierRuleNeverBurnsMore) {
  const sim::Scenario sc = simple_network(0.1);
  TwinConfig cfg;
  cfg.seed = 2;
  cfg.penetration = 0.6;
  const TwinMeasures m = run_twin(sc, cfg);
  for (const FuelBySegment* f : {&m.fuel_advised, &m.fuel_ordinary}) {
    ASSERT_GT(f->approach_vehicles, 0);
    for (std::size_t twin = 0; twin < 2; ++twin) {
      for (std::size_t rule = 0; rule < sim::kFuelCutoffs; ++rule) {
        EXPECT_GT(f->g[FuelBySegment::approach][rule][twin], 0.0);
        EXPECT_LT(f->g[FuelBySegment::approach][rule][twin], f->g[FuelBySegment::through_exit][rule][twin]);
        EXPECT_LT(f->g[FuelBySegment::through_exit][rule][twin], f->g[FuelBySegment::trip][rule][twin]);
      }
      const auto any = static_cast<std::size_t>(sim::FuelCutoff::any_deceleration);
      const auto coast = static_cast<std::size_t>(sim::FuelCutoff::coasting);
      for (std::size_t seg = 0; seg < 3; ++seg) EXPECT_LT(f->g[seg][any][twin], f->g[seg][coast][twin]);
    }
  }
  // The default rule is the one behind fuel_mg, bit for bit; the option switches it.
  sim::RunOptions ro;
  ro.duration_s = 600;
  for (sim::FuelCutoff rule : {sim::FuelCutoff::coasting, sim::FuelCutoff::any_deceleration}) {
    ro.fuel_cutoff = rule;
    sim::Simulation s(sc, ro);
    s.run();
    ASSERT_FALSE(s.trips().empty());
    for (const sim::TripRecord& t : s.trips()) {
      EXPECT_EQ(t.fuel_mg, t.fuel_by_rule_mg[static_cast<std::size_t>(rule)]);
      ASSERT_EQ(t.fuel_at_link_entry_mg.size(), 2u);  // approach link, exit link
      EXPECT_EQ(t.fuel_at_link_entry_mg[0][0], 0.0);
      ASSERT_EQ(t.crossings.size(), 1u);
      EXPECT_EQ(t.crossings[0].route_index, 1);
      EXPECT_LE(t.crossings[0].fuel_mg[0], t.fuel_at_link_entry_mg[1][0]);  // same step or earlier
    }
  }
}

TEST(Spat, BroadcastsAreOrderedAndJoinedToTheActualEnd) {
  const sim::Scenario sc = simple_network(0.1);
  TwinConfig cfg;
  cfg.seed = 4;
  cfg.penetration = 0.5;
  cfg.record_spat = true;
  cfg.prior_green_s = {39, 40, 42, 45, 48};
  cfg.duration_s = 1800;
  const RunRecord r = run_once(sc, cfg, true, {});
  ASSERT_GT(r.spat.size(), 500u);
  int settled = 0, joined = 0;
  for (const SpatRow& row : r.spat) {
    EXPECT_LE(row.end.min_end_s, row.end.likely_end_s);
    EXPECT_LE(row.end.likely_end_s, row.end.max_end_s);
    EXPECT_GE(row.end.min_end_s, row.time_s);
    EXPECT_GE(row.time_s, row.green_start_s);
    if (std::isfinite(row.actual_end_s)) {
      ++joined;
      EXPECT_GT(row.actual_end_s, row.time_s);
      // Until Algorithm A settles an end, its bounds are the controller's own minimum and maximum.
      if (row.predictor == 'A' && row.end.min_end_s < row.end.max_end_s) {
        EXPECT_LE(row.actual_end_s, row.end.max_end_s + 1e-9) << row.time_s;
        EXPECT_GE(row.actual_end_s, row.end.min_end_s - 1e-9) << row.time_s;
      }
    }
    if (row.predictor == 'A') settled += row.end.min_end_s == row.end.max_end_s;
    if (row.predictor == 'B' && std::isfinite(row.end.confidence)) {
      EXPECT_GE(row.end.confidence, 0.0);
      EXPECT_LE(row.end.confidence, 1.0);
    }
  }
  EXPECT_GT(joined, 400);
  EXPECT_GT(settled, 50) << "Algorithm A never settled a green's end";
}

TEST(Study, DetailReplicationMustBeOneOfTheReplications) {
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / ("sasim_detail_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const std::filesystem::path file = tmp / "bad.toml";
  {
    std::ofstream s(file);
    s << "[study]\nnetwork = \""
      << (std::filesystem::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml").string()
      << "\"\nreplications = 3\ndetail_replication = 3\n";
  }
  try {
    load_study(file);
    ADD_FAILURE() << "accepted detail_replication 3 of 3 replications";
  } catch (const sim::io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:4: study.detail_replication:"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace sasim::study
