// The network description: distances along the lanes to the stop line, T_a-i and controller
// wiring, checked on the shipped Montgomery County scenario against an independent walk of its
// lanes, and the trait draws against what the native simulator gave its vehicles.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "sim/io/scenario_file.h"
#include "sim/network.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace fs = std::filesystem;
using namespace sasim;

namespace {

const sim::Scenario& montgomery() {
  static const sim::Scenario sc =
      sim::io::load_scenario_file(fs::path(SASIM_SOURCE_DIR) / "networks" / "montgomery.toml");
  return sc;
}

/// Shortest distance from the start of (link, lane) to a stop line of `signal`, by Dijkstra over
/// the scenario's connections and their vias (written from the scenario alone, not from the network description).
double start_to_line_m(const sim::Scenario& sc, const std::string& link, int lane, const std::string& signal) {
  std::map<std::string, double> length;
  for (const sim::LinkSpec& l : sc.links) length[l.id] = l.length_m;
  using Item = std::pair<double, std::pair<std::string, int>>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::map<std::pair<std::string, int>, double> best;
  open.push({0.0, {link, lane}});
  while (!open.empty()) {
    const auto [d, at] = open.top();
    open.pop();
    if (best.count(at)) continue;
    best[at] = d;
    for (const sim::ConnectionSpec& c : sc.connections) {
      if (c.from_link != at.first || c.from_lane != at.second) continue;
      if (c.signal == signal) return d + length[at.first];
      // a junction with length (a via) adds its length on the way
      open.push({d + length[at.first] + c.via_length_m.value_or(0.0), {c.to_link, c.to_lane}});
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

TEST(Network, TaiCountsTheWholeWayAlongTheLanesToTheStopLine) {
  const sim::Scenario& sc = montgomery();
  const sim::Network net = sim::describe_network(sc);
  ASSERT_EQ(net.wiring.size(), sc.signals.size());
  std::map<std::string, double> limit;
  for (const sim::LinkSpec& l : sc.links) limit[l.id] = l.speed_limit_mps;
  int actuators = 0, upstream = 0;
  for (std::size_t d = 0; d < sc.detectors.size(); ++d) {
    const sim::DetectorSpec& det = sc.detectors[d];
    if (det.role != sim::DetectorRole::actuator) continue;
    ++actuators;
    const double dist = start_to_line_m(sc, det.link, det.lane, det.signal) - det.pos_m;
    ASSERT_TRUE(std::isfinite(dist)) << det.id;
    EXPECT_NEAR(net.detectors[d].to_stop_line_m, dist, 1e-9) << det.id;
    const double link_length = net.lanes[static_cast<std::size_t>(net.detectors[d].lane)].length_m;
    upstream += dist > link_length - det.pos_m + 1e-9;
    const double tai = std::ceil(dist / limit[det.link] - 1e-9);
    for (std::size_t s = 0; s < sc.signals.size(); ++s) EXPECT_EQ(net.wiring[s].detector_tai_s[d], tai) << det.id;
  }
  EXPECT_GT(actuators, 50);
  EXPECT_GE(upstream, 15);  // actuators on a link upstream of a short approach
  const int act = net.detector_index.at("act_5982169#0_0");
  // its own link, the junction's via and the approach after it: 4 s (3 s before junctions had length)
  EXPECT_EQ(net.wiring[0].detector_tai_s[static_cast<std::size_t>(act)], 4.0);
}

TEST(Network, WiresEveryActuatedPhaseWithItsActuators) {
  const sim::Scenario& sc = montgomery();
  const sim::Network net = sim::describe_network(sc);
  for (std::size_t s = 0; s < sc.signals.size(); ++s) {
    const sim::SignalSpec& sig = sc.signals[s];
    ASSERT_EQ(net.wiring[s].phase_detectors.size(), sig.phases.size()) << sig.id;
    for (std::size_t p = 0; p < sig.phases.size(); ++p) {
      ASSERT_EQ(net.wiring[s].phase_detectors[p].size(), sig.phases[p].actuators.size()) << sig.id << " phase " << p;
      for (std::size_t a = 0; a < sig.phases[p].actuators.size(); ++a)
        EXPECT_EQ(sc.detectors[static_cast<std::size_t>(net.wiring[s].phase_detectors[p][a])].id,
                  sig.phases[p].actuators[a]);
    }
  }
  // The native simulator steps over this very description.
  const sim::Simulation world(sc, sim::RunOptions{});
  EXPECT_EQ(world.network().wiring.size(), net.wiring.size());
  for (std::size_t s = 0; s < net.wiring.size(); ++s) {
    EXPECT_EQ(world.network().wiring[s].phase_detectors, net.wiring[s].phase_detectors);
    EXPECT_EQ(world.network().wiring[s].detector_tai_s, net.wiring[s].detector_tai_s);
  }
}

TEST(VehicleKeys, RoundTripThroughSumoIds) {
  const sim::Scenario& sc = montgomery();
  ASSERT_GT(sc.flows.size(), 3u);
  const std::uint64_t key = sim::VehicleKey::of_flow(3, 12);
  EXPECT_EQ(sim::VehicleKey::flow(key), 3u);
  EXPECT_EQ(sim::VehicleKey::index(key), 12u);
  EXPECT_FALSE(sim::VehicleKey::is_listed(key));
  EXPECT_EQ(sim::vehicle_id(sc, key), sc.flows[3].id + ".12");
  EXPECT_EQ(sim::vehicle_key(sc, sc.flows[3].id + ".12"), key);
  EXPECT_FALSE(sim::vehicle_key(sc, "no-such-flow.3").has_value());
  EXPECT_FALSE(sim::vehicle_key(sc, sc.flows[3].id + ".").has_value());
  EXPECT_FALSE(sim::vehicle_key(sc, sc.flows[3].id + ".1a").has_value());
  EXPECT_TRUE(sim::VehicleKey::is_listed(sim::VehicleKey::of_listed(4)));
}

TEST(VehicleTraits, AreTheDrawsTheNativeSimulatorMade) {
  const sim::Scenario& sc = montgomery();
  sim::RunOptions ro;
  ro.seed = 9;
  ro.replication = 3;
  ro.duration_s = 600;
  ro.equipped_share = 0.5;
  ro.accel_override = {2.0, 3.5};
  sim::Simulation world(sc, ro);
  world.run();
  ASSERT_GT(world.trips().size(), 100u);
  std::size_t equipped = 0;
  for (const sim::TripRecord& t : world.trips()) {
    const sim::VehicleTraits d = sim::draw_vehicle_traits(ro, sim::vehicle_type(sc, t.key), t.key);
    EXPECT_EQ(d.equipped, t.equipped) << t.id;
    EXPECT_EQ(d.max_accel_mps2, t.max_accel_mps2) << t.id;
    EXPECT_EQ(sim::vehicle_key(sc, t.id), t.key) << t.id;
    equipped += t.equipped;
  }
  EXPECT_GT(equipped, world.trips().size() / 4);
  EXPECT_LT(equipped, world.trips().size() * 3 / 4);
}
