#include "sim/lane_change.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace sasim::sim {

namespace {

/// MSCFModel_Krauss::followSpeed while SUMO computes lane changes (MSGlobals::gComputeLC is set in
/// MSEdgeControl::changeLanes): maximumSafeFollowSpeed then skips its emergency-braking correction,
/// so the safe speed is the plain stop speed over gap + the leader's braking distance.
double lc_follow_speed_mps(const KraussParams& p, double speed_mps, double gap_m, double pred_speed_mps,
                           double pred_decel_mps2, double dt_s) {
  const double leader_brake = brake_gap_m(pred_speed_mps, std::max(p.decel_mps2, pred_decel_mps2), 0.0, dt_s);
  const double vsafe = max_safe_stop_speed_mps(gap_m + leader_brake, p.decel_mps2, p.tau_s, dt_s);
  return std::min(vsafe, max_next_speed_mps(p, speed_mps, dt_s));
}

/// MSCFModel::maximumSafeFollowSpeed(..., onInsertion = true): no emergency correction either.
double safe_follow_speed_on_insertion_mps(const KraussParams& p, double gap_m, double pred_speed_mps,
                                          double pred_decel_mps2, double dt_s) {
  const double leader_brake = brake_gap_m(pred_speed_mps, std::max(p.decel_mps2, pred_decel_mps2), 0.0, dt_s);
  return max_safe_stop_speed_mps(gap_m + leader_brake, p.decel_mps2, p.tau_s, dt_s);
}

/// MSCFModel::maximumSafeStopSpeed with its default relaxEmergency = true and the vehicle's tau as
/// headway: a stop that needs more than decel is softened to the emergency estimate, never harder
/// than the plain stop speed demands.
double safe_stop_speed_relaxed_mps(const KraussParams& p, double gap_m, double speed_mps, double dt_s) {
  double vsafe = max_safe_stop_speed_mps(gap_m, p.decel_mps2, p.tau_s, dt_s);
  if (p.decel_mps2 != p.emergency_decel_mps2) {
    const double orig_safe_decel = (speed_mps - vsafe) / dt_s;
    if (orig_safe_decel > p.decel_mps2 + kNumericalEps) {
      double safe_decel = kEmergencyDecelAmplifier * emergency_decel_needed_mps2(p, gap_m, speed_mps, 0.0, 1.0, dt_s);
      safe_decel = std::max(safe_decel, p.decel_mps2);
      safe_decel = std::min(safe_decel, orig_safe_decel);
      vsafe = std::max(speed_mps - safe_decel * dt_s, 0.0);
    }
  }
  return vsafe;
}

/// MSCFModel::brakeGap(speed): with the vehicle's own decel and tau.
double own_brake_gap_m(const KraussParams& p, double speed_mps, double dt_s) {
  return brake_gap_m(speed_mps, p.decel_mps2, p.tau_s, dt_s);
}

/// MSLCM_LC2013::overtakeDistance: how far `follower` must drive to pass `leader` with a safe gap.
double overtake_distance_m(const LcVehicle& follower, const LcVehicle& leader, double gap_m, double follower_speed_mps,
                           double leader_speed_mps, double dt_s) {
  const double d = gap_m + (leader.length_m + leader.min_gap_m) + follower.length_m +
                   secure_gap_m(leader.cf, leader_speed_mps, follower_speed_mps, follower.cf.decel_mps2, dt_s);
  return std::max(d, 0.0);
}

/// MSLCM_LC2013::slowDownForBlocked: a vehicle ahead on this lane wants in here urgently; below
/// decel speed, fall in behind it so it can go.
int slow_down_for_blocked(LaneChangeState& s, const LcVehicle& ego, const LcNeighbour& blocked, int state,
                          double dt_s) {
  if (!blocked.present) return state;
  const double gap = blocked.v.pos_m - blocked.v.length_m - ego.pos_m - ego.min_gap_m;
  if (gap > kPositionEps_m && ego.speed_mps < ego.cf.decel_mps2) {
    state |= blocked.v.speed_mps < kHaltingSpeed_mps ? lca::kAmBackBlockerStanding : lca::kAmBackBlocker;
    add_speed_advice(s, ego.speed_mps,
                     lc_follow_speed_mps(ego.cf, ego.speed_mps, gap - kPositionEps_m, blocked.v.speed_mps,
                                         blocked.v.cf.decel_mps2, dt_s),
                     dt_s);
  }
  return state;
}

/// MSLCM_LC2013::informLeader: decide between overtaking and following the blocking target-lane
/// leader and tell it. Returns the planned speed, or -1 when ego overtakes.
double inform_leader(const LaneChangeParams& p, LaneChangeState& s, const LcVehicle& ego, int blocked, int dir,
                     const LcNeighbour& neigh_lead, double remaining_s, std::vector<LcMessage>& out, double dt_s) {
  double planned = ego.speed_mps;
  planned = std::min(planned, stop_speed_mps(ego.cf, ego.speed_mps, s.left_space_m - s.leading_blocker_length_m, dt_s));
  for (double a : s.accel_advices_mps2) {
    if (a >= -ego.cf.decel_mps2) planned = std::min(planned, ego.speed_mps + a * dt_s);
  }
  if (!neigh_lead.present) return planned;
  const LcVehicle& nv = neigh_lead.v;
  const double neigh_next_speed = nv.speed_mps - std::max(1.0, -nv.accel_mps2) * dt_s;
  const double neigh_next_gap = neigh_lead.gap_m + (neigh_next_speed - planned) * dt_s;
  if ((blocked & lca::kBlockedByLeader) != 0) {
    if (neigh_lead.divergent_route) return planned;
    const double overtake_dist = overtake_distance_m(ego, nv, neigh_lead.gap_m, ego.speed_mps, nv.speed_mps, dt_s);
    const double dv = planned - nv.speed_mps;
    const double dv_threshold = p.overtake_delta_speed_factor * ego.lane_speed_limit_mps;
    const double overtake_time = dv > dv_threshold ? overtake_dist / dv : remaining_s + 1;
    const bool cannot_overtake =
        dv < dv_threshold
        // overtaking on the right of an uncongested road is forbidden
        || (dir == lca::kMLeft && !congested(ego)) ||
        s.left_space_m - s.leading_blocker_length_m - own_brake_gap_m(ego.cf, ego.speed_mps, dt_s) < overtake_dist ||
        remaining_s < overtake_time;
    if (cannot_overtake && !nv.stopped) {
      out.push_back({nv.id, std::numeric_limits<double>::max(), dir | lca::kAmBlockingLeader});
      // fall in behind, allowing for a little braking by the leader (dawdling)
      const double target = std::max(
          min_next_speed_mps(ego.cf, ego.speed_mps, dt_s),
          lc_follow_speed_mps(ego.cf, ego.speed_mps, neigh_next_gap, neigh_next_speed, nv.cf.decel_mps2, dt_s));
      if (target < ego.speed_mps) {
        const double decel =
            remaining_s == 0. ? ego.cf.decel_mps2
                              : std::min(ego.cf.decel_mps2,
                                         std::max(lc2013::kMinFallBehind_mps, (ego.speed_mps - target) / remaining_s));
        const double next = std::min(planned, std::max(0.0, ego.speed_mps - decel * dt_s));
        add_speed_advice(s, ego.speed_mps, next, dt_s);
        return next;
      }
      add_speed_advice(s, ego.speed_mps, target, dt_s);
      return planned;
    }
    // overtaking: the leader should not accelerate
    out.push_back({nv.id, nv.speed_mps, dir | lca::kAmBlockingLeader});
    return -1;
  }
  // not blocked by the leader: keep far enough from it
  const double target =
      std::max(min_next_speed_mps(ego.cf, ego.speed_mps, dt_s),
               lc_follow_speed_mps(ego.cf, ego.speed_mps, neigh_next_gap, neigh_next_speed, nv.cf.decel_mps2, dt_s));
  add_speed_advice(s, ego.speed_mps, target, dt_s);
  return std::min(target, planned);
}

/// MSLCM_LC2013::informFollower (Euler branch): ask the blocking target-lane follower to brake
/// (one step of its decel, or over the remaining time) or to overtake.
void inform_follower(LaneChangeState& s, const LcVehicle& ego, int blocked, int dir, const LcNeighbour& neigh_follow,
                     double remaining_s, double planned, std::vector<LcMessage>& out, double dt_s) {
  if (!neigh_follow.present) return;
  const LcVehicle& nv = neigh_follow.v;
  const double gap = neigh_follow.gap_m;
  if ((blocked & lca::kBlockedByFollower) != 0) {
    if (neigh_follow.divergent_route) return;
    // fast enough to cut in without help?
    if (std::max(planned, 0.) - nv.speed_mps >= lc2013::kHelpOvertake_mps) {
      const double needed = secure_gap_m(nv.cf, nv.speed_mps, planned, ego.cf.decel_mps2, dt_s);
      if ((needed - gap) / remaining_s < (std::max(planned, 0.) - nv.speed_mps)) {
        out.push_back({nv.id, std::max(planned, 0.) - lc2013::kHelpOvertake_mps, dir | lca::kAmBlockingFollower});
        return;
      }
    }
    const double help_decel = nv.cf.decel_mps2 * lc2013::kHelpDecelFactor;
    const double neigh_new_speed = std::max(0., nv.speed_mps - help_decel * dt_s);
    const double neigh_new_speed_1s = std::max(0., nv.speed_mps - help_decel);
    const double dv = planned - neigh_new_speed_1s;
    const double decel_gap = gap + dv;
    const double secure =
        secure_gap_m(nv.cf, std::max(neigh_new_speed_1s, 0.), std::max(planned, 0.), ego.cf.decel_mps2, dt_s);
    // (the on-ramp exception needs lcExperimental1 > 0; with its default 0 it never applies)
    if (decel_gap > 0 && decel_gap >= secure) {
      // the follower's braking could open the gap: the speed it needs, computed twice as an upper bound
      const double vsafe1 = std::max(neigh_new_speed, lc_follow_speed_mps(nv.cf, nv.speed_mps, gap + planned * dt_s,
                                                                          planned, ego.cf.decel_mps2, dt_s));
      const double vsafe = std::max(
          neigh_new_speed,
          lc_follow_speed_mps(nv.cf, nv.speed_mps, gap + (planned - vsafe1) * dt_s, planned, ego.cf.decel_mps2, dt_s));
      out.push_back({nv.id, vsafe, dir | lca::kAmBlockingFollower});
    } else if (dv > 0 && dv * remaining_s > (secure - decel_gap + kPositionEps_m)) {
      // braking once is enough to open the gap in time
      out.push_back({nv.id, neigh_new_speed, dir | lca::kAmBlockingFollower});
    } else if (dir == lca::kMRight && !congested(nv)) {
      // the follower may not overtake on the right
      out.push_back({nv.id, std::max(neigh_new_speed, lc2013::kHelpOvertake_mps), dir | lca::kAmBlockingFollower});
    } else {
      double vhelp = std::max(nv.speed_mps, ego.speed_mps + lc2013::kHelpOvertake_mps);
      // waiting time is never below LCA_RIGHT_IMPATIENCE (-1), so a right change always qualifies
      if (nv.speed_mps > ego.speed_mps &&
          (dir == lca::kMRight || (dir == lca::kMLeft && planned > lc2013::kCutInLeftSpeedThreshold_mps) ||
           (dir == lca::kMLeft && ego.lane_length_m > lc2013::kMaxOnrampLength_m))) {
        // let the follower slow down a bit so that later vehicles may help
        vhelp = std::max(neigh_new_speed, ego.speed_mps + lc2013::kHelpOvertake_mps);
        if ((nv.speed_mps - ego.speed_mps) / help_decel < remaining_s) {
          out.push_back({nv.id, vhelp, dir | lca::kAmBlockingFollower});
          return;
        }
      }
      out.push_back({nv.id, vhelp, dir | lca::kAmBlockingFollower});
      // the follower is to overtake: slow down smoothly to let it
      const double overtake_dist = overtake_distance_m(nv, ego, gap, vhelp, planned, dt_s);
      const double need_dv = overtake_dist / remaining_s;
      add_speed_advice(s, ego.speed_mps, std::max(vhelp - need_dv, ego.speed_mps - ego.cf.decel_mps2 * dt_s), dt_s);
    }
  } else if ((blocked & lca::kBlockedByLeader) != 0) {
    // not blocked by the follower: keep it that way
    const double vsafe1 =
        lc_follow_speed_mps(nv.cf, nv.speed_mps, gap + planned * dt_s, planned, ego.cf.decel_mps2, dt_s);
    const double vsafe =
        lc_follow_speed_mps(nv.cf, nv.speed_mps, gap + (planned - vsafe1) * dt_s, planned, ego.cf.decel_mps2, dt_s);
    out.push_back({nv.id, vsafe, dir});
  }
}

/// MSLCHelper::saveBlockerLength: `blocker` ahead wants to change the other way (a counter-lane
/// change). Reserve room for it if there is enough before the lane end; otherwise ask it to reserve
/// room for ego (MSLCM_LC2013::saveBlockerLength on its side). Returns whether a reservation exists.
bool save_blocker_length(const LcVehicle& ego, const LcNeighbour& blocker, int lca_counter, double left_space_m,
                         bool relief_connection, double& leading_blocker_length_m, std::vector<LcMessage>& out,
                         double dt_s) {
  if (!blocker.present || (blocker.lc_state & lca_counter) == 0) return true;
  const double potential = left_space_m - brake_gap_m(ego.speed_mps, ego.cf.decel_mps2, 0, dt_s);
  const double blocker_length = blocker.v.length_m + blocker.v.min_gap_m;
  if (blocker_length <= potential) {
    leading_blocker_length_m = std::max(blocker_length, leading_blocker_length_m);
    return true;
  }
  // MSLCHelper::canSaveBlockerLength on the blocker's side (its action step = the step as headway)
  const double requested = ego.length_m + ego.min_gap_m;
  const bool room =
      blocker.lc_left_space_m - brake_gap_m(blocker.v.speed_mps, blocker.v.cf.decel_mps2, dt_s, dt_s) >= requested;
  const bool can_reserve = room || blocker.lc_left_space_m > left_space_m;
  if (can_reserve) out.push_back({blocker.v.id, 0.0, 0, requested});
  // reserve anyway and try to avoid a deadlock with emergency braking
  if (!can_reserve && !relief_connection) leading_blocker_length_m = std::max(blocker_length, leading_blocker_length_m);
  return can_reserve;
}

bool current_dist_disallows(double dist_m, int lane_offset, double look_forward_m) {
  return dist_m / std::abs(lane_offset) < look_forward_m;
}

bool current_dist_allows(double dist_m, int lane_offset, double look_forward_m) {
  return dist_m / std::abs(lane_offset) > look_forward_m;
}

}  // namespace

std::vector<std::string> validate(const LaneChangeParams& p) {
  std::vector<std::string> e;
  if (!(p.assertive > 0)) e.push_back("lcAssertive: must be > 0 (required gaps are divided by it)");
  if (!(p.lookahead_left > 0)) e.push_back("lcLookaheadLeft: must be > 0");
  if (p.speed_gain > 0 && !(p.speed_gain_right > 0)) e.push_back("lcSpeedGainRight: must be > 0 while lcSpeedGain > 0");
  if (p.overtake_right != 0.0)
    e.push_back("lcOvertakeRight: only 0 is supported (a non-zero value needs a random draw per decision)");
  if (p.keep_right_acceptance_time_s != -1.0 && !(p.keep_right_acceptance_time_s > 0))
    e.push_back("lcKeepRightAcceptanceTime: must be -1 (legacy) or > 0");
  return e;
}

std::string lane_change_reason(int state) {
  // SUMO names its bits in this order when it writes a state as text.
  static constexpr struct {
    int bit;
    const char* name;
  } kNames[] = {{lca::kStrategic, "strategic"}, {lca::kCooperative, "cooperative"}, {lca::kSpeedGain, "speedGain"},
                {lca::kKeepRight, "keepRight"}, {lca::kSublane, "sublane"},         {lca::kTraci, "TraCI"},
                {lca::kUrgent, "urgent"}};
  std::string out;
  for (const auto& n : kNames) {
    if ((state & n.bit) == 0) continue;
    if (!out.empty()) out += '|';
    out += n.name;
  }
  return out;
}

double best_lanes_max_brake_dist_m(double start_lane_length_m, const KraussParams& cf, double min_gap_m, double dt_s) {
  return start_lane_length_m + cf.tau_s * cf.max_speed_mps + own_brake_gap_m(cf, cf.max_speed_mps, dt_s) + min_gap_m;
}

std::vector<BestLane> best_lanes(const std::vector<RouteEdge>& route, double max_brake_dist_m,
                                 std::vector<std::vector<std::pair<int, int>>>* continuations) {
  if (route.empty()) return {};
  // One LaneQ per lane per looked-at edge, with its continuation as (edge, lane) pairs.
  struct Q {
    BestLane q;
    std::vector<std::pair<int, int>> cont;
    int next_link_priority = -1;  ///< MSVehicle::nextLinkPriority of cont (-1 = no next lane)
  };
  std::vector<std::vector<Q>> edges;
  // Forward pass: 4 edges up to 3 km, 8 edges up to 200 m (or the brake distance if longer).
  int seen = 0;
  double seen_length = 0;
  bool progress = true;
  for (std::size_t ce = 0; progress;) {
    const RouteEdge& e = route[ce];
    const bool has_next = ce + 1 < route.size();
    std::vector<Q> lanes(e.lanes.size());
    bool any_allowed_to_next = false;
    for (const RouteLane& l : e.lanes) any_allowed_to_next |= l.allowed && !l.next_lanes.empty();
    for (std::size_t i = 0; i < e.lanes.size(); ++i) {
      const RouteLane& l = e.lanes[i];
      Q& q = lanes[i];
      q.cont.push_back({static_cast<int>(ce), static_cast<int>(i)});
      q.q.length_m = l.allowed ? e.length_m : 0.0;
      q.q.current_length_m = q.q.length_m;
      // allowedLanes(nextEdge): lanes with a link to the next edge; if none is allowed there is
      // no preference (SUMO's "all lanes forbidden" rule)
      q.q.allows_continuation = !has_next || !any_allowed_to_next || (l.allowed && !l.next_lanes.empty());
    }
    edges.push_back(std::move(lanes));
    ++seen;
    seen_length += e.length_m;
    ++ce;
    progress &= (seen <= 4 || seen_length < std::max(max_brake_dist_m, 3000.0));
    progress &= (seen <= 8 || seen_length < std::max(max_brake_dist_m, 200.0));
    progress &= ce != route.size();
  }
  auto offset_to_best = [](int index, int best_min, int best_max) {
    return std::abs(best_min - index) < std::abs(best_max - index) ? best_min - index : best_max - index;
  };
  auto may_change = [&](int edge, int index, int offset) {
    const RouteEdge& e = route[static_cast<std::size_t>(edge)];
    const RouteLane& l = e.lanes[static_cast<std::size_t>(index)];
    const int n = index + (offset < 0 ? -1 : 1);
    const bool neighbour_allowed =
        n >= 0 && n < static_cast<int>(e.lanes.size()) && e.lanes[static_cast<std::size_t>(n)].allowed;
    return (offset < 0 ? l.may_change_right : l.may_change_left) && neighbour_allowed;
  };
  // The last edge: lanes of maximal length are best; the others point to the nearest best lane.
  {
    const int last_edge = static_cast<int>(edges.size()) - 1;
    std::vector<Q>& last = edges.back();
    double best_length = -1;
    int best_min = 0, best_max = 0;
    for (int i = 0; i < static_cast<int>(last.size()); ++i) {
      if (last[i].q.length_m > best_length) {
        best_length = last[i].q.length_m;
        best_min = best_max = i;
      } else if (last[i].q.length_m == best_length) {
        best_max = i;
      }
    }
    bool right_forbidden = false;
    int left_forbidden_up_to = -1;
    for (int i = 0; i < static_cast<int>(last.size()); ++i) {
      BestLane& q = last[i].q;
      if (q.length_m >= best_length) continue;
      q.best_lane_offset = offset_to_best(i, best_min, best_max);
      if (q.best_lane_offset < 0 && (!may_change(last_edge, i, -1) || right_forbidden)) {
        // this lane and all lanes further left cannot be used
        right_forbidden = true;
        q.length_m = 0;
      } else if (q.best_lane_offset > 0 && !may_change(last_edge, i, 1)) {
        left_forbidden_up_to = i;  // this lane and all to its right cannot be used
      }
    }
    for (int i = left_forbidden_up_to; i >= 0; --i) last[i].q.length_m = 0;
  }
  // Backward pass: each lane takes its best connected continuation.
  for (int ei = static_cast<int>(edges.size()) - 2; ei >= 0; --ei) {
    std::vector<Q>& next = edges[static_cast<std::size_t>(ei) + 1];
    std::vector<Q>& cl = edges[static_cast<std::size_t>(ei)];
    const RouteEdge& e = route[static_cast<std::size_t>(ei)];
    // a next lane is approached from this edge if any lane here links to it
    std::vector<bool> approached(next.size(), false);
    for (const RouteLane& l : e.lanes)
      for (int m : l.next_lanes) approached[static_cast<std::size_t>(m)] = true;
    double best_connected_length = -1, best_length = -1;
    for (std::size_t m = 0; m < next.size(); ++m) {
      if (approached[m] && best_connected_length < next[m].q.length_m) best_connected_length = next[m].q.length_m;
      if (best_length < next[m].q.length_m) best_length = next[m].q.length_m;
    }
    int best_min = 0, best_max = 0;
    if (best_connected_length > 0) {
      for (int i = 0; i < static_cast<int>(cl.size()); ++i) {
        Q& j = cl[static_cast<std::size_t>(i)];
        const RouteLane& jl = e.lanes[static_cast<std::size_t>(i)];
        const Q* bcn = nullptr;
        bool bcn_priority = false;
        if (j.q.allows_continuation) {
          for (std::size_t k = 0; k < jl.next_lanes.size(); ++k) {
            const auto m = static_cast<std::size_t>(jl.next_lanes[k]);
            if (!route[static_cast<std::size_t>(ei) + 1].lanes[m].allowed) continue;
            const Q& c = next[m];
            if (bcn == nullptr || bcn->q.length_m < c.q.length_m ||
                (bcn->q.length_m == c.q.length_m &&
                 std::abs(bcn->q.best_lane_offset) > std::abs(c.q.best_lane_offset))) {
              bcn = &c;
              bcn_priority = k < jl.next_priority.size() ? jl.next_priority[k] : true;
            }
          }
          if (bcn != nullptr) {
            if (bcn->q.length_m == best_connected_length && std::abs(bcn->q.best_lane_offset) < 2) {
              j.q.length_m += best_length;
            } else {
              j.q.length_m += bcn->q.length_m;
            }
            j.q.best_lane_offset = bcn->q.best_lane_offset;
          }
        }
        if (bcn != nullptr && (bcn->q.allows_continuation || bcn->q.length_m > 0)) {
          j.cont.insert(j.cont.end(), bcn->cont.begin(), bcn->cont.end());
          j.next_link_priority = bcn_priority ? 1 : 0;
        } else {
          j.q.allows_continuation = false;
        }
        const Q& b = cl[static_cast<std::size_t>(best_min)];
        if (b.q.length_m < j.q.length_m ||
            (b.q.length_m == j.q.length_m && std::abs(b.q.best_lane_offset) > std::abs(j.q.best_lane_offset)) ||
            (b.q.length_m == j.q.length_m && std::abs(b.q.best_lane_offset) == std::abs(j.q.best_lane_offset) &&
             b.next_link_priority < j.next_link_priority)) {
          best_min = best_max = i;
        } else if (b.q.length_m == j.q.length_m && std::abs(b.q.best_lane_offset) == std::abs(j.q.best_lane_offset) &&
                   b.next_link_priority == j.next_link_priority) {
          best_max = i;
        }
      }
    } else {
      // only for disconnected routes: the lane whose continuation needs the fewest changes
      int best_next = 0;
      int best_dist = static_cast<int>(cl.size());
      for (int i = 0; i < static_cast<int>(cl.size()); ++i) {
        if (!cl[static_cast<std::size_t>(i)].q.allows_continuation) continue;
        for (int m : e.lanes[static_cast<std::size_t>(i)].next_lanes) {
          if (best_dist > std::abs(next[static_cast<std::size_t>(m)].q.best_lane_offset)) {
            best_dist = std::abs(next[static_cast<std::size_t>(m)].q.best_lane_offset);
            best_min = best_max = i;
            best_next = m;
          }
        }
      }
      Q& b = cl[static_cast<std::size_t>(best_min)];
      b.q.length_m += next[static_cast<std::size_t>(best_next)].q.length_m;
      b.cont.insert(b.cont.end(), next[static_cast<std::size_t>(best_next)].cont.begin(),
                    next[static_cast<std::size_t>(best_next)].cont.end());
    }
    // offsets of every lane towards the best one(s)
    bool right_forbidden = false;
    int left_forbidden_up_to = -1;
    const Q best = cl[static_cast<std::size_t>(best_min)];
    for (int i = 0; i < static_cast<int>(cl.size()); ++i) {
      Q& j = cl[static_cast<std::size_t>(i)];
      if (j.q.length_m < best.q.length_m ||
          (j.q.length_m == best.q.length_m && std::abs(j.q.best_lane_offset) > std::abs(best.q.best_lane_offset)) ||
          j.next_link_priority < best.next_link_priority) {
        j.q.best_lane_offset = offset_to_best(i, best_min, best_max);
        // leave a lower-priority lane before it ends
        if (j.next_link_priority < best.next_link_priority) j.q.length_m = j.q.current_length_m;
        if (j.q.best_lane_offset < 0 && (!may_change(ei, i, -1) || right_forbidden)) {
          right_forbidden = true;
          if (j.q.length_m == j.q.current_length_m) j.q.length_m = 0;
        } else if (j.q.best_lane_offset > 0 && !may_change(ei, i, 1)) {
          left_forbidden_up_to = i;
        }
      } else {
        j.q.best_lane_offset = 0;
      }
    }
    for (int i = left_forbidden_up_to; i >= 0; --i) {
      BestLane& q = cl[static_cast<std::size_t>(i)].q;
      if (q.length_m == q.current_length_m) q.length_m = 0;
    }
  }
  // updateOccupancyAndCurrentBestLane: occupancy of the continuation beyond the current edge.
  std::vector<BestLane> out;
  out.reserve(edges.front().size());
  for (const Q& q : edges.front()) {
    BestLane b = q.q;
    b.next_occupation_m = 0;
    for (std::size_t k = 1; k < q.cont.size(); ++k)
      b.next_occupation_m += route[static_cast<std::size_t>(q.cont[k].first)]
                                 .lanes[static_cast<std::size_t>(q.cont[k].second)]
                                 .brutto_occupancy_m;
    b.occupation_m = b.next_occupation_m;
    b.continuation_count = static_cast<int>(q.cont.size());
    b.continuation_has_links = route[static_cast<std::size_t>(q.cont.back().first)]
                                   .lanes[static_cast<std::size_t>(q.cont.back().second)]
                                   .has_links;
    out.push_back(b);
  }
  if (continuations != nullptr) {
    continuations->clear();
    for (const Q& q : edges.front()) continuations->push_back(q.cont);
  }
  return out;
}

double secure_gap_m(const KraussParams& follower, double speed_mps, double leader_speed_mps, double leader_decel_mps2,
                    double dt_s) {
  // Taking the leader's braking at no less than our own keeps the paths from crossing before both stand.
  const double max_decel = std::max(follower.decel_mps2, leader_decel_mps2);
  const double bg_leader = brake_gap_m(leader_speed_mps, max_decel, 0.0, dt_s);
  return std::max(0.0, brake_gap_m(speed_mps, follower.decel_mps2, follower.tau_s, dt_s) - bg_leader);
}

int change_blocked(int lane_offset, const LcVehicle& ego, const LaneChangeParams& ego_params,
                   const LcNeighbour& neigh_leader, const LcNeighbour& neigh_follower, double dt_s) {
  const int by_leader = lane_offset == -1 ? lca::kBlockedByRightLeader : lca::kBlockedByLeftLeader;
  const int by_follower = lane_offset == -1 ? lca::kBlockedByRightFollower : lca::kBlockedByLeftFollower;
  const double safety_factor = 1.0 / ego_params.assertive;  // MSLCM_LC2013::getSafetyFactor
  int blocked = 0;
  if (neigh_follower.present && neigh_follower.gap_m < 0) blocked |= by_follower | lca::kOverlapping;
  if (neigh_leader.present && neigh_leader.gap_m < 0) blocked |= by_leader | lca::kOverlapping;
  // The action step is the step, so the tau remainder that would extrapolate speeds is 0.
  if ((blocked & by_follower) == 0 && neigh_follower.present) {
    const double secure_back =
        secure_gap_m(neigh_follower.v.cf, neigh_follower.v.speed_mps, ego.speed_mps, ego.cf.decel_mps2, dt_s);
    if (neigh_follower.gap_m < secure_back * safety_factor) blocked |= by_follower;
  }
  if ((blocked & by_leader) == 0 && neigh_leader.present) {
    const double secure_front =
        secure_gap_m(ego.cf, ego.speed_mps, neigh_leader.v.speed_mps, neigh_leader.v.cf.decel_mps2, dt_s);
    if (neigh_leader.gap_m < secure_front * safety_factor) blocked |= by_leader;
  }
  return blocked;
}

bool needs_critical_leader_check(const LcVehicle& ego, double dt_s) {
  const double seen = ego.lane_length_m - ego.pos_m;
  return seen < own_brake_gap_m(ego.cf, ego.speed_mps, dt_s) + ego.min_gap_m;
}

int critical_leader_blocked(int lane_offset, const LcVehicle& ego, const LaneChangeParams& ego_params,
                            const LcNeighbour& critical, double dt_s) {
  if (!critical.present) return 0;
  const double secure = secure_gap_m(ego.cf, ego.speed_mps, critical.v.speed_mps, critical.v.cf.decel_mps2, dt_s);
  if (critical.gap_m < secure * (1.0 / ego_params.assertive))
    return lane_offset == -1 ? lca::kBlockedByRightLeader : lca::kBlockedByLeftLeader;
  return 0;
}

void prepare_step(LaneChangeState& s) {
  // a strategic wish survives the step (others' messages are re-sent each step)
  s.own_state = (s.own_state & lca::kStrategic) != 0 ? (s.own_state & lca::kWantsLaneChange) : 0;
  s.leading_blocker_length_m = 0;
  s.left_space_m = 0;
  s.accel_advices_mps2.clear();
  s.dont_brake = false;
  s.speed_gain_probability = std::ceil(s.speed_gain_probability * 100000.0) * 0.00001;
  s.keep_right_probability = std::ceil(s.keep_right_probability * 100000.0) * 0.00001;
}

void lane_changed(LaneChangeState& s, int best_lane_offset_after) {
  s.own_state = 0;
  s.speed_gain_probability = 0;
  s.keep_right_probability = 0;
  if (best_lane_offset_after == 0) {
    // not yet on a best lane there may still be unseen blockers to leave room for
    s.leading_blocker_length_m = 0;
    s.left_space_m = 0;
  }
  s.look_ahead_speed_mps = 0;
  s.accel_advices_mps2.clear();
  s.dont_brake = false;
}

void add_speed_advice(LaneChangeState& s, double speed_mps, double v_safe_mps, double dt_s) {
  s.accel_advices_mps2.push_back((v_safe_mps - speed_mps) / dt_s);
}

void receive_message(LaneChangeState& receiver, double receiver_speed_mps, const LcMessage& m, double dt_s) {
  if (m.reserve_length_m > 0) {
    receiver.leading_blocker_length_m = std::max(m.reserve_length_m, receiver.leading_blocker_length_m);
    return;
  }
  add_speed_advice(receiver, receiver_speed_mps, m.speed_mps, dt_s);
  receiver.own_state |= m.flags;
}

double anticipate_follow_speed_mps(const LcVehicle& ego, const LcNeighbour& leader, double dist_m, double v_max_mps,
                                   bool accelerating_leader, double dt_s) {
  double future;
  if (accelerating_leader) {
    // with accelerating leaders compare the speeds reachable within 1 s
    const double max_speed_1s = ego.speed_mps + ego.cf.max_accel_mps2 - ego.cf.max_accel_mps2 * dt_s;
    future = leader.present ? lc_follow_speed_mps(ego.cf, max_speed_1s, leader.gap_m, leader.v.speed_mps,
                                                  leader.v.cf.decel_mps2, dt_s)
                            : lc_follow_speed_mps(ego.cf, max_speed_1s, dist_m, 0, 0, dt_s);
  } else {
    // onInsertion = true because the vehicle has already moved this step
    future = leader.present ? safe_follow_speed_on_insertion_mps(ego.cf, leader.gap_m, leader.v.speed_mps,
                                                                 leader.v.cf.decel_mps2, dt_s)
                            : safe_stop_speed_relaxed_mps(ego.cf, dist_m, ego.speed_mps, dt_s);
  }
  // (lcSpeedGainLookahead > 0 would anticipate braking here; its default 0 disables it)
  return std::min(v_max_mps, future);
}

LcDecision wants_change(const LaneChangeParams& p, LaneChangeState& s, const LcSituation& sit, double dt_s) {
  LcDecision d;
  const int lane_offset = sit.lane_offset;
  const LcVehicle& ego = sit.ego;
  const std::vector<BestLane>& preb = *sit.best;
  const BestLane& curr = preb[static_cast<std::size_t>(sit.lane_index)];
  const BestLane& neigh = preb[static_cast<std::size_t>(sit.lane_index + lane_offset)];
  double current_dist = curr.length_m;
  double neigh_dist = neigh.length_m;
  int best_lane_offset = curr.best_lane_offset;
  // both lanes best: every "best_lane_offset == 0" test below then means "the target is not better"
  if (best_lane_offset == 0 && neigh.best_lane_offset == 0) best_lane_offset = lane_offset;
  const BestLane& best = preb[static_cast<std::size_t>(sit.lane_index + best_lane_offset)];
  const bool right = lane_offset == -1;
  const double pos = ego.pos_m;
  const int lca_dir = right ? lca::kRight : lca::kLeft;
  const int my_lca = right ? lca::kMRight : lca::kMLeft;
  const bool change_to_best = (right && best_lane_offset < 0) || (!right && best_lane_offset > 0);
  const double thr_right =
      p.speed_gain <= 0 ? std::numeric_limits<double>::max() : (0.2 / p.speed_gain_right) / p.speed_gain;
  const double thr_left = p.speed_gain <= 0 ? std::numeric_limits<double>::max() : 0.2 / p.speed_gain;

  // keep what others told us (blocking leader / follower bits)
  int ret = s.own_state & lca::kFromMessages;
  ret = slow_down_for_blocked(s, ego, sit.last_blocked, ret, dt_s);
  if (sit.first_blocked.present && (!sit.last_blocked.present || sit.first_blocked.v.id != sit.last_blocked.v.id))
    ret = slow_down_for_blocked(s, ego, sit.first_blocked, ret, dt_s);

  // the look-ahead speed grows at once and decays slowly
  if (ego.speed_mps > s.look_ahead_speed_mps) {
    s.look_ahead_speed_mps = ego.speed_mps;
  } else {
    const double memory = 1. - (1. - lc2013::kLookAheadSpeedMemory) * dt_s;
    s.look_ahead_speed_mps = std::max(0.0, memory * s.look_ahead_speed_mps + (1 - memory) * ego.speed_mps);
  }
  double la_dist = s.look_ahead_speed_mps * lc2013::kLookForward * p.strategic * (right ? 1 : p.lookahead_left);
  la_dist += (ego.length_m + ego.min_gap_m) * 2.;
  if (best_lane_offset == 0 && sit.leader.present && sit.leader.v.stopped && sit.leader.gap_m < current_dist - pos) {
    // a stopped leader on this lane: halved because the check below doubles it (there and back)
    la_dist =
        0.5 * ((ego.length_m + ego.min_gap_m) + (sit.leader.v.length_m + sit.leader.v.min_gap_m) + sit.leader.gap_m);
  } else if (best_lane_offset == lane_offset && sit.neigh_leader.present && sit.neigh_leader.v.stopped &&
             sit.neigh_leader.gap_m < current_dist - pos) {
    la_dist = (ego.length_m + ego.min_gap_m) + (sit.neigh_leader.v.length_m + sit.neigh_leader.v.min_gap_m) +
              sit.neigh_leader.gap_m;
  }
  if (p.strategic < 0) la_dist = -1e3;

  // (no roundabout bonus: sasim networks have no roundabouts; no stops on the route)
  const double usable_dist = current_dist - pos - best.occupation_m * lc2013::kJamFactor;
  const double max_jam = std::max(neigh.occupation_m, curr.occupation_m);
  const double neigh_left_place = std::max(0.0, neigh_dist - pos - max_jam);
  const double v_max = ego.lane_max_speed_mps;
  const double neigh_v_max = sit.neigh_lane_max_speed_mps;
  double this_lane_v_safe = v_max;
  // lcOvertakeRight = 0 and lanechange.overtake-right off: no draw, no overtaking right unless congested
  const bool check_overtake_right = !congested(ego);

  bool change_left_to_avoid_overtake_right = false;
  if (change_to_best && best_lane_offset == curr.best_lane_offset &&
      current_dist_disallows(usable_dist, best_lane_offset, la_dist)) {
    ret = ret | lca_dir | lca::kStrategic | lca::kUrgent;
  } else {
    if (sit.neigh_leader.present && check_overtake_right && !right) {
      // a slower leader on the left: follow it rather than pass it on the right
      const LcVehicle& nv = sit.neigh_leader.v;
      const double delta_v = std::max(v_max - sit.neigh_leader_lane_max_speed_mps, ego.speed_mps - nv.speed_mps);
      if (delta_v > 0) {
        const double v_max_decel = min_next_speed_mps(ego.cf, ego.speed_mps, dt_s);
        const double v_safe_follow =
            lc_follow_speed_mps(ego.cf, ego.speed_mps, sit.neigh_leader.gap_m, nv.speed_mps, nv.cf.decel_mps2, dt_s);
        const double v_stay_behind = nv.speed_mps - lc2013::kHelpOvertake_mps;
        double v_safe = v_safe_follow >= v_max_decel ? v_safe_follow : std::max(v_max_decel, v_stay_behind);
        if (s.speed_gain_probability < thr_left) v_safe = std::max(v_safe, nv.speed_mps);
        this_lane_v_safe = std::min(this_lane_v_safe, v_safe);
        add_speed_advice(s, ego.speed_mps, v_safe, dt_s);
        // push towards overtaking on the left only shortly before braking would be needed
        const double delta_gap_future = delta_v * 8;
        const double v_safe_future = lc_follow_speed_mps(
            ego.cf, ego.speed_mps, sit.neigh_leader.gap_m - delta_gap_future, nv.speed_mps, nv.cf.decel_mps2, dt_s);
        if (v_safe_future < v_safe) {
          const double rel_gain = delta_v / std::max(v_max, lc2013::kRelGainNormalizationMinSpeed_mps);
          s.speed_gain_probability += dt_s * rel_gain;
          change_left_to_avoid_overtake_right = true;
        }
      }
    }
    const bool curr_free_until_neigh_end = !sit.leader.present || neigh_dist - pos <= sit.leader.gap_m;
    const double overtake_dist =
        !sit.leader.present ? -1 : sit.leader.gap_m + ego.length_m + (sit.leader.v.length_m + sit.leader.v.min_gap_m);
    if (sit.leader.present && sit.leader.v.stopped && sit.leader.gap_m < lc2013::kReactToStoppedDistance_m &&
        std::min(neigh_dist, current_dist) - pos > overtake_dist && (!check_overtake_right || !right) &&
        p.strategic >= 0 &&
        (!sit.neigh_leader.present || !sit.neigh_leader.v.stopped || sit.neigh_leader.gap_m > overtake_dist)) {
      // do not get stuck behind a stopped leader
      current_dist = ego.pos_m + sit.leader.gap_m;
      ret = ret | lca_dir | lca::kStrategic | lca::kUrgent;
    } else if (!change_to_best && current_dist_disallows(neigh_left_place, std::abs(best_lane_offset) + 2, la_dist)) {
      // not enough room to go the wrong way and come back in time
      ret = ret | lca::kStay | lca::kStrategic;
    } else if (best_lane_offset == 0 && (neigh_left_place * 2. < la_dist)) {
      // close to the end of the best lane: leaving it would strand the vehicle
      ret = ret | lca::kStay | lca::kStrategic;
    } else if (best_lane_offset == 0 && (!sit.leader.present || !sit.leader.v.stopped) &&
               neigh.continuation_has_links &&
               ((p.strategic >= 0 && neigh_dist < lc2013::kTurnLaneDist_m) ||
                (p.strategic < 0 && curr_free_until_neigh_end))) {
      // do not leave the best lane for one that turns off soon
      ret = ret | lca::kStay | lca::kStrategic;
    }
  }
  if ((ret & lca::kStay) != 0) {
    d.state = ret;
    return d;
  }
  if ((ret & lca::kUrgent) != 0) {
    // prepare the urgent change: how much room is left, and help from the neighbours
    s.left_space_m = current_dist - pos;
    if (change_to_best && std::abs(best_lane_offset) > 1) {
      // a vehicle one lane further may need to change the other way unseen
      s.leading_blocker_length_m = std::max(right ? 20.0 : 40.0, s.leading_blocker_length_m);
    }
    // let a leader that must change the other way merge in ahead
    const int lca_counter = right ? lca::kLeft : lca::kRight;
    const bool can_continue = curr.continuation_count > 1;
    bool can_reserve = save_blocker_length(ego, sit.neigh_leader, lca_counter, s.left_space_m, can_continue,
                                           s.leading_blocker_length_m, d.messages, dt_s);
    const bool same_blocker = sit.first_blocked.present == sit.neigh_leader.present &&
                              (!sit.first_blocked.present || sit.first_blocked.v.id == sit.neigh_leader.v.id);
    if (!same_blocker)
      can_reserve &= save_blocker_length(ego, sit.first_blocked, lca_counter, s.left_space_m, can_continue,
                                         s.leading_blocker_length_m, d.messages, dt_s);
    // a low-priority relief connection: do not brake for the reservation
    if (!can_reserve) s.dont_brake = can_continue;
    const int remaining_lanes = std::max(1, std::abs(best_lane_offset));
    // SUMO's lower bound STEPS2TIME(TS) evaluates to 0.001 s (a seconds value read as milliseconds)
    const double remaining_s = std::max(0.001 * dt_s, s.left_space_m / std::max(s.look_ahead_speed_mps, kNumericalEps) /
                                                          remaining_lanes / lc2013::kUrgency);
    const double planned =
        inform_leader(p, s, ego, sit.blocked, my_lca, sit.neigh_leader, remaining_s, d.messages, dt_s);
    if (planned >= 0)
      inform_follower(s, ego, sit.blocked, my_lca, sit.neigh_follower, remaining_s, planned, d.messages, dt_s);
    d.state = ret;
    return d;
  }

  // anticipated speeds on both lanes; with accelerating leaders compare the next second only
  const bool accelerating_leader = (sit.neigh_leader.present && sit.neigh_leader.v.accel_mps2 > 0) ||
                                   (sit.leader.present && sit.leader.v.accel_mps2 > 0);
  const double neigh_lane_v_safe =
      std::min(neigh_v_max,
               anticipate_follow_speed_mps(ego, sit.neigh_leader, neigh_dist, neigh_v_max, accelerating_leader, dt_s));
  this_lane_v_safe = std::min(
      this_lane_v_safe, anticipate_follow_speed_mps(ego, sit.leader, current_dist, v_max, accelerating_leader, dt_s));

  // a high inconvenience prevents cooperative changes
  double inconvenience = lane_offset < 0 ? s.speed_gain_probability / thr_right : -s.speed_gain_probability / thr_left;
  const double rel_speed_diff =
      this_lane_v_safe == 0 ? 0
                            : (this_lane_v_safe - neigh_lane_v_safe) / std::max(this_lane_v_safe, neigh_lane_v_safe);
  inconvenience = std::max(rel_speed_diff, inconvenience);
  inconvenience = std::min(1.0, inconvenience);
  const bool speed_gain_inconvenient = inconvenience > p.cooperative;

  // on fast roads, do not get stranded on a right lane that leaves the best lanes (on-ramps)
  if (right && best_lane_offset == 0 && ego.lane_speed_limit_mps > lc2013::kOnrampLaneLimit_mps &&
      s.look_ahead_speed_mps > kHaltingSpeed_mps) {
    d.state = ret | lca::kStay | lca::kStrategic;
    return d;
  }

  // make room for a blocked follower on this lane (cooperative)
  if ((s.own_state & (lca::kAmBlockingFollower | lca::kAmBlockingFollowerDontBrake)) != 0 && !speed_gain_inconvenient &&
      (s.own_state & my_lca) != 0 &&
      (change_to_best || current_dist_allows(neigh_dist, std::abs(best_lane_offset) + 1, la_dist))) {
    d.state = ret | lca_dir | lca::kCooperative | lca::kUrgent;
    return d;
  }

  const double relative_gain =
      (neigh_lane_v_safe - this_lane_v_safe) / std::max(neigh_lane_v_safe, lc2013::kRelGainNormalizationMinSpeed_mps);

  if (right) {
    if (this_lane_v_safe - 5 / 3.6 > neigh_lane_v_safe) {
      // this lane is clearly faster than the right one
      if (s.speed_gain_probability < 0) s.speed_gain_probability *= std::pow(0.5, dt_s);
    } else {
      if (s.speed_gain_probability < 0 || relative_gain > 0) s.speed_gain_probability -= dt_s * relative_gain;
      // keep right (Rechtsfahrgebot)
      const double road_speed_factor = v_max / ego.lane_speed_limit_mps;
      double acceptance_time;
      if (p.keep_right_acceptance_time_s == -1) {
        // legacy: scale with the current speed
        acceptance_time = 7 * road_speed_factor * std::max(1.0, ego.speed_mps);
      } else {
        acceptance_time = p.keep_right_acceptance_time_s * road_speed_factor;
        if (sit.follower.present &&
            sit.follower.gap_m < 2 * own_brake_gap_m(sit.follower.v.cf, sit.follower.v.speed_mps, dt_s) &&
            sit.follower.v.speed_mps >= ego.speed_mps) {
          // a faster follower shortens the acceptance time
          acceptance_time *= std::max(1.0, ego.speed_mps) / std::max(1.0, sit.follower.v.speed_mps);
          const double f_rsf = sit.follower.v.lane_max_speed_mps / sit.follower.v.lane_speed_limit_mps;
          if (f_rsf > road_speed_factor) acceptance_time /= f_rsf;
        }
      }
      double full_speed_gap = std::max(0., neigh_dist - own_brake_gap_m(ego.cf, v_max, dt_s));
      double full_speed_driving_s = std::min(acceptance_time, full_speed_gap / v_max);
      if (sit.neigh_leader.present && sit.neigh_leader.v.speed_mps < v_max) {
        full_speed_gap = std::max(
            0.,
            std::min(full_speed_gap, sit.neigh_leader.gap_m - secure_gap_m(ego.cf, v_max, sit.neigh_leader.v.speed_mps,
                                                                           sit.neigh_leader.v.cf.decel_mps2, dt_s)));
        full_speed_driving_s = std::min(full_speed_driving_s, full_speed_gap / (v_max - sit.neigh_leader.v.speed_mps));
      }
      // stay if a slow leader on this lane could not be overtaken on the right
      if (check_overtake_right && sit.leader.present && sit.leader_lane_max_speed_mps < v_max) {
        full_speed_gap = std::min(full_speed_gap, sit.leader.gap_m);
        full_speed_driving_s = std::min(full_speed_driving_s, full_speed_gap / (v_max - sit.leader.v.speed_mps));
        const double rel_gain =
            (v_max - sit.leader_lane_max_speed_mps) / std::max(v_max, lc2013::kRelGainNormalizationMinSpeed_mps);
        // tie-breaker against Buridan's paradox
        s.speed_gain_probability += dt_s * rel_gain;
      }
      const double delta_prob = thr_right * (full_speed_driving_s / acceptance_time) / lc2013::kKeepRightTime_s;
      s.keep_right_probability -= dt_s * delta_prob;
      if (s.keep_right_probability * p.keep_right < -thr_right) {
        d.state = ret | lca_dir | lca::kKeepRight;
        return d;
      }
    }
    if (s.speed_gain_probability < -thr_right &&
        neigh_dist / std::max(.1, ego.speed_mps) > lc2013::kSpeedGainMinRunTime_s) {
      d.state = ret | lca_dir | lca::kSpeedGain;
      return d;
    }
  } else {
    if (this_lane_v_safe > neigh_lane_v_safe) {
      if (s.speed_gain_probability > 0) s.speed_gain_probability *= std::pow(0.5, dt_s);
    } else if (this_lane_v_safe == neigh_lane_v_safe) {
      if (s.speed_gain_probability > 0) s.speed_gain_probability *= std::pow(0.8, dt_s);
    } else {
      s.speed_gain_probability += dt_s * relative_gain;
    }
    if (s.speed_gain_probability > thr_left && (relative_gain > kNumericalEps || change_left_to_avoid_overtake_right) &&
        neigh_dist / std::max(.1, ego.speed_mps) > lc2013::kSpeedGainMinRunTime_s) {
      d.state = ret | lca_dir | lca::kSpeedGain;
      return d;
    }
  }
  // towards the best lane when it costs no speed
  if (change_to_best && best_lane_offset == curr.best_lane_offset && p.strategic >= 0 && relative_gain >= 0 &&
      (right ? s.speed_gain_probability < 0 : s.speed_gain_probability > 0)) {
    d.state = ret | lca_dir | lca::kStrategic;
    return d;
  }
  d.state = ret;
  return d;
}

double patch_speed(const LaneChangeParams& p, LaneChangeState& s, const LcVehicle& ego, double min_mps,
                   double wanted_mps, double max_mps, bool edge_has_lane_changer, int best_lane_offset, double dt_s) {
  // negative minimum speeds come only from the ballistic update
  double min = std::max(min_mps, 0.0);
  double max = max_mps;
  const double wanted = wanted_mps;
  const int state = s.own_state;
  double n_v_safe = wanted;
  bool got_one = false;
  // leave room for a blocking leader that must merge in ahead (counter-lane change)
  if (s.leading_blocker_length_m != 0) {
    const double space = s.left_space_m - s.leading_blocker_length_m - 1.0 - ego.min_gap_m;
    if (space > 0) {
      const double v_min_emergency = min_next_speed_emergency_mps(ego.cf, ego.speed_mps, dt_s);
      const double safe = stop_speed_mps(ego.cf, ego.speed_mps, space, dt_s);
      max = std::min(max, std::max(safe, v_min_emergency));
      if (safe < wanted) {
        if (safe < min && safe >= v_min_emergency) min = std::max(v_min_emergency, safe);
        n_v_safe = std::max(min, safe);
        got_one = true;
      }
    }
  }
  const double coop_weight = std::max(0.0, std::min(1.0, p.cooperative_speed));
  for (double a : s.accel_advices_mps2) {
    const double v = ego.speed_mps + a * dt_s;
    if (v >= min && v <= max) {
      n_v_safe = std::min(v * coop_weight + (1 - coop_weight) * wanted, n_v_safe);
      got_one = true;
    }
  }
  if (got_one && !s.dont_brake) return n_v_safe;
  // blocked: strategic changers speed up (decelerations come as advices); cooperative ones adjust a little
  if ((state & lca::kWantsLaneChange) != 0 && (state & lca::kBlocked) != 0) {
    if ((state & lca::kStrategic) != 0) return (max + wanted) / 2.0;
    if ((state & lca::kCooperative) != 0) {
      if ((state & lca::kBlockedByLeader) != 0) return wanted >= 0. ? (std::max(0., min) + wanted) / 2.0 : wanted;
      if ((state & lca::kBlockedByFollower) != 0) return (max + wanted) / 2.0;
    }
  }
  // a blocking leader speeds up to let the changer in behind it
  if ((state & lca::kAmBlockingLeader) != 0) return (max + wanted) / 2.0;
  if (!edge_has_lane_changer) lane_changed(s, best_lane_offset);
  return wanted;
}

}  // namespace sasim::sim
