// Simulation::next_signal, what the advisory hosts ask of a vehicle each step: the next signalised
// stop line on its route, the distance to it and the movement (link index) it takes there, as
// SUMO's Vehicle::getNextTLS reports them.
#include <gtest/gtest.h>

#include <string>

#include "sim/io/scenario_file.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

// A single lane widening to two lanes before signal B; only lane 1 of the wide link leads on
// (movement 3 of the signal), so a vehicle inserted on lane 0 has to change lanes first.
const char* const kWidening = R"(
[run]
duration_s = 60
seed = 1
[[nodes]]
id = "A"
[[nodes]]
id = "B"
x_m = 300
[[nodes]]
id = "C"
x_m = 500
[[links]]
id = "in"
from = "A"
to = "B"
length_m = 300
speed_mps = 13.89
lanes = 2
[[links]]
id = "out"
from = "B"
to = "C"
length_m = 200
speed_mps = 13.89
[[connections]]
from = "in"
from_lane = 1
to = "out"
signal = "B"
link_index = 3
dir = "s"
[[signals]]
id = "B"
phases = [
  { state = "rrrG", duration_s = 27 },
  { state = "rrry", duration_s = 3 },
  { state = "rrrr", duration_s = 30 },
]
[[vehicle_types]]
id = "car"
sigma = 0
[[routes]]
id = "r"
links = ["in", "out"]
[[vehicles]]
id = "v"
type = "car"
route = "r"
depart_s = 0
depart_lane = 0
)";

TEST(NextSignal, AVehicleStillToChangeLanesGetsTheSignalAndMovementOfTheLaneThatLeadsOn) {
  const Scenario sc = io::load_scenario_text(kWidening, "widening.toml");  // the simulation keeps a reference
  Simulation sim(sc, RunOptions{});
  sim.step();  // inserted on lane 0; lane changes come before insertion in a step
  const std::vector<VehicleView> vs = sim.vehicles();
  ASSERT_EQ(vs.size(), 1u);
  ASSERT_EQ(vs[0].lane, sim.network().lane("in", 0)) << "the case needs the vehicle on the lane that does not lead on";
  const NextSignal next = sim.next_signal(vs[0].slot, 1000.0);
  EXPECT_EQ(next.signal, sim.signal_index("B"));
  EXPECT_EQ(next.link_index, 3);
  EXPECT_NEAR(next.distance_m, 300.0 - vs[0].pos_m, 1e-9);
  // Beyond the horizon there is none.
  const NextSignal far = sim.next_signal(vs[0].slot, 100.0);
  EXPECT_EQ(far.signal, -1);
  EXPECT_EQ(far.link_index, -1);
}

}  // namespace
}  // namespace sasim::sim
