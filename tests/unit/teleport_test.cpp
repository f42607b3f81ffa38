// Taking stuck vehicles off and moving them on out of sight (sim/teleport.h, SUMO 1.15's
// MSLane::executeMovements and MSVehicleTransfer); the whole behaviour is checked against SUMO
// in the reference case tests/data/sumo/teleport.
#include "sim/teleport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <pugixml.hpp>
#include <vector>

#include "sim/io/sumo_import.h"
#include "sim/world.h"

namespace sasim::sim {
namespace {

TEST(Teleport, OnlyAVehicleHaltingLongerThanTheLimitIsStuck) {
  EXPECT_FALSE(stuck_too_long(300.0, 300.0));  // strictly longer
  EXPECT_TRUE(stuck_too_long(301.0, 300.0));
  EXPECT_FALSE(stuck_too_long(299.0, 300.0));
  EXPECT_FALSE(stuck_too_long(10000.0, 0.0));  // off
  EXPECT_TRUE(stuck_too_long(kTimeToTeleport_s + 1.0, kTimeToTeleport_s));
}

TEST(Teleport, ReasonsAsSumoNamesThem) {
  EXPECT_EQ(teleport_reason(false, true), TeleportReason::wrong_lane);
  EXPECT_EQ(teleport_reason(false, false), TeleportReason::wrong_lane);
  EXPECT_EQ(teleport_reason(true, false), TeleportReason::yield);  // a minor link or a red light
  EXPECT_EQ(teleport_reason(true, true), TeleportReason::jam);
}

TEST(Teleport, EdgeMeanSpeedCountsAnEmptyLaneOnceAtItsLimit) {
  // Two vehicles at 2 and 4 m/s on one lane, the other lane empty with a 13.89 m/s limit:
  // (2 * 3 + 1 * 13.89) / 3.
  const std::vector<LaneSpeeds> lanes{{2, 6.0, 13.89}, {0, 0.0, 13.89}};
  EXPECT_DOUBLE_EQ(edge_mean_speed_mps(lanes), (6.0 + 13.89) / 3.0);
  EXPECT_DOUBLE_EQ(edge_mean_speed_mps(std::vector<LaneSpeeds>{{0, 0.0, 22.22}}), 22.22);
  EXPECT_DOUBLE_EQ(edge_mean_speed_mps(std::vector<LaneSpeeds>{{3, 0.0, 22.22}}), 0.0);  // a standing queue
}

TEST(Teleport, MovesOnAfterTheLinksTravelTimeAtLeastOneMetrePerSecond) {
  // A standing queue on 30 m: 30 s at the minimum speed; a free 100 m link at 12.5 m/s: 8 s.
  EXPECT_DOUBLE_EQ(teleport_proceed_s(316.0, 30.0, 0.0), 346.0);
  EXPECT_DOUBLE_EQ(teleport_proceed_s(316.0, 100.0, 12.5), 324.0);
  // Whole milliseconds, as SUMO's TIME2STEPS rounds.
  EXPECT_DOUBLE_EQ(teleport_proceed_s(0.0, 10.0, 3.0), 3.333);
}

/// The reference case: three vehicles halt at red lights for more than 300 s.
Simulation::Counters run_teleport_case(double time_to_teleport_s, std::vector<TripRecord>* trips = nullptr) {
  const std::filesystem::path dir = std::filesystem::path(SASIM_TEST_DATA_DIR) / "sumo" / "teleport";
  const io::SumoImport imp = io::import_sumo(io::read_sumocfg(dir / "run.sumocfg"));
  RunOptions ro;
  ro.rng = RngMode::sumo;
  ro.merge = MergeModel::none;
  ro.time_to_teleport_s = time_to_teleport_s;
  Simulation sim(imp.scenario, ro);
  sim.run();
  if (trips) *trips = sim.trips();
  return sim.counters();
}

TEST(Teleport, CountsByReasonAsSumosStatistics) {
  const std::filesystem::path stats =
      std::filesystem::path(SASIM_TEST_DATA_DIR) / "sumo" / "teleport" / "run.statistics.xml";
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(stats.c_str()));
  const pugi::xml_node t = doc.child("statistics").child("teleports");
  const Simulation::Counters c = run_teleport_case(kTimeToTeleport_s);
  EXPECT_EQ(c.teleports_jam, t.attribute("jam").as_int());
  EXPECT_EQ(c.teleports_yield, t.attribute("yield").as_int());
  EXPECT_EQ(c.teleports_wrong_lane, t.attribute("wrongLane").as_int());
  EXPECT_EQ(c.teleports_jam + c.teleports_yield + c.teleports_wrong_lane, t.attribute("total").as_int());
  EXPECT_EQ(c.teleporting, 0);
}

TEST(Teleport, OffKeepsEveryVehicleInItsQueue) {
  std::vector<TripRecord> on, off;
  const Simulation::Counters c_off = run_teleport_case(0.0, &off);
  run_teleport_case(kTimeToTeleport_s, &on);
  EXPECT_EQ(c_off.teleports_jam + c_off.teleports_yield + c_off.teleports_wrong_lane, 0);
  // Teleported, the queue's first vehicle arrives before the light turns green at t = 420; kept in
  // its queue, no vehicle does.
  const auto first_arrival = [](const std::vector<TripRecord>& trips) {
    double first = 1e9;
    for (const TripRecord& t : trips) first = std::min(first, t.arrival_s);
    return first;
  };
  EXPECT_LT(first_arrival(on), 420.0);
  EXPECT_GT(first_arrival(off), 420.0);
}

}  // namespace
}  // namespace sasim::sim
