#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sim/io/results.h"
#include "sim/io/scenario_file.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

namespace fs = std::filesystem;

Scenario simple_network() {
  return io::load_scenario_file(std::string(SASIM_SOURCE_DIR) + "/networks/simple-intersection.toml");
}

/// A fresh directory under the system temp dir, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("sasim-" + std::string(info->name()) + "-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// The `sasim run` path: simulate, finish, write every output (fcd and tripinfo included)
/// through an AtomicFileSet into `out`.
void run_to(const Scenario& sc, const RunOptions& ro, const fs::path& out) {
  Simulation sim(sc, ro);
  sim.run();
  sim.finish();
  io::AtomicFileSet files(out);
  io::add_run_outputs(files, sc, sim, {true, true});
  files.commit();
}

RunOptions cli_options(const Scenario& sc, double duration_s) {
  RunOptions ro;
  ro.seed = sc.run.seed;
  ro.record_trajectories = true;
  ro.duration_s = duration_s;
  return ro;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Every regular file of a directory by name, with its bytes.
std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = slurp(e.path());
  return out;
}

TEST(Determinism, SameSeedGivesByteIdenticalFiles) {
  const Scenario sc = simple_network();
  TempDir a("a"), b("b");
  for (RngMode rng : {RngMode::keyed, RngMode::sumo}) {
    RunOptions ro = cli_options(sc, 1800);
    ro.rng = rng;
    const std::string sub = rng == RngMode::keyed ? "keyed" : "sumo";
    run_to(sc, ro, a.path() / sub);
    run_to(sc, ro, b.path() / sub);
    const auto fa = files_in(a.path() / sub), fb = files_in(b.path() / sub);
    // The full set, and nothing left over from the temporary names.
    for (const char* name :
         {"trips.csv", "crossings.csv", "greens.csv", "detector_events.csv", "summary.json", "fcd.csv", "tripinfo.xml"})
      EXPECT_TRUE(fa.count(name)) << sub << ": " << name << " missing";
    EXPECT_EQ(fa.size(), 7u) << sub;
    ASSERT_EQ(fa.size(), fb.size()) << sub;
    for (const auto& [name, bytes] : fa) {
      ASSERT_TRUE(fb.count(name)) << sub << ": " << name;
      EXPECT_TRUE(bytes == fb.at(name)) << sub << ": " << name << " differs between two runs of the same seed";
    }
    // Not trivially equal: the run produced trips.
    EXPECT_GT(std::count(fa.at("trips.csv").begin(), fa.at("trips.csv").end(), '\n'), 100) << sub;
  }
}

TEST(Determinism, SameSeedIsIndependentOfWhatRanBefore) {
  // A run must not depend on process state left by an earlier one (static caches, RNGs).
  const Scenario sc = simple_network();
  TempDir a("a"), b("b"), other("other");
  run_to(sc, cli_options(sc, 900), a.path());
  RunOptions different = cli_options(sc, 900);
  different.seed = 99;
  different.rng = RngMode::sumo;
  run_to(sc, different, other.path());
  run_to(sc, cli_options(sc, 900), b.path());
  EXPECT_TRUE(files_in(a.path()) == files_in(b.path()));
}

TEST(Determinism, AnotherSeedGivesDifferentTrips) {
  const Scenario sc = simple_network();
  TempDir a("a"), b("b");
  RunOptions ro = cli_options(sc, 1800);
  run_to(sc, ro, a.path());
  ro.seed = sc.run.seed + 1;
  run_to(sc, ro, b.path());
  EXPECT_NE(slurp(a.path() / "trips.csv"), slurp(b.path() / "trips.csv"));
}

TEST(Determinism, AnotherSeedGivesDifferentTripsInSumoMode) {
  const Scenario sc = simple_network();
  TempDir a("a"), b("b");
  RunOptions ro = cli_options(sc, 1800);
  ro.rng = RngMode::sumo;
  run_to(sc, ro, a.path());
  ro.seed = sc.run.seed + 1;
  run_to(sc, ro, b.path());
  EXPECT_NE(slurp(a.path() / "trips.csv"), slurp(b.path() / "trips.csv"));
}

/// Every vehicle created in a run (finished or not), by id.
std::map<std::string, TripRecord> all_vehicles(const Simulation& sim) {
  std::map<std::string, TripRecord> out;
  for (const TripRecord& t : sim.trips()) out[t.id] = t;
  for (const TripRecord& t : sim.unfinished_trips()) out[t.id] = t;
  return out;
}

std::map<std::string, TripRecord> run_with_north_probability(double p, RngMode rng) {
  Scenario sc = simple_network();
  for (FlowSpec& f : sc.flows)
    if (f.id == "N") f.probability_per_s = p;
  RunOptions ro;
  ro.seed = 5;
  ro.rng = rng;
  ro.duration_s = 1800;
  Simulation sim(sc, ro);
  sim.run();
  return all_vehicles(sim);
}

bool from_flow(const std::string& id, const std::string& flow) { return id.rfind(flow + ".", 0) == 0; }

// Keyed mode gives common random numbers: the streams are keyed per vehicle, so more traffic on
// one approach leaves every other vehicle's speed factor (and route) as it was.
TEST(Determinism, KeyedStreamsAreCommonRandomNumbersAcrossFlows) {
  const auto base = run_with_north_probability(0.1, RngMode::keyed);
  const auto busy = run_with_north_probability(0.3, RngMode::keyed);
  std::size_t compared = 0, north_base = 0, north_busy = 0;
  for (const auto& [id, t] : base) {
    if (from_flow(id, "N")) {
      ++north_base;
      continue;
    }
    auto it = busy.find(id);
    ASSERT_NE(it, busy.end()) << id << " was not generated when only flow N changed";
    EXPECT_EQ(t.speed_factor, it->second.speed_factor) << id;
    EXPECT_EQ(t.route_length_m, it->second.route_length_m) << id;
    ++compared;
  }
  for (const auto& [id, t] : busy) {
    if (from_flow(id, "N"))
      ++north_busy;
    else
      EXPECT_TRUE(base.count(id)) << id << " appeared only in the busier run";
  }
  // The change took effect and the comparison covered the other three approaches.
  EXPECT_GT(north_busy, north_base + 100);
  EXPECT_GT(compared, 3u * 1800u / 10u / 2u);
}

// SUMO's discipline draws speed factors from one generator in creation order, so the extra
// north vehicles shift the other flows' draws: the opposite of common random numbers. This
// guards the keyed test above against passing for a reason unrelated to keying.
TEST(Determinism, SumoStreamsShiftWhenAnotherFlowChanges) {
  const auto base = run_with_north_probability(0.1, RngMode::sumo);
  const auto busy = run_with_north_probability(0.3, RngMode::sumo);
  std::size_t same = 0, differ = 0;
  for (const auto& [id, t] : base) {
    if (from_flow(id, "N")) continue;
    auto it = busy.find(id);
    if (it == busy.end()) continue;
    (t.speed_factor == it->second.speed_factor ? same : differ)++;
  }
  EXPECT_GT(differ, same);
}

}  // namespace
}  // namespace sasim::sim
