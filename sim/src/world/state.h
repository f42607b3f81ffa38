// The simulator's private state: the runtime network, the vehicles and the stepping world,
// shared by the stage files under sim/src/world/ (one file per stage of the step, in the way
// SUMO keeps MSLane, MSLaneChanger and MSInsertionControl apart). Not a public header.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/depart_lane.h"
#include "sim/fuel.h"
#include "sim/junction_blocking.h"
#include "sim/junction_conflict.h"
#include "sim/krauss.h"
#include "sim/lane_change.h"
#include "sim/link_gap.h"
#include "sim/teleport.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim::detail {

inline constexpr double kDt = 1.0;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNumericalEpsSpeed = 0.1 * kNumericalEps / kDt;
inline constexpr double kStopLineGap_m = 1.0;     // DIST_TO_STOPLINE_EXPECT_PRIORITY
inline constexpr double kLookAheadLengths = 5.0;  // CRLL_LOOK_AHEAD
inline constexpr int kSumoLaneRngs = 64;          // --thread-rngs

/// A crossing of this connection's via with a foe's (ViaCrossing), with what the check needs.
struct RtCrossing {
  int foe = -1;           // the foe connection
  int foe_via = -1;       // its via lane
  double behind_m = 0.0;  // own via beyond the crossing point
  double foe_at_m = 0.0;  // from the start of the foe's stretch to the crossing point
  double from_m = 0.0;    // the foe's stretch along its via (SUMO's one internal lane)
  double to_m = 0.0;
  bool foe_blocks = false;   // a stretch before the foe's waiting point: its vehicles always block
  double foe_width_m = 0.0;  // SUMO's crossingWidth
  double own_width_m = 0.0;  // SUMO's foeCrossingWidth
};

struct RtConn {
  int from_lane = -1;
  int to_lane = -1;
  int signal = -1;
  int sig_index = -1;
  std::vector<int> merge_peers;  // other connections into the same lane
  std::vector<int> yields_to;    // priority movements this one must find a gap in
  int via = -1;                  // its internal lane, -1 when it has no length
  bool keep_clear = false;       // vehicles do not enter the via without room beyond (junction_blocking.h)
  bool waits_inside = false;     // SUMO's cont link: no foe-visibility stop at the line
  std::vector<RtCrossing> crossings;  // where its via crosses foes' vias (junction_conflict.h)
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
  // A connection's way through the junction (SUMO's internal lane), in no link's lane list: a
  // vehicle enters it from the connection's from lane and leaves it onto `via_to`, its route
  // index that of the from lane meanwhile. Lane changing never starts or ends on it.
  bool internal = false;
  int via_conn = -1;
  int via_to = -1;
};

struct RtLink {
  std::vector<int> lanes;
  int turn = -1;  // index into scenario turns
  bool sink = true;
  bool multi_lane = false;  // has a lane changer (SUMO's haveNeighbors)
};

/// Where a vehicle goes: the links of its route and the lane it takes on each.
struct VehicleRoute {
  std::vector<int> links;
  std::vector<int> lanes;  // chosen lane per route index, -1 undecided
  // Per route index: lanes (by index within the link, as bits) from which some sequence of
  // connections follows the rest of the route; 0 when none does (then any connected lane).
  std::vector<std::uint64_t> usable;
};

/// What the trip record sums up over the trip (tripinfo's accumulators and the study's marks).
struct TripTotals {
  double depart_s = 0.0;
  double waiting_s = 0.0;
  int waiting_count = 0;
  bool waiting_now = false;
  double halted_s = 0.0;  // halting without a break so far (MSVehicle::getWaitingTime), for impatience
  double time_loss_s = 0.0;
  FuelSoFar fuel_mg{};
  std::vector<FuelSoFar> fuel_at_link_entry;
  double first_stop_s = -1.0;      // first halt since the last signal crossing (or departure); < 0 none
  bool crossing_fuel_due = false;  // the last crossing waits for the fuel of its step
  std::vector<SignalCrossing> crossings;
};

/// Set by one stage of a step and read by a later one of the same step.
struct StepScratch {
  double v_plan = 0.0;              // safe speed from planning
  double v_next = 0.0;              // the speed the move will drive
  bool closed_at_lane_end = false;  // planning found the link at the current lane's end closed
  int start_lane = -1;              // lane at the start of the step (SUMO's active-lane bookkeeping)
  // Committed to a yellow it can no longer brake for: the least speed that carries the front
  // POSITION_EPS past that line this step (capped at the speed planned up to it); 0 otherwise.
  double pass_min_mps = 0.0;
  double command = std::numeric_limits<double>::quiet_NaN();  // a host's speed command, NaN none
  bool waits_next = false;  // planning stops it before a link (becomes RtVeh::waits_at_link)
};

/// One vehicle: what it is, where it is now, and its route, trip totals and step scratch.
struct RtVeh {
  bool alive = false;
  std::uint64_t key = 0;
  int type = 0;
  int flow = 0;
  std::int64_t index_in_flow = 0;
  double speed_factor = 1.0;
  KraussParams kp;
  double length_m = 5.0;
  double min_gap_m = 2.5;
  bool equipped = false;
  std::uint64_t dawdle_stream = 0;  // keyed stream prefix, so each step's draw costs one mix
  // A gap beyond c2 v^2 + c1 v + c0 cannot constrain speed v: twice the braking distance
  // v^2 / 2b plus a generous headway run, so the safe follow speed there exceeds v by far.
  double free_gap_c2 = 0.0, free_gap_c1 = 0.0, free_gap_c0 = 0.0;
  // Departure as demanded.
  double depart_sched_s = 0.0;
  double depart_pos_m = -1.0;  // < 0: length + POSITION_EPS
  double depart_speed_mps = 0.0;
  bool depart_speed_max = false;
  DepartLane depart_lane;             // SUMO's departLane; own: lane_at's choice
  int depart_draw = -1;               // "random": this step's draw (draw_depart_lanes)
  std::vector<double> depart_best_m;  // "best": bestLanes lengths of the first attempt, kept as SUMO keeps them
  bool inserted = false;
  // Where it is: route index, lane, front position and speed.
  int ri = 0;
  int lane = -1;  // -1 off the lanes: not inserted yet, or teleporting
  // Teleporting (sim/teleport.h): off the lanes at route index ri until there is room on it;
  // when it moves on to the next link if there is none (< 0: not set yet).
  bool teleporting = false;
  double teleport_proceed_s = -1.0;
  std::int64_t serial = 0;  // creation order (SUMO's numerical id)
  // The step it last entered a junction (a via), SUMO's myJunctionEntryTime: inside a junction
  // the vehicle that entered first goes first (MSVehicle::isLeader).
  std::int64_t junction_entry_step = std::numeric_limits<std::int64_t>::max();
  double pos_m = 0.0;
  double speed_mps = 0.0;
  double prev_speed_mps = 0.0;
  // Last step's planning stopped it before a link (SUMO's myHaveToWaitOnNextLink): a vehicle
  // behind it counts the space up to it as taken when deciding whether to enter a junction.
  bool waits_at_link = false;
  VehicleRoute route;
  TripTotals trip;
  StepScratch scratch;
  // Lane changing within links (LC2013): off for types that keep their lane, and when the
  // scenario switches it off; then the lane chosen at each link entry follows the route.
  bool changes_lanes = false;
  LaneChangeState lc;
  // bestLanes of the link at route index best_ri, computed when the vehicle needs it there first and
  // kept while it is on that link, as MSVehicle::updateBestLanes keeps it per edge; per lane of the
  // link its continuation (the lanes it leads to along the route, itself first).
  mutable int best_ri = -1;
  mutable std::vector<BestLane> best;
  mutable std::vector<std::vector<int>> best_cont;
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

}  // namespace sasim::sim::detail

namespace sasim::sim {

using namespace detail;  // NOLINT: the stage files share these private names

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
  bool has_vias = false;  // some connection has an internal lane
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
  // SUMO's global generator (RandHelper's default), which departLane="random" draws from.
  std::mt19937 default_rng{static_cast<std::uint32_t>(opt.seed)};
  std::vector<int> random_pending;  // not yet inserted "random" vehicles, in creation order
  std::vector<int> transfer;        // teleporting vehicles, in creation order (MSVehicleTransfer)
  StepHook* hook = nullptr;
  Counters count;
  mutable Probe probe;

  Impl(const Scenario& s, RunOptions o);

  std::vector<Hbefa3Model> fuel_models;

  std::size_t next_explicit = 0;
  bool lane_changing = false;            // the scenario's run.lane_changing
  std::vector<double> brutto_m;          // per lane: length + minGap of the vehicles on it (getBruttoVehLenSum)
  std::vector<std::int64_t> changed_at;  // per link: the step its lanes were last changed (SUMO's myLastLaneChange)
  std::vector<LaneChangeRecord> lane_changes;
  Simulation* outer = nullptr;
  std::vector<LoopEvent> scratch_events;
  std::vector<MoveEntry> scratch_entries;
  std::vector<LinkAhead> scratch_links;         // plan: the links on the look-ahead of the vehicle planned
  std::vector<int> scratch_link_lanes;          // plan: the lane each of them leads onto
  std::vector<LaneOccupant> scratch_occupants;  // keep_junctions_clear: one lane's vehicles, rear first
  std::vector<int> scratch_entered_lanes;

  // ---------------------------------------------------------------- lanes.cpp
  /// The runtime lanes and connections, from the network description (which is kept for hosts).
  void build_network();
  void build_detectors_and_signals();
  double lane_max(const RtVeh& v, int lane) const;
  /// Back of vehicle `w` measured on lane `lane` (which is w's lane or one it still covers).
  double back_on_lane(const RtVeh& w, int lane) const;
  char link_state(int conn) const;
  /// MSLink::havePriority: an upper-case state; an unsignalised movement that yields is minor.
  bool has_priority(int conn) const;
  /// The first connection from `lane` onto a lane of link `link`, -1 when none leads there.
  int conn_onto_link(int lane, int link) const;
  int conn_between(int from_lane, int to_lane) const;
  /// The lane behind `lane` on vehicle v's way (the via into it, or the route lane before), with
  /// `r` the route index that goes with `lane` (updated); -1 before the route's first lane.
  int path_prev(const RtVeh& v, int lane, int& r) const;
  /// Length of the via between route lanes `r` and `r + 1` of vehicle v (0 without one, or when
  /// the lane of `r + 1` is still open).
  double via_after(const RtVeh& v, int r) const;
  // ---------------------------------------------------------------- routes.cpp
  void draw_route(RtVeh& v, const FlowSpec& f);
  /// Which lanes of each route link can continue the route to its end (backwards over the
  /// connections), as bit masks by lane index.
  void compute_usable(RtVeh& v);
  /// Lane of route index `ri`, chosen now if still open: a lane of that link with a connection
  /// towards the following link, the least occupied one (lowest index on ties).
  int lane_at(RtVeh& v, int ri);
  /// Forgets the lanes a vehicle chose ahead of its position (insertion failed, or it left).
  void release_claims(RtVeh& v, int from_ri);
  // ---------------------------------------------------------------- plan.cpp
  /// Safe speed for the coming step from start-of-step states (MSVehicle::planMoveInternal
  /// and processLinkApproaches; internal lanes are followed, their links open).
  /// `lengths_in_front_m`: length plus min gap of the vehicles ahead on its lane (SUMO's
  /// lengthsInFront, summed by the caller as it plans the lane front to back).
  double plan(int slot, int leader, double lengths_in_front_m);
  /// Gap acceptance for a permissive movement (MSLink::opened): no vehicle approaching a priority
  /// movement it yields to may expect to occupy that link within the window `own` (plus the
  /// look-ahead), and none may still be clearing its stop line. Start-of-step states only, so
  /// the order of evaluation does not matter.
  bool gap_available(int conn, const LinkWindow& own, Impatience imp) const;
  /// Foes inside the junction at the exit of `via_conn`'s via, `seen` ahead of vehicle `slot`
  /// (MSLink::getLeaderInfo, MSVehicle::checkLinkLeader): each foe vehicle short of a crossing
  /// point limits the speed (junction_leader_speed_mps). `v` falls to the least limit, not below
  /// `v_floor` (the wait speed before the junction, when the vehicle has not yet entered it;
  /// NaN on the via); `request` is withdrawn when that leaves it halting for a foe that has
  /// itself halted long. Returns the least limit (infinity without a foe), the leave speed the
  /// vehicle can expect on its entry link.
  double junction_leaders(int slot, int via_conn, double seen, double& v, double v_floor, bool& request) const;
  /// MSVehicle::isLeader for vehicle `e` on its via: whether foe `w`, on or partly on via lane
  /// `foe_via`, goes first.
  bool foe_goes_first(const RtVeh& e, const RtVeh& w, int foe_via) const;
  /// The window vehicle `slot` asks for at its link `conn`, `seen` ahead at planning speed `v` and
  /// pass speed `v_pass`,
  /// its leave speed lowered by the vehicle ahead on the via and the foes inside the junction.
  LinkWindow own_window(int slot, int conn, double seen, double v, double v_pass) const;
  /// The vehicle's id in outputs (the flow's id and its index in the flow, or the listed id).
  std::string vehicle_id(const RtVeh& v) const;
  /// Whether connection `conn`'s via has a crossing with foe connection `foe`.
  bool crosses(int conn, int foe) const;
  /// Zipper merge: treat the nearest vehicle that is closer to the merge point on another lane
  /// feeding the same lane (and will go now) as a leader, at its distance along the merge.
  /// With vias the streams meet at the via end: `seen` is e's distance to that point.
  double merge_speed(const RtVeh& e, int conn, double seen) const;
  /// MSVehicle::checkRewindLinkLanes on the links plan() collected for vehicle `slot`, then the
  /// safe speed they give (`v` when no request was withdrawn); sets the vehicle's waits_next.
  double keep_junctions_clear(int slot, double v, double lengths_in_front_m);
  // ---------------------------------------------------------------- move.cpp
  double dawdle_draw(const RtVeh& v);
  /// Bounds, dawdling (one draw per vehicle, also when commanded) and commands of one lane's
  /// vehicles, front to back.
  void finalize_lane(int l);
  void move_all(std::int64_t k);
  /// Position of vehicle v's front in the coordinates of route lane `ri`, `ref_pos` being its
  /// position on its current lane (route index `ref_ri` = v.ri; on a via, the via's).
  double local_pos(const RtVeh& v, int ri, int ref_ri, double ref_pos) const;
  void record_crossing(RtVeh& v, int conn, std::int64_t k, double seen_old);
  void account(RtVeh& v, double old_speed, double booked_speed, std::int64_t k);
  void update_partials();
  // ---------------------------------------------------------------- active_lanes.cpp
  /// Lanes that gained vehicles last step join the active list, in netconvert order.
  void join_active_lanes();
  void mark_joining(int l);
  /// After the moves and arrivals: a lane none of whose own vehicles is left drops out (and
  /// rejoins at the end if others entered it); empty lanes that received vehicles join.
  void leave_active_lanes();
  // ---------------------------------------------------------------- detectors.cpp
  void entries_between(int slot, int lane, double old_pos, double new_pos, int ri, std::int64_t k);
  void detect_leaves(std::int64_t k);
  /// A vehicle leaving its lane other than by driving on (lane change, teleport) leaves the loops
  /// it is on without a leave event (MSInductLoop::notifyLeave discards it).
  void leave_loops_silently(int slot, int lane = -1);
  /// A vehicle placed on `lane` (lane change, teleport) is on the loops its length covers there.
  void enter_loops_in_place(int slot, int lane, std::int64_t k);
  // ---------------------------------------------------------------- arrivals.cpp
  void arrivals(std::int64_t k);
  TripRecord trip_record(const RtVeh& v, double arrival_s) const;
  /// The trip ends now (arrival, or teleported past its last link), off the lanes.
  void finish_trip(int slot, std::int64_t k);
  // ---------------------------------------------------------------- insertion.cpp
  int new_slot();
  /// Creates a vehicle of flow `flow` (or explicit vehicle `flow == -1`, index `explicit_index`).
  void create_vehicle(int flow, double depart_sched_s, std::size_t explicit_index = 0);
  void generate(std::int64_t k);
  void insertion(std::int64_t k);
  /// SUMO's insertion test for departSpeed 0 (sumo-internals §2 and the rear check found
  /// against 1.15): the leader's back must be at least minGap ahead of the new front, and an
  /// upstream vehicle heading onto the lane must keep its braking distance to the new back.
  /// `ri`: the route index of `lane`; `patch_speed`: a speed too high for the leader is lowered
  /// (else refused); `ahead`: the leader's index on the lane, -1 its rear vehicle, -2 none but
  /// a vehicle still covering the lane's end.
  bool insertion_free(RtVeh& v, int lane, int ri, double depart_pos, double& depart_speed, bool patch_speed,
                      int ahead = -1);
  /// The nearest vehicle upstream of `lane` on each connection into it that is bound for the
  /// lane's link, with the distance from its front to the lane's start.
  template <class Fn>
  void for_each_upstream_follower(int lane, Fn&& fn) const {
    const RtLane& ln = lanes[static_cast<std::size_t>(lane)];
    for (const RtConn& c : conns) {
      if (c.to_lane != lane) continue;
      // The nearest upstream vehicle: on the connection's via, or else at the front of its from lane.
      const RtLane* via = c.via >= 0 ? &lanes[static_cast<std::size_t>(c.via)] : nullptr;
      const bool on_via = via && !via->vehicles.empty();
      const RtLane& pl = on_via ? *via : lanes[static_cast<std::size_t>(c.from_lane)];
      if (pl.vehicles.empty()) continue;
      const RtVeh& f = veh[static_cast<std::size_t>(pl.vehicles.front())];
      if (!on_via && (f.ri + 1 >= static_cast<int>(f.route.links.size()) ||
                      f.route.links[static_cast<std::size_t>(f.ri + 1)] != ln.link))
        continue;
      fn(f, via && !on_via ? pl.length_m - f.pos_m + via->length_m : pl.length_m - f.pos_m);
    }
  }
  // ---------------------------------------------------------------- teleport.cpp
  /// After the moves: every lane's front vehicle halting longer than time_to_teleport_s leaves the
  /// lanes for the next link of its route (or arrives, past its last one).
  void teleport_stuck(std::int64_t k);
  /// Before the insertions: each teleporting vehicle, in creation order, back onto its link if
  /// there is room, else on to the next link once its time on this one is up.
  void reinsert_teleported(std::int64_t k);
  bool reinsert(int slot, std::int64_t k);
  // ---------------------------------------------------------------- depart_lane.cpp
  /// The lane of the entry link for a vehicle with a departLane mode (MSEdge::getDepartLane), -1 none.
  int depart_lane_choice(RtVeh& v);
  /// The bestLanes lengths of the entry link's lanes (MSVehicle::updateBestLanes from its first lane).
  std::vector<double> entry_best_lengths(const RtVeh& v) const;
  /// One "random" draw for every pending vehicle, in creation order (SUMO tries them all each step).
  void draw_depart_lanes(std::int64_t k);
  // ---------------------------------------------------------------- outputs.cpp
  void record_trajectories(std::int64_t k);
  // ---------------------------------------------------------------- lane_change.cpp
  void change_lanes(std::int64_t k);
  void change_link(int link, std::int64_t k, std::vector<int>& gained);
  LcVehicle lc_view(int slot) const;
  /// The lane's link has several lanes (SUMO's haveNeighbors; internal lanes have none).
  bool has_lane_changer(int lane) const {
    const RtLane& ln = lanes[static_cast<std::size_t>(lane)];
    return !ln.internal && links[static_cast<std::size_t>(ln.link)].multi_lane;
  }
  LcNeighbour lc_neighbour(int slot, double gap_m) const;
  double max_brake_dist_at(const RtVeh& v, int ri) const;
  void route_edges(const RtVeh& v, int from_ri, std::vector<RouteEdge>& out) const;
  std::vector<BestLane> best_lanes_from(const RtVeh& v, int from_ri) const;
  const std::vector<BestLane>& best_lanes_here(const RtVeh& v) const;
  int entered_lane(const RtVeh& v, int ri, int from_lane) const;
  LcNeighbour consecutive_leader(int slot, int lane) const;
  LcNeighbour consecutive_follower(int slot, int lane) const;
  void detect_lane_change(int slot, int from_lane, int to_lane, std::int64_t k);
  // ---------------------------------------------------------------- world.cpp
  void do_step();
};

}  // namespace sasim::sim
