#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sim/depart_lane.h"
#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"
#include "sim/io/sumo_export.h"
#include "sim/io/sumo_import.h"
#include "sim/rng.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

DepartLaneInput lane(double occupancy, bool has_last = false, double last_pos_m = 0.0) {
  DepartLaneInput l;
  l.brutto_occupancy = occupancy;
  l.has_last = has_last;
  l.last_pos_m = last_pos_m;
  return l;
}

DepartLaneQuery query(DepartLane d, double edge_length_m = 500.0) {
  DepartLaneQuery q;
  q.lane = d;
  q.edge_length_m = edge_length_m;
  q.depart_pos_upper_m = edge_length_m;
  return q;
}

// --------------------------------------------------------------------------- the text

TEST(DepartLane, ParsesSumosValues) {
  EXPECT_EQ(parse_depart_lane("first"), (DepartLane{DepartLaneMode::first}));
  EXPECT_EQ(parse_depart_lane("free"), (DepartLane{DepartLaneMode::free}));
  EXPECT_EQ(parse_depart_lane("best"), (DepartLane{DepartLaneMode::best}));
  EXPECT_EQ(parse_depart_lane("random"), (DepartLane{DepartLaneMode::random}));
  EXPECT_EQ(parse_depart_lane("allowed"), (DepartLane{DepartLaneMode::allowed}));
  EXPECT_EQ(parse_depart_lane("2"), (DepartLane{DepartLaneMode::index, 2}));
  EXPECT_EQ(parse_depart_lane("0"), (DepartLane{DepartLaneMode::index, 0}));
  for (const char* bad : {"", "-1", "1a", "Free", "best_prob", " 1"})
    EXPECT_FALSE(parse_depart_lane(bad).has_value()) << bad;
  for (const char* text : {"first", "free", "best", "random", "allowed", "3"})
    EXPECT_EQ(depart_lane_text(*parse_depart_lane(text)), text);
  EXPECT_EQ(depart_lane_text(DepartLane{}), "");
}

// --------------------------------------------------------------------------- MSLane::getBruttoOccupancy

TEST(DepartLane, BruttoOccupancyCountsPartialAndRearOverhang) {
  // Two 5 m cars with 2.5 m minGap on a 100 m lane: 15 / 100.
  EXPECT_DOUBLE_EQ(brutto_occupancy(15.0, 100.0, std::nullopt, true, 60.0, 5.0), 0.15);
  // A car on the next lane whose back is 3 m before this lane's end adds 3 m.
  EXPECT_DOUBLE_EQ(brutto_occupancy(15.0, 100.0, 97.0, true, 60.0, 5.0), 0.18);
  // A rearmost car with its front at 3 m sticks out 2 m behind the lane start: minus 2 m.
  EXPECT_DOUBLE_EQ(brutto_occupancy(15.0, 100.0, 97.0, true, 3.0, 5.0), 0.16);
  // Capped at 1.
  EXPECT_DOUBLE_EQ(brutto_occupancy(150.0, 100.0, std::nullopt, true, 60.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(brutto_occupancy(0.0, 100.0, std::nullopt, false, 0.0, 0.0), 0.0);
}

// --------------------------------------------------------------------------- MSEdge::getFreeLane

TEST(DepartLane, FreeLaneTakesTheLargestGapToTheRearmostVehicle) {
  // The situation checked against SUMO 1.15 (500 m, 2 lanes): lane 0 holds one car whose front is
  // at 7.7 m, lane 1 two cars, the rear one at 75.19 m. With the default departPos the gap is
  // measured from 0: lane 1 (75.19 > 7.7) although lane 0 is less occupied.
  const std::vector<DepartLaneInput> lanes{lane(7.5 / 500, true, 7.7), lane(15.0 / 500, true, 75.19)};
  EXPECT_EQ(free_lane(lanes, {0, 1}, 500.0, 0.0), 1);
  // An empty lane counts as the edge length ahead, so it wins over any occupied one.
  const std::vector<DepartLaneInput> with_empty{lane(7.5 / 500, true, 480.0), lane(0.0)};
  EXPECT_EQ(free_lane(with_empty, {0, 1}, 500.0, 0.0), 1);
  // Equal gaps: the first lane (strictly larger gaps replace it).
  EXPECT_EQ(free_lane({lane(0.0), lane(0.0), lane(0.0)}, {0, 1, 2}, 500.0, 0.0), 0);
  EXPECT_EQ(free_lane({lane(0.0), lane(0.0), lane(0.0)}, {1, 2}, 500.0, 0.0), 1);
}

TEST(DepartLane, FreeLaneFallsBackToTheLeastOccupancy) {
  // departPos 100 m: lane 0's rear car (front at 90 m) and lane 1's (at 60 m) are both behind it,
  // so no gap is positive and the less occupied lane wins: lane 1 (0.02 < 0.05).
  const std::vector<DepartLaneInput> lanes{lane(0.05, true, 90.0), lane(0.02, true, 60.0), lane(0.02, true, 40.0)};
  EXPECT_EQ(free_lane(lanes, {0, 1, 2}, 500.0, 100.0), 1);  // 1 before 2 on the tie
  EXPECT_EQ(free_lane(lanes, {0, 2}, 500.0, 100.0), 2);
  EXPECT_EQ(free_lane(lanes, {}, 500.0, 0.0), -1);
}

// --------------------------------------------------------------------------- "best" candidates

TEST(DepartLane, BestCandidatesAreTheLanesOfTheLongestContinuation) {
  std::vector<DepartLaneInput> lanes(3);
  lanes[0].best_length_m = 100;
  lanes[1].best_length_m = 250;
  lanes[2].best_length_m = 250;
  EXPECT_EQ(best_candidates(lanes, 500.0), (std::vector<int>{1, 2}));
  // Beyond 3000 m every lane reaching 3000 m past the departure position is as good:
  // max 3500 -> min(3500 - 0, 3000) = 3000; lanes 0 and 1 reach it, lane 2 (900 m) does not.
  lanes[0].best_length_m = 3500;
  lanes[1].best_length_m = 3200;
  lanes[2].best_length_m = 900;
  EXPECT_EQ(best_candidates(lanes, 0.0), (std::vector<int>{0, 1}));
  // Departing at 300 m: 3200 - 300 = 2900 < min(3500 - 300, 3000) = 3000, so only lane 0.
  EXPECT_EQ(best_candidates(lanes, 300.0), (std::vector<int>{0}));
}

// --------------------------------------------------------------------------- MSEdge::getDepartLane

TEST(DepartLane, GivenIndexAndFirst) {
  std::vector<DepartLaneInput> lanes{lane(0.5), lane(0.0), lane(0.0)};
  EXPECT_EQ(depart_lane(query({DepartLaneMode::index, 2}), lanes), 2);
  EXPECT_EQ(depart_lane(query({DepartLaneMode::index, 3}), lanes), -1);  // beyond the lanes: no insertion
  EXPECT_EQ(depart_lane(query({DepartLaneMode::first}), lanes), 0);      // occupancy does not matter
  lanes[0].allowed = false;
  EXPECT_EQ(depart_lane(query({DepartLaneMode::index, 0}), lanes), -1);  // not allowed: no insertion
  EXPECT_EQ(depart_lane(query({DepartLaneMode::first}), lanes), 1);      // the first allowed one
  EXPECT_EQ(depart_lane(query({DepartLaneMode::own}), lanes), -1);
}

TEST(DepartLane, FreeSkipsLanesThatAreNotAllowed) {
  std::vector<DepartLaneInput> lanes{lane(0.0), lane(0.1, true, 50.0), lane(0.1, true, 20.0)};
  EXPECT_EQ(depart_lane(query({DepartLaneMode::free}), lanes), 0);
  lanes[0].allowed = false;
  EXPECT_EQ(depart_lane(query({DepartLaneMode::free}), lanes), 1);
}

TEST(DepartLane, AllowedKeepsTheLanesThatLeadToTheNextLink) {
  // Lane 0 is empty but turns off; of lanes 1 and 2, lane 2's rear car is further ahead.
  std::vector<DepartLaneInput> lanes{lane(0.0), lane(0.1, true, 20.0), lane(0.1, true, 50.0)};
  lanes[0].leads_to_next = false;
  DepartLaneQuery q = query({DepartLaneMode::allowed});
  q.route_has_next = true;
  EXPECT_EQ(depart_lane(q, lanes), 2);
  // A one-link route: every lane.
  q.route_has_next = false;
  EXPECT_EQ(depart_lane(q, lanes), 0);
  // No lane leads on (allowedLanes(next) is null): getFreeLane falls back to all lanes.
  q.route_has_next = true;
  for (DepartLaneInput& l : lanes) l.leads_to_next = false;
  EXPECT_EQ(depart_lane(q, lanes), 0);
}

TEST(DepartLane, BestIsFreeAmongTheBestLanes) {
  // Lanes 1 and 2 continue 250 m, lane 0 only 100 m; lane 2 is empty, lane 1's rear car at 20 m.
  std::vector<DepartLaneInput> lanes{lane(0.0), lane(0.1, true, 20.0), lane(0.0)};
  lanes[0].best_length_m = 100;
  lanes[1].best_length_m = 250;
  lanes[2].best_length_m = 250;
  EXPECT_EQ(depart_lane(query({DepartLaneMode::best}), lanes), 2);
  lanes[2] = lane(0.2, true, 10.0);
  lanes[2].best_length_m = 250;
  EXPECT_EQ(depart_lane(query({DepartLaneMode::best}), lanes), 1);  // 20 m beats 10 m
}

TEST(DepartLane, RandomIndexesTheAllowedLanes) {
  std::vector<DepartLaneInput> lanes{lane(0.0), lane(0.0), lane(0.0)};
  DepartLaneQuery q = query({DepartLaneMode::random});
  q.random_draw = 1;
  EXPECT_EQ(depart_lane(q, lanes), 1);
  lanes[0].allowed = false;
  EXPECT_EQ(allowed_lane_count(lanes), 2);
  EXPECT_EQ(depart_lane(q, lanes), 2);  // the second allowed lane
  q.random_draw = -1;
  EXPECT_EQ(depart_lane(q, lanes), -1);
}

TEST(DepartLane, RandomIndexMasksAndRejectsLikeRandHelper) {
  // n = 3: mask 3; words 7 (-> 3, rejected), 11 (-> 3, rejected), 6 (-> 2).
  std::vector<std::uint32_t> words{7, 11, 6, 99};
  std::size_t used = 0;
  EXPECT_EQ(random_index(3, [&] { return words[used++]; }), 2);
  EXPECT_EQ(used, 3u);
  // n = 1 needs one word and always gives 0; n = 4 takes the low two bits.
  used = 0;
  EXPECT_EQ(random_index(1, [&] { return words[used++]; }), 0);
  EXPECT_EQ(used, 1u);
  EXPECT_EQ(random_index(4, [] { return std::uint32_t{0xfffffffe}; }), 2);
  // The first mt19937 word for seed 5489 is 3499211612, divisible by 4: lane 0 of 3.
  std::mt19937 rng;
  EXPECT_EQ(random_index(3, [&] { return rng(); }), 0);
}

// --------------------------------------------------------------------------- in the simulator

// A 3-lane entry link A (200 m) leading straight on to a 3-lane link B; listed vehicles only.
std::string three_lanes(const std::string& vehicles) {
  std::string text = R"([scenario]
name = "depart-lanes"
[run]
duration_s = 30
seed = 3
[[nodes]]
id = "a"
[[nodes]]
id = "b"
x_m = 200
[[nodes]]
id = "c"
x_m = 400
[[links]]
id = "A"
from = "a"
to = "b"
length_m = 200
lanes = 3
speed_mps = 13.89
[[links]]
id = "B"
from = "b"
to = "c"
length_m = 200
lanes = 3
speed_mps = 13.89
)";
  for (int k = 0; k < 3; ++k)
    text += "[[connections]]\nfrom = \"A\"\nto = \"B\"\nfrom_lane = " + std::to_string(k) +
            "\nto_lane = " + std::to_string(k) + "\n";
  text += R"([[vehicle_types]]
id = "car"
sigma = 0
[[routes]]
id = "AB"
links = ["A", "B"]
)";
  return text + vehicles;
}

/// Lane index on which each listed vehicle (by list position) was first seen, and the step.
std::map<std::size_t, int> insertion_lanes(const Scenario& s, RngMode rng = RngMode::keyed,
                                           std::map<std::size_t, std::int64_t>* steps = nullptr) {
  RunOptions o;
  o.rng = rng;
  o.seed = s.run.seed;
  Simulation sim(s, o);
  std::map<std::size_t, int> out;
  while (!sim.done()) {
    sim.step();
    for (const VehicleView& v : sim.vehicles()) {
      const std::size_t i = v.key & VehicleKey::kIndexMask;
      if (out.count(i)) continue;
      out[i] = sim.network().lanes[static_cast<std::size_t>(v.lane)].index;
      if (steps) (*steps)[i] = sim.next_step() - 1;
    }
  }
  return out;
}

TEST(DepartLaneInSimulation, ModesPickTheirLanes) {
  // v0 on lane 1 at 0 s. At 5 s "free" takes an empty lane (an empty lane counts as 200 m ahead,
  // more than v0's 44 m): lane 0, the first. At 6 s "free" takes lane 2, the only empty one; then
  // "first" wants lane 0, where v1's back is only 2.7 m ahead: it waits (SUMO tries no other lane)
  // and lane 0 refuses the rest of this step, while v4 behind it in the queue goes onto lane 1.
  const Scenario s = io::load_scenario_text(three_lanes(R"([[vehicles]]
id = "v0"
type = "car"
route = "AB"
depart_s = 0
depart_lane = 1
[[vehicles]]
id = "v1"
type = "car"
route = "AB"
depart_s = 5
depart_lane = "free"
[[vehicles]]
id = "v2"
type = "car"
route = "AB"
depart_s = 6
depart_lane = "free"
[[vehicles]]
id = "v3"
type = "car"
route = "AB"
depart_s = 6
depart_lane = "first"
[[vehicles]]
id = "v4"
type = "car"
route = "AB"
depart_s = 6
depart_lane = 1
)"),
                                            "modes.toml");
  std::map<std::size_t, std::int64_t> steps;
  const auto lanes = insertion_lanes(s, RngMode::keyed, &steps);
  ASSERT_EQ(lanes.size(), 5u);
  EXPECT_EQ(lanes, (std::map<std::size_t, int>{{0, 1}, {1, 0}, {2, 2}, {3, 0}, {4, 1}}));
  EXPECT_EQ(steps, (std::map<std::size_t, std::int64_t>{{0, 0}, {1, 5}, {2, 6}, {3, 7}, {4, 6}}));
}

TEST(DepartLaneInSimulation, RandomIsDeterministicAndUsesEveryLane) {
  std::string vehicles;
  for (int i = 0; i < 60; ++i)
    vehicles += "[[vehicles]]\nid = \"r" + std::to_string(i) +
                "\"\ntype = \"car\"\nroute = \"AB\"\ndepart_s = " + std::to_string(i / 3 * 3) +
                "\ndepart_lane = \"random\"\n";
  std::string text = three_lanes(vehicles);
  text.replace(text.find("duration_s = 30"), 15, "duration_s = 200");
  const Scenario s = io::load_scenario_text(text, "random.toml");
  for (RngMode rng : {RngMode::keyed, RngMode::sumo}) {
    const auto a = insertion_lanes(s, rng);
    EXPECT_EQ(a, insertion_lanes(s, rng));
    ASSERT_EQ(a.size(), 60u);
    int per_lane[3] = {0, 0, 0};
    for (const auto& [i, l] : a) ++per_lane[l];
    for (int n : per_lane) EXPECT_GT(n, 5);
  }
}

// --------------------------------------------------------------------------- scenario errors

/// The issue for `field` when loading `text`; fails the test if there is none.
ScenarioIssue issue_for(const std::string& text, const std::string& field) {
  try {
    io::load_scenario_text(text, "bad.toml");
  } catch (const io::ScenarioError& e) {
    for (const ScenarioIssue& i : e.issues())
      if (i.field == field) return i;
    ADD_FAILURE() << "no issue for " << field << ": " << e.what();
    return {};
  }
  ADD_FAILURE() << "loaded";
  return {};
}

std::string one_vehicle(const std::string& depart_lane_line) {
  return three_lanes("[[vehicles]]\nid = \"v\"\ntype = \"car\"\nroute = \"AB\"\n" + depart_lane_line + "\n");
}

TEST(DepartLaneErrors, UnknownModeNamesFileLineAndField) {
  const std::string text = one_vehicle("depart_lane = \"fastest\"");
  const ScenarioIssue i = issue_for(text, "vehicles[0].depart_lane");
  EXPECT_EQ(i.where.file, "bad.toml");
  int line = 0, n = 0;
  for (std::size_t at = 0; at < text.find("depart_lane = \"fastest\""); ++at) n += text[at] == '\n';
  line = n + 1;
  EXPECT_EQ(i.where.line, line);
  EXPECT_NE(i.message.find("first, free, best, random, allowed"), std::string::npos) << i.message;
  EXPECT_EQ(issue_for(one_vehicle("depart_lane = -1"), "vehicles[0].depart_lane").field, "vehicles[0].depart_lane");
  EXPECT_EQ(issue_for(one_vehicle("depart_lane = 1.5"), "vehicles[0].depart_lane").field, "vehicles[0].depart_lane");
}

TEST(DepartLaneErrors, IndexBeyondTheLanesOfTheLink) {
  const ScenarioIssue i = issue_for(one_vehicle("depart_lane = 3"), "vehicles[0].depart_lane");
  EXPECT_NE(i.message.find("lane 3 does not exist: 'A' has 3 lanes"), std::string::npos) << i.message;
  EXPECT_GT(i.where.line, 0);
}

TEST(DepartLaneErrors, LaneThatCannotFollowTheRoute) {
  // B's lane 2 entered from A's lane 1 instead: a vehicle inserted on A's lane 2 would need a lane change.
  const std::string conn2 = "from_lane = 2\nto_lane = 2\n", conn12 = "from_lane = 1\nto_lane = 2\n";
  // Only where vehicles keep their lanes: with lane changing (the default) "free" is fine.
  const auto keep_lanes = [](std::string t) {
    return t.replace(t.find("[run]\n"), 6, "[run]\nlane_changing = false\n");
  };
  std::string text = one_vehicle("depart_lane = \"free\"");
  text.replace(text.find(conn2), conn2.size(), conn12);
  EXPECT_NO_THROW(io::load_scenario_text(text, "changing.toml"));
  const ScenarioIssue i = issue_for(keep_lanes(text), "vehicles[0].depart_lane");
  EXPECT_NE(i.message.find("lane 2 of 'A', which cannot continue to route 'AB'"), std::string::npos) << i.message;
  // "allowed" and index 1 only choose lanes that go on: they load.
  for (const char* ok : {"depart_lane = \"allowed\"", "depart_lane = 1", "depart_lane = \"best\""}) {
    std::string t = keep_lanes(one_vehicle(ok));
    t.replace(t.find(conn2), conn2.size(), conn12);
    EXPECT_NO_THROW(io::load_scenario_text(t, "ok.toml")) << ok;
  }
}

TEST(DepartLaneErrors, FlowByTurningFractionsNeedsLanesThatReachEveryTurn) {
  // A (2 lanes) splits: lane 0 to B, lane 1 to C, half the vehicles each way.
  auto text = [](const std::string& depart_lane) {
    return R"([scenario]
name = "split"
[run]
lane_changing = false
[[nodes]]
id = "a"
[[nodes]]
id = "m"
x_m = 200
[[nodes]]
id = "b"
x_m = 400
[[nodes]]
id = "c"
x_m = 200
y_m = 200
[[links]]
id = "A"
from = "a"
to = "m"
length_m = 200
speed_mps = 13.89
lanes = 2
[[links]]
id = "B"
from = "m"
to = "b"
length_m = 200
speed_mps = 13.89
[[links]]
id = "C"
from = "m"
to = "c"
length_m = 200
speed_mps = 13.89
[[connections]]
from = "A"
to = "B"
from_lane = 0
[[connections]]
from = "A"
to = "C"
from_lane = 1
[[vehicle_types]]
id = "car"
[[turns]]
at = "A"
to = { B = 0.5, C = 0.5 }
[[flows]]
id = "f"
type = "car"
from = "A"
period_s = 4
)" + depart_lane +
           "\n";
  };
  EXPECT_NE(issue_for(text("depart_lane = \"free\""), "flows[0].depart_lane")
                .message.find("lane 1 of 'A', which cannot continue to link 'B'"),
            std::string::npos);
  EXPECT_NE(issue_for(text("depart_lane = \"first\""), "flows[0].depart_lane")
                .message.find("lane 0 of 'A', which cannot continue to link 'C'"),
            std::string::npos);
  for (const char* ok : {"", "depart_lane = \"allowed\"", "depart_lane = \"best\""}) {
    // These choose the lane of each vehicle's drawn turn, so every vehicle gets through.
    const Scenario s = io::load_scenario_text(text(ok), "ok.toml");
    RunOptions o;
    o.duration_s = 120;
    Simulation sim(s, o);
    sim.run();
    EXPECT_EQ(sim.counters().arrived + sim.counters().running + sim.counters().waiting_to_enter,
              sim.counters().generated);
    EXPECT_GT(sim.counters().arrived, 20) << ok;
  }
}

// --------------------------------------------------------------------------- SUMO files and the writer

/// A SUMO network and route file given as text, imported (the files live only for the import).
io::SumoImport import_texts(const std::string& net, const std::string& routes) {
  namespace fs = std::filesystem;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("sasim_" + std::string(info->name()) + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "n.net.xml") << net;
  std::ofstream(dir / "r.rou.xml") << routes;
  io::SumoFiles files;
  files.net = dir / "n.net.xml";
  files.routes = {dir / "r.rou.xml"};
  io::SumoImport imp = io::import_sumo(files);
  fs::remove_all(dir);
  return imp;
}

bool warned(const io::SumoImport& imp, const std::string& what) {
  return std::any_of(imp.warnings.begin(), imp.warnings.end(),
                     [&](const std::string& w) { return w.find(what) != std::string::npos; });
}

TEST(DepartLaneFiles, ImportedFromSumoAndWrittenBack) {
  // Edge a: a sidewalk (dropped on import, so SUMO's lane 2 is sasim's lane 1) and two car lanes.
  const io::SumoImport imp = import_texts(R"(<net version="1.9">
  <location netOffset="0,0"/>
  <edge id="a" from="A" to="B"><lane id="a_0" index="0" allow="pedestrian" speed="2" length="100"/><lane id="a_1" index="1" speed="13.89" length="100"/><lane id="a_2" index="2" speed="13.89" length="100"/></edge>
  <junction id="A" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="B" type="dead_end" x="100" y="0" incLanes="a_0 a_1 a_2" intLanes=""/>
</net>
)",
                                          R"(<routes>
  <route id="r" edges="a"/>
  <flow id="f" route="r" begin="0" end="10" period="5" departLane="random"/>
  <vehicle id="v0" route="r" depart="1" departLane="2"/>
  <vehicle id="v1" route="r" depart="2" departLane="best"/>
  <vehicle id="v2" route="r" depart="3"/>
  <vehicle id="v3" route="r" depart="4" departLane="0"/>
  <vehicle id="v4" route="r" depart="5" departLane="best_prob"/>
</routes>
)");
  ASSERT_EQ(imp.scenario.flows.size(), 1u);
  ASSERT_EQ(imp.scenario.vehicles.size(), 5u);
  EXPECT_EQ(imp.scenario.flows[0].depart_lane, (DepartLane{DepartLaneMode::random}));
  EXPECT_EQ(imp.scenario.vehicles[0].depart_lane, (DepartLane{DepartLaneMode::index, 1}));  // renumbered
  EXPECT_EQ(imp.scenario.vehicles[1].depart_lane, (DepartLane{DepartLaneMode::best}));
  EXPECT_EQ(imp.scenario.vehicles[2].depart_lane, DepartLane{});  // absent: sasim's own choice
  EXPECT_EQ(imp.scenario.vehicles[3].depart_lane, DepartLane{});  // the sidewalk: reported
  EXPECT_EQ(imp.scenario.vehicles[4].depart_lane, DepartLane{});  // not a SUMO 1.15 value: reported
  EXPECT_TRUE(warned(imp, "vehicle v3: departLane 0 is not a lane of 'a' open to cars"));
  EXPECT_TRUE(warned(imp, "vehicle v4: departLane 'best_prob' not represented"));
  ASSERT_TRUE(validate(imp.scenario).empty());

  // The exporter writes the modes (the index in SUMO's numbering of the exported network).
  const io::SumoExport ex = io::export_sumo(imp.scenario);
  std::string routes;
  for (const io::SumoExportFile& f : ex.files)
    if (f.name.find(".rou.xml") != std::string::npos) routes = f.content;
  EXPECT_NE(routes.find("departLane=\"random\""), std::string::npos) << routes;
  EXPECT_NE(routes.find("departLane=\"1\""), std::string::npos) << routes;
  EXPECT_NE(routes.find("departLane=\"best\""), std::string::npos) << routes;

  // The scenario writer keeps them: written and read back, the same modes.
  const Scenario back = io::load_scenario_text(io::write_scenario_text(imp.scenario), "back.toml");
  ASSERT_EQ(back.vehicles.size(), 5u);
  EXPECT_EQ(back.flows[0].depart_lane, imp.scenario.flows[0].depart_lane);
  for (std::size_t i = 0; i < back.vehicles.size(); ++i)
    EXPECT_EQ(back.vehicles[i].depart_lane, imp.scenario.vehicles[i].depart_lane) << i;
}

TEST(DepartLaneFiles, ImportKeepsModesThatNeedALaneChange) {
  // Lane a_1 only turns into c; a vehicle routed a -> b inserted there would need a lane change.
  const io::SumoImport imp = import_texts(R"(<net version="1.9">
  <location netOffset="0,0"/>
  <edge id="a" from="A" to="B"><lane id="a_0" index="0" speed="13.89" length="100"/><lane id="a_1" index="1" speed="13.89" length="100"/></edge>
  <edge id="b" from="B" to="C"><lane id="b_0" index="0" speed="13.89" length="100"/></edge>
  <edge id="c" from="B" to="D"><lane id="c_0" index="0" speed="13.89" length="100"/></edge>
  <junction id="A" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="B" type="priority" x="100" y="0" incLanes="a_0 a_1" intLanes=""/>
  <junction id="C" type="dead_end" x="200" y="0" incLanes="b_0" intLanes=""/>
  <junction id="D" type="dead_end" x="100" y="100" incLanes="c_0" intLanes=""/>
  <connection from="a" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
  <connection from="a" to="c" fromLane="1" toLane="0" dir="l" state="M"/>
</net>
)",
                                          R"(<routes>
  <route id="ab" edges="a b"/>
  <route id="ac" edges="a c"/>
  <vehicle id="v0" route="ab" depart="1" departLane="free"/>
  <vehicle id="v1" route="ab" depart="2" departLane="allowed"/>
  <vehicle id="v2" route="ac" depart="3" departLane="1"/>
</routes>
)");
  ASSERT_EQ(imp.scenario.vehicles.size(), 3u);
  // With lane changing a vehicle inserted on a_1 changes to a_0 on its way to b.
  EXPECT_EQ(imp.scenario.vehicles[0].depart_lane, (DepartLane{DepartLaneMode::free}));
  EXPECT_EQ(imp.scenario.vehicles[1].depart_lane, (DepartLane{DepartLaneMode::allowed}));
  EXPECT_EQ(imp.scenario.vehicles[2].depart_lane, (DepartLane{DepartLaneMode::index, 1}));
  EXPECT_TRUE(validate(imp.scenario).empty());
  // Without lane changing the same mode is refused, naming the vehicle.
  Scenario keep = imp.scenario;
  keep.run.lane_changing = false;
  const std::vector<ScenarioIssue> issues = validate(keep);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().field, "vehicles[0].depart_lane");
}

}  // namespace
}  // namespace sasim::sim
