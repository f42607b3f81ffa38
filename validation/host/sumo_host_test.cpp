// The SUMO host: sasim's controller drives SUMO's light, Algorithm A labels SUMO's vehicles and
// the advisory commands them, with the draws and records the native host produces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "host_compare.h"
#include "sim/io/scenario_file.h"
#include "sim/vehicle.h"
#include "sumo_host.h"
#include "study/twin.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

sim::Scenario simple(double demand) {
  sim::Scenario sc = sim::io::load_scenario_file(fs::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml");
  for (sim::FlowSpec& f : sc.flows) f.probability_per_s = demand;
  return sc;
}

// Ten minutes of medium demand with 60 % equipped: the paper's controller must run its program
// in SUMO (greens in [39, 48] s, one per 90 s cycle), SUMO must show every state it sets and no
// vehicle may cross on its red, Algorithm A must label vehicles and the advisory must command
// equipped ones, and every measure must come out finite.
TEST(SumoHost, ShortTwinRunsThePaperControllerAndAdvisesInSumo) {
  const sim::Scenario sc = simple(0.1);
  study::TwinConfig cfg;
  cfg.seed = 11;
  cfg.penetration = 0.6;
  cfg.duration_s = 600;
  study::RunRecord on, off;
  SumoRunStats son, soff;
  const study::TwinMeasures m = run_twin_sumo(sc, cfg, {}, &on, &off, &son, &soff);

  for (const study::RunRecord* r : {&on, &off}) {
    ASSERT_GE(r->greens.size(), 5u);
    for (std::size_t k = 0; k < r->greens.size(); ++k) {
      const sim::GreenRecord& g = r->greens[k];
      EXPECT_GE(g.end_s - g.start_s, 39.0) << "cycle " << g.cycle;
      EXPECT_LE(g.end_s - g.start_s, 48.0) << "cycle " << g.cycle;
      if (k > 0) {
        EXPECT_DOUBLE_EQ(g.start_s - r->greens[k - 1].start_s, 90.0) << "cycle " << g.cycle;
      }
    }
  }
  for (const SumoRunStats* s : {&son, &soff}) {
    EXPECT_EQ(s->steps, 600);
    EXPECT_EQ(s->state_mismatches, 0);
    EXPECT_GT(s->crossings, 50);
    EXPECT_EQ(s->red_crossings, 0);
    EXPECT_GT(s->counter_events, 20);
  }
  std::int64_t crossings = 0;
  for (const sim::TripRecord& t : on.trips)
    for (const sim::SignalCrossing& x : t.crossings) {
      ++crossings;
      EXPECT_FALSE(sim::is_red(x.state)) << t.id << " crossed at " << x.time_s;
    }
  EXPECT_EQ(crossings, son.crossings);

  EXPECT_FALSE(on.labels.empty()) << "Algorithm A labelled no vehicle";
  EXPECT_FALSE(on.advised.empty());
  EXPECT_GT(son.commands, 0);
  EXPECT_GT(son.commanded_vehicles, 0);
  EXPECT_GT(son.releases, 0) << "commanded vehicles must be handed back to car following";
  EXPECT_EQ(soff.commands, 0);
  std::size_t equipped = 0;
  for (const sim::TripRecord& t : on.trips) equipped += t.equipped;
  EXPECT_GT(equipped, on.trips.size() / 3);
  EXPECT_LT(equipped, on.trips.size() * 5 / 6);

  ASSERT_EQ(m.signals.size(), 1u);
  const study::SignalMeasures& s = m.signals[0];
  EXPECT_GT(s.equipped_crossing, 20);
  EXPECT_GT(s.labelled, 0);
  EXPECT_TRUE(std::isfinite(s.accuracy));
  EXPECT_GE(s.accuracy, 0.0);
  EXPECT_LE(s.accuracy, 1.0);
  EXPECT_GT(m.equipped, 0);
  EXPECT_TRUE(std::isfinite(m.fuel_equipped_sas_g) && m.fuel_equipped_sas_g > 0);
  EXPECT_TRUE(std::isfinite(m.fuel_equipped_off_g) && m.fuel_equipped_off_g > 0);
  EXPECT_TRUE(std::isfinite(study::TwinMeasures::saving_pct(m.fuel_equipped_sas_g, m.fuel_equipped_off_g)));
  EXPECT_GE(s.mean_green_s, 39.0);
  EXPECT_LE(s.mean_green_s, 48.0);
  ASSERT_FALSE(s.pog.empty());
  for (double p : s.pog) EXPECT_TRUE(p >= 0 && p <= 100) << p;
  for (const sim::TripRecord& t : on.trips)
    if (t.arrival_s >= 0) {
      EXPECT_GT(t.fuel_mg, 0) << t.id;
      EXPECT_GT(t.travel_time_s, 1200 / 13.89 / 1.3) << t.id;
    }
}

// SUMO ids map to sasim's vehicle keys, and the host draws equipment and acceleration on the
// keyed streams exactly as the native simulator does, so both hosts equip the same vehicles.
TEST(SumoHost, DrawsEquipmentAndAccelerationAsTheNativeSimulator) {
  const sim::Scenario sc = simple(0.1);
  EXPECT_EQ(sim::vehicle_key(sc, "W.12"), sim::VehicleKey::of_flow(3, 12));
  EXPECT_EQ(sim::vehicle_key(sc, "N.0"), std::uint64_t{0});
  EXPECT_FALSE(sim::vehicle_key(sc, "X.3").has_value());
  EXPECT_FALSE(sim::vehicle_key(sc, "W.").has_value());
  EXPECT_FALSE(sim::vehicle_key(sc, "W.1a").has_value());

  study::TwinConfig cfg;
  cfg.seed = 5;
  cfg.replication = 2;
  cfg.penetration = 0.5;
  cfg.accel = study::AccelScenario::random_known;
  cfg.duration_s = 900;
  const study::RunRecord native = study::run_once(sc, cfg, true, {});
  const sim::RunOptions ro = study::run_options(cfg);
  ASSERT_GT(native.trips.size(), 100u);
  std::size_t equipped = 0;
  for (const sim::TripRecord& t : native.trips) {
    ASSERT_EQ(sim::vehicle_key(sc, t.id), t.key) << t.id;
    const sim::VehicleTraits d = sim::draw_vehicle_traits(ro, sc.vehicle_types.front(), t.key);
    EXPECT_EQ(d.equipped, t.equipped) << t.id;
    EXPECT_EQ(d.max_accel_mps2, t.max_accel_mps2) << t.id;
    equipped += t.equipped;
  }
  EXPECT_GT(equipped, 0u);
  EXPECT_LT(equipped, native.trips.size());
}

// With nothing random left (no dawdling, speed factor 1, period flows, everyone straight on),
// SUMO and sasim move every vehicle identically, so the host's translation must give the very
// records the native host gives, with and without advice: the same greens, counter times,
// labels, advised vehicles, crossing cycles, arrivals and fuel.
class DeterministicTraffic : public ::testing::TestWithParam<double> {};

TEST_P(DeterministicTraffic, GivesTheNativeRecordsInSumo) {
  sim::Scenario sc = simple(0.1);
  for (sim::VehicleTypeSpec& t : sc.vehicle_types) {
    t.krauss.sigma = 0.0;
    t.speed_factor_dev = 0.0;
  }
  const double periods[] = {9.0, 7.0, 11.0, 6.0};
  for (std::size_t i = 0; i < sc.flows.size(); ++i) {
    sc.flows[i].mode = sim::FlowMode::period;
    sc.flows[i].period_s = periods[i];
  }
  const std::map<std::string, std::string> straight{{"NC", "CS"}, {"EC", "CW"}, {"SC", "CN"}, {"WC", "CE"}};
  for (sim::TurnSpec& t : sc.turns)
    for (auto& [to, fraction] : t.to) fraction = to == straight.at(t.at_link) ? 1.0 : 0.0;
  study::TwinConfig cfg;
  cfg.seed = 3;
  cfg.duration_s = 900;
  cfg.penetration = GetParam();
  const bool advise = cfg.penetration > 0;
  const study::RunRecord native = study::run_once(sc, cfg, advise, {});
  SumoRunStats stats;
  const study::RunRecord sumo = run_once_sumo(sc, cfg, advise, {}, {}, &stats);

  ASSERT_EQ(native.greens.size(), sumo.greens.size());
  bool extended = false;
  for (std::size_t k = 0; k < native.greens.size(); ++k) {
    EXPECT_EQ(native.greens[k].start_s, sumo.greens[k].start_s) << "green " << k;
    EXPECT_EQ(native.greens[k].end_s, sumo.greens[k].end_s) << "green " << k;
    extended = extended || native.greens[k].end_s - native.greens[k].start_s > 39.0;
  }
  EXPECT_TRUE(extended) << "no green was extended: the actuators were not exercised";
  ASSERT_EQ(native.arrivals_s.size(), 1u);
  ASSERT_EQ(native.arrivals_s[0].size(), sumo.arrivals_s[0].size());
  for (std::size_t i = 0; i < native.arrivals_s[0].size(); ++i)
    EXPECT_NEAR(native.arrivals_s[0][i], sumo.arrivals_s[0][i], 1e-9) << "counter event " << i;
  ASSERT_EQ(native.labels.size(), sumo.labels.size());
  for (std::size_t i = 0; i < native.labels.size(); ++i) {
    EXPECT_EQ(native.labels[i].key, sumo.labels[i].key);
    EXPECT_EQ(native.labels[i].label, sumo.labels[i].label);
    EXPECT_EQ(native.labels[i].cycle, sumo.labels[i].cycle);
  }
  // Arrivals as ATSPM counts them (the first stop on the approach, else the stop line) agree.
  std::map<std::uint64_t, const sim::TripRecord*> sumo_trip;
  for (const sim::TripRecord& t : sumo.trips) sumo_trip[t.key] = &t;
  int compared = 0, stopped = 0;
  for (const sim::TripRecord& t : native.trips) {
    auto it = sumo_trip.find(t.key);
    if (it == sumo_trip.end() || it->second->crossings.size() != t.crossings.size()) continue;
    for (std::size_t k = 0; k < t.crossings.size(); ++k) {
      EXPECT_NEAR(t.crossings[k].arrival_s, it->second->crossings[k].arrival_s, 1e-6) << t.id;
      ++compared;
      stopped += t.crossings[k].arrival_s < t.crossings[k].time_s;
    }
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(stopped, 0) << "no vehicle stopped: the first-stop arrival was not compared";
  // SUMO's loop times equal sasim's to rounding, not bit for bit, so two vehicles reaching
  // their counters at the same instant on different approaches may reach the advisory in
  // either order.
  std::vector<std::uint64_t> advised_native = native.advised, advised_sumo = sumo.advised;
  std::sort(advised_native.begin(), advised_native.end());
  std::sort(advised_sumo.begin(), advised_sumo.end());
  EXPECT_EQ(advised_native, advised_sumo);
  if (advise) {
    EXPECT_FALSE(native.labels.empty());
    EXPECT_GT(stats.commands, 0);
  }

  std::map<std::uint64_t, const sim::TripRecord*> by_key;
  for (const sim::TripRecord& t : sumo.trips) by_key[t.key] = &t;
  std::size_t finished = 0;
  for (const sim::TripRecord& t : native.trips) {
    if (t.arrival_s < 0) continue;
    auto it = by_key.find(t.key);
    ASSERT_NE(it, by_key.end()) << t.id;
    const sim::TripRecord& u = *it->second;
    ++finished;
    EXPECT_EQ(t.equipped, u.equipped) << t.id;
    EXPECT_EQ(t.arrival_s, u.arrival_s) << t.id;
    // tripinfo prints fuel with 6 decimals
    EXPECT_NEAR(t.fuel_mg, u.fuel_mg, 1e-5) << t.id;
    ASSERT_EQ(t.crossings.size(), u.crossings.size()) << t.id;
    for (std::size_t c = 0; c < t.crossings.size(); ++c) {
      EXPECT_EQ(t.crossings[c].cycle, u.crossings[c].cycle) << t.id;
      EXPECT_NEAR(t.crossings[c].time_s, u.crossings[c].time_s, 1e-9) << t.id;
    }
  }
  EXPECT_GT(finished, 200u);
}

INSTANTIATE_TEST_SUITE_P(WithoutAndWithAdvice, DeterministicTraffic, ::testing::Values(0.0, 0.6));

// The report's verdicts: a figure agrees within its tolerance, and a difference counts as
// resolved only when it exceeds the two confidence half-widths combined.
TEST(HostCompare, JudgesFiguresAgainstToleranceAndNoise) {
  const fs::path tmp = fs::temp_directory_path() / ("sasim_host_compare_" + std::to_string(::getpid()));
  fs::create_directories(tmp / "native");
  fs::create_directories(tmp / "sumo");
  auto write = [&](const fs::path& dir, double acc, double acc_ci, double fuel) {
    std::ofstream os(dir / "cells.csv");
    os << "cell,demand_per_s,penetration,acceleration,predictor,signal,accuracy_pct_mean,accuracy_pct_ci,"
          "fuel_saving_equipped_pct_mean,fuel_saving_equipped_pct_ci,pog_off_pct_mean,pog_off_pct_ci\n"
       << "0,0.100000,0.00,fixed,A,C,nan,nan,nan,nan,50,1\n"
       << "1,0.100000,0.60,fixed,A,C," << acc << ',' << acc_ci << ',' << fuel << ",1,50,1\n";
  };
  write(tmp / "native", 90.0, 1.0, 20.0);
  write(tmp / "sumo", 94.0, 1.0, 24.0);
  const auto rows = compare_hosts(tmp / "native", tmp / "sumo");
  const Comparison* acc = nullptr;
  const Comparison* fuel = nullptr;
  std::size_t pog_off = 0;
  for (const Comparison& c : rows) {
    if (c.tolerance.column == "accuracy_pct") acc = &c;
    if (c.tolerance.column == "fuel_saving_equipped_pct") fuel = &c;
    pog_off += c.tolerance.column == "pog_off_pct";
    EXPECT_NE(c.tolerance.column, "mean_green_s") << "a figure missing from both files must not appear";
  }
  ASSERT_NE(acc, nullptr);
  ASSERT_NE(fuel, nullptr);
  EXPECT_FALSE(acc->within);   // 4 points apart, tolerance 3
  EXPECT_TRUE(acc->resolved);  // 4 > sqrt(1 + 1)
  EXPECT_TRUE(fuel->within);   // 4 points apart, tolerance 5
  EXPECT_EQ(pog_off, 1u) << "the no-SAS twin is one row per demand";
  write_host_report(rows, tmp / "native", tmp / "sumo", "## Notes\n\nhand-written", tmp / "report.md");
  std::ifstream in(tmp / "report.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("**differs** (resolved)"), std::string::npos);
  EXPECT_NE(text.str().find("hand-written"), std::string::npos);
  fs::remove_all(tmp);
}

}  // namespace
// The SUMO host wires its controllers and routes detector events from the native simulator's own
// network description: on the Montgomery County scenario the same T_a-i for every detector, the
// same phase wiring and the same served approaches.
TEST(SumoHost, WiresControllersAndApproachesAsTheNativeSimulator) {
  const sim::Scenario sc = sim::io::load_scenario_file(fs::path(SASIM_SOURCE_DIR) / "networks" / "montgomery.toml");
  const HostWiring host = host_wiring(sc);
  const sim::Simulation native(sc, sim::RunOptions{});
  ASSERT_EQ(host.network.wiring.size(), native.network().wiring.size());
  for (std::size_t s = 0; s < host.network.wiring.size(); ++s) {
    EXPECT_EQ(host.network.wiring[s].phase_detectors, native.network().wiring[s].phase_detectors) << sc.signals[s].id;
    EXPECT_EQ(host.network.wiring[s].detector_tai_s, native.network().wiring[s].detector_tai_s) << sc.signals[s].id;
  }
  const std::vector<study::Served> served = study::discover(sc, native.network());
  ASSERT_EQ(host.served.size(), served.size());
  ASSERT_GE(served.size(), 9u);
  for (std::size_t i = 0; i < served.size(); ++i) {
    EXPECT_EQ(host.served[i].signal, served[i].signal);
    ASSERT_EQ(host.served[i].approaches.size(), served[i].approaches.size());
    for (std::size_t a = 0; a < served[i].approaches.size(); ++a) {
      EXPECT_EQ(host.served[i].approaches[a].counters, served[i].approaches[a].counters);
      EXPECT_EQ(host.served[i].approaches[a].actuators, served[i].approaches[a].actuators);
      EXPECT_EQ(host.served[i].setup.phase.approaches[a].actuator_to_stopline_m,
                served[i].setup.phase.approaches[a].actuator_to_stopline_m);
    }
  }
}

// A published network is checked against the scenario before SUMO starts: each missing signal
// or detector lane is named, with the scenario line that asks for it.
TEST(SumoHost, APublishedNetworkWithoutOneOfTheScenariosSignalsOrLoopLanesIsRefused) {
  const sim::Scenario sc = simple(0.1);
  auto net = [&](const std::string& skip_signal, const std::string& skip_lane) {
    std::ostringstream os;
    os << "<net>\n";
    for (const sim::LinkSpec& l : sc.links) {
      os << "  <edge id=\"" << l.id << "\">";
      for (int k = 0; k < l.lanes; ++k) {
        const std::string id = l.id + "_" + std::to_string(k);
        if (id != skip_lane) os << "<lane id=\"" << id << "\"/>";
      }
      os << "</edge>\n";
    }
    for (const sim::SignalSpec& g : sc.signals)
      if (g.id != skip_signal) os << "  <tlLogic id=\"" << g.id << "\"/>\n";
    os << "</net>\n";
    const fs::path f = fs::temp_directory_path() / ("sasim-published-" + std::to_string(::getpid()) + ".net.xml");
    std::ofstream(f) << os.str();
    return f;
  };
  const fs::path whole = net("", "");
  EXPECT_NO_THROW(check_published_network(sc, whole));
  const sim::DetectorSpec& loop = sc.detectors.front();
  const std::string loop_lane = loop.link + "_" + std::to_string(loop.lane);
  const std::pair<std::string, std::string> cases[] = {{sc.signals.front().id, ""}, {"", loop_lane}};
  for (const auto& [signal, lane] : cases) {
    const fs::path f = net(signal, lane);
    try {
      check_published_network(sc, f);
      ADD_FAILURE() << "accepted a network without " << signal << lane;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (!signal.empty()) {
        EXPECT_NE(what.find("no traffic light '" + signal + "'"), std::string::npos) << what;
        EXPECT_NE(what.find(sc.signals.front().where.file + ":" + std::to_string(sc.signals.front().where.line)),
                  std::string::npos)
            << what;
      } else {
        EXPECT_NE(what.find("no lane '" + lane + "' for detector '" + loop.id + "'"), std::string::npos) << what;
      }
    }
    fs::remove(f);
  }
  fs::remove(whole);
  EXPECT_THROW(check_published_network(sc, "/nonexistent/net.xml"), std::runtime_error);
}

}  // namespace sasim::validation
