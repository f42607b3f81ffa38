#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/io/scenario_file.h"
#include "sim/scenario.h"
#include "sim/signal.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

// The paper's demand levels, per approach.
constexpr double kLow = 1.0 / 40.0;
constexpr double kMedium = 1.0 / 10.0;
constexpr double kHigh = 1.0 / 3.0;

Scenario simple_network(double probability_per_s) {
  Scenario s = io::load_scenario_file(std::string(SASIM_SOURCE_DIR) + "/networks/simple-intersection.toml");
  for (FlowSpec& f : s.flows) f.probability_per_s = probability_per_s;
  return s;
}

/// Counts violations of one kind and keeps the first for the message, so a broken invariant
/// gives one readable failure instead of thousands.
struct Violations {
  std::int64_t count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
  void merge(const Violations& o, const std::string& where) {
    if (o.count && !count) first = where + ": " + o.first;
    count += o.count;
  }
};

/// What runs saw: violations per invariant, and counts showing the checks were exercised.
struct RunStats {
  std::int64_t runs = 0;
  std::int64_t steps = 0;
  std::int64_t max_running = 0;
  std::int64_t followers_checked = 0;  ///< probe rows with a same-lane leader
  std::int64_t stopped_at_red = 0;     ///< probe rows standing with red ahead
  std::int64_t signal_crossings = 0;   ///< lane changes over a signalised connection
  std::int64_t arrived = 0;
  std::int64_t waiting_to_enter = 0;  ///< at the end of the last run
  Violations overlap, speed_low, speed_high, conservation, red_by_probe, red_recorded, crossings_agree, green_cycle;

  void merge(const RunStats& o, const std::string& where) {
    runs += o.runs;
    steps += o.steps;
    max_running = std::max(max_running, o.max_running);
    followers_checked += o.followers_checked;
    stopped_at_red += o.stopped_at_red;
    signal_crossings += o.signal_crossings;
    arrived += o.arrived;
    waiting_to_enter = o.waiting_to_enter;
    overlap.merge(o.overlap, where);
    speed_low.merge(o.speed_low, where);
    speed_high.merge(o.speed_high, where);
    conservation.merge(o.conservation, where);
    red_by_probe.merge(o.red_by_probe, where);
    red_recorded.merge(o.red_recorded, where);
    crossings_agree.merge(o.crossings_agree, where);
    green_cycle.merge(o.green_cycle, where);
  }
};

std::string describe(const RunOptions& o, double demand) {
  std::ostringstream os;
  os << "seed " << o.seed << ", demand " << demand << " veh/s, rng " << (o.rng == RngMode::keyed ? "keyed" : "sumo")
     << ", merge " << (o.merge == MergeModel::zipper ? "zipper" : "none");
  return os.str();
}

/// Signalised connection from (link, lane) to (link, lane): controlling signal and index.
struct SignalRef {
  std::string signal;
  int index;
};

RunStats run_and_check(double demand, const RunOptions& opt) {
  const Scenario sc = simple_network(demand);
  Simulation sim(sc, opt);

  std::map<std::pair<int, int>, SignalRef> signalised;  // (from lane, to lane) by global lane index
  {
    std::map<std::pair<std::string, int>, int> lane_of;
    for (std::size_t l = 0; l < sim.lanes().size(); ++l) {
      const LaneInfo& li = sim.lanes()[l];
      lane_of[{sc.links[static_cast<std::size_t>(li.link)].id, li.index}] = static_cast<int>(l);
    }
    for (const ConnectionSpec& c : sc.connections)
      if (!c.signal.empty())
        signalised[{lane_of.at({c.from_link, c.from_lane}), lane_of.at({c.to_link, c.to_lane})}] = {c.signal,
                                                                                                    c.signal_index};
  }

  RunStats st;
  st.runs = 1;
  Violations &overlap = st.overlap, &speed_low = st.speed_low, &speed_high = st.speed_high,
             &conservation = st.conservation, &red_by_probe = st.red_by_probe, &red_recorded = st.red_recorded,
             &green_cycle = st.green_cycle;
  std::unordered_map<std::uint64_t, int> lane_before;  // vehicle -> lane after the previous step
  while (!sim.done()) {
    const std::int64_t k = sim.next_step();
    sim.step();
    ++st.steps;
    const Simulation::Probe& probe = sim.probe();
    std::unordered_map<std::uint64_t, int> lane_now;
    lane_now.reserve(probe.rows.size());
    for (const auto& r : probe.rows) {
      lane_now[r.key] = r.lane;
      const std::string& lane_id = sim.lanes()[static_cast<std::size_t>(r.lane)].id;
      // SUMO keeps the gap to the leader's back >= 0; minGap may be eaten into by emergency
      // braking, but two vehicles never overlap.
      if (!std::isnan(r.leader_back_m)) {
        ++st.followers_checked;
        if (r.leader_back_m - r.pos_m < 0.0) {
          std::ostringstream os;
          os << "step " << k << ": vehicle " << vehicle_id(sc, r.key) << " at " << r.pos_m
             << " m overlaps its leader's back at " << r.leader_back_m << " m on lane " << lane_id;
          overlap.add(os.str());
        }
      }
      if (r.speed_mps < 0.0)
        speed_low.add("step " + std::to_string(k) + ": vehicle " + vehicle_id(sc, r.key) + " negative speed");
      if (r.speed_mps > r.lane_max_mps + 1e-9) {
        std::ostringstream os;
        os << "step " << k << ": vehicle " << vehicle_id(sc, r.key) << " at " << r.speed_mps
           << " m/s above its lane maximum " << r.lane_max_mps;
        speed_high.add(os.str());
      }
      if (r.signal_state_ahead == 'r' && r.speed_mps < kHaltingSpeed_mps) ++st.stopped_at_red;
      // A vehicle that changed lanes in this step crossed the connection between the two:
      // if signalised, its state during this step must not have been red.
      auto before = lane_before.find(r.key);
      if (before != lane_before.end() && before->second != r.lane) {
        auto sig = signalised.find({before->second, r.lane});
        if (sig != signalised.end()) {
          ++st.signal_crossings;
          const char state = sim.signal(sim.signal_index(sig->second.signal)).link_state(sig->second.index);
          if (is_red(state)) {
            std::ostringstream os;
            os << "step " << k << ": vehicle " << vehicle_id(sc, r.key) << " crossed from lane "
               << sim.lanes()[static_cast<std::size_t>(before->second)].id << " to " << lane_id << " on state '"
               << state << "'";
            red_by_probe.add(os.str());
          }
        }
      }
    }
    lane_before.swap(lane_now);
    const Simulation::Counters c = sim.counters();
    if (c.generated != c.inserted + c.waiting_to_enter || c.inserted != c.arrived + c.running ||
        c.arrived != static_cast<std::int64_t>(sim.trips().size()) ||
        c.running != static_cast<std::int64_t>(probe.rows.size())) {
      std::ostringstream os;
      os << "step " << k << ": generated " << c.generated << ", inserted " << c.inserted << ", waiting "
         << c.waiting_to_enter << ", arrived " << c.arrived << ", running " << c.running << ", trips "
         << sim.trips().size() << ", probe rows " << probe.rows.size();
      conservation.add(os.str());
    }
    st.max_running = std::max(st.max_running, c.running);
  }
  sim.finish();

  // Crossings recorded by the simulator itself: never on red.
  std::int64_t recorded = 0;
  auto check_trip = [&](const TripRecord& t) {
    for (const SignalCrossing& x : t.crossings) {
      ++recorded;
      if (is_red(x.state)) {
        std::ostringstream os;
        os << "vehicle " << t.id << " crossed signal " << x.signal << " at " << x.time_s << " s on '" << x.state << "'";
        red_recorded.add(os.str());
      }
    }
  };
  for (const TripRecord& t : sim.trips()) check_trip(t);
  for (const TripRecord& t : sim.unfinished_trips()) check_trip(t);

  // The time-gap signal keeps its 90 s cycle: every E-W green starts on a cycle boundary and
  // lasts between minimum and maximum.
  const SignalController& sig = sim.signal(0);
  for (const GreenRecord& g : sig.greens()) {
    if (g.phase != 0) continue;
    if (std::fmod(g.start_s, 90.0) != 0.0 || g.end_s - g.start_s < 39.0 || g.end_s - g.start_s > 48.0) {
      std::ostringstream os;
      os << "cycle " << g.cycle << ": E-W green " << g.start_s << " .. " << g.end_s;
      green_cycle.add(os.str());
    }
  }

  // Every crossing seen from the probe is also recorded in a trip and vice versa (a vehicle
  // cannot enter and cross, or cross and arrive, within one step on 600 m links).
  if (recorded != st.signal_crossings)
    st.crossings_agree.add(std::to_string(recorded) + " crossings recorded, " + std::to_string(st.signal_crossings) +
                           " seen by the probe");

  const Simulation::Counters c = sim.counters();
  st.arrived = c.arrived;
  st.waiting_to_enter = c.waiting_to_enter;
  return st;
}

RunOptions options(std::uint64_t seed, RngMode rng, MergeModel merge) {
  RunOptions o;
  o.seed = seed;
  o.rng = rng;
  o.merge = merge;
  return o;
}

/// Runs every seed and aggregates; one failure per broken invariant, naming the first case.
RunStats run_seeds(double demand, RngMode rng, MergeModel merge, std::initializer_list<std::uint64_t> seeds) {
  RunStats all;
  for (std::uint64_t seed : seeds) {
    const RunOptions o = options(seed, rng, merge);
    all.merge(run_and_check(demand, o), describe(o, demand));
  }
  return all;
}

void expect_invariants_hold(const RunStats& st, bool merges_may_collide = false) {
  if (!merges_may_collide) {
    EXPECT_EQ(st.overlap.count, 0) << st.overlap.first;
  }
  EXPECT_EQ(st.speed_low.count, 0) << st.speed_low.first;
  EXPECT_EQ(st.speed_high.count, 0) << st.speed_high.first;
  EXPECT_EQ(st.conservation.count, 0) << st.conservation.first;
  EXPECT_EQ(st.red_by_probe.count, 0) << st.red_by_probe.first;
  EXPECT_EQ(st.red_recorded.count, 0) << st.red_recorded.first;
  EXPECT_EQ(st.crossings_agree.count, 0) << st.crossings_agree.first;
  EXPECT_EQ(st.green_cycle.count, 0) << st.green_cycle.first;
}

/// The checks only mean something if vehicles actually queued at red, followed each other and
/// crossed the line: about 4 * 3600 * demand vehicles per run.
void expect_exercised(const RunStats& st, double demand) {
  const double per_run = 4 * 3600 * demand;
  EXPECT_EQ(st.steps, st.runs * 3600);
  EXPECT_GT(st.stopped_at_red, 0);
  EXPECT_GT(st.followers_checked, 0);
  EXPECT_GT(st.signal_crossings, static_cast<std::int64_t>(static_cast<double>(st.runs) * per_run * 0.5));
  EXPECT_GT(st.arrived, static_cast<std::int64_t>(static_cast<double>(st.runs) * per_run * 0.4));
}

class WorldInvariants : public ::testing::TestWithParam<double> {};

// The main sweep: ten seeds for an hour at each demand with the default run options.
TEST_P(WorldInvariants, HoldEveryStepOverTenSeeds) {
  const RunStats st = run_seeds(GetParam(), RngMode::keyed, MergeModel::zipper, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  expect_invariants_hold(st);
  expect_exercised(st, GetParam());
}

// SUMO's generators change which vehicles exist and how they dawdle.
TEST_P(WorldInvariants, HoldWithSumoRandomNumbers) {
  const RunStats st = run_seeds(GetParam(), RngMode::sumo, MergeModel::zipper, {1, 2, 3, 4, 5, 6, 7, 8, 9, 23423});
  expect_invariants_hold(st);
  expect_exercised(st, GetParam());
}

// Without the zipper, streams merging into one exit lane (a right turn and the opposing left
// turn, both 'G') ignore each other, exactly as SUMO without internal lanes, where they
// collide (tests/data/sumo/cross_merge). Overlaps are then expected on those exit lanes; every
// other invariant still holds.
TEST_P(WorldInvariants, HoldWithoutMergeModelKeyed) {
  const RunStats st = run_seeds(GetParam(), RngMode::keyed, MergeModel::none, {1, 2, 3, 4, 5, 11});
  expect_invariants_hold(st, true);
  expect_exercised(st, GetParam());
}

TEST_P(WorldInvariants, HoldWithoutMergeModelSumo) {
  const RunStats st = run_seeds(GetParam(), RngMode::sumo, MergeModel::none, {1, 2, 3, 4, 5, 23423});
  expect_invariants_hold(st, true);
  expect_exercised(st, GetParam());
}

// The zipper is what keeps merging streams apart: without it the same seeds do collide.
TEST(WorldInvariantsMerge, StreamsCollideWithoutTheZipper) {
  const RunStats st = run_seeds(kMedium, RngMode::keyed, MergeModel::none, {1, 2, 3, 4, 5, 11});
  EXPECT_GT(st.overlap.count, 0);
}

INSTANTIATE_TEST_SUITE_P(PaperDemands, WorldInvariants, ::testing::Values(kLow, kMedium, kHigh),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return info.param == kLow      ? std::string("Low")
                                  : info.param == kMedium ? std::string("Medium")
                                                          : std::string("High");
                         });

// At the high demand the approaches saturate: the queue reaches the entry and vehicles wait to
// enter, which is where insertion and conservation are stressed.
TEST(WorldInvariantsHighDemand, QueuesReachTheEntry) {
  const RunStats st = run_seeds(kHigh, RngMode::keyed, MergeModel::zipper, {3});
  expect_invariants_hold(st);
  EXPECT_GT(st.waiting_to_enter, 0);
  EXPECT_GT(st.max_running, 100);
}

}  // namespace
}  // namespace sasim::sim
