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
  EXPECT_TRUE(blocked_by_foe({6.5, 7.0, true}, arrival, leave, {}, 2.0));
}

TEST(LinkGap, ImpatienceGrowsWithTheTimeWaited) {
  EXPECT_DOUBLE_EQ(impatience(90.0, 180.0), 0.5);
  EXPECT_DOUBLE_EQ(impatience(0.0, 180.0), 0.0);
  EXPECT_DOUBLE_EQ(impatience(400.0, 180.0), 1.0);  // at most 1
  EXPECT_DOUBLE_EQ(impatience(50.0, 0.0), 0.0);     // turned off
  EXPECT_DOUBLE_EQ(impatience(36.0), 0.2);          // SUMO's default of 180 s
}

TEST(LinkGap, FoeArrivalIfItBrakedForAnImpatientVehicle) {
  // A foe 58.77 m away at 13.89 m/s (arriving at 4.231 s) can stop at 0.6 x 4.5 m/s^2 (35.7 m)
  // within the way it has left, 58.77 m and 0.8 s more at 13.89 m/s counted back from SIMSTEP
  // (1 s) to the own arrival (0.2 s): it arrives 30 s later.
  const LinkWindow far{4.231, 5.67, true, 58.77, 4.5};
  EXPECT_DOUBLE_EQ(foe_arrival_braking_s(0.2, far, 0.6, kDt), 34.231);
  // Both arrive within the same step: the foe's planned arrival.
  EXPECT_DOUBLE_EQ(foe_arrival_braking_s(4.1, far, 0.6, kDt), 4.231);
  // A foe 20 m away arriving at 1.5 s cannot stop at 2.25 m/s^2: it arrives x later, where the
  // way it saves braking from the own arrival (0.5 s) to its planned arrival, m dt^2 / 2, is the
  // way it drives past that time still braking: (v - m dt) x - m x^2 / 2.
  const LinkWindow near{1.5, 3.0, true, 20.0, 4.5};
  const double x = foe_arrival_braking_s(0.5, near, 0.5, kDt) - 1.5;
  const double m = 2.25, dt = 1.0, v = 20.0 / 1.5;
  EXPECT_GT(x, 0.0);
  EXPECT_NEAR((v - m * dt) * x - m * x * x / 2.0, m * dt * dt / 2.0, 0.5e-3 * v);  // x in whole ms
}

TEST(LinkGap, AnImpatientVehicleCountsOnFoesBrakingForIt) {
  const double arrival = 0.2, leave = 3.6;  // own window, 4.6 s with the look-ahead
  const LinkWindow foe{4.231, 5.67, true, 58.77, 4.5};
  EXPECT_TRUE(blocked_by_foe(foe, arrival, leave));
  // Barely impatient: the foe could not stop at 1 % of its deceleration; it still blocks.
  EXPECT_TRUE(blocked_by_foe(foe, arrival, leave, {0.01, 100.0}));
  // After 108 s of waiting (0.6): 0.4 x 4.231 + 0.6 x 34.231 = 22.231 s, past the window.
  EXPECT_FALSE(blocked_by_foe(foe, arrival, leave, {0.6, 100.0}));
  // Impatience does not help a vehicle that would arrive after the foe.
  EXPECT_TRUE(blocked_by_foe(foe, 4.3, 7.6, {1.0, 100.0}));
}

}  // namespace
}  // namespace sasim::sim
