// Keeping junctions clear (sim/include/sim/junction_blocking.h) on hand-made look-aheads; the
// whole mechanism against SUMO is tests/data/sumo/keep_clear.
#include "sim/junction_blocking.h"

#include <gtest/gtest.h>

namespace sasim::sim {
namespace {

constexpr double kLengthWithGap_m = 7.5;
constexpr double kLength_m = 5.0;

TEST(SpaceTillLastStanding, UpToTheRearmostHaltingVehicleLessTheMovingOnesBehindIt) {
  bool halting = false;
  // Rear first: a moving car (7.5 m with its gap), then a halting one whose back is at 40 m.
  const double space = space_till_last_standing_m(100.0, {{20.0, 5.0, 10.0, 7.5}, {40.0, 0.0, 0.0, 7.5}}, halting);
  EXPECT_TRUE(halting);
  EXPECT_DOUBLE_EQ(space, 40.0 - 7.5);
  halting = false;
  EXPECT_DOUBLE_EQ(space_till_last_standing_m(100.0, {{20.0, 5.0, 10.0, 7.5}}, halting), 100.0 - 7.5);
  EXPECT_FALSE(halting);
}

// A vehicle 30 m before a junction: the link onto the via, then the link out of it onto a lane.
std::vector<LinkAhead> junction_ahead(double space_beyond_m, bool halting_beyond, bool keep_clear) {
  LinkAhead entry;
  entry.has_via = true;
  entry.keep_clear = keep_clear;
  entry.dist_m = 30.0;
  entry.v_pass_mps = 10.0;
  entry.v_wait_mps = 4.0;
  entry.lane_length_m = 15.0;
  entry.space_m = 15.0;
  LinkAhead exit;
  exit.exit = true;
  exit.dist_m = 45.0;
  exit.v_pass_mps = 10.0;
  exit.v_wait_mps = 6.0;
  exit.lane_length_m = 100.0;
  exit.space_m = space_beyond_m;
  exit.halting_on_lane = halting_beyond;
  exit.lane_empty = false;
  return {entry, exit};
}

TEST(RewindLinkRequests, NoRoomBeyondAJunctionWithFoesWithdrawsTheRequests) {
  std::vector<LinkAhead> items = junction_ahead(4.0, true, true);
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 11.0, false), 0);
  // The via's space does not count at a junction kept clear; the space beyond is carried back.
  EXPECT_DOUBLE_EQ(items[0].available_m, 4.0);
  EXPECT_FALSE(items[0].request);
  EXPECT_FALSE(items[1].request);
  EXPECT_DOUBLE_EQ(items[0].v_pass_mps, 4.0);
  bool waits = false;
  EXPECT_DOUBLE_EQ(link_approach_speed_mps(items, 10.0, waits), 4.0);
  EXPECT_TRUE(waits);
}

TEST(RewindLinkRequests, RoomForTheVehicleAndThoseAheadOfItLetsItGo) {
  std::vector<LinkAhead> items = junction_ahead(20.0, true, true);
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 11.0, false), -1);
  EXPECT_TRUE(items[0].request);
  // Two vehicles ahead on the own lane take 15 m of those 20.
  items = junction_ahead(20.0, true, true);
  EXPECT_EQ(rewind_link_requests(items, 15.0, kLengthWithGap_m, kLength_m, 11.0, false), 0);
}

TEST(RewindLinkRequests, OnlyJunctionsWithFoesAndOnlyBehindAHaltingVehicle) {
  std::vector<LinkAhead> items = junction_ahead(4.0, true, false);  // no foes: it may wait on the via
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 11.0, false), -1);
  items = junction_ahead(4.0, false, true);  // the queue beyond still moves
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 11.0, false), -1);
}

TEST(RewindLinkRequests, TooCloseToBrakeKeepsTheRequestButNotThePassSpeed) {
  std::vector<LinkAhead> items = junction_ahead(4.0, true, true);
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 30.0, false), 0);
  EXPECT_TRUE(items[0].request);
  EXPECT_DOUBLE_EQ(items[0].v_pass_mps, 4.0);
  // The exit link follows a link still requested: it keeps its request (always leave a junction entered).
  EXPECT_TRUE(items[1].request);
  bool waits = true;
  EXPECT_DOUBLE_EQ(link_approach_speed_mps(items, 10.0, waits), 6.0);
  EXPECT_FALSE(waits);
}

TEST(RewindLinkRequests, AVehicleOnTheViaNeverGivesUpItsWayOut) {
  LinkAhead exit = junction_ahead(4.0, true, true)[1];
  exit.keep_clear = true;  // as if the link out were kept clear too
  std::vector<LinkAhead> items{exit};
  EXPECT_EQ(rewind_link_requests(items, 0.0, kLengthWithGap_m, kLength_m, 11.0, true), -1);
  EXPECT_TRUE(items[0].request);
}

}  // namespace
}  // namespace sasim::sim
