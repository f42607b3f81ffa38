// The gap decision of a yielding movement on time windows (sim/link_gap.h, SUMO's
// MSLink::blockedByFoe and the windows planMoveInternal registers).
#include "sim/link_gap.h"

#include <gtest/gtest.h>

namespace sasim::sim {
namespace {

constexpr double kDt = 1.0;

TEST(LinkGap, MinimalArrivalTimeAcceleratesThenHolds) {
  // Cruising: distance over speed.
  EXPECT_DOUBLE_EQ(minimal_arrival_time_s(30.0, 10.0, 10.0, 2.6, 4.5), 3.0);
  // From a stop to 2.6 m/s in 1 s (1.3 m), the other 8.7 m at 2.6 m/s; whole milliseconds.
  EXPECT_DOUBLE_EQ(minimal_arrival_time_s(10.0, 0.0, 2.6, 2.6, 4.5), 4.346);
  // Arriving before reaching the arrival speed: sqrt(2 a d) / a.
  EXPECT_DOUBLE_EQ(minimal_arrival_time_s(1.0, 0.0, 2.6, 2.6, 4.5), 0.877);
  // At the line already, and standing with no speed to arrive with (the halting speed).
  EXPECT_DOUBLE_EQ(minimal_arrival_time_s(0.0, 5.0, 5.0, 2.6, 4.5), 0.0);
  EXPECT_DOUBLE_EQ(minimal_arrival_time_s(5.0, 0.0, 0.0, 2.6, 4.5), 50.0);
}

TEST(LinkGap, LeaveTimeIsLinkPlusLengthAtTheMeanSpeed) {
  EXPECT_DOUBLE_EQ(link_leave_time_s(2.0, 10.0, 14.0, 20.0, 5.0), 4.083);
  EXPECT_DOUBLE_EQ(speed_after_distance_mps(32.85, 2.6, 2.6, 22.22), std::sqrt(2 * 32.85 * 2.6 + 2.6 * 2.6));
  EXPECT_DOUBLE_EQ(speed_after_distance_mps(500.0, 2.6, 2.6, 22.22), 22.22);
}

TEST(LinkGap, WindowOfAVehicleStartingAtItsLine) {
  // Standing 0.1 m short of the line of a 32.85 m via (signal 6's left turn at Montgomery),
  // planning 2.6 m/s: it arrives after 0.038 s and clears the via with its 5 m after 4.791 s.
  const KraussParams kp;
  const LinkWindow w = approach_window(0.1, 2.6, 2.6, 0.0, false, 32.85, 22.22, 5.0, kp, kDt);
  EXPECT_DOUBLE_EQ(w.arrival_s, 0.038);
  EXPECT_DOUBLE_EQ(w.leave_s, 4.791);
  EXPECT_TRUE(w.will_pass);
  EXPECT_FALSE(approach_window(0.1, 0.0, 0.0, 0.0, false, 32.85, 22.22, 5.0, kp, kDt).will_pass);
}

TEST(LinkGap, AMinorVehicleFarFromTheLinePlansToArriveSlower) {
  // 50 m away at 13 m/s: with priority it keeps its speed; without, it plans as if braking to
  // what it could stop from within the visibility distance, so it arrives and leaves later.
  const KraussParams kp;
  const LinkWindow major = approach_window(50.0, 13.0, 13.0, 13.0, true, 0.0, 13.89, 5.0, kp, kDt);
  const LinkWindow minor = approach_window(50.0, 13.0, 13.0, 13.0, false, 0.0, 13.89, 5.0, kp, kDt);
  EXPECT_DOUBLE_EQ(major.arrival_s, 3.846);
  EXPECT_GT(minor.arrival_s, major.arrival_s);
  EXPECT_GT(minor.leave_s - minor.arrival_s, major.leave_s - major.arrival_s);
  // Within the visibility distance it sees the foes and need not slow down.
  const LinkWindow near = approach_window(4.0, 4.0, 4.0, 4.0, false, 0.0, 13.89, 5.0, kp, kDt);
  EXPECT_DOUBLE_EQ(near.arrival_s, 1.0);
}

TEST(LinkGap, BlockedByFoeWhenTheWindowsOverlap) {
  const double arrival = 1.0, leave = 5.0;
  // Gone before the own arrival: free.
  EXPECT_FALSE(blocked_by_foe({0.0, 0.9, true}, arrival, leave));
  // Arriving after the own leave time plus the 1 s look-ahead: free; at exactly that time: not.
  EXPECT_FALSE(blocked_by_foe({6.001, 7.0, true}, arrival, leave));
  EXPECT_TRUE(blocked_by_foe({6.0, 7.0, true}, arrival, leave));
  // Anything in between blocks.
  EXPECT_TRUE(blocked_by_foe({2.0, 3.0, true}, arrival, leave));
  EXPECT_TRUE(blocked_by_foe({0.0, 1.0, true}, arrival, leave));
  // A foe that does not request the link (it stops before it) never blocks.
  EXPECT_FALSE(blocked_by_foe({2.0, 3.0, false}, arrival, leave));
  // A longer look-ahead widens the own window.
  EXPECT_TRUE(blocked_by_foe({6.5, 7.0, true}, arrival, leave, 2.0));
}

}  // namespace
}  // namespace sasim::sim
