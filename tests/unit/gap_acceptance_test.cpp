// Permissive movements: a vehicle on a movement that yields waits at its line while a priority
// vehicle is within the critical gap of the conflict, and goes once the stream has passed.
#include <gtest/gtest.h>

#include <string>

#include "sim/io/scenario_file.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

// A T junction: the main road W -> C -> E, a side road S -> C joining it. The main stream runs
// 2 s apart from t = 0 to 60 s; one side vehicle arrives at the junction at about 25 s.
std::string t_junction(bool yields, const std::string& period_s = "2.0", const std::string& side_via = "") {
  std::string s = R"(
[run]
duration_s = 150
seed = 1
[[nodes]]
id = "W"
x_m = -300
[[nodes]]
id = "C"
[[nodes]]
id = "E"
x_m = 300
[[nodes]]
id = "S"
y_m = -300
[[links]]
id = "WC"
from = "W"
to = "C"
length_m = 300
speed_mps = 13.89
[[links]]
id = "SC"
from = "S"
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
[[connections]]
from = "SC"
to = "CE"
dir = "r"
)";
  s += side_via;
  if (yields) s += "yields_to = [\"WC_0>CE_0\"]\n";
  s += R"(
[[vehicle_types]]
id = "car"
sigma = 0.0
speed_factor_dev = 0.0
[[routes]]
id = "main"
links = ["WC", "CE"]
[[routes]]
id = "side"
links = ["SC", "CE"]
[[flows]]
id = "m"
type = "car"
from = "WC"
period_s = PERIOD
end_s = 60
routes = "main"
[[vehicles]]
id = "side"
type = "car"
route = "side"
depart_s = 2
)";
  s.replace(s.find("PERIOD"), 6, period_s);
  return s;
}

struct SideTrace {
  double waited_s = 0;    // steps the side vehicle stood still at its line
  double crossed_s = -1;  // when it entered CE
  double max_stop_pos_m = 0;
};

SideTrace run(bool yields, const std::string& period_s = "2.0", const std::string& side_via = "") {
  const Scenario sc = io::load_scenario_text(t_junction(yields, period_s, side_via), "t.toml");
  RunOptions ro;
  Simulation sim(sc, ro);
  SideTrace tr;
  const std::uint64_t side_key = VehicleKey::of_listed(0);
  while (!sim.done()) {
    sim.step();
    for (const auto& r : sim.probe().rows) {
      if (r.key != side_key) continue;
      if (sim.lanes()[static_cast<std::size_t>(r.lane)].id == "SC_0") {
        if (r.speed_mps < 0.1 && r.pos_m > 290) {
          tr.waited_s += 1;
          tr.max_stop_pos_m = std::max(tr.max_stop_pos_m, r.pos_m);
        }
      } else if (tr.crossed_s < 0) {
        tr.crossed_s = static_cast<double>(sim.next_step() - 1);
      }
    }
  }
  return tr;
}

TEST(GapAcceptance, SideVehicleWaitsForTheMainStreamToPass) {
  const SideTrace tr = run(true);
  EXPECT_GT(tr.waited_s, 20) << "it should have waited at the line while the stream passed";
  // The stream's last vehicle departs at 58 s and needs about 23 s to the junction.
  EXPECT_GT(tr.crossed_s, 75);
  EXPECT_LT(tr.crossed_s, 100);
  // It stops just short of its line, as at SUMO's minor links.
  EXPECT_GT(tr.max_stop_pos_m, 299.8);
  EXPECT_LT(tr.max_stop_pos_m, 300.0);
}

TEST(GapAcceptance, WithoutYieldingItMergesIntoTheStream) {
  const SideTrace tr = run(false);
  EXPECT_GT(tr.crossed_s, 0);
  EXPECT_LT(tr.crossed_s, 50);
}

// The gap is judged on time windows (MSLink::blockedByFoe): the side vehicle, starting from its
// line, needs (20 m via + 5 m) / mean(2.6, 10.8 m/s) = 3.7 s to clear a 20 m via, plus the 1 s
// look-ahead. Main vehicles 4.5 s apart never leave that much room; 9 s apart they do.
const std::string kSideVia = "via_length_m = 20\nvia_speed_mps = 13.89\n";

TEST(GapAcceptance, NoGapShorterThanTheOwnWindowPlusLookahead) {
  const SideTrace tr = run(true, "4.5", kSideVia);
  // The stream's last vehicle (departing at 58.5 s) reaches the junction at about 80 s.
  EXPECT_GT(tr.crossed_s, 78);
  EXPECT_LT(tr.crossed_s, 100);
}

TEST(GapAcceptance, AGapLongerThanTheWindowIsTaken) {
  const SideTrace tr = run(true, "9.0", kSideVia);
  EXPECT_GT(tr.crossed_s, 0);
  EXPECT_LT(tr.crossed_s, 50);
}

}  // namespace
}  // namespace sasim::sim
