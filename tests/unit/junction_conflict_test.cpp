// Where vias cross and how fast a vehicle may go towards a foe still short of the crossing point
// (sim/junction_conflict.h: MSLink::setRequestInformation, MSVehicle::adaptToJunctionLeader).
#include "sim/junction_conflict.h"

#include <gtest/gtest.h>

namespace sasim::sim {
namespace {

constexpr double kDt = 1.0;

TEST(JunctionConflict, SegmentsMeetWhereTheyCross) {
  Point2 at;
  ASSERT_TRUE(segments_meet({0, 0}, {10, 0}, {4, -3}, {4, 5}, at));
  EXPECT_DOUBLE_EQ(at.x, 4.0);
  EXPECT_DOUBLE_EQ(at.y, 0.0);
  // Short of each other, parallel, or touching only beyond an end: no crossing.
  EXPECT_FALSE(segments_meet({0, 0}, {10, 0}, {4, 1}, {4, 5}, at));
  EXPECT_FALSE(segments_meet({0, 0}, {10, 0}, {0, 1}, {10, 1}, at));
  EXPECT_FALSE(segments_meet({0, 0}, {10, 0}, {11, -1}, {11, 1}, at));
  // Ending in the same point, they meet there.
  ASSERT_TRUE(segments_meet({0, 0}, {10, 0}, {10, 5}, {10, 0}, at));
  EXPECT_DOUBLE_EQ(at.x, 10.0);
  // On one line, they meet in the middle of their overlap.
  ASSERT_TRUE(segments_meet({0, 0}, {10, 0}, {6, 0}, {14, 0}, at));
  EXPECT_DOUBLE_EQ(at.x, 8.0);
}

TEST(JunctionConflict, IntersectionsAreDistancesAlongTheShape) {
  // An L-shaped shape, 10 m east then 10 m north: the line x = 5 crosses its first leg 5 m along
  // it, the line y = 4 its second leg 14 m along.
  const std::vector<Point2> shape{{0, 0}, {10, 0}, {10, 10}};
  const std::vector<double> a = intersections_at_lengths(shape, {{5, -1}, {5, 20}});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0], 5.0);
  const std::vector<double> b = intersections_at_lengths(shape, {{-1, 4}, {20, 4}});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0], 14.0);
  EXPECT_TRUE(intersections_at_lengths(shape, {{20, 0}, {30, 0}}).empty());
}

TEST(JunctionConflict, CrossingPointMovesBackByHalfTheFoesWidth) {
  // The minor_gap junction: two straight 11.2 m shapes crossing in their middles, each lane
  // 15 m long. The crossing lies 5.6 m along each shape, 1.6 m earlier for the other's width,
  // in lane positions 4 x 15 / 11.2 m: 9.642857... m of each via lie beyond it.
  const ViaGeometry side{{{298.4, 204.0}, {298.4, 192.8}}, 15.0, 3.2};
  const ViaGeometry main{{{292.8, 198.4}, {304.0, 198.4}}, 15.0, 3.2};
  const CrossingLengths x = crossing_lengths(side, main);
  ASSERT_TRUE(x.crosses);
  EXPECT_NEAR(x.behind_m, 15.0 - 4.0 * 15.0 / 11.2, 1e-12);
  EXPECT_NEAR(x.foe_behind_m, 15.0 - 4.0 * 15.0 / 11.2, 1e-12);
  // A wider foe moves the own crossing point back further.
  const ViaGeometry wide_main{main.shape, 15.0, 5.0};
  EXPECT_GT(crossing_lengths(side, wide_main).behind_m, x.behind_m);
  // Vias that do not meet have no crossing.
  const ViaGeometry apart{{{400, 204}, {400, 192.8}}, 15.0, 3.2};
  EXPECT_FALSE(crossing_lengths(side, apart).crosses);
}

TEST(JunctionConflict, LeaderOverlappingThePathStopsTheVehicleBeforeTheJunction) {
  const KraussParams kp;
  // Gap < 0, the crossing not to be approached (-1): stop 0.1 m short of the junction, 6 m ahead.
  const double v = junction_leader_speed_mps(kp, 8.0, -1.0, 0.0, 4.5, 6.0, -1.0, 2.5, kDt);
  EXPECT_DOUBLE_EQ(v, stop_speed_mps(kp, 8.0, 6.0 - kPositionEps_m, kDt));
}

TEST(JunctionConflict, MayDriveUpToTheCrossingBehindALeaderCrossingIt) {
  const KraussParams kp;
  // Standing 0.1 m before the line, the crossing 5.46 m ahead, a fast foe 0.08 m clear of the path.
  const double gap = 0.08, dtc = 5.46, min_gap = 2.5;
  const double follow = follow_speed_mps(kp, 0.0, gap, 13.89, 4.5, kDt);
  const double v = junction_leader_speed_mps(kp, 0.0, gap, 13.89, 4.5, 0.1, dtc, min_gap, kDt);
  // Never slower than following it, never beyond stopping min_gap short of the crossing.
  EXPECT_GE(v, follow);
  EXPECT_LE(v, std::max(follow, stop_speed_mps(kp, 0.0, dtc - min_gap, kDt)));
  // A foe crossing slowly holds the vehicle back more than a fast one.
  const double slow = junction_leader_speed_mps(kp, 6.0, gap, 1.0, 4.5, 8.0, dtc, min_gap, kDt);
  const double fast = junction_leader_speed_mps(kp, 6.0, gap, 13.89, 4.5, 8.0, dtc, min_gap, kDt);
  EXPECT_LE(slow, fast);
  // Driving up to the crossing point: it arrives no sooner than the slow leader has left it
  // (leaderDistToCrossing / leader speed), at the mean of the old and new speed at most.
  const double leader_past_s = (dtc - gap) / 1.0;
  const double v_final = std::max(6.0, 2.0 * (dtc - min_gap) / leader_past_s - 6.0);
  EXPECT_LE(slow, std::max(follow_speed_mps(kp, 6.0, gap, 1.0, 4.5, kDt), 6.0 + (v_final - 6.0) / leader_past_s));
}

}  // namespace
}  // namespace sasim::sim
