// How the study host groups a signal's counters and actuators into approaches: a counter on an
// upstream link that feeds several actuator lanes is one approach over all of them, and its
// queue is counted only when every lane its vehicles can take has a stop bar of the approach.
#include <gtest/gtest.h>

#include <string>

#include "sim/io/scenario_file.h"
#include "sim/world.h"
#include "study/twin.h"

namespace sasim::study {
namespace {

// One lane of 400 m widening to three lanes of 100 m before signal B; the counter sits on the
// single lane, the actuators on the wide link. `actuated_lanes` of the three carry an actuator
// and a stop bar.
std::string widening(int actuated_lanes) {
  std::string s = R"(
[scenario]
name = "widening"
[run]
duration_s = 600
[[nodes]]
id = "A"
[[nodes]]
id = "U"
[[nodes]]
id = "B"
[[nodes]]
id = "C"
[[links]]
id = "up"
from = "A"
to = "U"
length_m = 400
speed_mps = 13.89
[[links]]
id = "in"
from = "U"
to = "B"
length_m = 100
speed_mps = 13.89
lanes = 3
[[links]]
id = "out"
from = "B"
to = "C"
length_m = 200
speed_mps = 13.89
lanes = 3
)";
  for (int l = 0; l < 3; ++l) {
    s += "[[connections]]\nfrom = \"up\"\nto = \"in\"\nto_lane = " + std::to_string(l) + "\n";
    s += "[[connections]]\nfrom = \"in\"\nfrom_lane = " + std::to_string(l) +
         "\nto = \"out\"\nto_lane = " + std::to_string(l) + "\nsignal = \"B\"\nlink_index = " + std::to_string(l) +
         "\ndir = \"s\"\n";
  }
  std::string actuators;
  for (int l = 0; l < actuated_lanes; ++l) {
    const std::string n = std::to_string(l);
    actuators += (l ? ", " : "") + std::string("\"act_") + n + "\"";
    s += "[[detectors]]\nid = \"act_" + n + "\"\nlink = \"in\"\nlane = " + n +
         "\npos_m = 60\nrole = \"actuator\"\nsignal = \"B\"\n";
    s += "[[detectors]]\nid = \"bar_" + n + "\"\nlink = \"in\"\nlane = " + n +
         "\ndistance_to_stopline_m = 2\nrole = \"stop_bar\"\nsignal = \"B\"\n";
  }
  s += R"(
[[detectors]]
id = "cnt"
link = "up"
pos_m = 100
role = "counter"
signal = "B"
[[signals]]
id = "B"
controller = "time_gap"
cycle_s = 60
min_gap_s = 3.0
phases = [
  { state = "GGG", min_s = 10, max_s = 30, role = "actuated", actuators = [)" +
       actuators + R"(] },
  { state = "yyy", duration_s = 3 },
  { state = "rrr", min_s = 27, max_s = 47, role = "coordinated" },
]
[[vehicle_types]]
id = "car"
[[routes]]
id = "through"
links = ["up", "in", "out"]
[[flows]]
id = "f"
type = "car"
from = "up"
routes = "through"
probability_per_s = 0.1
)";
  return s;
}

std::vector<Served> served_of(const std::string& text) {
  const sim::Scenario sc = sim::io::load_scenario_text(text, "widening.toml");
  return discover(sc, sim::describe_network(sc));
}

TEST(ServedApproach, ACounterFeedingThreeActuatorLanesIsOneApproachOverThreeLanes) {
  const std::vector<Served> served = served_of(widening(3));
  ASSERT_EQ(served.size(), 1u);
  ASSERT_EQ(served[0].approaches.size(), 1u);
  const ServedApproach& ap = served[0].approaches[0];
  EXPECT_EQ(ap.counters.size(), 1u);
  EXPECT_EQ(ap.actuators.size(), 3u);
  EXPECT_EQ(ap.stop_bars.size(), 3u);
  const sas::SignalSetup& setup = served[0].setup;
  // 300 m to the end of the single lane, 60 m to the actuators, 40 m on to the stop line.
  ASSERT_EQ(setup.counter_to_stopline_m.size(), 1u);
  EXPECT_DOUBLE_EQ(setup.counter_to_stopline_m[0], 400.0);
  ASSERT_EQ(setup.phase.approaches.size(), 1u);
  EXPECT_EQ(setup.phase.approaches[0].lanes, 3);
  EXPECT_DOUBLE_EQ(setup.phase.approaches[0].counter_to_actuator_m, 360.0);
  EXPECT_DOUBLE_EQ(setup.phase.approaches[0].actuator_to_stopline_m, 40.0);
  ASSERT_EQ(setup.counts_queue.size(), 1u);
  EXPECT_TRUE(setup.counts_queue[0]);
}

TEST(ServedApproach, AQueueIsNotCountedWhenCountedVehiclesCanLeaveUnseen) {
  // Lane 2 has no stop bar of the approach: vehicles counted upstream that take it would never
  // be seen leaving, so the queue between counter and stop line is unknown.
  const std::vector<Served> served = served_of(widening(2));
  ASSERT_EQ(served.size(), 1u);
  ASSERT_EQ(served[0].approaches.size(), 1u);
  EXPECT_EQ(served[0].approaches[0].actuators.size(), 2u);
  EXPECT_EQ(served[0].setup.phase.approaches[0].lanes, 2);
  EXPECT_FALSE(served[0].setup.counts_queue[0]);
}

// widening(3) with another program: the actuated green, its yellow, then `later` (the state of
// a phase closing the cycle).
std::string with_closing_phase(const std::string& later) {
  std::string s = widening(3);
  const std::string old = R"({ state = "rrr", min_s = 27, max_s = 47, role = "coordinated" },)";
  s.replace(s.find(old), old.size(),
            R"({ state = "rrr", min_s = 17, max_s = 37, role = "actuated", actuators = ["act_0"] },
  { state = ")" +
                later + R"(", min_s = 5, max_s = 10, role = "coordinated" },)");
  return s;
}

TEST(ServedApproach, APhaseGreenForAllTheApproachsMovementsServesItToo) {
  const std::vector<Served> served = served_of(with_closing_phase("GGg"));
  ASSERT_EQ(served.size(), 1u);
  const sas::SignalSetup& setup = served[0].setup;
  ASSERT_EQ(setup.serving_phases.size(), 1u);
  EXPECT_EQ(setup.serving_phases[0], std::vector<int>{3});
  EXPECT_EQ(setup.phase_min_s, (std::vector<double>{10, 3, 17, 5}));
  EXPECT_EQ(setup.phase_max_s, (std::vector<double>{30, 3, 37, 10}));
  EXPECT_EQ(setup.coordinated_phase, 3);
}

TEST(ServedApproach, APhaseWithOneOfTheApproachsMovementsRedDoesNotServeIt) {
  const std::vector<Served> served = served_of(with_closing_phase("GGr"));
  ASSERT_EQ(served.size(), 1u);
  ASSERT_EQ(served[0].setup.serving_phases.size(), 1u);
  EXPECT_TRUE(served[0].setup.serving_phases[0].empty());
}

TEST(ServedApproach, ALaneWhoseMovementsTheActuatedGreenLeavesRedIsNotAdvised) {
  // Lane 2 of the approach turns only in the closing phase, as the protected lefts beside the
  // actuated through lanes at Towne Rd / Montrose Pkwy do.
  std::string text = with_closing_phase("rrG");
  const std::string axis = R"({ state = "GGG", min_s = 10)";
  text.replace(text.find(axis), axis.size(), R"({ state = "GGr", min_s = 10)");
  const sim::Scenario sc = sim::io::load_scenario_text(text, "widening.toml");
  const sim::Network net = sim::describe_network(sc);
  const std::vector<Served> served = discover(sc, net);
  ASSERT_EQ(served.size(), 1u);
  EXPECT_EQ(served[0].unserved_lanes, std::vector<int>{net.lane("in", 2)});
  EXPECT_TRUE(served_of(with_closing_phase("rrG"))[0].unserved_lanes.empty()) << "GGG serves every lane";
}

TEST(ServedApproach, EachMovementKnowsThePhasesThatShowItGreen) {
  // Movement 2 is green again in the closing phase (3); movements 0 and 1 only in the actuated
  // green, so the approach as a whole has no other green.
  const std::vector<Served> served = served_of(with_closing_phase("rrG"));
  ASSERT_EQ(served.size(), 1u);
  const sas::SignalSetup& setup = served[0].setup;
  EXPECT_TRUE(setup.serving_phases[0].empty());
  EXPECT_EQ(setup.movement_actuated, (std::vector<bool>{true, true, true}));
  ASSERT_EQ(setup.movement_phases.size(), 3u);
  EXPECT_TRUE(setup.movement_phases[0].empty());
  EXPECT_TRUE(setup.movement_phases[1].empty());
  EXPECT_EQ(setup.movement_phases[2], std::vector<int>{3});
}

}  // namespace
}  // namespace sasim::study
