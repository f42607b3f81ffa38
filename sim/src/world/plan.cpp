// Stage 2 of the step: every vehicle's safe speed from start-of-step states.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

/// Safe speed for the coming step from start-of-step states (MSVehicle::planMoveInternal
/// and processLinkApproaches; internal lanes are followed, their links open).
double Simulation::Impl::plan(int slot, int leader, double lengths_in_front_m) {
  RtVeh& e = veh[static_cast<std::size_t>(slot)];
  const KraussParams& kp = e.kp;
  const double v_old = e.speed_mps;
  const double max_v = max_next_speed_mps(kp, v_old, kDt);
  const double v_min_comf = min_next_speed_mps(kp, v_old, kDt);
  double lane_max_v = std::max(lane_max(e, e.lane), v_min_comf);
  double v = std::min(max_v, lane_max_v);
  double dist = -1.0;  // look-ahead distance, computed when first needed
  int lane = e.lane;
  int ri = e.ri;
  double seen = lanes[static_cast<std::size_t>(lane)].length_m - e.pos_m;
  // SUMO's vLinkPass: the speed a link may be passed at, the arrival speed the vehicle
  // registers there. An upper bound from accelerating over what is seen of the own lane, lowered
  // only by leaders (on the lanes and inside junctions) as the look-ahead meets them.
  double v_link_pass = speed_after_distance_mps(seen, v, kp.max_accel_mps2, lane_max_v);
  double seen_non_internal = 0.0;
  // planMoveInternal's look-ahead counts internal lanes apart and ends only past a link without a via.
  double seen_internal = lanes[static_cast<std::size_t>(lane)].internal ? seen : 0.0;
  bool had_non_internal = false;
  bool first = true;
  // The look-ahead ends once far enough past a link without a via and no longer needed.
  const auto look_further = [&](bool set_request) {
    if (!had_non_internal ||
        !(seen_non_internal > std::max(e.length_m * kLookAheadLengths, e.length_m + seen_internal)))
      return true;
    if (dist < 0) dist = max_v * kDt + brake_gap_m(max_v, kp.decel_mps2, kp.tau_s, kDt);
    return set_request && v > 0 && seen <= dist;
  };
  // Past a link: the speed limit ahead, and the last vehicle on (or partly on) the lane entered.
  const auto move_on = [&](int next) {
    lane = next;
    lane_max_v = lane_max(e, lane);
    // freeSpeed never returns less than its target, so a lane at least as fast cannot bind.
    if (lane_max_v < v)
      v = std::min(std::max(free_speed_mps(kp.decel_mps2, seen, lane_max_v, false, kDt), v_min_comf), v);
    const RtLane& nl = lanes[static_cast<std::size_t>(lane)];
    (nl.internal ? seen_internal : seen_non_internal) += nl.length_m;
    leader = nl.vehicles.empty() ? nl.partial : nl.vehicles.back();
    if (leader == slot) leader = -1;
    seen += nl.length_m;
    first = false;
  };
  e.scratch.closed_at_lane_end = false;
  e.scratch.pass_min_mps = 0.0;
  e.scratch.waits_next = false;
  // The links met on the way (SUMO's DriveProcessItems), for keeping junctions clear.
  std::vector<LinkAhead>& ahead = scratch_links;
  ahead.clear();
  scratch_link_lanes.clear();
  bool keep_clear_ahead = false;
  // SUMO's myVLinkWait: the speed so far, also stopping before the link at `seen` (the stop
  // offset as for the links below: 1 m where the vehicle expects priority or stops for a signal).
  const auto wait_speed = [&](double v_now, bool expect_priority) {
    const double brake_dist = brake_gap_m(v_old, kp.decel_mps2, 0.0, kDt);
    double offset = expect_priority ? kStopLineGap_m : kPositionEps_m;
    if (seen >= brake_dist) offset = std::min(offset, seen - brake_dist);
    offset = std::max(kPositionEps_m, offset);
    return std::min(v_now, stop_speed_mps(kp, v_old, std::max(0.0, seen - offset), kDt));
  };
  const auto add_link = [&](int conn, int onto, bool exit, bool request, bool opened, double v_pass, double v_wait) {
    if (!has_vias) return;
    LinkAhead a;
    a.has_link = conn >= 0;
    if (conn >= 0) {
      const RtConn& c = conns[static_cast<std::size_t>(conn)];
      a.exit = exit;
      a.has_via = !exit && c.via >= 0;
      a.keep_clear = !exit && c.keep_clear;
      a.priority = exit || has_priority(conn);  // exit links are major
      keep_clear_ahead = keep_clear_ahead || a.keep_clear;
    }
    a.request = request;
    a.opened = opened;
    a.dist_m = seen;
    a.v_pass_mps = v_pass;
    a.v_wait_mps = v_wait;
    ahead.push_back(a);
    scratch_link_lanes.push_back(onto);
  };
  // Every way out of the planning: the links are checked for junctions to keep clear first.
  const auto done = [&](double v_safe) { return keep_clear_ahead ? keep_junctions_clear(slot, v_safe, lengths_in_front_m) : v_safe; };
  // `leader`: the vehicle ahead on the own lane, or one whose back still covers the lane end.
  while (true) {
    if (leader >= 0) {
      const RtVeh& w = veh[static_cast<std::size_t>(leader)];
      const double pred_back = back_on_lane(w, lane);
      const double gap = first ? pred_back - e.pos_m - e.min_gap_m
                               : pred_back + seen - lanes[static_cast<std::size_t>(lane)].length_m - e.min_gap_m;
      // A leader this far away cannot bind (the safe speed at that gap exceeds v and the pass
      // speed by far): skipping the exact formula changes nothing and saves most of the work in
      // free flow.
      const double bound = std::max(v, v_link_pass);
      if (gap < e.free_gap_c2 * bound * bound + e.free_gap_c1 * bound + e.free_gap_c0) {
        const double v_follow = follow_speed_mps(kp, v_old, gap, w.speed_mps, w.kp.apparent_decel_mps2, kDt);
        v = std::min(v, v_follow);
        v_link_pass = std::min(v_link_pass, v_follow);
      }
    }
    if (lanes[static_cast<std::size_t>(lane)].internal) {
      // Leaving the junction: the way out is a major link, foes were dealt with on entering,
      // but those still inside it, short of where the vias cross, are leaders.
      const int via_conn = lanes[static_cast<std::size_t>(lane)].via_conn;
      if (opt.merge == MergeModel::zipper && !conns[static_cast<std::size_t>(via_conn)].merge_peers.empty())
        v = std::min(v, merge_speed(e, via_conn, seen));
      had_non_internal = true;
      bool request = v > kNumericalEpsSpeed || first;  // first: leavingCurrentIntersection
      double v_wait = wait_speed(v, true);
      if (!conns[static_cast<std::size_t>(via_conn)].crossings.empty()) {
        // Before the junction the vehicle can at least drive up to its entry and wait there.
        const double floor =
            first || ahead.empty() ? std::numeric_limits<double>::quiet_NaN() : ahead.back().v_wait_mps;
        v_link_pass = std::min(v_link_pass, junction_leaders(slot, via_conn, seen, v, floor, request));
        v_wait = std::min(v_wait, v);
      }
      add_link(via_conn, lanes[static_cast<std::size_t>(lane)].via_to, true, request, true, v, v_wait);
      if (!look_further(request)) break;
      ++ri;
      move_on(lanes[static_cast<std::size_t>(lane)].via_to);
      continue;
    }
    if (ri + 1 == static_cast<int>(e.route.links.size())) {
      // SUMO's arrival term max(eps, freeSpeed(..., laneMaxV)) is never below laneMaxV >= v.
      add_link(-1, -1, false, false, false, v, v);
      break;
    }
    const int next_lane = lane_at(e, ri + 1);
    if (next_lane < 0) {
      // A lane that does not lead on along the route: stop at its end until a lane change
      // (MSVehicle::planMoveInternal without a link: lane_end_speed_mps for the own lane).
      e.scratch.closed_at_lane_end = first;
      const double v_stop = std::min(v, stop_speed_mps(kp, v_old, seen, kDt));
      add_link(-1, -1, false, false, false, v_stop, v_stop);
      return done(v_stop);
    }
    const int conn = conn_between(lane, next_lane);
    const int via = conns[static_cast<std::size_t>(conn)].via;
    const int onto = via < 0 ? next_lane : via;  // the lane the link leads onto
    const double via_len_m = via < 0 ? 0.0 : lanes[static_cast<std::size_t>(via)].length_m;
    const char state = link_state(conn);
    const bool red = is_red(state);
    const bool yellow_or_red = red || is_yellow(state);
    const double brake_dist = brake_gap_m(v_old, kp.decel_mps2, 0.0, kDt);
    const bool can_brake_before_lane_end = seen >= brake_dist;
    const bool can_brake_before_stop_line = seen >= brake_dist;
    double stop_offset = yellow_or_red || state == 'G' ? kStopLineGap_m : kPositionEps_m;
    if (can_brake_before_lane_end) stop_offset = std::min(stop_offset, seen - brake_dist);
    stop_offset = std::max(kPositionEps_m, stop_offset);
    // Red is a hard stop; yellow stops only a vehicle that can still brake comfortably.
    if ((yellow_or_red && can_brake_before_stop_line) || red) {
      const double stop_dist = std::max(0.0, seen - stop_offset);
      e.scratch.closed_at_lane_end = first;
      const double v_stop = std::min(v, stop_speed_mps(kp, v_old, stop_dist, kDt));
      e.scratch.waits_next = true;
      add_link(conn, onto, false, false, false, v_stop, v_stop);
      return done(v_stop);
    }
    // SUMO 1.15 does not let a vehicle that is past braking for a yellow linger before it:
    // dawdling may not leave it short of the line. processLinkApproaches sets vSafeMin =
    // min(DIST2SPEED(myDistance + POSITION_EPS), myVLinkPass) at every opened link without
    // priority (yellow 'y' is one: MSLink::havePriority is true for upper case states only), so
    // the last such link wins. myVLinkPass is the
    // speed planned up to this link only; finalize_lane caps the minimum by the final safe
    // speed, which still includes the leader beyond the line.
    if (is_yellow(state)) e.scratch.pass_min_mps = std::min(seen + kPositionEps_m, v);
    // A green movement without priority ('g', or unsignalised and yielding) stops its vehicle
    // at the line while it finds no gap in the streams it yields to (the time window it would
    // occupy the link in, as it registers it there: approach_window), and, gap or not, until the
    // vehicle is within the foe visibility distance, where it sees its foes
    // (MSVehicle::processLinkApproaches: !determinedFoePresence; SUMO's cont links, which wait
    // inside, excepted). From there it must at least cross, as at a yellow light.
    const RtConn& cn = conns[static_cast<std::size_t>(conn)];
    const bool minor_green = (state == 'g' || cn.signal < 0) && !has_priority(conn);
    const bool sees_foes = cn.waits_inside || seen <= kFoeVisibility_m;
    if (minor_green && ((!cn.yields_to.empty() && can_brake_before_stop_line &&
                         !gap_available(conn, own_window(slot, conn, seen, v, v_link_pass),
                                        Impatience{impatience(e.trip.halted_s, opt.time_to_impatience_s),
                                                   static_cast<double>(step - 1) * kDt})) ||
                        !sees_foes)) {
      // Like SUMO's minor links, it stops just POSITION_EPS short of the line.
      const double v_stop = std::min(v, stop_speed_mps(kp, v_old, std::max(0.0, seen - kPositionEps_m), kDt));
      e.scratch.closed_at_lane_end = false;
      e.scratch.waits_next = true;
      add_link(conn, onto, false, v > kNumericalEpsSpeed, false, v, v_stop);
      return done(v_stop);
    }
    if (minor_green && !cn.waits_inside) e.scratch.pass_min_mps = std::min(seen + kPositionEps_m, v);
    if (opt.merge == MergeModel::zipper && !conns[static_cast<std::size_t>(conn)].merge_peers.empty())
      v = std::min(v, merge_speed(e, conn, seen + via_len_m));
    const bool set_request = v > kNumericalEpsSpeed;
    add_link(conn, onto, false, set_request, true, v,
             wait_speed(v, yellow_or_red || state == 'G'));
    had_non_internal = had_non_internal || via < 0;
    if (!look_further(set_request)) break;
    if (via < 0) ++ri;  // onto a via the route index stays that of the from lane
    move_on(onto);
  }
  return done(v);
}

double Simulation::Impl::keep_junctions_clear(int slot, double v, double lengths_in_front_m) {
  RtVeh& e = veh[static_cast<std::size_t>(slot)];
  std::vector<LinkAhead>& ahead = scratch_links;
  // What each link leads onto, as checkRewindLinkLanes reads it.
  std::vector<LaneOccupant>& rear_first = scratch_occupants;
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    LinkAhead& a = ahead[i];
    if (!a.has_link) continue;
    const RtLane& ln = lanes[static_cast<std::size_t>(scratch_link_lanes[i])];
    a.lane_length_m = ln.length_m;
    rear_first.clear();
    for (auto it = ln.vehicles.rbegin(); it != ln.vehicles.rend(); ++it) {
      const RtVeh& w = veh[static_cast<std::size_t>(*it)];
      a.via_brutto_m += w.length_m + w.min_gap_m;
      if (*it != slot)
        rear_first.push_back({w.pos_m - w.length_m, w.speed_mps,
                              brake_gap_m(w.speed_mps, w.kp.decel_mps2, w.kp.tau_s, kDt), w.length_m + w.min_gap_m});
    }
    a.space_m = space_till_last_standing_m(ln.length_m, rear_first, a.halting_on_lane);
    // getLastAnyVehicle: the rear vehicle on the lane, else one whose back still covers it.
    const int last = !ln.vehicles.empty() ? ln.vehicles.back() : ln.partial;
    a.lane_empty = last < 0 || last == slot;
    a.last_waits = !a.lane_empty && veh[static_cast<std::size_t>(last)].waits_at_link;
  }
  const bool on_via = lanes[static_cast<std::size_t>(e.lane)].internal;
  const int removal = rewind_link_requests(ahead, lengths_in_front_m, e.length_m + e.min_gap_m, e.length_m,
                                           brake_gap_m(e.speed_mps, e.kp.decel_mps2, 0.0, kDt), on_via);
  if (removal < 0) return v;
  bool waits = false;
  const double v_safe = link_approach_speed_mps(ahead, v, waits);
  e.scratch.waits_next = waits;
  // Stopping for the link at the own lane's end: never past it (as for a closed signal).
  if (removal == 0 && !ahead.front().request) e.scratch.closed_at_lane_end = true;
  return v_safe;
}

/// Gap acceptance for a permissive movement (MSLink::opened): no vehicle approaching a priority
/// link it yields to, while that link has right of way, may expect to occupy it within the
/// movement's own window `own` plus the look-ahead (blocked_by_foe, with the waiting vehicle's
/// impatience `imp`), and no
/// vehicle may still be crossing that link's stop line. Every vehicle on the foe's lane bound for
/// the foe's lane beyond registers, as in SUMO, not only the front one; each with the speed it
/// can plan from start-of-step states (its acceleration, the lane's limit and the vehicle ahead),
/// so the order of evaluation does not matter. Vehicles on the lanes before the foe's lane are
/// not counted (SUMO counts those whose look-ahead reaches the link).
bool Simulation::Impl::gap_available(int conn, const LinkWindow& own, Impatience imp) const {
  for (int f : conns[static_cast<std::size_t>(conn)].yields_to) {
    const RtConn& fc = conns[static_cast<std::size_t>(f)];
    const char fs = link_state(f);
    if (fs != 'G') continue;  // only a priority stream that currently has right of way
    const RtLane& fl = lanes[static_cast<std::size_t>(fc.from_lane)];
    if (fl.partial >= 0) {
      // A foe is still crossing its stop line. Where the vias cross, SUMO meets it on its via
      // (junction_leaders); else it is taken to be past the conflict once wholly on its via (a
      // queue standing on a via would otherwise block the movement for good).
      const RtVeh& w = veh[static_cast<std::size_t>(fl.partial)];
      if (w.lane == fc.to_lane || (w.lane == fc.via && !crosses(conn, f))) return false;
    }
    const double link_len = fc.via < 0 ? 0.0 : lanes[static_cast<std::size_t>(fc.via)].length_m;
    // The vehicle ahead of the next one on the foe's lane: first the last one on the foe's via.
    int ahead = fc.via >= 0 && !lanes[static_cast<std::size_t>(fc.via)].vehicles.empty()
                    ? lanes[static_cast<std::size_t>(fc.via)].vehicles.back()
                    : -1;
    double ahead_back_m = ahead >= 0 ? veh[static_cast<std::size_t>(ahead)].pos_m -
                                           veh[static_cast<std::size_t>(ahead)].length_m + fl.length_m
                                     : 0.0;
    for (int s : fl.vehicles) {
      const RtVeh& w = veh[static_cast<std::size_t>(s)];
      const bool last_link = w.ri + 1 >= static_cast<int>(w.route.links.size());
      const int next = last_link ? -1 : w.route.lanes[static_cast<std::size_t>(w.ri + 1)];
      const double lane_limit = lane_max(w, fc.from_lane);
      double v_w = std::min(max_next_speed_mps(w.kp, w.speed_mps, kDt), lane_limit);
      // Its pass speed (vLinkPass): accelerating over the way to the line, lowered by its leader.
      double pass_w = speed_after_distance_mps(fl.length_m - w.pos_m, v_w, w.kp.max_accel_mps2, lane_limit);
      if (ahead >= 0) {
        const RtVeh& a = veh[static_cast<std::size_t>(ahead)];
        const double v_follow = follow_speed_mps(w.kp, w.speed_mps, ahead_back_m - w.pos_m - w.min_gap_m, a.speed_mps,
                                                 a.kp.apparent_decel_mps2, kDt);
        v_w = std::min(v_w, v_follow);
        pass_w = std::min(pass_w, v_follow);
      }
      ahead = s;
      ahead_back_m = w.pos_m - w.length_m;
      if (last_link || (next >= 0 && next != fc.to_lane)) continue;  // registers at another link
      const LinkWindow foe = approach_window(fl.length_m - w.pos_m, v_w, pass_w, w.speed_mps, true, link_len,
                                             lane_max(w, fc.via < 0 ? fc.to_lane : fc.via), w.length_m, w.kp, kDt);
      if (blocked_by_foe(foe, own.arrival_s, own.leave_s, imp, kLinkLookahead_s, kDt)) return false;
    }
  }
  return true;
}

/// The window vehicle `slot` asks for at link `conn`, `seen` ahead, planning speed `v` and pass
/// speed `v_pass` (SUMO's vLinkPass, the arrival speed it registers): it expects
/// to leave the link no faster than the vehicle ahead on the via and the foes inside the junction
/// let it (DriveProcessItem::adaptLeaveSpeed, from MSVehicle::adaptToLeader and
/// adaptToJunctionLeader with the link as lastLink).
LinkWindow Simulation::Impl::own_window(int slot, int conn, double seen, double v, double v_pass) const {
  const RtVeh& e = veh[static_cast<std::size_t>(slot)];
  const RtConn& c = conns[static_cast<std::size_t>(conn)];
  const int onto = c.via < 0 ? c.to_lane : c.via;
  const double via_len = c.via < 0 ? 0.0 : lanes[static_cast<std::size_t>(c.via)].length_m;
  const double lane_limit = lane_max(e, onto);
  LinkWindow w = approach_window(seen, v, v_pass, e.speed_mps, false, via_len, lane_limit, e.length_m, e.kp, kDt);
  if (c.via < 0) return w;
  double leave = w.leave_speed_mps;
  const RtLane& vl = lanes[static_cast<std::size_t>(c.via)];
  const double seen_exit = seen + via_len;
  const int ahead = vl.vehicles.empty() ? vl.partial : vl.vehicles.back();
  if (ahead >= 0 && ahead != slot) {
    const RtVeh& a = veh[static_cast<std::size_t>(ahead)];
    const double gap = back_on_lane(a, c.via) + seen_exit - via_len - e.min_gap_m;
    leave = std::min(leave, follow_speed_mps(e.kp, leave, gap, a.speed_mps, a.kp.apparent_decel_mps2, kDt));
  }
  if (!c.crossings.empty()) {
    double v_probe = v;
    bool request_probe = true;
    leave = std::min(leave, junction_leaders(slot, conn, seen_exit, v_probe, std::numeric_limits<double>::quiet_NaN(),
                                             request_probe));
  }
  if (leave < w.leave_speed_mps)
    w = approach_window(seen, v, v_pass, e.speed_mps, false, via_len, std::min(lane_limit, leave), e.length_m, e.kp,
                        kDt);
  return w;
}

bool Simulation::Impl::crosses(int conn, int foe) const {
  for (const RtCrossing& x : conns[static_cast<std::size_t>(conn)].crossings)
    if (x.foe == foe) return true;
  return false;
}

/// MSLink::getLeaderInfo for a crossing (neither origin nor target shared), each foe vehicle
/// handed to MSVehicle::checkLinkLeader as SUMO iterates them: foe lanes in request order, on
/// each the vehicle partly on it first, then front to back.
double Simulation::Impl::junction_leaders(int slot, int via_conn, double seen, double& v, double v_floor,
                                          bool& request) const {
  const RtVeh& e = veh[static_cast<std::size_t>(slot)];
  const RtConn& c = conns[static_cast<std::size_t>(via_conn)];
  const double dist_to_entry = seen - lanes[static_cast<std::size_t>(c.via)].length_m;
  const bool on_junction = e.lane == c.via;
  double least = kInf;
  for (const RtCrossing& x : c.crossings) {
    const double dist_to_crossing = seen - x.behind_m;
    if (dist_to_crossing + x.foe_width_m < 0.0) continue;  // already past this crossing point
    const RtConn& fc = conns[static_cast<std::size_t>(x.foe)];
    // Green on both sides, a foe waiting before its internal junction only counts in the way.
    const auto green = [&](int k) {
      const char st = link_state(k);
      return conns[static_cast<std::size_t>(k)].signal >= 0 && (st == 'G' || st == 'g');
    };
    const bool ignore_green_cont = x.foe_blocks && green(via_conn) && green(x.foe) && c.from_lane != fc.from_lane;
    const RtLane& fl = lanes[static_cast<std::size_t>(x.foe_via)];
    const auto consider = [&](int s) {
      if (s == slot) return;
      const RtVeh& w = veh[static_cast<std::size_t>(s)];
      const double back = back_on_lane(w, x.foe_via);
      const double front = w.lane == x.foe_via ? w.pos_m : back + w.length_m;
      if (!(back < x.to_m && front > x.from_m)) return;  // not on SUMO's foe lane
      const double back_dist = x.foe_at_m - (back - x.from_m);
      const bool past = back_dist + x.own_width_m < 0.0;
      const bool in_the_way = !past && dist_to_crossing > 0.0 && back_dist < w.length_m;
      if (ignore_green_cont && !in_the_way) return;
      if (dist_to_crossing < -kPositionEps_m && !in_the_way) return;
      double gap = -1.0;  // a foe before its waiting point always blocks
      if (!x.foe_blocks) {
        if (past) return;
        gap = dist_to_crossing - e.min_gap_m - back_dist - x.own_width_m;
      }
      // A foe still on the stretch that always blocks must be stopped for before the junction.
      const bool stop_asap = x.foe_blocks && w.lane == x.foe_via && front <= x.to_m;
      if (on_junction && !in_the_way && !foe_goes_first(e, w, x.foe_via)) return;
      const double v_safe =
          junction_leader_speed_mps(e.kp, e.speed_mps, gap, w.speed_mps, w.kp.apparent_decel_mps2, dist_to_entry,
                                    stop_asap ? -1.0 : dist_to_crossing, e.min_gap_m, kDt);
      least = std::min(least, v_safe);
      v = std::min(v, v_safe);
      if (!std::isnan(v_floor)) v = std::max(v, v_floor);
      if (v < kHaltingSpeed_mps && w.trip.halted_s > kJunctionBlockage_s) request = false;
    };
    if (fl.partial >= 0) consider(fl.partial);
    for (int s : fl.vehicles) consider(s);
  }
  return least;
}

bool Simulation::Impl::foe_goes_first(const RtVeh& e, const RtVeh& w, int foe_via) const {
  if (w.lane != foe_via) return true;  // only partly inside the junction
  // SUMO weighs right of way only to choose which entry time counts, the junction's or its
  // conflict area's; without internal junctions a vehicle enters both in the same step, so the
  // order of entering alone decides: the vehicle that entered first goes first.
  if (e.junction_entry_step == w.junction_entry_step) {
    if (e.speed_mps == w.speed_mps) return vehicle_id(e) < vehicle_id(w);
    return e.speed_mps < w.speed_mps;  // the faster one keeps moving
  }
  return e.junction_entry_step > w.junction_entry_step;
}

/// Zipper merge: treat the nearest vehicle that is closer to the merge point on another lane
/// feeding the same lane (and will go now) as a leader, at its distance along the merge.
double Simulation::Impl::merge_speed(const RtVeh& e, int conn, double seen) const {
  const RtConn& c = conns[static_cast<std::size_t>(conn)];
  double v = kInf;
  for (int peer : c.merge_peers) {
    const RtConn& pc = conns[static_cast<std::size_t>(peer)];
    // A priority stream does not zip with a movement that has to yield to it.
    if (std::find(pc.yields_to.begin(), pc.yields_to.end(), conn) != pc.yields_to.end()) continue;
    // Distances are to the merge point: the end of the peer's via, if it has one.
    const double via_len = pc.via >= 0 ? lanes[static_cast<std::size_t>(pc.via)].length_m : 0.0;
    const auto follow = [&](const RtVeh& w, double d) {
      const bool ahead = d < seen || (d == seen && pc.from_lane < c.from_lane);
      if (!ahead) return false;
      const double gap = seen - d - w.length_m - e.min_gap_m;
      v = std::min(v, follow_speed_mps(e.kp, e.speed_mps, gap, w.speed_mps, w.kp.apparent_decel_mps2, kDt));
      return true;  // the rest of that stream is behind w
    };
    if (pc.via >= 0 && !lanes[static_cast<std::size_t>(pc.via)].vehicles.empty()) {
      const RtVeh& w = veh[static_cast<std::size_t>(lanes[static_cast<std::size_t>(pc.via)].vehicles.front())];
      if (follow(w, via_len - w.pos_m)) continue;
    }
    if (!is_go(link_state(peer))) continue;
    const RtLane& pl = lanes[static_cast<std::size_t>(pc.from_lane)];
    for (int s : pl.vehicles) {
      const RtVeh& w = veh[static_cast<std::size_t>(s)];
      // A vehicle that stopped for its line last step (a gap it has not found, a junction to
      // keep clear) does not come on, nor does anyone behind it: zipping with it could hold the
      // vehicle that it is waiting for.
      if (w.waits_at_link) break;
      if (w.ri + 1 >= static_cast<int>(w.route.links.size())) continue;
      if (w.route.lanes[static_cast<std::size_t>(w.ri + 1)] != c.to_lane) continue;
      if (follow(w, pc.via >= 0 ? pl.length_m - w.pos_m + via_len : pl.length_m - w.pos_m)) break;
    }
  }
  return v;
}

}  // namespace sasim::sim
