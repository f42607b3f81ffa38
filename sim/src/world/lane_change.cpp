// The lane-change stage of the step: SUMO 1.15's MSEdgeControl::changeLanes with LC2013 at 1 s.
// After the moves and arrivals, each link with more than one lane runs SUMO's changer loop
// (MSLaneChanger::laneChange): its vehicles front to back over all lanes, right before left, at
// most one instantaneous change per vehicle, hopped vehicles visible to those behind, messages to
// neighbours delivered at once. The decisions are the pure functions of sim/lane_change.h; this
// file only finds the neighbours and applies the changes (docs/lane-changing.md, section 3).
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {
namespace {

/// One lane of the link being changed (MSLaneChanger::ChangeElem).
struct ChangerLane {
  int lead = -1;  // last processed vehicle that stayed on this lane (nearest ahead of the candidate)
  int hopped = -1;
  int last_blocked = -1;
  int first_blocked = -1;
  double dens_m = 0.0;     // length + minGap of the vehicles processed onto this lane
  std::vector<int> queue;  // unprocessed vehicles, front first
  std::size_t next = 0;    // first unprocessed in queue
  std::vector<int> after;  // the lane's vehicles after the pass, front first
  int front() const { return next < queue.size() ? queue[next] : -1; }
};

}  // namespace

LcVehicle Simulation::Impl::lc_view(int slot) const {
  const RtVeh& v = veh[static_cast<std::size_t>(slot)];
  const RtLane& ln = lanes[static_cast<std::size_t>(v.lane)];
  LcVehicle o;
  o.id = slot;
  o.pos_m = v.pos_m;
  o.speed_mps = v.speed_mps;
  o.accel_mps2 = (v.speed_mps - v.prev_speed_mps) / kDt;
  o.length_m = v.length_m;
  o.min_gap_m = v.min_gap_m;
  o.cf = v.kp;
  o.lane_length_m = ln.length_m;
  o.lane_max_speed_mps = lane_max(v, v.lane);
  o.lane_speed_limit_mps = ln.speed_mps;
  return o;
}

LcNeighbour Simulation::Impl::lc_neighbour(int slot, double gap_m) const {
  LcNeighbour n;
  if (slot < 0) return n;
  n.present = true;
  n.v = lc_view(slot);
  n.gap_m = gap_m;
  const LaneChangeState& st = veh[static_cast<std::size_t>(slot)].lc;
  n.lc_state = st.own_state;
  n.lc_left_space_m = st.left_space_m;
  return n;
}

/// bestLanes' forward look-ahead bound for a vehicle on the link at route index `ri`.
double Simulation::Impl::max_brake_dist_at(const RtVeh& v, int ri) const {
  const RtLink& link = links[static_cast<std::size_t>(v.route.links[static_cast<std::size_t>(ri)])];
  return best_lanes_max_brake_dist_m(lanes[static_cast<std::size_t>(link.lanes.front())].length_m, v.kp, v.min_gap_m,
                                     kDt);
}

/// The route from route index `from_ri` on as bestLanes reads it, up to where its forward pass
/// stops (the same bound as best_lanes, so nothing built goes unused).
void Simulation::Impl::route_edges(const RtVeh& v, int from_ri, std::vector<RouteEdge>& out) const {
  out.clear();
  const int n = static_cast<int>(v.route.links.size());
  const double mbd = max_brake_dist_at(v, from_ri);
  double seen_length = 0.0;
  for (int r = from_ri; r < n; ++r) {
    const RtLink& link = links[static_cast<std::size_t>(v.route.links[static_cast<std::size_t>(r)])];
    const int next_link = r + 1 < n ? v.route.links[static_cast<std::size_t>(r + 1)] : -1;
    RouteEdge e;
    e.length_m = lanes[static_cast<std::size_t>(link.lanes.front())].length_m;
    e.lanes.resize(link.lanes.size());
    for (std::size_t i = 0; i < link.lanes.size(); ++i) {
      const int l = link.lanes[i];
      const RtLane& ln = lanes[static_cast<std::size_t>(l)];
      RouteLane& rl = e.lanes[i];
      rl.brutto_occupancy_m = brutto_m[static_cast<std::size_t>(l)];
      rl.has_links = !ln.out.empty();
      for (int c : ln.out) {
        const RtConn& cn = conns[static_cast<std::size_t>(c)];
        const RtLane& to = lanes[static_cast<std::size_t>(cn.to_lane)];
        if (to.link != next_link) continue;
        rl.next_lanes.push_back(to.index);
        // MSLink::havePriority: an upper-case link state (a minor or closed link is lower case)
        const char s = link_state(c);
        rl.next_priority.push_back(cn.signal < 0 ? cn.yields_to.empty() : (s >= 'A' && s <= 'Z'));
      }
    }
    out.push_back(std::move(e));
    seen_length += out.back().length_m;
    const int seen = static_cast<int>(out.size());
    if ((seen > 4 && seen_length >= std::max(mbd, 3000.0)) || (seen > 8 && seen_length >= std::max(mbd, 200.0))) break;
  }
}

std::vector<BestLane> Simulation::Impl::best_lanes_from(const RtVeh& v, int from_ri) const {
  std::vector<RouteEdge> route;
  route_edges(v, from_ri, route);
  return best_lanes(route, max_brake_dist_at(v, from_ri));
}

/// The vehicle's bestLanes on the link it is on (route index v.ri). Computed in full once per link
/// (MSVehicle::updateBestLanes returns early while the edge is the same), afterwards only the
/// occupancy of each lane's continuation is brought up to date (updateOccupancyAndCurrentBestLane).
const std::vector<BestLane>& Simulation::Impl::best_lanes_here(const RtVeh& v) const {
  if (v.best_ri != v.ri) {
    std::vector<RouteEdge> route;
    route_edges(v, v.ri, route);
    std::vector<std::vector<std::pair<int, int>>> cont;
    v.best = best_lanes(route, max_brake_dist_at(v, v.ri), &cont);
    v.best_cont.assign(cont.size(), {});
    for (std::size_t i = 0; i < cont.size(); ++i)
      for (const auto& [edge, lane] : cont[i])
        v.best_cont[i].push_back(links[static_cast<std::size_t>(v.route.links[static_cast<std::size_t>(v.ri + edge)])]
                                     .lanes[static_cast<std::size_t>(lane)]);
    v.best_ri = v.ri;
    return v.best;
  }
  for (std::size_t i = 0; i < v.best.size(); ++i) {
    double next = 0;
    for (std::size_t k = 1; k < v.best_cont[i].size(); ++k)
      next += brutto_m[static_cast<std::size_t>(v.best_cont[i][k])];
    v.best[i].next_occupation_m = next;
    v.best[i].occupation_m = next;
  }
  return v.best;
}

/// The lane of route link `ri` a vehicle enters from `from_lane` (a lane of link ri - 1): with lane
/// changing, the next lane of the best continuation (MSVehicle drives along
/// getBestLanesContinuation) of its lane on the link it is on; -1 when the continuation of its
/// own lane ends there (it must change lanes first). Beyond the continuation, the connected lane
/// with the best continuation from `from_lane`.
int Simulation::Impl::entered_lane(const RtVeh& v, int ri, int from_lane) const {
  const int to_link = v.route.links[static_cast<std::size_t>(ri)];
  const int here = v.ri;  // not inserted yet: 0, and route.lanes[0] is the lane it is to enter on
  const int cur = v.route.lanes[static_cast<std::size_t>(here)];
  if (cur >= 0 && ri > here) {
    best_lanes_here(v);
    const int start = ri - 1 == here ? from_lane : cur;
    const std::vector<int>& cont = v.best_cont[static_cast<std::size_t>(lanes[static_cast<std::size_t>(start)].index)];
    const std::size_t k = static_cast<std::size_t>(ri - here);
    if (k - 1 < cont.size() && cont[k - 1] == from_lane) {
      if (k < cont.size()) return cont[k];
      if (k == 1) return -1;
    }
  }
  int only = -1, count = 0;
  for (int c : lanes[static_cast<std::size_t>(from_lane)].out) {
    const int to = conns[static_cast<std::size_t>(c)].to_lane;
    if (lanes[static_cast<std::size_t>(to)].link != to_link) continue;
    if (only < 0) only = to;
    ++count;
  }
  if (count <= 1) return only;
  const std::vector<BestLane> next = best_lanes_from(v, ri);
  int best = -1;
  for (int c : lanes[static_cast<std::size_t>(from_lane)].out) {
    const int to = conns[static_cast<std::size_t>(c)].to_lane;
    if (lanes[static_cast<std::size_t>(to)].link != to_link) continue;
    if (best < 0) {
      best = to;
      continue;
    }
    const BestLane& q = next[static_cast<std::size_t>(lanes[static_cast<std::size_t>(to)].index)];
    const BestLane& b = next[static_cast<std::size_t>(lanes[static_cast<std::size_t>(best)].index)];
    if (b.length_m < q.length_m ||
        (b.length_m == q.length_m && std::abs(b.best_lane_offset) > std::abs(q.best_lane_offset)))
      best = to;
  }
  return best;
}

/// MSLane::getLeaderOnConsecutive for a vehicle that would be on `lane` of its link: the rearmost
/// vehicle on the lane it would enter next, when the lane end is within brakeGap + minGap.
LcNeighbour Simulation::Impl::consecutive_leader(int slot, int lane) const {
  const RtVeh& v = veh[static_cast<std::size_t>(slot)];
  const RtLane& ln = lanes[static_cast<std::size_t>(lane)];
  const double seen = ln.length_m - v.pos_m;
  if (seen > brake_gap_m(v.speed_mps, v.kp.decel_mps2, v.kp.tau_s, kDt) + v.min_gap_m) return {};
  if (v.ri + 1 >= static_cast<int>(v.route.links.size())) return {};
  const int target = entered_lane(v, v.ri + 1, lane);
  if (target < 0) return {};
  const RtLane& tl = lanes[static_cast<std::size_t>(target)];
  if (tl.vehicles.empty()) return {};
  const int l = tl.vehicles.back();
  const RtVeh& w = veh[static_cast<std::size_t>(l)];
  return lc_neighbour(l, seen + w.pos_m - w.length_m - v.min_gap_m);
}

/// MSLane::getFollowersOnConsecutive: the frontmost vehicle on a lane feeding `lane`.
LcNeighbour Simulation::Impl::consecutive_follower(int slot, int lane) const {
  const RtVeh& v = veh[static_cast<std::size_t>(slot)];
  for (int pl : net.lanes[static_cast<std::size_t>(lane)].in) {
    const RtLane& p = lanes[static_cast<std::size_t>(pl)];
    if (p.vehicles.empty()) continue;
    const int f = p.vehicles.front();
    const RtVeh& w = veh[static_cast<std::size_t>(f)];
    const double gap = v.pos_m - v.length_m + p.length_m - w.pos_m - w.min_gap_m;
    if (gap < 200) return lc_neighbour(f, gap);
  }
  return {};
}

/// Induction loops and a lane change, as SUMO 1.15's MSInductLoop does it (tests/data/sumo/lc_loops):
/// a vehicle that changes away while on a loop is forgotten (no leave, no contribution); one that
/// changes onto a loop with its front past it and its back before it enters it now.
void Simulation::Impl::detect_lane_change(int slot, int from_lane, int to_lane, std::int64_t k) {
  leave_loops_silently(slot, from_lane);
  enter_loops_in_place(slot, to_lane, k);
}

void Simulation::Impl::change_link(int link_index, std::int64_t k, std::vector<int>& gained) {
  const RtLink& link = links[static_cast<std::size_t>(link_index)];
  const int n = static_cast<int>(link.lanes.size());
  std::vector<ChangerLane> el(static_cast<std::size_t>(n));
  bool any_changer = false;
  for (int i = 0; i < n; ++i) {
    el[static_cast<std::size_t>(i)].queue =
        lanes[static_cast<std::size_t>(link.lanes[static_cast<std::size_t>(i)])].vehicles;
    for (int s : el[static_cast<std::size_t>(i)].queue) any_changer |= veh[static_cast<std::size_t>(s)].changes_lanes;
  }
  if (!any_changer) return;
  const auto pos = [&](int s) { return veh[static_cast<std::size_t>(s)].pos_m; };
  // SUMO's lanes are sorted by position when the changer runs (MSLane::integrateNewVehicles). A
  // lane entered from two links can have an entrant appended behind a vehicle it passed at the
  // merge; unsorted, that vehicle would be skipped as `lead` and a changer behind it would judge
  // its gap by the one further ahead.
  const auto front_first = [&](int a, int b) { return pos(a) > pos(b); };
  for (ChangerLane& e : el)
    if (!std::is_sorted(e.queue.begin(), e.queue.end(), front_first))
      std::stable_sort(e.queue.begin(), e.queue.end(), front_first);
  // getCloserFollower: of two candidates not ahead of max_pos, the one further forward
  const auto closer_follower = [&](double max_pos, int a, int b) {
    if (a < 0 || pos(a) > max_pos) return b;
    if (b < 0 || pos(b) > max_pos) return a;
    return pos(a) > pos(b) ? a : b;
  };
  bool changed_any = false;
  for (;;) {
    // findCandidate: the unprocessed vehicle furthest forward over all lanes (lowest lane on a tie)
    int cl = -1;
    for (int i = 0; i < n; ++i) {
      const int f = el[static_cast<std::size_t>(i)].front();
      if (f < 0) continue;
      if (cl < 0 || pos(el[static_cast<std::size_t>(cl)].front()) < pos(f)) cl = i;
    }
    if (cl < 0) break;
    ChangerLane& me = el[static_cast<std::size_t>(cl)];
    const int ego = me.front();
    ++me.next;
    RtVeh& v = veh[static_cast<std::size_t>(ego)];
    const auto stay = [&]() {
      me.lead = ego;
      me.dens_m += v.length_m + v.min_gap_m;
      me.after.push_back(ego);
    };
    if (!v.changes_lanes) {
      stay();
      continue;
    }
    const LcVehicle ev = lc_view(ego);
    const auto leader_on = [&](int i) {
      const ChangerLane& t = el[static_cast<std::size_t>(i)];
      int lead = t.lead;
      if (t.hopped >= 0 && pos(t.hopped) > v.pos_m && (lead < 0 || pos(lead) > pos(t.hopped))) lead = t.hopped;
      if (lead < 0) return consecutive_leader(ego, link.lanes[static_cast<std::size_t>(i)]);
      const RtVeh& w = veh[static_cast<std::size_t>(lead)];
      return lc_neighbour(lead, w.pos_m - w.length_m - v.pos_m - v.min_gap_m);
    };
    const auto follower_on = [&](int i) {
      const ChangerLane& t = el[static_cast<std::size_t>(i)];
      // The second pass (SUMO's against getPartialBehind, always null here) drops a candidate that
      // is ahead: a vehicle that hopped onto the lane in front of the ego is its leader, not its follower.
      const int f = closer_follower(v.pos_m, closer_follower(v.pos_m, t.front(), t.hopped), -1);
      if (f < 0) return consecutive_follower(ego, link.lanes[static_cast<std::size_t>(i)]);
      const RtVeh& w = veh[static_cast<std::size_t>(f)];
      return lc_neighbour(f, v.pos_m - v.length_m - w.pos_m - w.min_gap_m);
    };
    std::vector<BestLane> preb = best_lanes_here(v);
    for (int i = 0; i < n; ++i)
      adapt_best_lanes_occupation(preb[static_cast<std::size_t>(i)], el[static_cast<std::size_t>(i)].dens_m);
    const LcNeighbour leader = leader_on(cl);
    const LcNeighbour follower = follower_on(cl);
    const LaneChangeParams& params = sc.vehicle_types[static_cast<std::size_t>(v.type)].lane_change;
    int states[2] = {0, 0};
    bool changed = false;
    for (int dir : {-1, 1}) {
      const int tl = cl + dir;
      if (tl < 0 || tl >= n) continue;
      const int target_lane = link.lanes[static_cast<std::size_t>(tl)];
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
      s.neigh_lane_max_speed_mps = lane_max(v, target_lane);
      s.neigh_leader_lane_max_speed_mps =
          s.neigh_leader.present ? lane_max(veh[static_cast<std::size_t>(s.neigh_leader.v.id)], target_lane) : 0;
      s.leader_lane_max_speed_mps = leader.present ? leader.v.lane_max_speed_mps : 0;
      s.blocked = change_blocked(dir, ev, params, s.neigh_leader, s.neigh_follower, kDt);
      s.last_blocked = lc_neighbour(me.last_blocked, 0);
      s.first_blocked = lc_neighbour(me.first_blocked, 0);
      const LcDecision d = wants_change(params, v.lc, s, kDt);
      int state = s.blocked | d.state;
      for (const LcMessage& m : d.messages) {
        RtVeh& to = veh[static_cast<std::size_t>(m.to_id)];
        receive_message(to.lc, to.speed_mps, m, kDt);
      }
      if (s.blocked == 0 && (state & lca::kWantsLaneChange) != 0 && s.neigh_leader.present &&
          needs_critical_leader_check(ev, kDt)) {
        const LcNeighbour critical = consecutive_leader(ego, target_lane);
        if (critical.present && critical.v.id != s.neigh_leader.v.id)
          state |= critical_leader_blocked(dir, ev, params, critical, kDt);
      }
      states[dir < 0 ? 0 : 1] = state;
      ChangerLane& te = el[static_cast<std::size_t>(tl)];
      if (change_fires(state, dir)) {
        v.lc.own_state = state;
        const int from_lane = v.lane;
        lane_changes.push_back(
            {k, v.key, link_index, from_lane, target_lane, v.pos_m, v.speed_mps, lane_change_reason(state)});
        te.hopped = ego;
        te.dens_m += v.length_m + v.min_gap_m;
        te.after.push_back(ego);
        v.lane = target_lane;
        // The lanes chosen ahead were reached from the old lane; they are chosen again from the new one.
        release_claims(v, v.ri + 1);
        v.route.lanes[static_cast<std::size_t>(v.ri)] = target_lane;
        lane_changed(v.lc, preb[static_cast<std::size_t>(tl)].best_lane_offset);
        detect_lane_change(ego, from_lane, target_lane, k);
        changed = changed_any = true;
        break;
      }
      if (registers_as_blocked(state, dir)) {
        te.last_blocked = ego;
        if (te.first_blocked < 0) te.first_blocked = ego;
      }
    }
    if (changed) continue;
    v.lc.own_state = unchanged_state(states[0], states[1]);
    stay();
  }
  if (!changed_any) return;
  for (int i = 0; i < n; ++i) {
    const int l = link.lanes[static_cast<std::size_t>(i)];
    RtLane& ln = lanes[static_cast<std::size_t>(l)];
    ln.vehicles.swap(el[static_cast<std::size_t>(i)].after);
    double sum = 0.0;
    for (int s : ln.vehicles)
      sum += veh[static_cast<std::size_t>(s)].length_m + veh[static_cast<std::size_t>(s)].min_gap_m;
    brutto_m[static_cast<std::size_t>(l)] = sum;
    if (!ln.vehicles.empty()) gained.push_back(l);
  }
}

void Simulation::Impl::change_lanes(std::int64_t k) {
  if (!lane_changing) return;
  // Each lane's brutto occupancy as the moves and arrivals left it (MSLane::updateLengthSum).
  brutto_m.assign(lanes.size(), 0.0);
  for (std::size_t l = 0; l < lanes.size(); ++l)
    for (int s : lanes[l].vehicles)
      brutto_m[l] += veh[static_cast<std::size_t>(s)].length_m + veh[static_cast<std::size_t>(s)].min_gap_m;
  std::vector<int> gained;
  if (opt.rng == RngMode::sumo) {
    // SUMO walks its active lanes, whose front holds the lanes of multi-lane edges, and changes
    // each edge once; lanes that gained vehicles join the front of the list afterwards.
    std::vector<int> to_add;
    for (int l : active_lanes) {
      const int link = lanes[static_cast<std::size_t>(l)].link;
      if (!has_lane_changer(l)) break;
      if (changed_at[static_cast<std::size_t>(link)] == k) continue;
      changed_at[static_cast<std::size_t>(link)] = k;
      gained.clear();
      change_link(link, k, gained);
      for (int g : gained)
        if (lane_active[static_cast<std::size_t>(g)] != 1) to_add.push_back(g);
    }
    for (int l : to_add) {
      if (lane_active[static_cast<std::size_t>(l)] == 1) continue;
      lane_active[static_cast<std::size_t>(l)] = 1;
      active_lanes.insert(active_lanes.begin(), l);
    }
  } else {
    for (std::size_t link = 0; link < links.size(); ++link)
      if (links[link].multi_lane) change_link(static_cast<int>(link), k, gained);
  }
}

}  // namespace sasim::sim
