// The LC2013 lane-change model (sim/lane_change.h): SUMO 1.15's numbers from the spec's checks,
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

/// Test B of the spec: a 3-lane approach (592.8 m) whose lane 0 turns right onto B and whose lanes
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

// --------------------------------------------------------------------------- strategic (§1.6, B2)

/// Test B2 of the spec: a vehicle for C on the turn lane 0 of the 592.8 m approach.
LcSituation b2_situation(const std::vector<BestLane>& best, double pos_m, double speed_mps) {
  LcSituation s;
  s.lane_offset = 1;
  s.ego = car(7, pos_m, speed_mps, 13.89, 592.8);
  s.best = &best;
  s.lane_index = 0;
  s.neigh_lane_max_speed_mps = 13.89;
  return s;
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

TEST(Strategic, SpecB2UrgentStepMatchesSumo) {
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
  LcSituation s;
  s.lane_offset = 1;
  s.best = &best;
  s.neigh_lane_max_speed_mps = 13.89;
  s.ego = car(1, 100, 10);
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

TEST(Strategic, BlockingFollowerSlowsForBlockedVehicleAhead) {
  // slowDownForBlocked: a vehicle that wanted onto our lane urgently and was blocked, 10 m ahead;
  // we are below decel speed (4 m/s): we follow it with a 0.1 m margin.
  const auto best = straight(2, 1000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcSituation s;
  s.lane_offset = 1;
  s.best = &best;
  s.neigh_lane_max_speed_mps = 13.89;
  s.ego = car(1, 100, 4);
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
  LcSituation s;
  s.lane_offset = -1;
  s.ego = car(1, 492.8, 13.89, 13.89, 592.8);
  s.best = &best;
  s.lane_index = 1;
  s.neigh_lane_max_speed_mps = 13.89;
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
  LcSituation s;
  s.lane_offset = -1;
  s.ego = car(1, 1, 1, 13.89, 150);
  s.best = &best;
  s.lane_index = 1;
  s.neigh_lane_max_speed_mps = 13.89;
  EXPECT_EQ(wants_change(p, st, s, kDt).state, lca::kStay | lca::kStrategic);
}

// --------------------------------------------------------------------------- speed gain, keep right

LcSituation two_lane(const std::vector<BestLane>& best, int lane, int offset, const LcVehicle& ego) {
  LcSituation s;
  s.lane_offset = offset;
  s.best = &best;
  s.lane_index = lane;
  s.ego = ego;
  s.neigh_lane_max_speed_mps = ego.lane_max_speed_mps;
  return s;
}

TEST(SpeedGain, LeftAccumulatorAndThreshold) {
  // Behind a standing queue 10 m ahead on lane 0, an empty lane 1: relativeGain per step
  // = (vsafe(empty) - vsafe(behind)) / max(vsafe(empty), 10), accumulated until > 0.2.
  const auto best = straight(2, 2000);
  const LaneChangeParams p;
  LaneChangeState st;
  LcVehicle ego = car(1, 500, 8);
  LcSituation s = two_lane(best, 0, 1, ego);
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
  LcSituation s = two_lane(best, 0, 1, car(1, 50, 8, 13.89, 150));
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
  LcSituation s = two_lane(best, 1, -1, ego);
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
  LcSituation s = two_lane(best, 0, 1, ego);
  s.neigh_leader = neighbour(car(2, 567.5, 15, 25, 3000), 60);
  s.neigh_leader_lane_max_speed_mps = 25;
  ASSERT_FALSE(congested(ego));
  EXPECT_EQ(wants_change(p, st, s, kDt).state, lca::kLeft | lca::kSpeedGain);
  ASSERT_EQ(st.accel_advices_mps2.size(), 1u);
  EXPECT_GE(25 + st.accel_advices_mps2[0], 15.0);
  EXPECT_NEAR(st.speed_gain_probability, (25.0 - 15.0) / 25.0 * 0.8, 1e-12);
  // The same scene at 50 km/h is congested: no advice.
  LaneChangeState st2;
  LcSituation slow = two_lane(best, 0, 1, car(1, 500, 13.0, 13.89, 3000));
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

}  // namespace
}  // namespace sasim::sim
