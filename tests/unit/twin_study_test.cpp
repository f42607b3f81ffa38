// Twin runs and studies on the native host: the predictor agrees with the controller when its
// estimates are exact, twins without equipped vehicles are identical, and a study's files do
// not depend on the number of worker threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "sim/io/scenario_file.h"
#include "study/study.h"
#include "study/twin.h"

namespace sasim::study {
namespace {

namespace fs = std::filesystem;

sim::Scenario simple(double demand) {
  sim::Scenario sc = sim::io::load_scenario_file(fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml");
  for (sim::FlowSpec& f : sc.flows) f.probability_per_s = demand;
  return sc;
}

// With no dawdling and every speed factor 1, a vehicle at the counter cruises at the limit, so
// Algorithm A's estimate of its actuator time is exact; since the predictor replays the very
// rule the controller applies, its green length must equal the controller's in every cycle.
class AlgorithmAExact : public ::testing::TestWithParam<double> {};

TEST_P(AlgorithmAExact, GreenEstimateEqualsControllerGreenEveryCycle) {
  sim::Scenario sc = simple(GetParam());
  for (sim::VehicleTypeSpec& t : sc.vehicle_types) {
    t.krauss.sigma = 0.0;
    t.speed_factor_dev = 0.0;
  }
  int cycles = 0, longer_than_min = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    TwinConfig cfg;
    cfg.seed = seed;
    const RunRecord off = run_once(sc, cfg, false, {});
    ASSERT_FALSE(off.predictions.empty());
    for (const sas::GreenOutcome& g : off.predictions) {
      ++cycles;
      longer_than_min += g.actual_s > 39.0;
      EXPECT_EQ(g.algorithm_a_s, g.actual_s) << "seed " << seed << " cycle " << g.cycle;
    }
  }
  EXPECT_GE(cycles, 5 * 39);
  EXPECT_GT(longer_than_min, 0) << "no extended green: the agreement was not exercised";
}

INSTANTIATE_TEST_SUITE_P(LowAndMediumDemand, AlgorithmAExact, ::testing::Values(1.0 / 40, 0.1));

TEST(TwinRuns, ZeroPenetrationTwinsAreIdenticalVehicleForVehicle) {
  const sim::Scenario sc = simple(0.1);
  TwinConfig cfg;
  cfg.seed = 3;
  cfg.penetration = 0.0;
  const RunRecord advised = run_once(sc, cfg, true, {});
  const RunRecord plain = run_once(sc, cfg, false, {});
  ASSERT_EQ(advised.trips.size(), plain.trips.size());
  for (std::size_t i = 0; i < plain.trips.size(); ++i) {
    EXPECT_EQ(advised.trips[i].id, plain.trips[i].id);
    EXPECT_EQ(advised.trips[i].arrival_s, plain.trips[i].arrival_s);
    EXPECT_EQ(advised.trips[i].fuel_mg, plain.trips[i].fuel_mg);
  }
  const TwinMeasures m = compare(sc, advised, plain, served_signals(sc));
  ASSERT_EQ(m.signals.size(), 1u);
  EXPECT_EQ(m.signals[0].mismatches, 0);
  EXPECT_EQ(m.fuel_ordinary_sas_g, m.fuel_ordinary_off_g);
}

TEST(TwinRuns, AdvisedTwinSavesFuelAndNeverRunsARed) {
  const sim::Scenario sc = simple(0.1);
  TwinConfig cfg;
  cfg.seed = 5;
  cfg.penetration = 1.0;
  const RunRecord off = run_once(sc, cfg, false, {});
  const RunRecord on = run_once(sc, cfg, true, {});
  for (const sim::TripRecord& t : on.trips)
    for (const sim::SignalCrossing& x : t.crossings) EXPECT_NE(x.state, 'r') << t.id;
  const TwinMeasures m = compare(sc, on, off, served_signals(sc));
  EXPECT_GT(m.equipped, 1000);
  EXPECT_LT(m.fuel_equipped_sas_g, m.fuel_equipped_off_g);
  EXPECT_GT(m.signals[0].labelled, 100);
  EXPECT_GT(m.signals[0].accuracy, 0.8);
  // Advice is recomputed on events, not every second: far fewer plans than advised steps.
  EXPECT_LT(m.replans, 10 * m.signals[0].labelled);
}

TEST(TwinRuns, DetailListsEveryEquippedCrossingBehindTheMismatchCount) {
  const sim::Scenario sc = simple(0.3);
  TwinConfig cfg;
  cfg.seed = 3, cfg.penetration = 0.5;
  const RunRecord on = run_once(sc, cfg, true, {});
  const TwinMeasures m = compare(sc, on, run_once(sc, cfg, false, {}), served_signals(sc), true);
  ASSERT_EQ(m.signals.size(), 1u);
  const SignalMeasures& s = m.signals[0];
  EXPECT_TRUE(compare(sc, on, on, served_signals(sc)).signals[0].crossings.empty()) << "only with detail";
  ASSERT_EQ(static_cast<std::int64_t>(s.crossings.size()), s.equipped_crossing);
  std::int64_t advised = 0, advised_later = 0, later = 0, earlier = 0, labelled = 0, pass = 0;
  for (const VehicleCrossing& v : s.crossings) {
    labelled += v.label >= 0;
    later += v.cycle[0] > v.cycle[1];
    earlier += v.cycle[0] < v.cycle[1];
    // The advised figure is over the vehicles the signal counted.
    advised += v.counted;
    advised_later += v.counted && v.cycle[0] > v.cycle[1];
    pass += v.label == 1;
    if (v.label >= 0) {
      EXPECT_TRUE(v.counted) << "a label is given at a counter";
    }
    if (v.cycle[0] > v.cycle[1]) {
      EXPECT_GT(v.time_s[0], v.time_s[1]) << "a later cycle is a later time";
    }
  }
  EXPECT_EQ(advised, s.advised_crossing);
  EXPECT_EQ(advised_later, s.advised_mismatches);
  EXPECT_LT(s.advised_crossing, s.equipped_crossing) << "the side street's vehicles are never advised";
  EXPECT_DOUBLE_EQ(s.advised_accuracy, 1.0 - static_cast<double>(advised_later) / static_cast<double>(advised));
  EXPECT_EQ(later, s.mismatches);
  EXPECT_EQ(earlier, s.earlier);
  EXPECT_EQ(labelled, s.labelled);
  EXPECT_GT(pass, 0);
  EXPECT_GT(s.mismatches, 0) << "at 0.3 veh/s some advised vehicles shift a cycle";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Study, FilesDoNotDependOnTheNumberOfThreads) {
  const fs::path tmp = fs::temp_directory_path() / ("sasim_study_jobs_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const fs::path file = tmp / "study.toml";
  {
    std::ofstream s(file);
    s << "[study]\nname = \"tiny\"\nnetwork = \""
      << (fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml").string()
      << "\"\nreplications = 3\nseed = 9\nduration_s = 900\n[grid]\ndemand_per_s = [0.1, 0.25]\npenetration = [0.0, "
         "0.5]\n"
         "predictor = [\"A\", \"B0.8\", \"oracle\"]\n";
  }
  StudySpec spec = load_study(file);
  spec.network = fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml";
  const StudyResult one = run_study(spec, 1, {});
  const StudyResult two = run_study(spec, 2, {});
  write_study(one, tmp / "jobs1", {});
  write_study(two, tmp / "jobs2", {});
  for (const char* f : {"cells.csv", "replications.csv", "green_errors.csv", "pog.csv", "summary.json", "report.md"}) {
    const std::string a = slurp(tmp / "jobs1" / f), b = slurp(tmp / "jobs2" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between --jobs 1 and --jobs 2";
  }
  fs::remove_all(tmp);
}

TEST(Study, RejectsAStudyWithAnUnknownPredictor) {
  const fs::path tmp = fs::temp_directory_path() / ("sasim_study_bad_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const fs::path file = tmp / "bad.toml";
  {
    std::ofstream s(file);
    s << "[study]\nnetwork = \"" << (fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml").string()
      << "\"\n[grid]\npredictor = [\"A\", \"C\"]\n";
  }
  try {
    load_study(file);
    ADD_FAILURE() << "accepted predictor C";
  } catch (const sim::io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:4: grid.predictor: must be A, Aq, Ac, Aqc, B<eta> or oracle"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(tmp);
}

TEST(Study, SasGreensNamesWhichGreensTheAdvisoryOffers) {
  const fs::path tmp = fs::temp_directory_path() / ("sasim_study_greens_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string net = (fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml").string();
  auto load = [&](const std::string& value) {
    std::ofstream(tmp / "s.toml") << "[study]\nnetwork = \"" << net << "\"\n[sas]\ngreens = \"" << value << "\"\n";
    return load_study(tmp / "s.toml");
  };
  EXPECT_TRUE(load("approach").advisory.approach_greens);
  EXPECT_FALSE(load("actuated").advisory.approach_greens);
  try {
    load("all");
    ADD_FAILURE() << "accepted greens = all";
  } catch (const sim::io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:4: sas.greens: must be approach or actuated"), std::string::npos)
        << e.what();
  }
  fs::remove_all(tmp);
}

// Every study the project ships loads, names a network that loads, and numbers only signals
// that the study serves, so a typo in a study file fails here rather than after a long run.
TEST(Study, EveryShippedStudyLoadsAndNumbersServedSignals) {
  std::size_t studies = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(SASIM_SOURCE_DIR) / "networks/studies")) {
    if (e.path().extension() != ".toml") continue;
    ++studies;
    SCOPED_TRACE(e.path().filename().string());
    const StudySpec spec = load_study(e.path());
    EXPECT_FALSE(spec.predictors.empty());
    const std::vector<std::string> served = served_signals(sim::io::load_scenario_file(spec.network));
    EXPECT_FALSE(served.empty());
    for (const std::string& id : spec.paper.intersections)
      EXPECT_NE(std::find(served.begin(), served.end(), id), served.end()) << id << " is not a served signal";
  }
  EXPECT_GE(studies, 4u);
}

}  // namespace
}  // namespace sasim::study
