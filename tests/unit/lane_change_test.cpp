// The LC2013 lane-change model (sim/lane_change.h): SUMO 1.15's numbers from earlier checks,
// hand-worked cases for each rule, and SUMO 1.15 runs (tests/data/sumo/lc_*) whose recorded
// trajectories are fed back through the pure functions: they must make the same changes (time,
// vehicle, lanes, reason) as SUMO's lanechange-output records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "sim/lane_change.h"

namespace sasim::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDt = 1.0;

/// SUMO's default passenger car without dawdling.
LcVehicle car(int id, double pos_m, double speed_mps, double lane_limit_mps = 13.89, double lane_length_m = 1000) {
  LcVehicle v;
  v.id = id;
  v.pos_m = pos_m;
  v.speed_mps = speed_mps;
  v.cf.sigma = 0;
  v.cf.max_speed_mps = 55.55;
  v.lane_length_m = lane_length_m;
  v.lane_speed_limit_mps = lane_limit_mps;
  v.lane_max_speed_mps = std::min(lane_limit_mps, v.cf.max_speed_mps);
  return v;
}

LcNeighbour neighbour(const LcVehicle& v, double gap_m) {
  LcNeighbour n;
  n.present = true;
  n.v = v;
  n.gap_m = gap_m;
  return n;
}

/// A straight edge of `lanes` lanes at the end of the route: every lane is a best lane.
std::vector<BestLane> straight(int lanes, double length_m) {
  RouteEdge e;
  e.length_m = length_m;
  e.lanes.resize(static_cast<std::size_t>(lanes));
  return best_lanes({e}, 0);
}

/// A change by `offset` from `lane` of an edge described by `best`, no neighbours yet.
LcSituation situation(const std::vector<BestLane>& best, int lane, int offset, const LcVehicle& ego) {
  LcSituation s;
  s.lane_offset = offset;
  s.best = &best;
  s.lane_index = lane;
  s.ego = ego;
  s.neigh_lane_max_speed_mps = ego.lane_max_speed_mps;
  return s;
}

// --------------------------------------------------------------------------- parameters, names

TEST(LaneChangeParams, DefaultsAreSumo115s) {
  const LaneChangeParams p;
  EXPECT_EQ(p.strategic, 1.0);
  EXPECT_EQ(p.cooperative, 1.0);
  EXPECT_EQ(p.speed_gain, 1.0);
  EXPECT_EQ(p.keep_right, 1.0);
  EXPECT_EQ(p.assertive, 1.0);
  EXPECT_EQ(p.lookahead_left, 2.0);
  EXPECT_EQ(p.speed_gain_right, 0.1);
  EXPECT_EQ(p.overtake_right, 0.0);
  EXPECT_EQ(p.keep_right_acceptance_time_s, -1.0);
  EXPECT_TRUE(validate(p).empty());
}

TEST(LaneChangeParams, ValidateNamesTheField) {
  LaneChangeParams p;
  p.assertive = 0;
  p.overtake_right = 0.3;
  const auto e = validate(p);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].rfind("lcAssertive:", 0), 0u) << e[0];
  EXPECT_EQ(e[1].rfind("lcOvertakeRight:", 0), 0u) << e[1];
}

TEST(LaneChangeReason, SumosNamesInBitOrder) {
  EXPECT_EQ(lane_change_reason(lca::kLeft | lca::kStrategic | lca::kUrgent), "strategic|urgent");
  EXPECT_EQ(lane_change_reason(lca::kRight | lca::kSpeedGain), "speedGain");
  EXPECT_EQ(lane_change_reason(lca::kRight | lca::kKeepRight | lca::kAmBlockingLeader), "keepRight");
  EXPECT_EQ(lane_change_reason(lca::kLeft | lca::kCooperative | lca::kUrgent | lca::kMLeft), "cooperative|urgent");
  EXPECT_EQ(lane_change_reason(lca::kLeft | lca::kStrategic), "strategic");
}

// --------------------------------------------------------------------------- safety check (§1.4)

TEST(SecureGap, EulerBrakeGapDifference) {
  KraussParams cf;
  // 13.89 m/s behind a standing leader: brakeGap(13.89, 4.5, 1) = 14.67 + 13.89.
  EXPECT_NEAR(secure_gap_m(cf, 13.89, 0.0, 4.5, kDt), 3 * 13.89 - 4.5 * 6 + 13.89, 1e-12);
  // Equal speeds: only the headway term remains.
  EXPECT_NEAR(secure_gap_m(cf, 13.89, 13.89, 4.5, kDt), 13.89, 1e-12);
  // A leader that brakes harder than we do is assumed to brake at our rate... (max(b, bL))
  EXPECT_NEAR(secure_gap_m(cf, 13.89, 13.89, 9.0, kDt),
              brake_gap_m(13.89, 4.5, 1.0, kDt) - brake_gap_m(13.89, 9.0, 0.0, kDt), 1e-12);
  // ... and never as a negative gap.
  EXPECT_EQ(secure_gap_m(cf, 5.0, 20.0, 4.5, kDt), 0.0);
}

TEST(SecureGap, SumosPrintedSecureGapsOfTheOvertakeRun) {
  // tests/data/sumo/lc_overtake, first change: midF20 (18.27984 m/s) leaves truckF0 (15 m/s)
  // behind; SUMO printed origLeaderSecureGap = 28.3992.
  KraussParams cf;
  EXPECT_NEAR(secure_gap_m(cf, 18.27984, 15.0, 4.5, kDt), 28.3992, 1e-9);
}

TEST(ChangeBlocked, FollowerAndLeaderAgainstSecureGapOverAssertive) {
  const LaneChangeParams p;
  const LcVehicle ego = car(1, 500, 13.89);
  // Follower at 13.89 needs 13.89 m (headway) behind ego at 13.89.
  LcNeighbour f = neighbour(car(2, 0, 13.89), 13.88);
  EXPECT_EQ(change_blocked(1, ego, p, {}, f, kDt), lca::kBlockedByLeftFollower);
  f.gap_m = 13.89;
  EXPECT_EQ(change_blocked(1, ego, p, {}, f, kDt), 0);
  // The same vehicles to the right set the right-hand bit.
  f.gap_m = 1;
  EXPECT_EQ(change_blocked(-1, ego, p, {}, f, kDt), lca::kBlockedByRightFollower);
  // Leader standing 20 m ahead: ego needs 28.56 m.
  LcNeighbour l = neighbour(car(3, 600, 0.0), 20);
  EXPECT_EQ(change_blocked(-1, ego, p, l, {}, kDt), lca::kBlockedByRightLeader);
  // lcAssertive 2 halves the requirement: 20 >= 28.56 / 2.
  LaneChangeParams bold;
  bold.assertive = 2;
  EXPECT_EQ(change_blocked(-1, ego, bold, l, {}, kDt), 0);
  // Overlaps block at once.
  l.gap_m = -0.5;
  EXPECT_EQ(change_blocked(1, ego, bold, l, {}, kDt), lca::kBlockedByLeftLeader | lca::kOverlapping);
}

// --------------------------------------------------------------------------- bestLanes (§1.5)

/// SUMO check B: a 3-lane approach (592.8 m) whose lane 0 turns right onto B and whose lanes
/// 1, 2 go straight onto C (2 lanes, 500 m), for a vehicle bound for C.
std::vector<RouteEdge> approach_to_c(double c_occupancy_lane0_m = 0) {
  RouteEdge a;
  a.length_m = 592.8;
  a.lanes.resize(3);
  a.lanes[0].has_links = true;  // it leads to B, not along the route
  a.lanes[1].next_lanes = {0};
  a.lanes[2].next_lanes = {1};
  for (auto& l : a.lanes) {
    l.has_links = true;
    l.next_priority.assign(l.next_lanes.size(), true);
  }
  RouteEdge c;
  c.length_m = 500;
  c.lanes.resize(2);
  c.lanes[0].brutto_occupancy_m = c_occupancy_lane0_m;
  return {a, c};
}

TEST(BestLanes, LaneLeavingTheRouteKeepsItsOwnLengthAndPointsToTheBestLane) {
  const auto q = best_lanes(approach_to_c(), 0);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0].length_m, 592.8);  // it ends for this route at its own end
  EXPECT_EQ(q[0].best_lane_offset, 1);
  EXPECT_FALSE(q[0].allows_continuation);
  EXPECT_EQ(q[0].continuation_count, 1);
  EXPECT_TRUE(q[0].continuation_has_links);
  for (int i : {1, 2}) {
    EXPECT_EQ(q[static_cast<std::size_t>(i)].length_m, 592.8 + 500);
    EXPECT_EQ(q[static_cast<std::size_t>(i)].best_lane_offset, 0);
    EXPECT_EQ(q[static_cast<std::size_t>(i)].continuation_count, 2);
    EXPECT_FALSE(q[static_cast<std::size_t>(i)].continuation_has_links);  // C ends the network
  }
}

TEST(BestLanes, NextOccupationIsTheContinuationsBruttoLength) {
  auto q = best_lanes(approach_to_c(15.0), 0);
  EXPECT_EQ(q[1].next_occupation_m, 15.0);
  EXPECT_EQ(q[2].next_occupation_m, 0.0);
  EXPECT_EQ(q[0].next_occupation_m, 0.0);
  adapt_best_lanes_occupation(q[1], 7.5);
  EXPECT_EQ(q[1].occupation_m, 22.5);
}

TEST(BestLanes, TwoLanesAwayAddsOnlyTheConnectedLength) {
  // A 3-lane edge whose lane 2 alone continues onto a 1-lane edge; then a 2-lane edge.
  RouteEdge e0, e1, e2;
  e0.length_m = 300;
  e0.lanes.resize(3);
  e0.lanes[2].next_lanes = {0};
  e1.length_m = 100;
  e1.lanes.resize(1);
  e1.lanes[0].next_lanes = {0, 1};
  e2.length_m = 400;
  e2.lanes.resize(2);
  const auto q = best_lanes({e0, e1, e2}, 0);
  EXPECT_EQ(q[2].length_m, 800);
  EXPECT_EQ(q[2].best_lane_offset, 0);
  EXPECT_EQ(q[1].length_m, 300);
  EXPECT_EQ(q[1].best_lane_offset, 1);
  EXPECT_EQ(q[0].best_lane_offset, 2);
}

TEST(BestLanes, ForbiddenChangeTowardsTheBestLaneZeroesTheLength) {
  auto route = approach_to_c();
  route[0].lanes[0].may_change_left = false;
  const auto q = best_lanes(route, 0);
  EXPECT_EQ(q[0].length_m, 0);
}

TEST(BestLanes, LookAheadStopsAfterEightEdgesBeyond200m) {
  // Nine 100 m one-lane edges then a 2-lane edge whose lane 1 ends: too far to be seen.
  std::vector<RouteEdge> route;
  for (int i = 0; i < 9; ++i) {
    RouteEdge e;
    e.length_m = 100;
    e.lanes.resize(1);
    e.lanes[0].next_lanes = {0};
    route.push_back(e);
  }
  route[8].lanes[0].next_lanes = {0, 1};
  RouteEdge last;
  last.length_m = 50;
  last.lanes.resize(2);
  route.push_back(last);
  // The test "seen <= 8 || seenLength < 200" runs after each edge is added: the 9th edge (900 m)
  // still gets in, the 10th does not.
  const auto q = best_lanes(route, 0);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].length_m, 900);
  EXPECT_EQ(q[0].continuation_count, 9);
  // With a longer brake distance (fast vehicles) the lookahead reaches the 2-lane edge.
  const auto far = best_lanes(route, 1000);
  EXPECT_EQ(far[0].length_m, 950);
  EXPECT_EQ(far[0].continuation_count, 10);
}

// --------------------------------------------------------------------------- strategic

/// SUMO check B2: a vehicle for C on the turn lane 0 of the 592.8 m approach.
LcSituation b2_situation(const std::vector<BestLane>& best, double pos_m, double speed_mps) {
  return situation(best, 0, 1, car(7, pos_m, speed_mps, 13.89, 592.8));
}

TEST(Strategic, LookAheadDistanceAt13_89) {
  // laDist = la * 10 * lcStrategic * (right ? 1 : 2) + 2 * (length + minGap) = 292.8 m to the left.
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  // At 13.89 m/s, 292.9 m before the lane end the left look-ahead (292.8 m) does not reach it ...
  LaneChangeState st;
  LcSituation s = b2_situation(best, 592.8 - 292.9, 13.89);
  EXPECT_EQ(wants_change(p, st, s, kDt).state & lca::kUrgent, 0);
  // ... 0.2 m further it does.
  LaneChangeState st2;
  s = b2_situation(best, 592.8 - 292.7, 13.89);
  EXPECT_EQ(wants_change(p, st2, s, kDt).state, lca::kLeft | lca::kStrategic | lca::kUrgent);
}

TEST(Strategic, UrgentStepOfCheckB2MatchesSumo) {
  // SUMO 1.15: not urgent at t = 20 (la = 14.414, pos 285.69 so usable 307.0 > laDist 303.3),
  // urgent at t = 21 (la = 14.381, pos 299.89, usable 292.9 < laDist 302.6).
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  // The look-ahead speed before each step is chosen so that its decay at 14.2 m/s gives SUMO's la.
  LaneChangeState st;
  LcSituation s = b2_situation(best, 592.8 - 307.0, 14.2);
  st.look_ahead_speed_mps = (14.414 - 0.1 * 14.2) / 0.9;
  const int at20 = wants_change(p, st, s, kDt).state;
  EXPECT_NEAR(st.look_ahead_speed_mps, 14.414, 1e-9);
  EXPECT_EQ(at20 & lca::kUrgent, 0);
  st.look_ahead_speed_mps = (14.381 - 0.1 * 14.2) / 0.9;
  s = b2_situation(best, 299.89, 14.2);
  const int at21 = wants_change(p, st, s, kDt).state;
  EXPECT_NEAR(st.look_ahead_speed_mps, 14.381, 1e-9);
  EXPECT_EQ(lane_change_reason(at21), "strategic|urgent");
  EXPECT_NE(at21 & lca::kLeft, 0);
}

TEST(Strategic, LookAheadSpeedGrowsAtOnceAndDecaysSlowly) {
  const auto best = straight(2, 2000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = situation(best, 0, 1, car(1, 100, 10));
  wants_change(p, st, s, kDt);
  EXPECT_EQ(st.look_ahead_speed_mps, 10);
  s.ego.speed_mps = 5;
  wants_change(p, st, s, kDt);
  EXPECT_NEAR(st.look_ahead_speed_mps, 0.9 * 10 + 0.1 * 5, 1e-12);
  lane_changed(st, 0);
  EXPECT_EQ(st.look_ahead_speed_mps, 0);
}

TEST(Strategic, NoStrategicChangesWithNegativeLcStrategic) {
  const auto best = best_lanes(approach_to_c(), 0);
  LaneChangeParams p;
  p.strategic = -1;
  LaneChangeState st;
  const LcSituation s = b2_situation(best, 590, 3);
  EXPECT_EQ(wants_change(p, st, s, kDt).state & (lca::kStrategic | lca::kUrgent), 0);
}

TEST(Strategic, OccupationAheadOnTheBestLaneMakesItUrgentEarlier) {
  // usableDist = currentDist - pos - best.occupation: 60 m of queue on lane 1 turn 350 m of
  // room (not urgent) into 290 m (urgent at 13.89 m/s).
  auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  LaneChangeState a;
  LcSituation s = b2_situation(best, 592.8 - 350, 13.89);
  EXPECT_EQ(wants_change(p, a, s, kDt).state & lca::kUrgent, 0);
  adapt_best_lanes_occupation(best[1], 60);
  LaneChangeState b;
  EXPECT_NE(wants_change(p, b, s, kDt).state & lca::kUrgent, 0);
}

TEST(Strategic, BlockedUrgentChangeInformsLeaderAndFollower) {
  // On the turn lane 30 m before its end at 5 m/s; lane 1 has a leader 2 m ahead and a follower
  // 3 m behind, both at 5 m/s: the change is blocked both ways.
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = b2_situation(best, 562.8, 5);
  LcVehicle lead = car(8, 562.8 + 2 + 2.5 + 5, 5, 13.89, 592.8);
  LcVehicle foll = car(9, 562.8 - 5 - 3 - 2.5, 5, 13.89, 592.8);
  s.neigh_leader = neighbour(lead, 2);
  s.neigh_follower = neighbour(foll, 3);
  s.blocked = change_blocked(1, s.ego, p, s.neigh_leader, s.neigh_follower, kDt);
  ASSERT_EQ(s.blocked, lca::kBlockedByLeftLeader | lca::kBlockedByLeftFollower);
  const LcDecision d = wants_change(p, st, s, kDt);
  EXPECT_EQ(d.state, lca::kLeft | lca::kStrategic | lca::kUrgent);
  EXPECT_NEAR(st.left_space_m, 30, 1e-9);
  // The leader cannot be overtaken (same speed): it is told it blocks and ego falls back.
  ASSERT_EQ(d.messages.size(), 2u);
  EXPECT_EQ(d.messages[0].to_id, 8);
  EXPECT_EQ(d.messages[0].flags, lca::kMLeft | lca::kAmBlockingLeader);
  EXPECT_EQ(d.messages[0].speed_mps, std::numeric_limits<double>::max());
  // remainingSeconds = 30 / 5 / 1 / 2 = 3 s; target speed behind the leader (gap 2 + 4 - 5 = 1 m
  // at 4 m/s) is below 5, so ego slows by max(7/3.6, (5 - target) / 3), at most 4.5.
  ASSERT_EQ(st.accel_advices_mps2.size(), 1u);
  EXPECT_LT(st.accel_advices_mps2[0], -7 / 3.6 + 1e-12);
  // The follower: braking one step (5 -> 0.5) opens the gap at once: decelGap = 3 + planned - 0.5
  // >= secureGap(0.5 -> planned), so it is asked for the follow speed behind ego's planned speed.
  EXPECT_EQ(d.messages[1].to_id, 9);
  EXPECT_EQ(d.messages[1].flags, lca::kMLeft | lca::kAmBlockingFollower);
  EXPECT_LT(d.messages[1].speed_mps, 5.0);
  EXPECT_GE(d.messages[1].speed_mps, 0.5);
  // Delivered, the follower's state carries the blocking bit and it will brake next step.
  LaneChangeState fs;
  receive_message(fs, 5, d.messages[1], kDt);
  EXPECT_NE(fs.own_state & lca::kAmBlockingFollower, 0);
  const double v = patch_speed(p, fs, foll, 0.5, 5, 7.6, true, 0, kDt);
  EXPECT_DOUBLE_EQ(v, d.messages[1].speed_mps);
}

TEST(Strategic, OvertakesASlowBlockingLeaderWhenThereIsRoom) {
  // informLeader: on the turn lane 292.8 m before its end at 13.89 m/s, a 5 m/s vehicle 1 m ahead
  // on lane 1 blocks. Overtaking it needs 1 + 7.5 + 5 + secureGap(5 -> 13.89) = 13.5 m at
  // dv = 8.89 m/s, 1.5 s, well within remainingSeconds = 292.8 / 13.89 / 2 = 10.5 s and the room
  // left: ego overtakes, the leader is asked to hold its speed, and the follower is not asked.
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = b2_situation(best, 300, 13.89);
  s.neigh_leader = neighbour(car(8, 300 + 1 + 2.5 + 5, 5, 13.89, 592.8), 1);
  s.neigh_follower = neighbour(car(9, 250, 13.89, 13.89, 592.8), 300 - 5 - 250 - 2.5);
  s.blocked = change_blocked(1, s.ego, p, s.neigh_leader, s.neigh_follower, kDt);
  ASSERT_EQ(s.blocked, lca::kBlockedByLeftLeader);
  const LcDecision d = wants_change(p, st, s, kDt);
  EXPECT_EQ(d.state, lca::kLeft | lca::kStrategic | lca::kUrgent);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_EQ(d.messages[0].to_id, 8);
  EXPECT_EQ(d.messages[0].speed_mps, 5.0);
  EXPECT_EQ(d.messages[0].flags, lca::kMLeft | lca::kAmBlockingLeader);
  EXPECT_TRUE(st.accel_advices_mps2.empty());
}

TEST(Strategic, FastFollowerOnTheRightIsNotToBeOvertakenOnTheRight) {
  // informFollower, last resort for a right change: a 25 m/s follower 2 m behind on a 90 km/h road
  // (not congested, so it may not pass on the right) cannot brake enough in one step
  // (decelGap 1.5 m < secureGap(20.5 -> 20) = 22.5 m) and is slower after braking than ego:
  // it is asked for max(25 - 4.5, HELP_OVERTAKE) = 20.5 m/s.
  RouteEdge x, y;
  x.length_m = 500;
  x.lanes.resize(2);
  x.lanes[0].next_lanes = {0};
  y.length_m = 300;
  y.lanes.resize(1);
  const auto best = best_lanes({x, y}, 0);
  ASSERT_EQ(best[1].best_lane_offset, -1);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = situation(best, 1, -1, car(1, 300, 20, 25, 500));
  s.neigh_follower = neighbour(car(2, 300 - 5 - 2 - 2.5, 25, 25, 500), 2);
  s.blocked = change_blocked(-1, s.ego, p, {}, s.neigh_follower, kDt);
  ASSERT_EQ(s.blocked, lca::kBlockedByRightFollower);
  // usableDist 200 < laDist 20 * 10 + 15 = 215: urgent
  const LcDecision d = wants_change(p, st, s, kDt);
  EXPECT_EQ(d.state, lca::kRight | lca::kStrategic | lca::kUrgent);
  EXPECT_NEAR(secure_gap_m(KraussParams{}, 20.5, 20, 4.5, kDt), 22.5, 1e-12);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_EQ(d.messages[0].to_id, 2);
  EXPECT_DOUBLE_EQ(d.messages[0].speed_mps, 20.5);
  EXPECT_EQ(d.messages[0].flags, lca::kMRight | lca::kAmBlockingFollower);
}

TEST(Strategic, CounterChangingLeaderGetsRoomReserved) {
  // saveBlockerLength: the blocking target-lane leader wants to change the other way (into ego's
  // lane). With room before the lane end beyond ego's braking distance, ego reserves its length
  // with minGap (7.5 m); patch_speed then keeps ego behind that reservation.
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = b2_situation(best, 580, 5);
  s.neigh_leader = neighbour(car(8, 585, 0.5, 13.89, 592.8), -2.5);
  s.neigh_leader.lc_state = lca::kRight | lca::kStrategic | lca::kUrgent;
  s.blocked = change_blocked(1, s.ego, p, s.neigh_leader, {}, kDt);
  const LcDecision d = wants_change(p, st, s, kDt);
  ASSERT_NE(d.state & lca::kUrgent, 0);
  EXPECT_NEAR(st.left_space_m, 12.8, 1e-9);
  // 12.8 m left minus brakeGap(5, 4.5, 0) = 0.5 m is room enough for the blocker's 7.5 m
  EXPECT_EQ(st.leading_blocker_length_m, 7.5);
  // next step: stop 12.8 - 7.5 - 1 - 2.5 = 1.8 m ahead, far below the 7.6 m/s it could reach
  const double v = patch_speed(p, st, s.ego, 0.5, 7.6, 7.6, true, 1, kDt);
  EXPECT_LE(v, stop_speed_mps(s.ego.cf, 5, 1.8, kDt) + 1e-12);
  EXPECT_LT(v, 2.0);
}

TEST(Strategic, BlockingFollowerSlowsForBlockedVehicleAhead) {
  // slowDownForBlocked: a vehicle that wanted onto our lane urgently and was blocked, 10 m ahead;
  // we are below decel speed (4 m/s): we follow it with a 0.1 m margin.
  const auto best = straight(2, 1000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = situation(best, 0, 1, car(1, 100, 4));
  s.last_blocked = neighbour(car(2, 100 + 10 + 2.5 + 5, 3), 0);
  const int state = wants_change(p, st, s, kDt).state;
  EXPECT_NE(state & lca::kAmBackBlocker, 0);
  ASSERT_FALSE(st.accel_advices_mps2.empty());
  // above decel speed it does not
  LaneChangeState st2;
  s.ego.speed_mps = 5;
  EXPECT_EQ(wants_change(p, st2, s, kDt).state & lca::kAmBackBlocker, 0);
}

TEST(Strategic, StaysOnTheBestLaneNearItsEnd) {
  // On lane 1 (best) of the approach, 100 m before the end, at 13.89: lane 0 leaves the route, so
  // going right would leave no room to come back (2 * neighLeftPlace < laDist).
  const auto best = best_lanes(approach_to_c(), 0);
  const LaneChangeParams p;
  LaneChangeState st;
  const LcSituation s = situation(best, 1, -1, car(1, 492.8, 13.89, 13.89, 592.8));
  EXPECT_EQ(wants_change(p, st, s, kDt).state, lca::kStay | lca::kStrategic);
}

TEST(Strategic, DoesNotLeaveTheBestLaneForATurnLane) {
  // Far from the end (neighLeftPlace large) but the right lane leads elsewhere within 200 m of
  // its start: TURN_LANE_DIST keeps the vehicle on its lane.
  auto route = approach_to_c();
  route[0].length_m = 150;
  const auto best = best_lanes(route, 0);
  const LaneChangeParams p;
  LaneChangeState st;
  const LcSituation s = situation(best, 1, -1, car(1, 1, 1, 13.89, 150));
  EXPECT_EQ(wants_change(p, st, s, kDt).state, lca::kStay | lca::kStrategic);
}

// --------------------------------------------------------------------------- speed gain, keep right

TEST(SpeedGain, LeftAccumulatorAndThreshold) {
  // Behind a standing queue 10 m ahead on lane 0, an empty lane 1: relativeGain per step
  // = (vsafe(empty) - vsafe(behind)) / max(vsafe(empty), 10), accumulated until > 0.2.
  const auto best = straight(2, 2000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcVehicle ego = car(1, 500, 8);
  LcSituation s = situation(best, 0, 1, ego);
  s.leader = neighbour(car(2, 517.5, 0), 10);
  const double this_v = anticipate_follow_speed_mps(ego, s.leader, 2000, 13.89, false, kDt);
  const double neigh_v = anticipate_follow_speed_mps(ego, {}, 2000, 13.89, false, kDt);
  EXPECT_EQ(neigh_v, 13.89);
  const double gain = (neigh_v - this_v) / std::max(neigh_v, 10.0);
  ASSERT_GT(gain, 0.2);  // one step is enough here
  const LcDecision d = wants_change(p, st, s, kDt);
  EXPECT_EQ(d.state, lca::kLeft | lca::kSpeedGain);
  EXPECT_NEAR(st.speed_gain_probability, gain, 1e-15);
}

TEST(SpeedGain, TargetLaneMustLastTwentySeconds) {
  // neighDist / v > 20: at 8 m/s the target lane must run on for more than 160 m from its start.
  const auto best = straight(2, 150);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s = situation(best, 0, 1, car(1, 50, 8, 13.89, 150));
  s.leader = neighbour(car(2, 67.5, 0), 10);
  const int state = wants_change(p, st, s, kDt).state;
  EXPECT_GT(st.speed_gain_probability, 0.2);
  EXPECT_EQ(state & lca::kSpeedGain, 0);
}

TEST(SpeedGain, RightThresholdIsTenTimesHarder) {
  // Equal free lanes: going right gains nothing; keep right accumulates
  // thrRight * (fullSpeedDrivingSeconds / acceptanceTime) / 5 per step with thrRight = 2.
  const auto best = straight(2, 2000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcVehicle ego = car(1, 100, 13.89);
  LcSituation s = situation(best, 1, -1, ego);
  const double acceptance = 7 * 1.0 * 13.89;
  const double full_speed_gap = 2000 - brake_gap_m(13.89, 4.5, 1.0, kDt);
  const double dps = std::min(acceptance, full_speed_gap / 13.89);
  const double step = 2.0 * (dps / acceptance) / 5.0;
  int steps = 0;
  int state = 0;
  while ((state & lca::kKeepRight) == 0 && steps < 50) {
    prepare_step(st);
    state = wants_change(p, st, s, kDt).state;
    ++steps;
  }
  // -k * step < -2 first at k = floor(2 / step) + 1 (with the 1e-5 truncation in between)
  EXPECT_EQ(steps, static_cast<int>(std::floor(2.0 / step)) + 1);
  EXPECT_EQ(state, lca::kRight | lca::kKeepRight);
}

TEST(SpeedGain, AvoidOvertakeRightAbove60kmh) {
  // On lane 0 of a 25 m/s road at 25 m/s, a 15 m/s vehicle 60 m ahead on lane 1: ego must not pass
  // it on the right. It gets a speed advice at least the leader's speed and, being close enough
  // (braking within 8 s at the speed difference), an impulse deltaV / vMax = 0.4 to change left;
  // equal anticipated speeds on both lanes then decay it by 0.8, still above 0.2: speedGain left.
  const auto best = straight(2, 3000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcVehicle ego = car(1, 500, 25, 25, 3000);
  LcSituation s = situation(best, 0, 1, ego);
  s.neigh_leader = neighbour(car(2, 567.5, 15, 25, 3000), 60);
  s.neigh_leader_lane_max_speed_mps = 25;
  ASSERT_FALSE(congested(ego));
  EXPECT_EQ(wants_change(p, st, s, kDt).state, lca::kLeft | lca::kSpeedGain);
  ASSERT_EQ(st.accel_advices_mps2.size(), 1u);
  EXPECT_GE(25 + st.accel_advices_mps2[0], 15.0);
  EXPECT_NEAR(st.speed_gain_probability, (25.0 - 15.0) / 25.0 * 0.8, 1e-12);
  // The same scene at 50 km/h is congested: no advice.
  LaneChangeState st2;
  LcSituation slow = situation(best, 0, 1, car(1, 500, 13.0, 13.89, 3000));
  slow.neigh_leader = neighbour(car(2, 567.5, 8, 13.89, 3000), 60);
  slow.neigh_leader_lane_max_speed_mps = 13.89;
  wants_change(p, st2, slow, kDt);
  EXPECT_TRUE(st2.accel_advices_mps2.empty());
}

TEST(LaneChangeState, PrepareStepTruncatesAndKeepsOnlyStrategicWishes) {
  LaneChangeState s;
  s.speed_gain_probability = 0.1234561;
  s.keep_right_probability = -0.1234569;
  s.own_state = lca::kLeft | lca::kStrategic | lca::kUrgent | lca::kAmBlockingLeader;
  s.left_space_m = 5;
  s.accel_advices_mps2 = {1.0};
  prepare_step(s);
  EXPECT_DOUBLE_EQ(s.speed_gain_probability, std::ceil(0.1234561 * 100000.0) * 0.00001);
  EXPECT_DOUBLE_EQ(s.keep_right_probability, std::ceil(-0.1234569 * 100000.0) * 0.00001);
  EXPECT_EQ(s.own_state, lca::kLeft);
  EXPECT_EQ(s.left_space_m, 0);
  EXPECT_TRUE(s.accel_advices_mps2.empty());
  s.own_state = lca::kRight | lca::kSpeedGain;
  prepare_step(s);
  EXPECT_EQ(s.own_state, 0);
}

TEST(PatchSpeed, BlockedStrategicSpeedsUpBlockingLeaderToo) {
  const LaneChangeParams p;
  const LcVehicle ego = car(1, 100, 10);
  LaneChangeState s;
  s.own_state = lca::kLeft | lca::kStrategic | lca::kUrgent | lca::kBlockedByLeftLeader;
  EXPECT_DOUBLE_EQ(patch_speed(p, s, ego, 5.5, 10, 12.6, true, 1, kDt), (12.6 + 10) / 2);
  LaneChangeState l;
  l.own_state = lca::kAmBlockingLeader;
  EXPECT_DOUBLE_EQ(patch_speed(p, l, ego, 5.5, 10, 12.6, true, 0, kDt), (12.6 + 10) / 2);
  // An advice within [min, max] wins; one outside is ignored.
  LaneChangeState a;
  add_speed_advice(a, 10, 7, kDt);
  add_speed_advice(a, 10, 2, kDt);
  EXPECT_DOUBLE_EQ(patch_speed(p, a, ego, 5.5, 10, 12.6, true, 0, kDt), 7);
  // Single-lane edges forget the model state.
  LaneChangeState f;
  f.speed_gain_probability = 0.1;
  EXPECT_EQ(patch_speed(p, f, ego, 5.5, 10, 12.6, false, 0, kDt), 10);
  EXPECT_EQ(f.speed_gain_probability, 0);
}

TEST(LaneEnd, StopsAtTheEndOfALaneItMustLeave) {
  // 10 m before the end at 8 m/s the stop speed stands still at the end: the sum of the next
  // speeds never exceeds the distance left.
  LcVehicle v = car(1, 582.8, 8, 13.89, 592.8);
  double travelled = 0;
  for (int k = 0; k < 20; ++k) {
    v.speed_mps = lane_end_speed_mps(v, kDt);
    v.pos_m += v.speed_mps * kDt;
    travelled += v.speed_mps;
  }
  EXPECT_LE(travelled, 10.0 + 1e-9);
  EXPECT_LE(v.pos_m, 592.8);
  EXPECT_NEAR(v.pos_m, 592.8, 0.01);
}

TEST(Changer, RightBeforeLeftAndBothUrgentGoRight) {
  EXPECT_TRUE(change_fires(lca::kRight | lca::kSpeedGain, -1));
  EXPECT_FALSE(change_fires(lca::kRight | lca::kSpeedGain | lca::kBlockedByRightLeader, -1));
  EXPECT_FALSE(change_fires(lca::kLeft | lca::kSpeedGain, -1));
  EXPECT_TRUE(registers_as_blocked(lca::kLeft | lca::kStrategic | lca::kUrgent | lca::kBlockedByLeftFollower, 1));
  EXPECT_FALSE(registers_as_blocked(lca::kLeft | lca::kSpeedGain | lca::kBlockedByLeftFollower, 1));
  const int r = lca::kRight | lca::kUrgent | lca::kStrategic | lca::kBlockedByRightLeader;
  const int l = lca::kLeft | lca::kUrgent | lca::kStrategic | lca::kBlockedByLeftLeader;
  EXPECT_EQ(unchanged_state(r, l), r);
  EXPECT_EQ(unchanged_state(r, lca::kStay), r | lca::kStay);
}

// --------------------------------------------------------------------------- SUMO 1.15 replay
//
// The recorded fcd of a SUMO run gives every vehicle's position and speed after each step's
// movement. Fed through a changer loop built from the functions above (front to back over the
// lanes of each multi-lane edge, right before left, hopped vehicles visible to later candidates,
// messages delivered at once), the model must change lanes exactly where SUMO did.

struct NetEdge {
  std::string id;
  double length_m;
  double speed_mps;
  int lanes;
  std::vector<std::vector<std::pair<int, int>>> links;  ///< per lane: the (edge, lane) pairs it links to
};

/// Lane links of `lanes` lanes, each lane i to lane targets[i] of edge `to` (-1 = none).
std::vector<std::vector<std::pair<int, int>>> links_to(int to, std::vector<int> targets) {
  std::vector<std::vector<std::pair<int, int>>> out;
  for (int t : targets)
    out.push_back(t < 0 ? std::vector<std::pair<int, int>>{} : std::vector<std::pair<int, int>>{{to, t}});
  return out;
}

struct VType {
  KraussParams cf;
  double length_m = 5.0;
  double min_gap_m = 2.5;
};

struct Row {
  double pos_m;
  double speed_mps;
  std::string lane;
};

struct Change {
  long time;
  std::string id, from, to, reason;
  bool operator==(const Change&) const = default;
};

std::ostream& operator<<(std::ostream& o, const Change& c) {
  return o << c.time << " " << c.id << " " << c.from << "->" << c.to << " " << c.reason;
}

std::map<long, std::map<std::string, Row>> read_fcd(const fs::path& p) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(p.c_str())) << p;
  std::map<long, std::map<std::string, Row>> t;
  for (const auto& ts : doc.child("fcd-export").children("timestep")) {
    auto& step = t[std::lround(ts.attribute("time").as_double())];
    for (const auto& v : ts.children("vehicle"))
      step[v.attribute("id").as_string()] = {v.attribute("pos").as_double(), v.attribute("speed").as_double(),
                                             v.attribute("lane").as_string()};
  }
  return t;
}

std::vector<Change> read_lanechanges(const fs::path& p) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(p.c_str())) << p;
  std::vector<Change> out;
  for (const auto& c : doc.child("lanechanges").children("change"))
    out.push_back({std::lround(c.attribute("time").as_double()), c.attribute("id").as_string(),
                   c.attribute("from").as_string(), c.attribute("to").as_string(), c.attribute("reason").as_string()});
  return out;
}

class Replay {
 public:
  /// `routes`: edge indices by vehicle-id prefix ("" = everyone else).
  Replay(std::vector<NetEdge> net, std::vector<int> edge_order, std::map<std::string, VType> types,
         std::map<std::string, std::vector<int>> routes, std::map<std::string, double> speed_factors = {})
      : net_(std::move(net)),
        order_(std::move(edge_order)),
        types_(std::move(types)),
        routes_(std::move(routes)),
        speed_factors_(std::move(speed_factors)) {}

  /// The changes the model makes on SUMO's trajectories.
  std::vector<Change> run(const std::map<long, std::map<std::string, Row>>& fcd) {
    std::vector<Change> out;
    for (auto it = std::next(fcd.begin()); it != fcd.end(); ++it)
      step(it->first, std::prev(it)->second, it->second, out);
    return out;
  }

 private:
  struct Veh {
    std::string id;
    int edge, lane;
    double pos, speed, accel;
    const VType* type;
  };
  struct Elem {
    int lead = -1, hopped = -1, last_blocked = -1, first_blocked = -1;
    double dens = 0;
    std::vector<int> queue;  ///< unprocessed vehicles, front first
  };

  std::pair<int, int> lane_of(const std::string& lane) const {
    const auto u = lane.rfind('_');
    const std::string e = lane.substr(0, u);
    for (int i = 0; i < static_cast<int>(net_.size()); ++i)
      if (net_[static_cast<std::size_t>(i)].id == e) return {i, std::stoi(lane.substr(u + 1))};
    ADD_FAILURE() << "unknown lane " << lane;
    return {0, 0};
  }
  std::string lane_id(int e, int l) const { return net_[static_cast<std::size_t>(e)].id + "_" + std::to_string(l); }

  template <class T>
  static const T& by_prefix(const std::map<std::string, T>& m, const std::string& id) {
    for (const auto& [prefix, t] : m)
      if (!prefix.empty() && id.rfind(prefix, 0) == 0) return t;
    return m.at("");  // the default
  }
  const VType& type_of(const std::string& id) const { return by_prefix(types_, id); }

  /// The edge after `edge` on vehicle i's route, -1 at its end.
  int next_edge(int i, int edge) const {
    const auto& r = by_prefix(routes_, vs_[static_cast<std::size_t>(i)].id);
    const auto it = std::find(r.begin(), r.end(), edge);
    return it == r.end() || it + 1 == r.end() ? -1 : *(it + 1);
  }
  /// The lanes of `to` that lane (e, l) links to.
  std::vector<int> lanes_to(int e, int l, int to) const {
    std::vector<int> out;
    if (to < 0) return out;
    for (const auto& [te, tl] : net_[static_cast<std::size_t>(e)].links[static_cast<std::size_t>(l)])
      if (te == to) out.push_back(tl);
    return out;
  }

  LcVehicle view(int i) const {
    const Veh& v = vs_[static_cast<std::size_t>(i)];
    const NetEdge& e = net_[static_cast<std::size_t>(v.edge)];
    LcVehicle o;
    o.id = i;
    o.pos_m = v.pos;
    o.speed_mps = v.speed;
    o.accel_mps2 = v.accel;
    o.length_m = v.type->length_m;
    o.min_gap_m = v.type->min_gap_m;
    o.cf = v.type->cf;
    o.lane_length_m = e.length_m;
    o.lane_speed_limit_mps = e.speed_mps;
    // MSLane::getVehicleMaxSpeed: the limit times the vehicle's speed factor, capped by its type
    const auto f = speed_factors_.find(v.id);
    const double factor = f == speed_factors_.end() ? 1.0 : f->second;
    o.lane_max_speed_mps = std::min(v.type->cf.max_speed_mps, factor * e.speed_mps);
    return o;
  }
  LcNeighbour with_gap(int i, double gap) const {
    LcNeighbour n;
    if (i < 0) return n;
    n.present = true;
    n.v = view(i);
    n.gap_m = gap;
    const LaneChangeState& st = states_.at(vs_[static_cast<std::size_t>(i)].id);
    n.lc_state = st.own_state;
    n.lc_left_space_m = st.left_space_m;
    return n;
  }
  /// Vehicles on lane (e, l) now, rearmost first.
  std::vector<int> on_lane(int e, int l) const {
    std::vector<int> r;
    for (int i = 0; i < static_cast<int>(vs_.size()); ++i)
      if (vs_[static_cast<std::size_t>(i)].edge == e && vs_[static_cast<std::size_t>(i)].lane == l) r.push_back(i);
    std::sort(r.begin(), r.end(), [&](int a, int b) {
      return vs_[static_cast<std::size_t>(a)].pos < vs_[static_cast<std::size_t>(b)].pos;
    });
    return r;
  }
  /// MSLane::getLeaderOnConsecutive, first lane of the continuation only (enough for these networks).
  LcNeighbour consecutive_leader(int ego, int lane) const {
    const Veh& v = vs_[static_cast<std::size_t>(ego)];
    const NetEdge& e = net_[static_cast<std::size_t>(v.edge)];
    const double seen = e.length_m - v.pos;
    if (seen > brake_gap_m(v.speed, v.type->cf.decel_mps2, v.type->cf.tau_s, kDt) + v.type->min_gap_m) return {};
    const int ne = next_edge(ego, v.edge);
    const int target = entered_lane(ego, v.edge, lane, ne);
    if (target < 0) return {};
    const auto next = on_lane(ne, target);
    if (next.empty()) return {};
    const Veh& l = vs_[static_cast<std::size_t>(next.front())];
    return with_gap(next.front(), seen + l.pos - l.type->length_m - v.type->min_gap_m);
  }
  /// MSLane::getFollowersOnConsecutive: the frontmost vehicle on the lane feeding (e, l).
  LcNeighbour consecutive_follower(int ego, int lane) const {
    const Veh& v = vs_[static_cast<std::size_t>(ego)];
    for (int pe = 0; pe < static_cast<int>(net_.size()); ++pe) {
      const NetEdge& p = net_[static_cast<std::size_t>(pe)];
      for (int pl = 0; pl < p.lanes; ++pl) {
        const auto& links = p.links[static_cast<std::size_t>(pl)];
        if (std::find(links.begin(), links.end(), std::make_pair(v.edge, lane)) == links.end()) continue;
        const auto up = on_lane(pe, pl);
        if (up.empty()) continue;
        const Veh& f = vs_[static_cast<std::size_t>(up.back())];
        const double gap = v.pos - v.type->length_m + p.length_m - f.pos - f.type->min_gap_m;
        if (gap < 200) return with_gap(up.back(), gap);
      }
    }
    return {};
  }

  /// Vehicle i's route from edge `from` on, as bestLanes sees it now.
  std::vector<RouteEdge> route_from(int i, int from) const {
    std::vector<RouteEdge> route;
    for (int r = from; r >= 0; r = next_edge(i, r)) {
      const NetEdge& n = net_[static_cast<std::size_t>(r)];
      RouteEdge re;
      re.length_m = n.length_m;
      re.lanes.resize(static_cast<std::size_t>(n.lanes));
      for (int l = 0; l < n.lanes; ++l) {
        RouteLane& rl = re.lanes[static_cast<std::size_t>(l)];
        rl.next_lanes = lanes_to(r, l, next_edge(i, r));
        rl.next_priority.assign(rl.next_lanes.size(), true);
        rl.has_links = !n.links[static_cast<std::size_t>(l)].empty();
        for (int i : on_lane(r, l))
          rl.brutto_occupancy_m +=
              vs_[static_cast<std::size_t>(i)].type->length_m + vs_[static_cast<std::size_t>(i)].type->min_gap_m;
      }
      route.push_back(re);
    }
    return route;
  }

  /// The lane of edge `to` that vehicle i enters from lane (e, l): the link towards its best
  /// continuation (longest, then fewest changes), as MSVehicle follows bestLanes; -1 = none.
  int entered_lane(int i, int e, int l, int to) const {
    const auto targets = lanes_to(e, l, to);
    if (targets.empty()) return -1;
    const auto& v = vs_[static_cast<std::size_t>(i)];
    const auto next = best_lanes(
        route_from(i, to),
        best_lanes_max_brake_dist_m(net_[static_cast<std::size_t>(to)].length_m, v.type->cf, v.type->min_gap_m, kDt));
    int best = targets.front();
    for (int t : targets) {
      const BestLane& q = next[static_cast<std::size_t>(t)];
      const BestLane& b = next[static_cast<std::size_t>(best)];
      if (b.length_m < q.length_m ||
          (b.length_m == q.length_m && std::abs(b.best_lane_offset) > std::abs(q.best_lane_offset)))
        best = t;
    }
    return best;
  }

  int closer_follower(double max_pos, int a, int b) const {
    auto pos = [&](int i) { return vs_[static_cast<std::size_t>(i)].pos; };
    if (a < 0 || pos(a) > max_pos) return b;
    if (b < 0 || pos(b) > max_pos) return a;
    return pos(a) > pos(b) ? a : b;
  }

  void step(long k, const std::map<std::string, Row>& prev, const std::map<std::string, Row>& cur,
            std::vector<Change>& out) {
    vs_.clear();
    for (const auto& [id, row] : cur) {
      const auto p = prev.find(id);
      if (p == prev.end()) continue;  // inserted after this step's lane changes
      auto [e, l] = lane_of(p->second.lane);
      const auto [ce, cl] = lane_of(row.lane);
      if (ce != e) {
        // crossed onto the next edge in this step's move: it entered by its lane's link
        vs_.push_back({id, e, l, row.pos_m, row.speed_mps, row.speed_mps - p->second.speed_mps, &type_of(id)});
        l = entered_lane(static_cast<int>(vs_.size()) - 1, e, l, ce);
        vs_.pop_back();
        e = ce;
      }
      vs_.push_back({id, e, l, row.pos_m, row.speed_mps, row.speed_mps - p->second.speed_mps, &type_of(id)});
      prepare_step(states_[id]);
    }
    for (int ei : order_) {
      const NetEdge& e = net_[static_cast<std::size_t>(ei)];
      if (e.lanes < 2) continue;
      std::vector<Elem> el(static_cast<std::size_t>(e.lanes));
      for (int l = 0; l < e.lanes; ++l) {
        auto q = on_lane(ei, l);
        std::reverse(q.begin(), q.end());
        el[static_cast<std::size_t>(l)].queue = q;
      }
      for (;;) {
        int cl = -1;
        for (int l = 0; l < e.lanes; ++l) {
          const auto& q = el[static_cast<std::size_t>(l)].queue;
          if (q.empty()) continue;
          if (cl < 0 || vs_[static_cast<std::size_t>(el[static_cast<std::size_t>(cl)].queue.front())].pos <
                            vs_[static_cast<std::size_t>(q.front())].pos)
            cl = l;
        }
        if (cl < 0) break;
        change(k, ei, cl, el, out);
      }
    }
  }

  void change(long k, int ei, int cl, std::vector<Elem>& el, std::vector<Change>& out) {
    const NetEdge& e = net_[static_cast<std::size_t>(ei)];
    Elem& me = el[static_cast<std::size_t>(cl)];
    const int ego = me.queue.front();
    me.queue.erase(me.queue.begin());
    Veh& v = vs_[static_cast<std::size_t>(ego)];
    LaneChangeState& st = states_[v.id];
    const LcVehicle ev = view(ego);
    auto leader_on = [&](int l) {
      const Elem& t = el[static_cast<std::size_t>(l)];
      int lead = t.lead;
      if (t.hopped >= 0 && vs_[static_cast<std::size_t>(t.hopped)].pos > v.pos &&
          (lead < 0 || vs_[static_cast<std::size_t>(lead)].pos > vs_[static_cast<std::size_t>(t.hopped)].pos))
        lead = t.hopped;
      if (lead < 0) return consecutive_leader(ego, l);
      const Veh& L = vs_[static_cast<std::size_t>(lead)];
      return with_gap(lead, L.pos - L.type->length_m - v.pos - v.type->min_gap_m);
    };
    auto follower_on = [&](int l) {
      const Elem& t = el[static_cast<std::size_t>(l)];
      int f = closer_follower(v.pos, t.queue.empty() ? -1 : t.queue.front(), t.hopped);
      // getRealFollower's second pass (against a partial occupier, none here) drops a candidate ahead
      f = closer_follower(v.pos, f, -1);
      if (f < 0) return consecutive_follower(ego, l);
      const Veh& F = vs_[static_cast<std::size_t>(f)];
      return with_gap(f, v.pos - v.type->length_m - F.pos - F.type->min_gap_m);
    };
    // bestLanes from the current edge on, with the continuation occupancy of this moment
    std::vector<BestLane> preb =
        best_lanes(route_from(ego, ei), best_lanes_max_brake_dist_m(e.length_m, v.type->cf, v.type->min_gap_m, kDt));
    for (int l = 0; l < e.lanes; ++l)
      adapt_best_lanes_occupation(preb[static_cast<std::size_t>(l)], el[static_cast<std::size_t>(l)].dens);
    const LcNeighbour leader = leader_on(cl);
    const LcNeighbour follower = follower_on(cl);
    int states[2] = {0, 0};
    for (int dir : {-1, 1}) {
      const int tl = cl + dir;
      if (tl < 0 || tl >= e.lanes) continue;
      LcSituation s;
      s.lane_offset = dir;
      s.ego = ev;
      s.leader = leader;
      s.follower = follower;
      s.neigh_leader = leader_on(tl);
      s.neigh_follower = follower_on(tl);
      if (s.neigh_leader.present && s.neigh_follower.present && s.neigh_leader.v.id == s.neigh_follower.v.id)
        s.neigh_follower = {};
      s.best = &preb;
      s.lane_index = cl;
      s.neigh_lane_max_speed_mps = ev.lane_max_speed_mps;
      s.neigh_leader_lane_max_speed_mps = s.neigh_leader.present ? s.neigh_leader.v.lane_max_speed_mps : 0;
      s.leader_lane_max_speed_mps = leader.present ? leader.v.lane_max_speed_mps : 0;
      s.blocked = change_blocked(dir, ev, params_, s.neigh_leader, s.neigh_follower, kDt);
      s.last_blocked = with_gap(me.last_blocked, 0);
      s.first_blocked = with_gap(me.first_blocked, 0);
      const LcDecision d = wants_change(params_, st, s, kDt);
      int state = s.blocked | d.state;
      for (const LcMessage& m : d.messages)
        receive_message(states_[vs_[static_cast<std::size_t>(m.to_id)].id],
                        vs_[static_cast<std::size_t>(m.to_id)].speed, m, kDt);
      if (s.blocked == 0 && (state & lca::kWantsLaneChange) != 0 && s.neigh_leader.present &&
          needs_critical_leader_check(ev, kDt)) {
        const LcNeighbour critical = consecutive_leader(ego, tl);
        if (critical.present && critical.v.id != s.neigh_leader.v.id)
          state |= critical_leader_blocked(dir, ev, params_, critical, kDt);
      }
      states[dir < 0 ? 0 : 1] = state;
      Elem& te = el[static_cast<std::size_t>(tl)];
      if (change_fires(state, dir)) {
        out.push_back({k, v.id, lane_id(ei, cl), lane_id(ei, tl), lane_change_reason(state)});
        te.hopped = ego;
        te.dens += v.type->length_m + v.type->min_gap_m;
        v.lane = tl;
        lane_changed(st, preb[static_cast<std::size_t>(tl)].best_lane_offset);
        return;
      }
      if (registers_as_blocked(state, dir)) {
        te.last_blocked = ego;
        if (te.first_blocked < 0) te.first_blocked = ego;
      }
    }
    st.own_state = unchanged_state(states[0], states[1]);
    me.lead = ego;
    me.dens += v.type->length_m + v.type->min_gap_m;
  }

  std::vector<NetEdge> net_;
  std::vector<int> order_;
  std::map<std::string, VType> types_;
  std::map<std::string, std::vector<int>> routes_;
  std::map<std::string, double> speed_factors_;  ///< per vehicle (tripinfo speedFactor); 1 if absent
  LaneChangeParams params_;
  std::vector<Veh> vs_;
  std::map<std::string, LaneChangeState> states_;
};

VType vtype(double max_speed_mps) {
  VType t;
  t.cf.sigma = 0;
  t.cf.max_speed_mps = max_speed_mps;
  return t;
}

/// Same changes in the same steps. Within a step the edges' changers are independent here, and SUMO
/// writes them in its active-lane order, so both lists are compared sorted by (time, vehicle).
void expect_same_changes(std::vector<Change> sumo, std::vector<Change> ours) {
  auto by_time_id = [](const Change& a, const Change& b) { return std::tie(a.time, a.id) < std::tie(b.time, b.id); };
  std::sort(sumo.begin(), sumo.end(), by_time_id);
  std::sort(ours.begin(), ours.end(), by_time_id);
  std::size_t i = 0;
  while (i < sumo.size() && i < ours.size() && sumo[i] == ours[i]) ++i;
  if (i < sumo.size() || i < ours.size()) {
    ADD_FAILURE() << "first difference at change " << i << " of " << sumo.size() << ": SUMO "
                  << (i < sumo.size() ? ::testing::PrintToString(sumo[i]) : "-") << ", model "
                  << (i < ours.size() ? ::testing::PrintToString(ours[i]) : "-");
  }
  EXPECT_EQ(sumo.size(), ours.size());
}

TEST(SumoReplay, OvertakeSpeedGainAndKeepRight) {
  // tests/data/sumo/lc_overtake: A (2 lanes, 13.89 m/s) with 8 m/s vehicles among cars; F (2
  // lanes, 25 m/s: no overtaking on the right) with 15 and 20 m/s vehicles among cars.
  const fs::path dir = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_overtake";
  std::vector<NetEdge> net = {{"A", 1500, 13.89, 2, {{}, {}}}, {"F", 2500, 25, 2, {{}, {}}}};
  Replay r(net, {0, 1}, {{"slow", vtype(8)}, {"mid", vtype(20)}, {"truck", vtype(15)}, {"", vtype(55.55)}},
           {{"", {0}}, {"carF", {1}}, {"midF", {1}}, {"truckF", {1}}});
  const auto sumo = read_lanechanges(dir / "overtake.lanechange.xml");
  ASSERT_GT(sumo.size(), 100u);
  expect_same_changes(sumo, r.run(read_fcd(dir / "overtake.fcd.xml")));
}

TEST(SumoReplay, LaneDropUrgentCooperativeAndKeepRight) {
  // tests/data/sumo/lc_lane_drop: A (3 lanes, 600 m) whose lane 0 ends; A_1 -> B_0, A_2 -> B_1.
  const fs::path dir = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_lane_drop";
  std::vector<NetEdge> net = {{"A", 600, 13.89, 3, links_to(1, {-1, 0, 1})}, {"B", 500, 13.89, 2, {{}, {}}}};
  Replay r(net, {0, 1}, {{"", vtype(55.55)}}, {{"", {0, 1}}});
  const auto sumo = read_lanechanges(dir / "drop.lanechange.xml");
  ASSERT_GT(sumo.size(), 50u);
  expect_same_changes(sumo, r.run(read_fcd(dir / "drop.fcd.xml")));
}

TEST(SumoReplay, VehicleThatMayNotChangeStopsAtTheLaneEnd) {
  // tests/data/sumo/lc_lane_drop/stuck: one vehicle with lcStrategic -1 on A_0, which does not lead
  // on: SUMO's speeds are the Krauss update with the lane-end stop speed as safe speed, and it
  // stands 1 mm before the end.
  const auto fcd = read_fcd(fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_lane_drop" / "stuck.fcd.xml");
  KraussParams cf;
  cf.sigma = 0;
  cf.max_speed_mps = 55.55;
  int steps = 0;
  for (auto it = std::next(fcd.begin()); it != fcd.end(); ++it) {
    const Row& prev = std::prev(it)->second.at("stuck");
    const Row& cur = it->second.at("stuck");
    ASSERT_EQ(cur.lane, "A_0");
    LcVehicle v = car(1, prev.pos_m, prev.speed_mps, 13.89, 600);
    v.cf = cf;
    const double next = finalize_speed_mps(cf, prev.speed_mps, lane_end_speed_mps(v, kDt), 13.89, 0.0, kDt);
    EXPECT_NEAR(cur.speed_mps, next, 1e-9) << "t=" << it->first;
    ++steps;
  }
  EXPECT_GE(steps, 90);
  EXPECT_NEAR(fcd.rbegin()->second.at("stuck").pos_m, 600 - kNumericalEps, 1e-9);
}

TEST(SumoReplay, BestLanesLooksAheadOverTheBrakeDistance) {
  // tests/data/sumo/lc_lookahead: e0 (100 m), nine 25 m edges, e10; all 2 lanes; lane 0 of e9 does
  // not lead on. With "8 edges or 200 m" alone the lane end would be out of sight from e0; SUMO
  // 1.15 looks as far as maxBrakeDist = 100 + tau * 55.55 + brakeGap(55.55) + 2.5 and changes on
  // e0 at t = 2 (pos 32.88, strategic|urgent): lane 0 runs 100 + 9 * 25 = 325 m, laDist 292.8 m.
  const fs::path dir = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_lookahead";
  const auto sumo = read_lanechanges(dir / "lookahead.lanechange.xml");
  ASSERT_EQ(sumo.size(), 1u);
  EXPECT_EQ(sumo[0], (Change{2, "v", "e0_0", "e0_1", "strategic|urgent"}));
  std::vector<RouteEdge> route;
  for (int i = 0; i <= 10; ++i) {
    RouteEdge e;
    e.length_m = i == 0 ? 100 : i == 10 ? 300 : 25;
    e.lanes.resize(2);
    if (i < 10) {
      e.lanes[0].next_lanes = {0};
      e.lanes[1].next_lanes = {1};
    }
    if (i == 9) e.lanes[0].next_lanes.clear();
    route.push_back(e);
  }
  KraussParams cf;
  cf.max_speed_mps = 55.55;
  const double reach = best_lanes_max_brake_dist_m(100, cf, 2.5, kDt);
  EXPECT_NEAR(reach, 100 + 55.55 + brake_gap_m(55.55, 4.5, 1.0, kDt) + 2.5, 1e-9);
  const auto far = best_lanes(route, reach);
  EXPECT_EQ(far[0].length_m, 325);
  EXPECT_EQ(far[0].best_lane_offset, 1);
  EXPECT_EQ(best_lanes(route, 0)[0].best_lane_offset, 0);  // the shorter lookahead misses it
  // The decision at the recorded positions: not urgent at t = 1 (18.99), urgent at t = 2 (32.88).
  const auto fcd = read_fcd(dir / "lookahead.fcd.xml");
  const LaneChangeParams p;
  LaneChangeState st;
  int first_urgent = -1;
  for (long k = 1; k <= 3 && first_urgent < 0; ++k) {
    const Row& r = fcd.at(k).at("v");
    prepare_step(st);
    const LcSituation s = situation(far, 0, 1, car(1, r.pos_m, r.speed_mps, 13.89, 100));
    if ((wants_change(p, st, s, kDt).state & lca::kUrgent) != 0) first_urgent = static_cast<int>(k);
  }
  EXPECT_EQ(first_urgent, 2);
}

TEST(SumoReplay, TurnLanesOnAnApproach) {
  // tests/data/sumo/lc_turn_lanes: U (2 lanes, 300 m; U_1 feeds W_1 and W_2) -> W (3 lanes,
  // 400 m: lane 0 right to S, lane 1 straight to E, lane 2 left to N), vehicles for S, E and N
  // inserted on the freest lane of U. Strategic changes up to two lanes over, before and after
  // the lane split, with turn lanes to stay off.
  const fs::path dir = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_turn_lanes";
  const int U = 0, W = 1, E = 2, N = 3, S = 4;
  std::vector<NetEdge> net = {{"U", 300, 13.89, 2, {{{W, 0}}, {{W, 1}, {W, 2}}}},
                              {"W", 400, 13.89, 3, {{{S, 0}}, {{E, 0}}, {{N, 0}}}},
                              {"E", 200, 13.89, 1, {{}}},
                              {"N", 200, 13.89, 1, {{}}},
                              {"S", 200, 13.89, 1, {{}}}};
  Replay r(net, {U, W}, {{"", vtype(55.55)}}, {{"fS", {U, W, S}}, {"fE", {U, W, E}}, {"fN", {U, W, N}}, {"", {}}});
  const auto sumo = read_lanechanges(dir / "turns.lanechange.xml");
  ASSERT_GT(sumo.size(), 100u);
  expect_same_changes(sumo, r.run(read_fcd(dir / "turns.fcd.xml")));
}

std::map<std::string, double> read_speed_factors(const fs::path& p) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(p.c_str())) << p;
  std::map<std::string, double> out;
  for (const auto& t : doc.child("tripinfos").children("tripinfo"))
    out[t.attribute("id").as_string()] = t.attribute("speedFactor").as_double();
  return out;
}

TEST(SumoReplay, DawdlingTrafficWithSpeedFactors) {
  // tests/data/sumo/lc_dawdle: one 2000 m edge, 2 lanes, 1400 veh/h for 240 s of SUMO's default
  // vType (sigma 0.5, speedDev 0.1), departLane first, departSpeed max.
  const fs::path dir = fs::path(SASIM_TEST_DATA_DIR) / "sumo" / "lc_dawdle";
  std::vector<NetEdge> net = {{"A", 2000, 13.89, 2, {{}, {}}}};
  Replay r(net, {0}, {{"", vtype(55.55)}}, {{"", {0}}}, read_speed_factors(dir / "dawdle.tripinfo.xml"));
  const auto sumo = read_lanechanges(dir / "dawdle.lanechange.xml");
  ASSERT_GT(sumo.size(), 150u);
  expect_same_changes(sumo, r.run(read_fcd(dir / "dawdle.fcd.xml")));
}

// --------------------------------------------------------------------------- loops (detectors)

TEST(SumoLoops, AVehicleChangingOntoALoopCountsAsEntered) {
  // tests/data/sumo/lc_loops is the lc_overtake run with induction loops every 7 m on both lanes
  // of A (one 400 s interval each). Rebuild every loop's nVehEntered / nVehContrib from the fcd:
  // entries by movement (front crosses), entries by a change onto the loop (loop_on_lane_change),
  // contributions when the back leaves by movement; a vehicle changing away leaves uncounted.
  const fs::path data = fs::path(SASIM_TEST_DATA_DIR) / "sumo";
  // same dynamics: the loops do not change the run
  ASSERT_EQ(read_lanechanges(data / "lc_loops" / "loops.lanechange.xml"),
            read_lanechanges(data / "lc_overtake" / "overtake.lanechange.xml"));
  const auto fcd = read_fcd(data / "lc_overtake" / "overtake.fcd.xml");
  constexpr double kLength = 5.0;
  struct Loop {
    int entered = 0, contrib = 0, onto = 0;
    std::set<std::string> on;
  };
  std::map<std::pair<int, int>, Loop> loops;  // (lane, pos)
  for (auto it = std::next(fcd.begin()); it != fcd.end(); ++it) {
    const auto& prev = std::prev(it)->second;
    for (const auto& [id, row] : it->second) {
      const auto p = prev.find(id);
      if (p == prev.end() || p->second.lane[0] != 'A') continue;
      const int l = p->second.lane.back() - '0';
      const int cl = row.lane.back() - '0';
      for (int pos = 100; pos < 1400; pos += 7) {
        Loop& lp = loops[{l, pos}];
        if (p->second.pos_m < pos && pos <= row.pos_m) {
          ++lp.entered;
          lp.on.insert(id);
        }
        if (lp.on.count(id) != 0 && row.pos_m - kLength > pos) {
          ++lp.contrib;
          lp.on.erase(id);
        }
      }
      if (cl == l) continue;
      for (int pos = 100; pos < 1400; pos += 7) {
        loops[{l, pos}].on.erase(id);
        if (loop_on_lane_change(row.pos_m, kLength, pos) == LoopOnLaneChange::on_loop) {
          Loop& lp = loops[{cl, pos}];
          ++lp.entered;
          ++lp.onto;
          lp.on.insert(id);
        }
      }
    }
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((data / "lc_loops" / "loops.e1.xml").c_str()));
  int checked = 0, with_onto = 0, onto_events = 0;
  for (const auto& iv : doc.child("detector").children("interval")) {
    const std::string id = iv.attribute("id").as_string();  // L<lane>_<pos>
    const Loop& lp = loops[{id[1] - '0', std::stoi(id.substr(3))}];
    EXPECT_EQ(iv.attribute("nVehEntered").as_int(), lp.entered) << id;
    EXPECT_EQ(iv.attribute("nVehContrib").as_int(), lp.contrib) << id;
    ++checked;
    with_onto += lp.onto > 0;
    onto_events += lp.onto;
  }
  EXPECT_EQ(checked, 2 * 186);
  // the rule is exercised, not vacuous: 44 changes onto 17 of the loops
  EXPECT_EQ(onto_events, 44);
  EXPECT_EQ(with_onto, 17);
  EXPECT_EQ(loop_on_lane_change(100, 5, 100), LoopOnLaneChange::on_loop);
  EXPECT_EQ(loop_on_lane_change(105.5, 5, 100), LoopOnLaneChange::passed);
  EXPECT_EQ(loop_on_lane_change(99, 5, 100), LoopOnLaneChange::not_reached);
}

// --------------------------------------------------------------------------- secure gaps in SUMO's output

TEST(SumoSecureGaps, EveryRecordedChangeHasSumosSecureGapsAndRespectsThem) {
  // lanechange-output prints each change's neighbour gaps (including minGap) and secure gaps. The
  // secure gaps must be getSecureGap of the printed speeds, and the net gaps must reach them.
  const fs::path data = fs::path(SASIM_TEST_DATA_DIR) / "sumo";
  KraussParams cf;  // all vehicles: decel 4.5, tau 1
  int leaders = 0, followers = 0;
  double min_margin = std::numeric_limits<double>::max();
  for (const char* f :
       {"lc_overtake/overtake.lanechange.xml", "lc_lane_drop/drop.lanechange.xml", "lc_dawdle/dawdle.lanechange.xml"}) {
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((data / f).c_str()));
    for (const auto& c : doc.child("lanechanges").children("change")) {
      const double v = c.attribute("speed").as_double();
      if (std::string(c.attribute("leaderGap").as_string()) != "None") {
        const double sg = secure_gap_m(cf, v, c.attribute("leaderSpeed").as_double(), 4.5, kDt);
        EXPECT_NEAR(sg, c.attribute("leaderSecureGap").as_double(), 1e-8) << c.attribute("id").as_string();
        min_margin = std::min(min_margin, c.attribute("leaderGap").as_double() - 2.5 - sg);
        ++leaders;
      }
      if (std::string(c.attribute("followerGap").as_string()) != "None") {
        const double sg = secure_gap_m(cf, c.attribute("followerSpeed").as_double(), v, 4.5, kDt);
        EXPECT_NEAR(sg, c.attribute("followerSecureGap").as_double(), 1e-8) << c.attribute("id").as_string();
        min_margin = std::min(min_margin, c.attribute("followerGap").as_double() - 2.5 - sg);
        ++followers;
      }
    }
  }
  EXPECT_GT(leaders, 200);
  EXPECT_GT(followers, 100);
  EXPECT_GE(min_margin, 0.0);
  EXPECT_LT(min_margin, 0.01);  // f.17 at t = 216 in lc_dawdle changed 8.5 mm above its secure gap
}

}  // namespace
}  // namespace sasim::sim
