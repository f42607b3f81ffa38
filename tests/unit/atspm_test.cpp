// The ATSPM controller log of a run holds what greens.csv and detector_events.csv hold: read
// back, it gives every terminated green (cycle, phase, start, end, termination) exactly and
// every detector event of the signals' loops to its 0.1 s resolution.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "sim/io/atspm.h"
#include "sim/io/scenario_file.h"
#include "sim/world.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

struct PhaseHook final : StepHook {
  PhaseLog log;
  void before_plan(Simulation& s) override { log.observe(s); }
};

/// A run of `network` with its phases logged step by step.
struct LoggedRun {
  Scenario sc;
  std::unique_ptr<Simulation> sim;
  PhaseHook hook;
  LoggedRun(const char* network, double duration_s)
      : sc(load_scenario_file(fs::path(SASIM_SOURCE_DIR) / "networks" / network)) {
    RunOptions ro;
    ro.duration_s = duration_s;
    sim = std::make_unique<Simulation>(sc, ro);
    sim->set_hook(&hook);
    sim->run();
    sim->finish();
    sim->set_hook(nullptr);
  }
};

class AtspmRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(AtspmRoundTrip, LogRebuildsGreensAndLoopEvents) {
  const LoggedRun run(GetParam(), 1800);
  const Scenario& sc = run.sc;
  const Simulation& sim = *run.sim;
  const PhaseHook& hook = run.hook;
  const std::vector<AtspmEvent> events = atspm_events(sc, sim, hook.log);
  std::stringstream csv;
  write_atspm_csv(csv, events);
  const std::vector<AtspmEvent> back = read_atspm_csv(csv, "events.csv");
  ASSERT_EQ(back, events);

  const AtspmRebuilt r = rebuild_from_atspm(sc, sim, back);
  std::size_t k = 0, greens = 0;
  for (int s = 0; s < sim.signal_count(); ++s) {
    for (const GreenRecord& g : sim.signal(s).greens()) {
      ++greens;
      ASSERT_LT(k, r.greens.size());
      const AtspmRebuilt::Green& b = r.greens[k++];
      EXPECT_EQ(b.signal, sim.signal(s).id());
      EXPECT_EQ(b.record.cycle, g.cycle) << b.signal << " green at " << g.start_s;
      EXPECT_EQ(b.record.phase, g.phase);
      EXPECT_EQ(b.record.start_s, g.start_s);
      EXPECT_EQ(b.record.end_s, g.end_s);
      EXPECT_EQ(b.record.actuated, g.actuated);
      if (g.actuated) {
        EXPECT_EQ(b.record.termination, g.termination) << b.signal << " green at " << g.start_s;
      }
      ASSERT_EQ(b.record.actuations_s.size(), g.actuations_s.size());
      for (std::size_t a = 0; a < g.actuations_s.size(); ++a)
        EXPECT_NEAR(b.record.actuations_s[a], g.actuations_s[a], 0.05 + 1e-9);
    }
  }
  EXPECT_EQ(k, r.greens.size());
  EXPECT_GT(greens, 10u);

  std::vector<AtspmRebuilt::Detection> expected;
  for (const LoopEvent& e : sim.detector_log()) {
    const DetectorInfo& d = sim.detectors()[static_cast<std::size_t>(e.detector)];
    if (d.signal >= 0) expected.push_back({d.id, atspm_time_ds(e.time_s), e.entered});
  }
  ASSERT_EQ(r.detections.size(), expected.size());
  ASSERT_FALSE(expected.empty());
  // Events of one tenth of a second may be listed in another order; compare as sorted sets.
  auto key = [](const AtspmRebuilt::Detection& x) { return std::make_tuple(x.time_ds, x.detector, x.entered); };
  std::vector<std::tuple<std::int64_t, std::string, bool>> a, b;
  for (const auto& x : r.detections) a.push_back(key(x));
  for (const auto& x : expected) b.push_back(key(x));
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

INSTANTIATE_TEST_SUITE_P(ShippedNetworks, AtspmRoundTrip,
                         ::testing::Values("simple-intersection.toml", "montgomery.toml"));

TEST(Atspm, LogUsesTheIndianaCodes) {
  const LoggedRun run("simple-intersection.toml", 900);
  std::map<int, int> count;
  for (const AtspmEvent& e : atspm_events(run.sc, *run.sim, run.hook.log)) ++count[e.code];
  for (int code : {kBeginGreen, kGapOut, kGreenTermination, kBeginYellow, kEndYellow, kPhaseCall, kDetectorOff,
                   kDetectorOn, kCoordPatternChange, kCycleLengthChange, kOffsetLengthChange})
    EXPECT_GT(count[code], 0) << "code " << code;
  // Every green that ended was terminated once and cleared by a yellow.
  EXPECT_EQ(count[kGreenTermination], count[kBeginYellow]);
  EXPECT_EQ(count[kGapOut] + count[kMaxOut] + count[kForceOff], count[kGreenTermination]);
}

TEST(Atspm, TimestampsCarryTenthsAndDays) {
  std::stringstream csv;
  write_atspm_csv(csv, {{"C", 0, 1, 1}, {"C", 864000 + 36000 + 1234, 82, 3}});
  EXPECT_EQ(csv.str(),
            "SignalID,Timestamp,EventCode,EventParam\nC,2000-01-01 00:00:00.0,1,1\nC,2000-01-02 01:02:03.4,82,3\n");
}

TEST(Atspm, BadRowNamesFileLineAndField) {
  std::stringstream csv(
      "SignalID,Timestamp,EventCode,EventParam\nC,2000-01-01 00:00:00.0,1,1\nC,2000-01-01 00:00:xx,1,1\n");
  try {
    read_atspm_csv(csv, "log.csv");
    FAIL() << "accepted a bad timestamp";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv:3: Timestamp:"), std::string::npos) << e.what();
  }
  std::stringstream code("SignalID,Timestamp,EventCode,EventParam\nC,2000-01-01 00:00:00.0,one,1\n");
  EXPECT_THROW(read_atspm_csv(code, "log.csv"), ScenarioError);
}

}  // namespace
}  // namespace sasim::sim::io
