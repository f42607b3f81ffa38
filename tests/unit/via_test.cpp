// Junctions with length: a connection's via is an internal lane between the stop line and the to
// lane. The network describes it, vehicles drive it under car following, trips count it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"
#include "sim/io/sumo_export.h"
#include "sim/io/sumo_import.h"
#include "sim/network.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

constexpr double kVia_m = 20.0;
constexpr double kViaSpeed_mps = 5.0;

// A corridor W -> C -> E (300 m each) through one uncontrolled junction, with or without a via.
std::string corridor(bool via, double period_s, double via_speed_mps = kViaSpeed_mps) {
  std::string s = R"(
[run]
duration_s = 300
seed = 3
[[nodes]]
id = "W"
x_m = -300
[[nodes]]
id = "C"
[[nodes]]
id = "E"
x_m = 300
[[links]]
id = "WC"
from = "W"
to = "C"
length_m = 300
speed_mps = 13.89
[[links]]
id = "CE"
from = "C"
to = "E"
length_m = 300
speed_mps = 13.89
[[connections]]
from = "WC"
to = "CE"
)";
  if (via) s += "via_length_m = 20\nvia_speed_mps = " + std::to_string(via_speed_mps) + "\n";
  s += R"(
[[vehicle_types]]
id = "car"
sigma = 0.5
[[routes]]
id = "r"
links = ["WC", "CE"]
[[flows]]
id = "f"
type = "car"
from = "WC"
end_s = 200
routes = "r"
)";
  s += "period_s = " + std::to_string(period_s) + "\n";
  return s;
}

TEST(Via, TheNetworkDescribesItAsAnInternalLaneAfterTheLinkLanes) {
  const Network net = describe_network(io::load_scenario_text(corridor(true, 5), "c.toml"));
  ASSERT_EQ(net.lanes.size(), 3u);
  const LaneInfo& via = net.lanes[2];
  EXPECT_TRUE(via.internal);
  EXPECT_EQ(via.id, ":C_0_0");
  EXPECT_EQ(via.via_of, 0);
  EXPECT_DOUBLE_EQ(via.length_m, kVia_m);
  EXPECT_DOUBLE_EQ(via.speed_mps, kViaSpeed_mps);
  EXPECT_EQ(net.connections[0].via_lane, 2);
  // The link lanes keep their numbers; netconvert lists internal lanes first.
  EXPECT_FALSE(net.lanes[0].internal);
  EXPECT_EQ(net.lanes[0].id, "WC_0");
  EXPECT_EQ(via.sumo_index, 0);
  EXPECT_EQ(net.lanes[1].sumo_index, 1);  // CE_0 sorts before WC_0
  EXPECT_EQ(net.lanes[0].sumo_index, 2);
  const Network plain = describe_network(io::load_scenario_text(corridor(false, 5), "c.toml"));
  ASSERT_EQ(plain.lanes.size(), 2u);
  EXPECT_EQ(plain.connections[0].via_lane, -1);
  EXPECT_EQ(plain.lanes[0].sumo_index, 1);
}

TEST(Via, StopLineDistancesStopAtTheApproachButCrossUpstreamVias) {
  // A -> B -> C, the signal at B's end; both movements have vias.
  Scenario sc;
  sc.nodes = {{"a", 0, 0, {}}, {"b", 300, 0, {}}, {"c", 600, 0, {}}, {"d", 900, 0, {}}};
  sc.links = {
      {"A", "a", "b", 300, 13.89, 1, {}}, {"B", "b", "c", 300, 13.89, 1, {}}, {"C", "c", "d", 300, 13.89, 1, {}}};
  ConnectionSpec ab;
  ab.from_link = "A";
  ab.to_link = "B";
  ab.via_length_m = 10;
  ab.via_speed_mps = 8;
  ConnectionSpec bc;
  bc.from_link = "B";
  bc.to_link = "C";
  bc.signal = "S";
  bc.signal_index = 0;
  bc.via_length_m = 15;
  bc.via_speed_mps = 8;
  sc.connections = {ab, bc};
  SignalSpec sig;
  sig.id = "S";
  sig.kind = ControllerKind::fixed_time;
  PhaseSpec g, r;
  g.state = "G";
  g.duration_s = 30;
  r.state = "r";
  r.duration_s = 30;
  sig.phases = {g, r};
  sc.signals = {sig};
  DetectorSpec up, on;
  up.id = "up";
  up.link = "A";
  up.pos_m = 100;
  up.signal = "S";
  on.id = "on";
  on.link = "B";
  on.pos_m = 220;
  on.signal = "S";
  sc.detectors = {up, on};
  const Network net = describe_network(sc);
  EXPECT_DOUBLE_EQ(net.detectors[0].to_stop_line_m, 200 + 10 + 300);  // A's rest, A>B's via, B
  EXPECT_DOUBLE_EQ(net.detectors[1].to_stop_line_m, 80);              // not B>C's via: the line is before it
  EXPECT_DOUBLE_EQ(actuator_to_stop_line_s(net.detectors[1], net.lanes[1]), std::ceil(80 / 13.89));
}

struct CorridorRun {
  std::vector<TripRecord> trips;
  int steps_on_via = 0;
  double min_spacing_m = 1e9;  // least front-to-front distance along the corridor, same step
  double max_speed_on_via_mps = 0;
};

CorridorRun run(bool via, double period_s, double via_speed_mps = kViaSpeed_mps) {
  const Scenario sc = io::load_scenario_text(corridor(via, period_s, via_speed_mps), "c.toml");
  RunOptions ro;
  ro.seed = 3;
  Simulation sim(sc, ro);
  CorridorRun out;
  const auto& lanes = sim.lanes();
  while (!sim.done()) {
    sim.step();
    std::vector<double> along;  // distance from the corridor's start
    for (const VehicleView& v : sim.vehicles()) {
      const LaneInfo& l = lanes[static_cast<std::size_t>(v.lane)];
      double x = v.pos_m;
      if (l.internal) {
        ++out.steps_on_via;
        EXPECT_EQ(v.route_index, 0);  // still the from link's index
        EXPECT_EQ(v.link, 0);
        out.max_speed_on_via_mps = std::max(out.max_speed_on_via_mps, v.speed_mps);
        x += 300;
      } else if (l.link == 1) {
        x += 300 + (via ? kVia_m : 0.0);
      }
      along.push_back(x);
    }
    std::sort(along.begin(), along.end());
    for (std::size_t i = 1; i < along.size(); ++i)
      out.min_spacing_m = std::min(out.min_spacing_m, along[i] - along[i - 1]);
  }
  out.trips = sim.trips();
  return out;
}

TEST(Via, VehiclesDriveItAtItsLimitAndTripsCountIt) {
  const CorridorRun with = run(true, 20), without = run(false, 20);
  ASSERT_FALSE(with.trips.empty());
  ASSERT_EQ(with.trips.size(), without.trips.size());
  EXPECT_GT(with.steps_on_via, 0);
  EXPECT_EQ(without.steps_on_via, 0);
  // Speed factors reach about 1.2 (SUMO's default deviation 0.1, cut at 2 deviations).
  EXPECT_LE(with.max_speed_on_via_mps, kViaSpeed_mps * 1.2 + 1e-9);
  double extra_s = 0;
  for (std::size_t i = 0; i < with.trips.size(); ++i) {
    EXPECT_DOUBLE_EQ(with.trips[i].route_length_m, without.trips[i].route_length_m + kVia_m);
    extra_s += with.trips[i].travel_time_s - without.trips[i].travel_time_s;
    EXPECT_GT(with.trips[i].time_loss_s, without.trips[i].time_loss_s);
  }
  // 20 m at 5 m/s instead of nothing: some 4 s per trip, less the time the slower exit gains.
  EXPECT_GT(extra_s / static_cast<double>(with.trips.size()), 2.5);
}

TEST(Via, FollowersKeepTheirDistanceToVehiclesOnTheVia) {
  // Vehicles every second queue into a 2 m/s via: without leaders seen on and through it they
  // would run into each other at the junction.
  const CorridorRun dense = run(true, 1, 2.0);
  EXPECT_GT(dense.steps_on_via, 100);
  EXPECT_GE(dense.min_spacing_m, 5.0) << "collision";  // a car length at least, front to front
}

TEST(Via, AQueueBacksUpThroughIt) {
  // CE shortened to 30 m ending at a light that stays red for 200 s: the queue fills CE, the via
  // and WC. Every vehicle must stop behind the one ahead, also across the via.
  std::string text = corridor(true, 3);
  const auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    text.replace(at, a.size(), b);
  };
  replace("id = \"CE\"\nfrom = \"C\"\nto = \"E\"\nlength_m = 300",
          "id = \"CE\"\nfrom = \"C\"\nto = \"E\"\nlength_m = 30");
  // 23 m: a stopped queue (7.5 m a vehicle) leaves the via's last vehicle clear of WC.
  replace("via_length_m = 20", "via_length_m = 23");
  replace("[[connections]]", R"([[nodes]]
id = "F"
x_m = 600
[[links]]
id = "EF"
from = "E"
to = "F"
length_m = 300
speed_mps = 13.89
[[signals]]
id = "S"
phases = [{ state = "r", duration_s = 200 }, { state = "G", duration_s = 100 }]
[[connections]]
from = "CE"
to = "EF"
signal = "S"
link_index = 0
[[connections]])");
  replace("links = [\"WC\", \"CE\"]", "links = [\"WC\", \"CE\", \"EF\"]");
  const Scenario sc = io::load_scenario_text(text, "q.toml");
  Simulation sim(sc, RunOptions{});
  const auto& lanes = sim.lanes();
  int stopped_on_via = 0;
  double min_spacing_m = 1e9;
  while (!sim.done()) {
    sim.step();
    std::vector<double> along;
    for (const VehicleView& v : sim.vehicles()) {
      const LaneInfo& l = lanes[static_cast<std::size_t>(v.lane)];
      if (l.internal && v.speed_mps == 0) ++stopped_on_via;
      along.push_back(v.pos_m + (l.internal ? 300 : l.link == 1 ? 323 : l.link == 2 ? 353 : 0));
    }
    std::sort(along.begin(), along.end());
    for (std::size_t i = 1; i < along.size(); ++i) min_spacing_m = std::min(min_spacing_m, along[i] - along[i - 1]);
  }
  EXPECT_GT(stopped_on_via, 10);
  EXPECT_GE(min_spacing_m, 5.0) << "collision";
}

TEST(Via, ScenarioFilesCarryIt) {
  const Scenario sc = io::load_scenario_text(corridor(true, 5), "c.toml");
  ASSERT_TRUE(sc.connections[0].via_length_m.has_value());
  EXPECT_DOUBLE_EQ(*sc.connections[0].via_length_m, kVia_m);
  EXPECT_DOUBLE_EQ(*sc.connections[0].via_speed_mps, kViaSpeed_mps);
  const Scenario back = io::load_scenario_text(io::write_scenario_text(sc), "back.toml");
  ASSERT_TRUE(back.connections[0].via_length_m && back.connections[0].via_speed_mps);
  EXPECT_DOUBLE_EQ(*back.connections[0].via_length_m, kVia_m);
  EXPECT_DOUBLE_EQ(*back.connections[0].via_speed_mps, kViaSpeed_mps);
  const Scenario plain =
      io::load_scenario_text(io::write_scenario_text(io::load_scenario_text(corridor(false, 5), "p")), "p");
  EXPECT_FALSE(plain.connections[0].via_length_m || plain.connections[0].via_speed_mps);
}

TEST(Via, SumoExportHasNetconvertBuildItAndTheImportReadsItBack) {
  const Scenario sc = io::load_scenario_text(corridor(true, 5), "c.toml");
  const io::SumoExport e = io::export_sumo(sc);
  std::string con, cfg;
  for (const io::SumoExportFile& f : e.files) {
    if (f.name.ends_with(".con.xml")) con = f.content;
    if (f.name == e.netconvert_config) cfg = f.content;
  }
  EXPECT_NE(con.find("length=\"20\" speed=\"5\""), std::string::npos) << con;
  // SUMO would keep the junction clear where it has foes; this movement does not ask for it.
  EXPECT_NE(con.find("keepClear=\"false\""), std::string::npos) << con;
  Scenario kept = sc;
  kept.connections[0].keep_clear = true;
  for (const io::SumoExportFile& f : io::export_sumo(kept).files) {
    if (f.name.ends_with(".con.xml")) {
      EXPECT_EQ(f.content.find("keepClear"), std::string::npos) << f.content;
    }
  }
  EXPECT_NE(cfg.find("<no-internal-links value=\"false\"/>"), std::string::npos) << cfg;
  const io::SumoExport plain = io::export_sumo(io::load_scenario_text(corridor(false, 5), "p.toml"));
  for (const io::SumoExportFile& f : plain.files) {
    if (f.name == plain.netconvert_config) {
      EXPECT_NE(f.content.find("<no-internal-links value=\"true\"/>"), std::string::npos);
    }
  }
  if (!io::program_on_path("netconvert")) GTEST_SKIP() << "netconvert is not on PATH";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sasim-via-export-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  io::write_sumo_export(e, dir, true);
  io::SumoFiles files;
  files.net = dir / e.net_file;
  const Scenario back = io::import_sumo(files).scenario;
  std::filesystem::remove_all(dir);
  ASSERT_EQ(back.connections.size(), 1u);
  ASSERT_TRUE(back.connections[0].via_length_m && back.connections[0].via_speed_mps);
  EXPECT_DOUBLE_EQ(*back.connections[0].via_length_m, kVia_m);
  EXPECT_DOUBLE_EQ(*back.connections[0].via_speed_mps, kViaSpeed_mps);
  EXPECT_FALSE(back.connections[0].keep_clear);
  for (const LinkSpec& l : back.links) EXPECT_DOUBLE_EQ(l.length_m, 300) << l.id;
}

}  // namespace
}  // namespace sasim::sim
