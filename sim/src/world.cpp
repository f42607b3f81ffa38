#include "sim/world.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "sim/fuel.h"
#include "sim/krauss.h"
#include "sim/vehicle.h"

namespace sasim::sim {
namespace {

constexpr double kDt = 1.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNumericalEpsSpeed = 0.1 * kNumericalEps / kDt;
constexpr double kStopLineGap_m = 1.0;     // DIST_TO_STOPLINE_EXPECT_PRIORITY
constexpr double kLookAheadLengths = 5.0;  // CRLL_LOOK_AHEAD
constexpr int kSumoLaneRngs = 64;          // --thread-rngs
// Critical gap of a permissive movement: a priority vehicle closer (in time) to its stop line
// than this blocks it. 4 s is within the usual 4-5 s range for permitted left turns.
constexpr double kGapAcceptance_s = 4.0;

struct RtConn {
  int from_lane = -1;
  int to_lane = -1;
  int signal = -1;
  int sig_index = -1;
  std::vector<int> merge_peers;  // other connections into the same lane
  std::vector<int> yields_to;    // priority movements this one must find a gap in
};

struct RtLane {
  int link = 0;
  int index = 0;
  double length_m = 0.0;
  double speed_mps = 0.0;
  std::vector<int> out;        // connection indices
  std::vector<int> vehicles;   // slots, front first
  int partial = -1;            // vehicle whose back still covers this lane's end
  std::vector<int> detectors;  // sorted by position
  int claims = 0;              // vehicles that chose this lane ahead of reaching it
  int sumo_rng = 0;
  int sumo_index = 0;  // position in netconvert's lane order
};

struct RtLink {
  std::vector<int> lanes;
  int turn = -1;  // index into scenario turns
  bool sink = true;
};

struct RtVeh {
  bool alive = false;
  std::uint64_t key = 0;
  int type = 0;
  int flow = 0;
  std::int64_t index_in_flow = 0;
  std::vector<int> route;  // links
  std::vector<int> lanes;  // chosen lane per route index, -1 undecided
  // Per route index: lanes (by index within the link, as bits) from which some sequence of
  // connections follows the rest of the route; 0 when none does (then any connected lane).
  std::vector<std::uint64_t> usable;
  int ri = 0;
  int lane = -1;
  double pos_m = 0.0;
  double speed_mps = 0.0;
  double prev_speed_mps = 0.0;
  double speed_factor = 1.0;
  KraussParams kp;
  double length_m = 5.0;
  double min_gap_m = 2.5;
  bool equipped = false;
  double depart_sched_s = 0.0;
  double depart_pos_m = -1.0;  // < 0: length + POSITION_EPS
  double depart_speed_mps = 0.0;
  bool depart_speed_max = false;
  bool inserted = false;
  double depart_s = 0.0;
  // tripinfo accumulators
  double waiting_s = 0.0;
  int waiting_count = 0;
  bool waiting_now = false;
  double time_loss_s = 0.0;
  FuelSoFar fuel_mg{};
  std::vector<FuelSoFar> fuel_at_link_entry;
  double first_stop_s = -1.0;      // first halt since the last signal crossing (or departure); < 0 none
  bool crossing_fuel_due = false;  // the last crossing waits for the fuel of its step
  std::vector<SignalCrossing> crossings;
  // per-step scratch
  std::uint64_t dawdle_stream = 0;
  // A gap beyond c2 v^2 + c1 v + c0 cannot constrain speed v: twice the braking distance
  // v^2 / 2b plus a generous headway run, so the safe follow speed there exceeds v by far.
  double free_gap_c2 = 0.0, free_gap_c1 = 0.0, free_gap_c0 = 0.0;  // keyed stream prefix, so each step costs one mix
  double v_plan = 0.0;
  double v_next = 0.0;
  bool closed_at_lane_end = false;  // planning found the link at the current lane's end closed
  int start_lane = -1;              // lane at the start of the step (SUMO's active-lane bookkeeping)
  // Committed to a yellow it can no longer brake for: the least speed that carries the front
  // POSITION_EPS past that line this step (capped at the speed planned up to it); 0 otherwise.
  double pass_min_mps = 0.0;
  double command = std::numeric_limits<double>::quiet_NaN();
};

struct MoveEntry {
  int slot;
  int lane;
  double pos;
};

struct OnDetector {
  int slot;
  int route_index;  // route index of the detector's lane on that vehicle's route
};

}  // namespace

struct Simulation::Impl {
  const Scenario& sc;
  RunOptions opt;
  std::int64_t step = 0;
  std::int64_t steps_total = 0;
  const Network net;
  const std::unordered_map<std::string, int>& link_index = net.link_index;
  const std::vector<DetectorInfo>& det_info = net.detectors;
  std::vector<RtLink> links;
  std::vector<RtLane> lanes;
  std::vector<RtConn> conns;
  std::vector<LoopState> loop_state;
  std::vector<std::vector<OnDetector>> on_det;
  std::vector<std::unique_ptr<SignalController>> signals;
  std::unordered_map<std::string, int> type_idx, route_idx;
  std::vector<RtVeh> veh;
  std::vector<int> free_slots;
  // Vehicles created but not yet inserted, first in first out per entry link; entries are
  // served in the order they first received a vehicle.
  std::vector<std::deque<int>> pending_by_link;
  std::vector<int> entry_order;
  std::int64_t pending_count = 0;
  std::vector<std::int64_t> flow_generated;
  std::vector<std::int64_t> flow_period_ms;
  std::vector<LoopEvent> events_step, events_all;
  std::vector<TripRecord> trips;
  std::vector<TrajectoryRow> traj;
  std::vector<std::mt19937> lane_rngs;
  // SUMO moves (and dawdles) vehicles lane by lane in its list of active lanes: a lane joins
  // the end of the list when it gains vehicles after being empty (lanes joining in the same
  // step in netconvert order) and leaves it when its own vehicles have all left or arrived.
  // Lanes sharing a random-number generator therefore draw in this order, not in lane order.
  std::vector<int> active_lanes;
  std::vector<char> lane_active;
  std::vector<int> joining_lanes;
  std::mt19937 flow_rng, parse_rng;
  StepHook* hook = nullptr;
  Counters count;
  mutable Probe probe;

  Impl(const Scenario& s, RunOptions o) : sc(s), opt(o), net(describe_network(s)) {
    if (sc.run.step_s != kDt) throw std::invalid_argument("the simulator runs at a 1 s step");
    const double dur = opt.duration_s >= 0 ? opt.duration_s : sc.run.duration_s;
    steps_total = static_cast<std::int64_t>(std::ceil(dur / kDt - 1e-9));
    build_network();
    build_detectors_and_signals();
    flow_generated.assign(sc.flows.size(), 0);
    for (const FlowSpec& f : sc.flows) flow_period_ms.push_back(std::llround(f.period_s * 1000.0));
    for (std::size_t i = 0; i < sc.vehicle_types.size(); ++i) type_idx[sc.vehicle_types[i].id] = static_cast<int>(i);
    for (std::size_t i = 0; i < sc.routes.size(); ++i) route_idx[sc.routes[i].id] = static_cast<int>(i);
    if (opt.rng == RngMode::sumo) {
      const auto seed = static_cast<std::uint32_t>(opt.seed);
      for (int i = 0; i < kSumoLaneRngs; ++i) lane_rngs.emplace_back(seed + static_cast<std::uint32_t>(i));
      flow_rng.seed(seed);
      parse_rng.seed(seed);
    }
  }

  // ---------------------------------------------------------------- construction
  /// The runtime lanes and connections, from the network description (which is kept for hosts).
  void build_network() {
    for (const LinkInfo& l : net.links) links.push_back({l.lanes, l.turn, l.sink});
    for (const LaneInfo& l : net.lanes) {
      RtLane lane;
      lane.link = l.link;
      lane.index = l.index;
      lane.length_m = l.length_m;
      lane.speed_mps = l.speed_mps;
      lane.out = l.out;
      lane.sumo_rng = l.sumo_index % kSumoLaneRngs;
      lane.sumo_index = l.sumo_index;
      lanes.push_back(std::move(lane));
    }
    for (const ConnectionInfo& c : net.connections)
      conns.push_back({c.from_lane, c.to_lane, c.signal, c.signal_index, c.merge_peers, c.yields_to});
  }

  void build_detectors_and_signals() {
    for (std::size_t d = 0; d < det_info.size(); ++d)
      lanes[static_cast<std::size_t>(det_info[d].lane)].detectors.push_back(static_cast<int>(d));
    for (RtLane& ln : lanes)
      std::stable_sort(ln.detectors.begin(), ln.detectors.end(), [&](int a, int b) {
        return det_info[static_cast<std::size_t>(a)].pos_m < det_info[static_cast<std::size_t>(b)].pos_m;
      });
    loop_state.assign(det_info.size(), LoopState{});
    on_det.assign(det_info.size(), {});
    for (std::size_t s = 0; s < sc.signals.size(); ++s)
      signals.push_back(make_controller(sc.signals[s], net.wiring[s], kDt));
  }

  // ---------------------------------------------------------------- helpers
  double lane_max(const RtVeh& v, int lane) const {
    return std::min(lanes[static_cast<std::size_t>(lane)].speed_mps * v.speed_factor, v.kp.max_speed_mps);
  }

  /// Lane of route index `ri`, chosen now if still open: a lane of that link with a connection
  /// towards the following link, the least occupied one (lowest index on ties).
  int lane_at(RtVeh& v, int ri) {
    int& chosen = v.lanes[static_cast<std::size_t>(ri)];
    if (chosen >= 0) return chosen;
    const RtLink& link = links[static_cast<std::size_t>(v.route[static_cast<std::size_t>(ri)])];
    const bool last = ri + 1 == static_cast<int>(v.route.size());
    const int prev_lane = ri > 0 ? v.lanes[static_cast<std::size_t>(ri - 1)] : -1;
    const std::uint64_t usable = v.usable.empty() ? 0 : v.usable[static_cast<std::size_t>(ri)];
    int best = -1;
    std::size_t best_count = 0;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      // First only lanes that can follow the whole remaining route; failing that, any lane
      // that reaches the next link.
      for (int l : link.lanes) {
        if (prev_lane >= 0 && conn_between(prev_lane, l) < 0) continue;
        const int index = lanes[static_cast<std::size_t>(l)].index;
        if (pass == 0 && usable != 0 && !(usable >> index & 1)) continue;
        if (!last) {
          const int next_link = v.route[static_cast<std::size_t>(ri + 1)];
          bool ok = false;
          for (int c : lanes[static_cast<std::size_t>(l)].out)
            ok = ok || lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)].link == next_link;
          if (!ok) continue;
        }
        // Vehicles on the lane and those that have chosen it already: choosing by occupancy
        // alone would send every vehicle of a platoon to the same, still empty, lane.
        const RtLane& ln = lanes[static_cast<std::size_t>(l)];
        const std::size_t n = ln.vehicles.size() + static_cast<std::size_t>(ln.claims);
        if (best < 0 || n < best_count) {
          best = l;
          best_count = n;
        }
      }
    }
    if (best < 0) throw std::logic_error("route has no connected lane (scenario validation should have caught this)");
    chosen = best;
    if (ri > v.ri || !v.inserted) ++lanes[static_cast<std::size_t>(best)].claims;
    return chosen;
  }

  /// Forgets the lanes a vehicle chose ahead of its position (insertion failed, or it left).
  void release_claims(RtVeh& v, int from_ri) {
    for (std::size_t r = static_cast<std::size_t>(std::max(0, from_ri)); r < v.lanes.size(); ++r) {
      if (v.lanes[r] >= 0) --lanes[static_cast<std::size_t>(v.lanes[r])].claims;
      v.lanes[r] = -1;
    }
  }

  /// Which lanes of each route link can continue the route to its end (backwards over the
  /// connections), as bit masks by lane index.
  void compute_usable(RtVeh& v) {
    const std::size_t n = v.route.size();
    v.usable.assign(n, 0);
    if (n == 0) return;
    for (int l : links[static_cast<std::size_t>(v.route[n - 1])].lanes)
      v.usable[n - 1] |= std::uint64_t{1} << lanes[static_cast<std::size_t>(l)].index;
    for (std::size_t r = n - 1; r-- > 0;) {
      for (int l : links[static_cast<std::size_t>(v.route[r])].lanes) {
        for (int c : lanes[static_cast<std::size_t>(l)].out) {
          const RtLane& to = lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)];
          if (to.link == v.route[r + 1] && (v.usable[r + 1] >> to.index & 1))
            v.usable[r] |= std::uint64_t{1} << lanes[static_cast<std::size_t>(l)].index;
        }
      }
    }
  }

  /// Back of vehicle `w` measured on lane `lane` (which is w's lane or one it still covers).
  double back_on_lane(const RtVeh& w, int lane) const {
    double back = w.pos_m - w.length_m;
    for (int r = w.ri; r > 0 && w.lanes[static_cast<std::size_t>(r)] != lane; --r)
      back += lanes[static_cast<std::size_t>(w.lanes[static_cast<std::size_t>(r - 1)])].length_m;
    return back;
  }

  char link_state(int conn) const {
    const RtConn& c = conns[static_cast<std::size_t>(conn)];
    if (c.signal < 0) return 'G';
    return signals[static_cast<std::size_t>(c.signal)]->link_state(c.sig_index);
  }

  int conn_between(int from_lane, int to_lane) const {
    for (int c : lanes[static_cast<std::size_t>(from_lane)].out)
      if (conns[static_cast<std::size_t>(c)].to_lane == to_lane) return c;
    return -1;
  }

  // ---------------------------------------------------------------- planning
  /// Safe speed for the coming step from start-of-step states (MSVehicle::planMoveInternal
  /// and processLinkApproaches for a network without internal lanes).
  double plan(int slot, int leader) {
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
    double seen_non_internal = 0.0;
    bool first = true;
    e.closed_at_lane_end = false;
    e.pass_min_mps = 0.0;
    // `leader`: the vehicle ahead on the own lane, or one whose back still covers the lane end.
    while (true) {
      if (leader >= 0) {
        const RtVeh& w = veh[static_cast<std::size_t>(leader)];
        const double pred_back = back_on_lane(w, lane);
        const double gap = first ? pred_back - e.pos_m - e.min_gap_m
                                 : pred_back + seen - lanes[static_cast<std::size_t>(lane)].length_m - e.min_gap_m;
        // A leader this far away cannot bind (the safe speed at that gap exceeds v by far):
        // skipping the exact formula changes nothing and saves most of the work in free flow.
        if (gap < e.free_gap_c2 * v * v + e.free_gap_c1 * v + e.free_gap_c0)
          v = std::min(v, follow_speed_mps(kp, v_old, gap, w.speed_mps, w.kp.apparent_decel_mps2, kDt));
      }
      if (ri + 1 == static_cast<int>(e.route.size())) {
        // SUMO's arrival term max(eps, freeSpeed(..., laneMaxV)) is never below laneMaxV >= v.
        break;
      }
      const int next_lane = lane_at(e, ri + 1);
      const int conn = conn_between(lane, next_lane);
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
        e.closed_at_lane_end = first;
        return std::min(v, stop_speed_mps(kp, v_old, stop_dist, kDt));
      }
      // SUMO 1.15 does not let a vehicle that is past braking for a yellow linger before it:
      // dawdling may not leave it short of the line (seen in SUMO: speed seen + 0.1 exactly).
      if (is_yellow(state) && e.pass_min_mps == 0.0) e.pass_min_mps = std::min(seen + kPositionEps_m, v);
      // A permissive movement waits at its line for a gap in the streams it yields to.
      if (!conns[static_cast<std::size_t>(conn)].yields_to.empty() &&
          (state == 'g' || conns[static_cast<std::size_t>(conn)].signal < 0) && can_brake_before_stop_line &&
          !gap_available(conn)) {
        // Like SUMO's minor links, it stops just POSITION_EPS short of the line.
        const double stop_dist = std::max(0.0, seen - kPositionEps_m);
        e.closed_at_lane_end = false;
        return std::min(v, stop_speed_mps(kp, v_old, stop_dist, kDt));
      }
      if (opt.merge == MergeModel::zipper && !conns[static_cast<std::size_t>(conn)].merge_peers.empty())
        v = std::min(v, merge_speed(e, conn, seen));
      const bool set_request = v > kNumericalEpsSpeed;
      if (seen_non_internal > std::max(e.length_m * kLookAheadLengths, e.length_m)) {
        if (dist < 0) dist = max_v * kDt + brake_gap_m(max_v, kp.decel_mps2, kp.tau_s, kDt);
        if (!set_request || v <= 0 || seen > dist) break;
      }
      lane = next_lane;
      ++ri;
      lane_max_v = lane_max(e, lane);
      // freeSpeed never returns less than its target, so a lane at least as fast cannot bind.
      if (lane_max_v < v)
        v = std::min(std::max(free_speed_mps(kp.decel_mps2, seen, lane_max_v, false, kDt), v_min_comf), v);
      const RtLane& nl = lanes[static_cast<std::size_t>(lane)];
      seen_non_internal += nl.length_m;
      leader = nl.vehicles.empty() ? nl.partial : nl.vehicles.back();
      if (leader == slot) leader = -1;
      seen += nl.length_m;
      first = false;
    }
    return v;
  }

  /// Gap acceptance for a permissive movement: every priority stream it yields to must be free of
  /// vehicles that would reach their stop line within the critical gap (and of vehicles still
  /// clearing it). Start-of-step states only, so the order of evaluation does not matter.
  bool gap_available(int conn) const {
    for (int f : conns[static_cast<std::size_t>(conn)].yields_to) {
      const RtConn& fc = conns[static_cast<std::size_t>(f)];
      const char fs = link_state(f);
      if (fs != 'G') continue;  // only a priority stream that currently has right of way
      const RtLane& fl = lanes[static_cast<std::size_t>(fc.from_lane)];
      if (fl.partial >= 0) {
        const RtVeh& w = veh[static_cast<std::size_t>(fl.partial)];
        if (w.lane == fc.to_lane) return false;  // a foe is still crossing
      }
      for (int s : fl.vehicles) {
        const RtVeh& w = veh[static_cast<std::size_t>(s)];
        if (w.ri + 1 >= static_cast<int>(w.route.size())) break;
        const int next = w.lanes[static_cast<std::size_t>(w.ri + 1)];
        if (next >= 0 && next != fc.to_lane) break;  // the front vehicle turns elsewhere
        const double dist = fl.length_m - w.pos_m;
        if (dist < kGapAcceptance_s * std::max(w.speed_mps, 0.1) + kPositionEps_m) return false;
        break;
      }
    }
    return true;
  }

  /// Zipper merge: treat the nearest vehicle that is closer to the merge point on another lane
  /// feeding the same lane (and will go now) as a leader, at its distance along the merge.
  double merge_speed(const RtVeh& e, int conn, double seen) const {
    const RtConn& c = conns[static_cast<std::size_t>(conn)];
    double v = kInf;
    for (int peer : c.merge_peers) {
      const RtConn& pc = conns[static_cast<std::size_t>(peer)];
      if (!is_go(link_state(peer))) continue;
      // A priority stream does not zip with a movement that has to yield to it.
      if (std::find(pc.yields_to.begin(), pc.yields_to.end(), conn) != pc.yields_to.end()) continue;
      const RtLane& pl = lanes[static_cast<std::size_t>(pc.from_lane)];
      for (int s : pl.vehicles) {
        const RtVeh& w = veh[static_cast<std::size_t>(s)];
        if (w.ri + 1 >= static_cast<int>(w.route.size())) continue;
        if (w.lanes[static_cast<std::size_t>(w.ri + 1)] != c.to_lane) continue;
        const double d = pl.length_m - w.pos_m;
        const bool ahead = d < seen || (d == seen && pc.from_lane < c.from_lane);
        if (!ahead) continue;
        const double gap = seen - d - w.length_m - e.min_gap_m;
        v = std::min(v, follow_speed_mps(e.kp, e.speed_mps, gap, w.speed_mps, w.kp.apparent_decel_mps2, kDt));
        break;  // the rest of that lane is behind w
      }
    }
    return v;
  }

  // ---------------------------------------------------------------- the step
  double dawdle_draw(const RtVeh& v) {
    if (opt.rng == RngMode::sumo)
      return sumo_uniform(lane_rngs[static_cast<std::size_t>(lanes[static_cast<std::size_t>(v.lane)].sumo_rng)]);
    return keyed_uniform_from_prefix(v.dawdle_stream, static_cast<std::uint64_t>(step));
  }

  void do_step() {
    const std::int64_t k = step;
    events_step.swap(scratch_events);
    // 1. Signals decide from what the loops saw up to the end of the previous step.
    DetectorInput in{loop_state, scratch_events};
    for (auto& s : signals) s->begin_step(k, in);
    events_step.clear();
    if (hook) hook->before_plan(*outer);
    // 2. Plan every vehicle from start-of-step states (front to back on each lane).
    for (std::size_t l = 0; l < lanes.size(); ++l) {
      const RtLane& ln = lanes[l];
      for (std::size_t i = 0; i < ln.vehicles.size(); ++i) {
        const int s = ln.vehicles[i];
        const int leader = i > 0 ? ln.vehicles[i - 1] : (ln.partial == s ? -1 : ln.partial);
        veh[static_cast<std::size_t>(s)].v_plan = plan(s, leader);
      }
    }
    // 3. Finalize: bounds, dawdling (one draw per vehicle, also when commanded), command.
    if (opt.rng == RngMode::sumo) {
      join_active_lanes();
      for (int l : active_lanes) finalize_lane(l);
    } else {
      for (std::size_t l = 0; l < lanes.size(); ++l) finalize_lane(static_cast<int>(l));
    }
    // 4. Move, detect, account.
    move_all(k);
    // 5. Arrivals.
    arrivals(k);
    if (opt.rng == RngMode::sumo) leave_active_lanes();
    // 6. Insertion.
    insertion(k);
    // 7. Outputs.
    if (opt.record_trajectories) record_trajectories(k);
    // Events come mostly in time order already; stable_sort would allocate its buffer anyway.
    const auto by_time = [](const LoopEvent& a, const LoopEvent& b) { return a.time_s < b.time_s; };
    if (!std::is_sorted(events_step.begin(), events_step.end(), by_time))
      std::stable_sort(events_step.begin(), events_step.end(), by_time);
    events_all.insert(events_all.end(), events_step.begin(), events_step.end());
    ++step;
    if (hook) hook->after_step(*outer);
  }

  /// Bounds, dawdling (one draw per vehicle, also when commanded) and commands of one lane's
  /// vehicles, front to back.
  void finalize_lane(int l) {
    for (int s : lanes[static_cast<std::size_t>(l)].vehicles) {
      RtVeh& v = veh[static_cast<std::size_t>(s)];
      v.start_lane = v.lane;
      const double r = dawdle_draw(v);
      const double lm = lane_max(v, v.lane);
      const SpeedBounds b = speed_bounds(v.kp, v.speed_mps, v.v_plan, lm, kDt);
      double vn = std::max({b.min_mps, dawdle_mps(v.kp, b.max_mps, r, kDt), v.pass_min_mps});
      if (!std::isnan(v.command)) {
        vn = std::max(b.min_mps, std::min({v.command, v.v_plan, max_next_speed_mps(v.kp, v.speed_mps, kDt)}));
        v.command = std::numeric_limits<double>::quiet_NaN();
      }
      // SUMO snaps speeds below NUMERICAL_EPS_SPEED to a standstill (MSVehicle::executeMove).
      v.v_next = vn < kNumericalEpsSpeed ? 0.0 : vn;
    }
  }

  /// Lanes that gained vehicles last step join the active list, in netconvert order.
  void join_active_lanes() {
    if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
    if (joining_lanes.empty()) return;
    std::sort(joining_lanes.begin(), joining_lanes.end(), [&](int a, int b) {
      return lanes[static_cast<std::size_t>(a)].sumo_index < lanes[static_cast<std::size_t>(b)].sumo_index;
    });
    for (int l : joining_lanes) {
      lane_active[static_cast<std::size_t>(l)] = 1;
      active_lanes.push_back(l);
    }
    joining_lanes.clear();
  }

  void mark_joining(int l) {
    if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
    char& a = lane_active[static_cast<std::size_t>(l)];
    if (a != 0) return;
    a = 2;
    joining_lanes.push_back(l);
  }

  /// After the moves and arrivals: a lane none of whose own vehicles is left drops out (and
  /// rejoins at the end if others entered it); empty lanes that received vehicles join.
  void leave_active_lanes() {
    std::size_t kept = 0;
    for (int l : active_lanes) {
      bool own = false;
      for (int s : lanes[static_cast<std::size_t>(l)].vehicles)
        own = own || veh[static_cast<std::size_t>(s)].start_lane == l;
      if (own) {
        active_lanes[kept++] = l;
        continue;
      }
      lane_active[static_cast<std::size_t>(l)] = 0;
      if (!lanes[static_cast<std::size_t>(l)].vehicles.empty()) mark_joining(l);
    }
    active_lanes.resize(kept);
    for (const MoveEntry& en : scratch_entries) mark_joining(en.lane);
  }

  void move_all(std::int64_t k) {
    std::vector<MoveEntry>& entries = scratch_entries;
    entries.clear();
    for (std::size_t l = 0; l < lanes.size(); ++l) {
      RtLane& ln = lanes[l];
      // Vehicles leave a lane from its front; collect them first so the deque stays valid.
      std::size_t leaving = 0;
      for (int s : ln.vehicles) {
        RtVeh& v = veh[static_cast<std::size_t>(s)];
        const double old_speed = v.speed_mps;
        v.prev_speed_mps = old_speed;
        // Position of the front before the move, in the coordinates of the lane being examined.
        double old_local = v.pos_m;
        v.speed_mps = v.v_next;
        v.pos_m += v.speed_mps * kDt;
        double accounted_speed = v.speed_mps;
        if (v.closed_at_lane_end && v.pos_m > lanes[l].length_m) {
          // Even emergency braking cannot stop before a red line: SUMO halts the vehicle at the
          // lane end (and books the step with the speed it had planned).
          v.pos_m = lanes[l].length_m;
          v.speed_mps = 0.0;
        }
        entries_between(s, v.lane, old_local, v.pos_m, v.ri, k);
        while (v.pos_m > lanes[static_cast<std::size_t>(v.lane)].length_m &&
               v.ri + 1 < static_cast<int>(v.route.size())) {
          const int from_lane = v.lane;
          const double from_len = lanes[static_cast<std::size_t>(from_lane)].length_m;
          const int next = lane_at(v, v.ri + 1);
          record_crossing(v, conn_between(from_lane, next), k, from_len - old_local);
          v.pos_m -= from_len;
          old_local -= from_len;
          v.lane = next;
          ++v.ri;
          --lanes[static_cast<std::size_t>(next)].claims;
          entries_between(s, next, old_local, v.pos_m, v.ri, k);
        }
        if (v.lane != static_cast<int>(l)) {
          ++leaving;
          entries.push_back({s, v.lane, v.pos_m});
        }
        account(v, old_speed, accounted_speed, k);
      }
      // Normally the leavers are the front of the lane; removing by lane keeps the list right
      // even when a conflict let a vehicle pass another.
      if (leaving)
        std::erase_if(ln.vehicles, [&](int x) { return veh[static_cast<std::size_t>(x)].lane != static_cast<int>(l); });
    }
    const auto by_lane_front_first = [](const MoveEntry& a, const MoveEntry& b) {
      return a.lane != b.lane ? a.lane < b.lane : a.pos > b.pos;
    };
    // A sorted list needs no sort (which allocates a buffer every step).
    if (!std::is_sorted(entries.begin(), entries.end(), by_lane_front_first))
      std::stable_sort(entries.begin(), entries.end(), by_lane_front_first);
    for (const MoveEntry& en : entries) lanes[static_cast<std::size_t>(en.lane)].vehicles.push_back(en.slot);
    detect_leaves(k);
    update_partials();
  }

  /// Position of vehicle v's front before the move in the coordinates of route lane `ri`.
  double local_pos(const RtVeh& v, int ri, int ref_ri, double ref_pos) const {
    double p = ref_pos;
    for (int r = ref_ri; r < ri; ++r)
      p -= lanes[static_cast<std::size_t>(v.lanes[static_cast<std::size_t>(r)])].length_m;
    for (int r = ri; r < ref_ri; ++r)
      p += lanes[static_cast<std::size_t>(v.lanes[static_cast<std::size_t>(r)])].length_m;
    return p;
  }

  void entries_between(int slot, int lane, double old_pos, double new_pos, int ri, std::int64_t k) {
    const RtVeh& v = veh[static_cast<std::size_t>(slot)];
    for (int d : lanes[static_cast<std::size_t>(lane)].detectors) {
      const double dp = det_info[static_cast<std::size_t>(d)].pos_m;
      if (!(new_pos >= dp && old_pos < dp)) continue;
      // Euler passing time: the vehicle moves at its new speed through the whole step.
      const double frac = std::min(kDt, std::max(0.0, (dp - old_pos) / v.speed_mps));
      const double t = static_cast<double>(k) + frac;
      events_step.push_back({d, v.key, t, v.speed_mps, true});
      LoopState& ls = loop_state[static_cast<std::size_t>(d)];
      ++ls.vehicles_on;
      ls.last_enter_s = t;
      on_det[static_cast<std::size_t>(d)].push_back({slot, ri});
    }
  }

  void detect_leaves(std::int64_t k) {
    for (std::size_t d = 0; d < on_det.size(); ++d) {
      auto& list = on_det[d];
      for (std::size_t i = 0; i < list.size();) {
        const RtVeh& v = veh[static_cast<std::size_t>(list[i].slot)];
        const double dp = det_info[d].pos_m;
        const double new_back = local_pos(v, list[i].route_index, v.ri, v.pos_m) - v.length_m;
        if (v.alive && new_back > dp) {
          const double old_back = new_back - v.speed_mps * kDt;
          const double frac = std::min(kDt, std::max(0.0, (dp - old_back) / v.speed_mps));
          const double t = static_cast<double>(k) + frac;
          events_step.push_back({static_cast<int>(d), v.key, t, v.speed_mps, false});
          LoopState& ls = loop_state[d];
          --ls.vehicles_on;
          ls.last_leave_s = t;
          list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
          ++i;
        }
      }
    }
  }

  void record_crossing(RtVeh& v, int conn, std::int64_t k, double seen_old) {
    const RtConn& c = conns[static_cast<std::size_t>(conn)];
    if (c.signal < 0) return;
    const SignalController& sig = *signals[static_cast<std::size_t>(c.signal)];
    SignalCrossing x;
    x.signal = c.signal;
    x.time_s = static_cast<double>(k) + std::min(kDt, std::max(0.0, seen_old / v.speed_mps));
    x.cycle = sig.cycle_index();
    x.phase = sig.phase();
    x.state = sig.link_state(c.sig_index);
    x.arrival_s = v.first_stop_s >= 0 ? std::min(v.first_stop_s, x.time_s) : x.time_s;
    x.route_index = v.ri + 1;
    v.first_stop_s = -1.0;
    v.crossing_fuel_due = true;
    v.crossings.push_back(x);
  }

  void account(RtVeh& v, double old_speed, double booked_speed, std::int64_t k) {
    ++count.vehicle_steps;
    if (v.speed_mps < kHaltingSpeed_mps) {
      v.waiting_s += kDt;
      if (!v.waiting_now) ++v.waiting_count;
      if (v.first_stop_s < 0) v.first_stop_s = static_cast<double>(k) + kDt;
      v.waiting_now = true;
    } else {
      v.waiting_now = false;
    }
    const double s = booked_speed;
    const double vmax = lane_max(v, v.lane);
    if (vmax > 0) v.time_loss_s += kDt * (1 - s / vmax);
    // Each type's fuel model, its body constants worked out once (the same bits as fuel_rate_mgps).
    if (fuel_models.empty())
      for (const VehicleTypeSpec& ty : sc.vehicle_types) fuel_models.emplace_back(0.0, ty.body);
    // The emission device sees the speed after the lane-end clamp, tripinfo's time loss the one
    // before it (both as in SUMO 1.15).
    if (v.fuel_at_link_entry.empty()) v.fuel_at_link_entry.push_back({});
    const std::array<double, kFuelCutoffs> rate =
        fuel_models[static_cast<std::size_t>(v.type)].fuel_rates_mgps(v.speed_mps, (v.speed_mps - old_speed) / kDt);
    for (std::size_t r = 0; r < kFuelCutoffs; ++r) v.fuel_mg[r] += rate[r] * kDt;
    // Marks for fuel over parts of the route: the step's fuel counts up to where it ended.
    while (v.fuel_at_link_entry.size() <= static_cast<std::size_t>(v.ri)) v.fuel_at_link_entry.push_back(v.fuel_mg);
    if (v.crossing_fuel_due) {
      v.crossings.back().fuel_mg = v.fuel_mg;
      v.crossing_fuel_due = false;
    }
  }
  std::vector<Hbefa3Model> fuel_models;

  void update_partials() {
    for (RtLane& ln : lanes) ln.partial = -1;
    for (const RtLane& ln : lanes) {
      if (ln.vehicles.empty()) continue;
      const int s = ln.vehicles.back();
      const RtVeh& v = veh[static_cast<std::size_t>(s)];
      double back = v.pos_m - v.length_m;
      for (int r = v.ri - 1; r >= 0 && back < 0; --r) {
        const int prev = v.lanes[static_cast<std::size_t>(r)];
        lanes[static_cast<std::size_t>(prev)].partial = s;
        back += lanes[static_cast<std::size_t>(prev)].length_m;
      }
    }
  }

  void arrivals(std::int64_t k) {
    bool any = false;
    for (RtLane& ln : lanes) {
      while (!ln.vehicles.empty()) {
        const int s = ln.vehicles.front();
        RtVeh& v = veh[static_cast<std::size_t>(s)];
        if (v.ri + 1 != static_cast<int>(v.route.size()) || !(v.pos_m > ln.length_m - kPositionEps_m)) break;
        ln.vehicles.erase(ln.vehicles.begin());
        trips.push_back(trip_record(v, static_cast<double>(k)));
        std::vector<int> kept = v.lanes;
        release_claims(v, v.ri + 1);
        v.lanes = std::move(kept);  // the trip record is written; only the claims go
        for (auto& list : on_det)
          list.erase(std::remove_if(list.begin(), list.end(), [&](const OnDetector& o) { return o.slot == s; }),
                     list.end());
        v.alive = false;
        ++count.arrived;
        free_slots.push_back(s);
        any = true;
      }
    }
    // Without an arrival the lanes are as move_all left them, partial occupants included.
    if (any) update_partials();
  }

  TripRecord trip_record(const RtVeh& v, double arrival_s) const {
    TripRecord t;
    t.id = v.flow >= 0 ? sc.flows[static_cast<std::size_t>(v.flow)].id + "." + std::to_string(v.index_in_flow)
                       : sc.vehicles[static_cast<std::size_t>(v.index_in_flow)].id;
    t.key = v.key;
    t.type = sc.vehicle_types[static_cast<std::size_t>(v.type)].id;
    t.equipped = v.equipped;
    t.depart_s = v.inserted ? v.depart_s : -1.0;
    t.depart_delay_s = v.inserted ? v.depart_s - v.depart_sched_s : 0.0;
    t.arrival_s = arrival_s;
    t.travel_time_s = arrival_s >= 0 ? arrival_s - v.depart_s : 0.0;
    double len = 0.0;
    for (std::size_t r = 0; r < v.lanes.size(); ++r)
      if (v.lanes[r] >= 0) len += lanes[static_cast<std::size_t>(v.lanes[r])].length_m;
    t.route_length_m = len;
    t.waiting_time_s = v.waiting_s;
    t.waiting_count = v.waiting_count;
    t.time_loss_s = v.time_loss_s;
    t.fuel_mg = v.fuel_mg[static_cast<std::size_t>(opt.fuel_cutoff)];
    t.fuel_by_rule_mg = v.fuel_mg;
    t.fuel_at_link_entry_mg = v.fuel_at_link_entry;
    t.speed_factor = v.speed_factor;
    t.max_accel_mps2 = v.kp.max_accel_mps2;
    t.crossings = v.crossings;
    return t;
  }

  // ---------------------------------------------------------------- demand and insertion
  int new_slot() {
    if (!free_slots.empty()) {
      const int s = free_slots.back();
      free_slots.pop_back();
      veh[static_cast<std::size_t>(s)] = RtVeh{};
      return s;
    }
    veh.emplace_back();
    return static_cast<int>(veh.size() - 1);
  }

  /// Creates a vehicle of flow `flow` (or explicit vehicle `flow == -1`, index `explicit_index`).
  void create_vehicle(int flow, double depart_sched_s, std::size_t explicit_index = 0) {
    const int s = new_slot();
    RtVeh& v = veh[static_cast<std::size_t>(s)];
    v.alive = true;
    v.flow = flow;
    std::string type;
    if (flow >= 0) {
      v.index_in_flow = flow_generated[static_cast<std::size_t>(flow)]++;
      v.key = VehicleKey::of_flow(static_cast<std::uint64_t>(flow), static_cast<std::uint64_t>(v.index_in_flow));
      type = sc.flows[static_cast<std::size_t>(flow)].type;
    } else {
      const VehicleSpec& spec = sc.vehicles[explicit_index];
      v.index_in_flow = static_cast<std::int64_t>(explicit_index);
      v.key = VehicleKey::of_listed(explicit_index);
      type = spec.type;
      v.depart_pos_m = spec.depart_pos_m;
      v.depart_speed_mps = spec.depart_speed_mps;
      v.depart_speed_max = spec.depart_speed_max;
    }
    v.type = type_idx.at(type);
    v.dawdle_stream = keyed_prefix({opt.seed, opt.replication, v.key, Purpose::dawdle});
    const VehicleTypeSpec& ty = sc.vehicle_types[static_cast<std::size_t>(v.type)];
    v.kp = ty.krauss;
    v.length_m = ty.length_m;
    v.min_gap_m = ty.min_gap_m;
    v.depart_sched_s = depart_sched_s;
    v.free_gap_c2 = 1.0 / v.kp.decel_mps2;
    v.free_gap_c1 = 2.0 * (v.kp.tau_s + 2.0);
    v.free_gap_c0 = 2.0 * (v.kp.decel_mps2 + 2.0);
    // Speed factor first: in SUMO mode it consumes the parsing RNG at creation, in creation order.
    if (opt.rng == RngMode::sumo) {
      v.speed_factor = draw_speed_factor(ty.speed_factor_mean, ty.speed_factor_dev, ty.speed_factor_min,
                                         ty.speed_factor_max, [&] { return sumo_uniform(parse_rng); });
    } else {
      KeyedStream ks({opt.seed, opt.replication, v.key, Purpose::speed_factor});
      v.speed_factor = draw_speed_factor(ty.speed_factor_mean, ty.speed_factor_dev, ty.speed_factor_min,
                                         ty.speed_factor_max, [&] { return ks.uniform(); });
    }
    const VehicleTraits traits = draw_vehicle_traits(opt, ty, v.key);
    v.kp.max_accel_mps2 = traits.max_accel_mps2;
    v.equipped = traits.equipped;
    if (flow >= 0) {
      draw_route(v, sc.flows[static_cast<std::size_t>(flow)]);
    } else {
      for (const std::string& l :
           sc.routes[static_cast<std::size_t>(route_idx.at(sc.vehicles[explicit_index].route))].links)
        v.route.push_back(link_index.at(l));
      v.lanes.assign(v.route.size(), -1);
    }
    compute_usable(v);
    ++count.generated;
    const int entry = v.route.front();
    if (pending_by_link.empty()) pending_by_link.resize(links.size());
    if (std::find(entry_order.begin(), entry_order.end(), entry) == entry_order.end()) entry_order.push_back(entry);
    pending_by_link[static_cast<std::size_t>(entry)].push_back(s);
    ++pending_count;
  }

  void draw_route(RtVeh& v, const FlowSpec& f) {
    KeyedStream ks({opt.seed, opt.replication, v.key, Purpose::route});
    if (!f.routes.empty()) {
      double total = 0.0;
      for (const auto& r : f.routes) total += r.second;
      double u = ks.uniform() * total;
      const RouteSpec* chosen = &sc.routes[static_cast<std::size_t>(route_idx.at(f.routes.back().first))];
      for (const auto& r : f.routes) {
        if (u < r.second) {
          chosen = &sc.routes[static_cast<std::size_t>(route_idx.at(r.first))];
          break;
        }
        u -= r.second;
      }
      for (const std::string& l : chosen->links) v.route.push_back(link_index.at(l));
    } else {
      int link = link_index.at(f.from_link);
      v.route.push_back(link);
      // Walk the turning fractions until a link without successors (bounded against loops).
      for (int guard = 0; guard < 10000 && !links[static_cast<std::size_t>(link)].sink; ++guard) {
        const int t = links[static_cast<std::size_t>(link)].turn;
        if (t < 0) break;
        const TurnSpec& ts = sc.turns[static_cast<std::size_t>(t)];
        double u = ks.uniform();
        std::string next = ts.to.back().first;
        for (const auto& [to, frac] : ts.to) {
          if (u < frac) {
            next = to;
            break;
          }
          u -= frac;
        }
        link = link_index.at(next);
        v.route.push_back(link);
      }
    }
    v.lanes.assign(v.route.size(), -1);
  }

  void generate(std::int64_t k) {
    const double t = static_cast<double>(k);
    // Listed vehicles are due at the first step at or after their departure time.
    while (next_explicit < sc.vehicles.size() && sc.vehicles[next_explicit].depart_s <= t) {
      create_vehicle(-1, sc.vehicles[next_explicit].depart_s, next_explicit);
      ++next_explicit;
    }
    for (std::size_t i = 0; i < sc.flows.size(); ++i) {
      const FlowSpec& f = sc.flows[i];
      if (f.mode == FlowMode::probability) {
        if (t < f.begin_s || t >= f.end_s) continue;
        const double r = opt.rng == RngMode::sumo ? sumo_uniform(flow_rng)
                                                  : keyed_uniform({opt.seed, opt.replication, i, Purpose::arrival},
                                                                  static_cast<std::uint64_t>(k));
        if (r < f.probability_per_s * kDt) create_vehicle(static_cast<int>(i), t);
      } else {
        // Departures begin + n * period in integer ms, as SUMO stores them.
        const std::int64_t begin_ms = std::llround(f.begin_s * 1000.0);
        const std::int64_t now_ms = k * 1000;
        while (true) {
          const std::int64_t n = flow_generated[i];
          if (f.number && n >= *f.number) break;
          const std::int64_t dep_ms = begin_ms + n * flow_period_ms[i];
          if (static_cast<double>(dep_ms) / 1000.0 >= f.end_s || dep_ms > now_ms) break;
          create_vehicle(static_cast<int>(i), static_cast<double>(dep_ms) / 1000.0);
        }
      }
    }
  }

  void insertion(std::int64_t k) {
    generate(k);
    for (int entry : entry_order) {
      std::deque<int>& queue = pending_by_link[static_cast<std::size_t>(entry)];
      while (!queue.empty()) {
        const int slot = queue.front();
        RtVeh& v = veh[static_cast<std::size_t>(slot)];
        const int lane = lane_at(v, 0);
        RtLane& ln = lanes[static_cast<std::size_t>(lane)];
        const double depart_pos = v.depart_pos_m >= 0 ? v.depart_pos_m : v.length_m + kPositionEps_m;
        double depart_speed = v.depart_speed_max ? lane_max(v, lane) : v.depart_speed_mps;
        if (!insertion_free(v, lane, depart_pos, depart_speed)) {
          // A blocked vehicle also blocks those behind it this step; its lanes are chosen anew.
          release_claims(v, 0);
          break;
        }
        v.lane = lane;
        v.ri = 0;
        --lanes[static_cast<std::size_t>(lane)].claims;  // it is on the lane now, no longer a claim
        v.pos_m = depart_pos;
        v.speed_mps = depart_speed;
        v.prev_speed_mps = depart_speed;
        v.inserted = true;
        v.depart_s = static_cast<double>(k);
        ln.vehicles.push_back(slot);
        if (opt.rng == RngMode::sumo) mark_joining(lane);
        ++count.inserted;
        --pending_count;
        queue.pop_front();
      }
    }
  }

  /// SUMO's insertion test for departSpeed 0 (sumo-internals §2 and the rear check found
  /// against 1.15): the leader's back must be at least minGap ahead of the new front, and an
  /// upstream vehicle heading onto the lane must keep its braking distance to the new back.
  bool insertion_free(RtVeh& v, int lane, double depart_pos, double& depart_speed) {
    const RtLane& ln = lanes[static_cast<std::size_t>(lane)];
    int leader = ln.vehicles.empty() ? ln.partial : ln.vehicles.back();
    double lead_gap = 0.0;
    if (leader >= 0) {
      lead_gap = back_on_lane(veh[static_cast<std::size_t>(leader)], lane) - depart_pos - v.min_gap_m;
    } else if (v.route.size() > 1) {
      const int next = lane_at(v, 1);
      const RtLane& nl = lanes[static_cast<std::size_t>(next)];
      leader = nl.vehicles.empty() ? nl.partial : nl.vehicles.back();
      if (leader >= 0)
        lead_gap = ln.length_m - depart_pos + back_on_lane(veh[static_cast<std::size_t>(leader)], next) - v.min_gap_m;
    }
    if (leader >= 0 && lead_gap < 0) return false;
    if (leader >= 0 && depart_speed > 0) {
      // A moving insertion must be safe behind the leader; "max" lowers the speed instead.
      const RtVeh& w = veh[static_cast<std::size_t>(leader)];
      const double safe =
          max_safe_follow_speed_mps(v.kp, lead_gap, depart_speed, w.speed_mps, w.kp.apparent_decel_mps2, kDt);
      if (safe < depart_speed) {
        if (!v.depart_speed_max) return false;
        depart_speed = safe;
      }
    }
    const double new_back = depart_pos - v.length_m;
    for (const RtConn& c : conns) {
      if (c.to_lane != lane) continue;
      const RtLane& pl = lanes[static_cast<std::size_t>(c.from_lane)];
      if (pl.vehicles.empty()) continue;
      const RtVeh& f = veh[static_cast<std::size_t>(pl.vehicles.front())];
      if (f.ri + 1 >= static_cast<int>(f.route.size()) || f.route[static_cast<std::size_t>(f.ri + 1)] != ln.link)
        continue;
      const double gap_back = (pl.length_m - f.pos_m) + new_back - f.min_gap_m;
      if (gap_back < brake_gap_m(f.speed_mps, f.kp.decel_mps2, f.kp.tau_s, kDt)) return false;
    }
    return true;
  }

  void record_trajectories(std::int64_t k) {
    for (std::size_t l = 0; l < lanes.size(); ++l) {
      for (int s : lanes[l].vehicles) {
        const RtVeh& v = veh[static_cast<std::size_t>(s)];
        const bool moved = v.depart_s < static_cast<double>(k);
        const double a = moved ? (v.speed_mps - v.prev_speed_mps) / kDt : 0.0;
        const double fuel =
            fuel_rate_mgps(v.speed_mps, a, 0.0, sc.vehicle_types[static_cast<std::size_t>(v.type)].body);
        traj.push_back({k, v.key, static_cast<int>(l), v.pos_m, v.speed_mps, a, fuel});
      }
    }
  }

  std::size_t next_explicit = 0;
  Simulation* outer = nullptr;
  std::vector<LoopEvent> scratch_events;
  std::vector<MoveEntry> scratch_entries;
};

}  // namespace sasim::sim

namespace sasim::sim {

Simulation::Simulation(const Scenario& scenario, RunOptions options)
    : impl_(std::make_unique<Impl>(scenario, options)) {
  impl_->outer = this;
}

Simulation::~Simulation() = default;

void Simulation::step() {
  if (done()) return;
  impl_->do_step();
}

void Simulation::run() {
  while (!done()) step();
}

bool Simulation::done() const { return impl_->step >= impl_->steps_total; }
std::int64_t Simulation::next_step() const { return impl_->step; }
std::int64_t Simulation::total_steps() const { return impl_->steps_total; }
void Simulation::set_hook(StepHook* hook) { impl_->hook = hook; }

std::vector<VehicleView> Simulation::vehicles() const {
  std::vector<VehicleView> out;
  for (std::size_t l = 0; l < impl_->lanes.size(); ++l) {
    for (int s : impl_->lanes[l].vehicles) {
      const RtVeh& v = impl_->veh[static_cast<std::size_t>(s)];
      VehicleView w;
      w.key = v.key;
      w.slot = s;
      w.lane = v.lane;
      w.link = impl_->lanes[l].link;
      w.pos_m = v.pos_m;
      w.speed_mps = v.speed_mps;
      w.lane_max_mps = impl_->lane_max(v, v.lane);
      w.max_accel_mps2 = v.kp.max_accel_mps2;
      w.decel_mps2 = v.kp.decel_mps2;
      w.equipped = v.equipped;
      w.route_index = v.ri;
      w.fuel_mg = v.fuel_mg;
      out.push_back(w);
    }
  }
  return out;
}

void Simulation::command_speed(int slot, double speed_mps) {
  impl_->veh.at(static_cast<std::size_t>(slot)).command = std::max(0.0, speed_mps);
}

std::pair<int, double> Simulation::next_signal(int slot, double horizon_m) const {
  const Impl& m = *impl_;
  const RtVeh& v = m.veh.at(static_cast<std::size_t>(slot));
  double seen = m.lanes[static_cast<std::size_t>(v.lane)].length_m - v.pos_m;
  int lane = v.lane;
  for (int ri = v.ri; ri + 1 < static_cast<int>(v.route.size()) && seen <= horizon_m; ++ri) {
    // Read-only: a lane not chosen yet is not chosen here (asking must not change the run), so
    // follow any connection towards the next link; they all cross the same junction.
    int c = -1;
    const int decided = v.lanes[static_cast<std::size_t>(ri + 1)];
    for (int x : m.lanes[static_cast<std::size_t>(lane)].out) {
      const int to = m.conns[static_cast<std::size_t>(x)].to_lane;
      if (decided >= 0 ? to == decided
                       : m.lanes[static_cast<std::size_t>(to)].link == v.route[static_cast<std::size_t>(ri + 1)]) {
        c = x;
        break;
      }
    }
    if (c < 0) break;
    if (m.conns[static_cast<std::size_t>(c)].signal >= 0) return {m.conns[static_cast<std::size_t>(c)].signal, seen};
    lane = m.conns[static_cast<std::size_t>(c)].to_lane;
    seen += m.lanes[static_cast<std::size_t>(lane)].length_m;
  }
  return {-1, std::numeric_limits<double>::infinity()};
}

const Network& Simulation::network() const { return impl_->net; }
const std::vector<LaneInfo>& Simulation::lanes() const { return impl_->net.lanes; }
const std::vector<DetectorInfo>& Simulation::detectors() const { return impl_->net.detectors; }
int Simulation::signal_count() const { return static_cast<int>(impl_->signals.size()); }
const SignalController& Simulation::signal(int index) const {
  return *impl_->signals.at(static_cast<std::size_t>(index));
}
int Simulation::signal_index(const std::string& id) const {
  auto it = impl_->net.signal_index.find(id);
  return it == impl_->net.signal_index.end() ? -1 : it->second;
}
std::span<const LoopEvent> Simulation::last_events() const { return impl_->events_step; }
const std::vector<TripRecord>& Simulation::trips() const { return impl_->trips; }

std::vector<TripRecord> Simulation::unfinished_trips() const {
  std::vector<TripRecord> out;
  for (std::size_t l = 0; l < impl_->lanes.size(); ++l)
    for (int s : impl_->lanes[l].vehicles)
      out.push_back(impl_->trip_record(impl_->veh[static_cast<std::size_t>(s)], -1.0));
  for (const auto& queue : impl_->pending_by_link)
    for (int s : queue) out.push_back(impl_->trip_record(impl_->veh[static_cast<std::size_t>(s)], -1.0));
  std::stable_sort(out.begin(), out.end(), [](const TripRecord& a, const TripRecord& b) { return a.key < b.key; });
  return out;
}

const std::vector<LoopEvent>& Simulation::detector_log() const { return impl_->events_all; }
const std::vector<TrajectoryRow>& Simulation::trajectories() const { return impl_->traj; }

void Simulation::finish() {
  for (auto& s : impl_->signals) s->finish(static_cast<double>(impl_->step));
}

Simulation::Counters Simulation::counters() const {
  Counters c = impl_->count;
  c.running = 0;
  for (const RtLane& l : impl_->lanes) c.running += static_cast<std::int64_t>(l.vehicles.size());
  c.waiting_to_enter = impl_->pending_count;
  return c;
}

const Simulation::Probe& Simulation::probe() const {
  Impl& m = *impl_;
  m.probe.rows.clear();
  for (std::size_t l = 0; l < m.lanes.size(); ++l) {
    const RtLane& ln = m.lanes[l];
    for (std::size_t i = 0; i < ln.vehicles.size(); ++i) {
      const int s = ln.vehicles[i];
      RtVeh& v = m.veh[static_cast<std::size_t>(s)];
      double leader_back = std::numeric_limits<double>::quiet_NaN();
      if (i > 0) {
        leader_back = m.back_on_lane(m.veh[static_cast<std::size_t>(ln.vehicles[i - 1])], static_cast<int>(l));
      } else if (ln.partial >= 0 && ln.partial != s) {
        leader_back = m.back_on_lane(m.veh[static_cast<std::size_t>(ln.partial)], static_cast<int>(l));
      }
      char ahead = '-';
      // Only a lane already chosen: probing must not change the run.
      if (v.ri + 1 < static_cast<int>(v.route.size()) && v.lanes[static_cast<std::size_t>(v.ri + 1)] >= 0)
        ahead = m.link_state(m.conn_between(static_cast<int>(l), v.lanes[static_cast<std::size_t>(v.ri + 1)]));
      m.probe.rows.push_back({v.key, static_cast<int>(l), v.pos_m, v.speed_mps, v.length_m, m.lane_max(v, v.lane),
                              leader_back, v.min_gap_m, ahead});
    }
  }
  return m.probe;
}

}  // namespace sasim::sim
