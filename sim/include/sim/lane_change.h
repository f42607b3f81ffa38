#pragma once
// Lane changing within a link as SUMO 1.15's default model LC2013 does it at a 1 s step with
// instantaneous changes (lanechange.duration 0, no sublane). The functions are pure: every input is
// plain data a lane-change stage reads from the world (the candidate vehicle, its neighbours on the
// current and target lanes, the per-lane best-lanes records of its route), and every output (the
// decision's state bits, speed advices, messages to neighbours) is returned or written into the
// per-vehicle model memory the caller owns. LC2013 with its default parameters draws no random
// numbers; nothing here does. Each function names the SUMO function it mirrors and keeps SUMO's
// operation order so results can match bit for bit. The car-following terms come from sim/krauss.h.
#include <string>
#include <vector>

#include "sim/krauss.h"

namespace sasim::sim {

/// LC2013 parameters of one vehicle type (SUMO's vType attributes lc*, 1.15 defaults). The factors
/// are dimensionless.
struct LaneChangeParams {
  double strategic = 1.0;       ///< lcStrategic: scales the look-ahead; 0 = only at the lane end; < 0 = never strategic
  double cooperative = 1.0;     ///< lcCooperative: inconvenience threshold for cooperative changes
  double speed_gain = 1.0;      ///< lcSpeedGain: thresholds are 0.2 / lcSpeedGain; <= 0 disables speed gain
  double keep_right = 1.0;      ///< lcKeepRight: weight of the keep-right accumulator
  double assertive = 1.0;       ///< lcAssertive: required safety gaps are divided by it
  double lookahead_left = 2.0;  ///< lcLookaheadLeft: look-ahead factor for changes to the left
  double speed_gain_right = 0.1;  ///< lcSpeedGainRight: the right threshold is (0.2 / this) / lcSpeedGain
  double overtake_right = 0.0;    ///< lcOvertakeRight: chance to ignore the no-overtake-right rule (only 0 here)
  double keep_right_acceptance_time_s = -1.0;  ///< lcKeepRightAcceptanceTime; -1 = legacy 7 s scaled by speed
  double overtake_delta_speed_factor = 0.0;    ///< lcOvertakeDeltaSpeedFactor: dv threshold for overtaking a blocker
  double cooperative_speed = 1.0;              ///< lcCooperativeSpeed: weight of speed advices in patch_speed
};

/// Problems with a parameter set, one line each starting with the field's name (empty = none).
/// lcOvertakeRight > 0 needs a random draw per decision, which this model does not make.
std::vector<std::string> validate(const LaneChangeParams& p);

/// LC2013's internal constants (MSLCM_LC2013.cpp).
namespace lc2013 {
inline constexpr double kLookForward = 10.0;                       ///< LOOK_FORWARD: seconds of look-ahead speed
inline constexpr double kJamFactor = 1.0;                          ///< JAM_FACTOR: weight of queued vehicle length
inline constexpr double kLookAheadSpeedMemory = 0.9;               ///< LOOK_AHEAD_SPEED_MEMORY
inline constexpr double kHelpDecelFactor = 1.0;                    ///< HELP_DECEL_FACTOR
inline constexpr double kHelpOvertake_mps = 10.0 / 3.6;            ///< HELP_OVERTAKE
inline constexpr double kMinFallBehind_mps = 7.0 / 3.6;            ///< MIN_FALLBEHIND
inline constexpr double kRelGainNormalizationMinSpeed_mps = 10.0;  ///< RELGAIN_NORMALIZATION_MIN_SPEED
inline constexpr double kUrgency = 2.0;                            ///< URGENCY
inline constexpr double kKeepRightTime_s = 5.0;                    ///< KEEP_RIGHT_TIME
inline constexpr double kTurnLaneDist_m = 200.0;                   ///< TURN_LANE_DIST
inline constexpr double kCutInLeftSpeedThreshold_mps = 27.0;       ///< CUT_IN_LEFT_SPEED_THRESHOLD
inline constexpr double kMaxOnrampLength_m = 200.0;                ///< MAX_ONRAMP_LENGTH
inline constexpr double kRightImpatience_s = -1.0;                 ///< LCA_RIGHT_IMPATIENCE
inline constexpr double kReactToStoppedDistance_m = 100.0;         ///< REACT_TO_STOPPED_DISTANCE
inline constexpr double kSpeedGainMinRunTime_s = 20.0;  ///< speed gain needs the target lane to last this long
/// MSVehicle::congested(): below this speed, or on lanes slower than kCongestedLaneLimit_mps, a
/// vehicle may overtake on the right.
inline constexpr double kCongestedSpeed_mps = 60.0 / 3.6;
inline constexpr double kCongestedLaneLimit_mps = 60.1 / 3.6;
/// Lanes faster than this keep a vehicle off a right lane that leaves its best lanes (on-ramps).
inline constexpr double kOnrampLaneLimit_mps = 80.0 / 3.6;
}  // namespace lc2013

/// SUMO's LaneChangeAction bits (SUMOXMLDefinitions.h), with SUMO's values so that the 0xffff0000
/// "kept from messages" mask means what it means in SUMO.
namespace lca {
inline constexpr int kNone = 0;
inline constexpr int kStay = 1 << 0;
inline constexpr int kLeft = 1 << 1;
inline constexpr int kRight = 1 << 2;
inline constexpr int kStrategic = 1 << 3;
inline constexpr int kCooperative = 1 << 4;
inline constexpr int kSpeedGain = 1 << 5;
inline constexpr int kKeepRight = 1 << 6;
inline constexpr int kTraci = 1 << 7;
inline constexpr int kUrgent = 1 << 8;
inline constexpr int kBlockedByLeftLeader = 1 << 9;
inline constexpr int kBlockedByLeftFollower = 1 << 10;
inline constexpr int kBlockedByRightLeader = 1 << 11;
inline constexpr int kBlockedByRightFollower = 1 << 12;
inline constexpr int kOverlapping = 1 << 13;
inline constexpr int kInsufficientSpace = 1 << 14;
inline constexpr int kSublane = 1 << 15;
inline constexpr int kAmBlockingLeader = 1 << 16;
inline constexpr int kAmBlockingFollower = 1 << 17;
inline constexpr int kMRight = 1 << 18;
inline constexpr int kMLeft = 1 << 19;
inline constexpr int kAmBlockingFollowerDontBrake = 1 << 20;
inline constexpr int kAmBackBlocker = 1 << 21;
inline constexpr int kAmBackBlockerStanding = 1 << 22;
inline constexpr int kBlockedByLeader = kBlockedByLeftLeader | kBlockedByRightLeader;
inline constexpr int kBlockedByFollower = kBlockedByLeftFollower | kBlockedByRightFollower;
inline constexpr int kBlocked = kBlockedByLeader | kBlockedByFollower | kInsufficientSpace;
inline constexpr int kWantsLaneChange = kLeft | kRight;
/// Bits a vehicle keeps in its state from other vehicles' messages (the 0xffff0000 in _wantsChange).
inline constexpr int kFromMessages = static_cast<int>(0xffff0000u);
}  // namespace lca

/// The reason of a change as SUMO's lanechange-output writes it: the set reason bits by name in bit
/// order, joined by '|' ("strategic|urgent", "speedGain", "keepRight", "cooperative|urgent").
std::string lane_change_reason(int state);

/// One lane of one edge as bestLanes needs it (MSLane / MSLink data along the route).
struct RouteLane {
  bool allowed = true;              ///< the vehicle's class may use the lane
  bool may_change_left = true;      ///< changeLeft permission of the lane for the class
  bool may_change_right = true;     ///< changeRight permission of the lane for the class
  double brutto_occupancy_m = 0.0;  ///< sum of length + minGap of the vehicles on it (getBruttoVehLenSum)
  std::vector<int> next_lanes;      ///< lanes of the next route edge this lane has a link to
  std::vector<bool> next_priority;  ///< per next lane: is that link a priority link (MSLink::havePriority)
  bool has_links = false;           ///< the lane has any outgoing link, route or not (dead ends have none)
};

/// One edge of the route from the vehicle's current edge on.
struct RouteEdge {
  double length_m = 0.0;
  std::vector<RouteLane> lanes;  ///< index 0 = rightmost
};

/// SUMO's MSVehicle::LaneQ for one lane of the current edge.
struct BestLane {
  double length_m = 0.0;                ///< distance from this lane's start the route can be followed without changing
  double current_length_m = 0.0;        ///< the edge's length (0 if the lane is not allowed)
  double occupation_m = 0.0;            ///< dens + next_occupation_m (set by adapt_best_lanes_occupation)
  double next_occupation_m = 0.0;       ///< brutto occupancy of the continuation lanes after this edge
  int best_lane_offset = 0;             ///< signed lane count to the nearest best lane (0 = this is one)
  bool allows_continuation = true;      ///< the lane leads on along the route
  int continuation_count = 1;           ///< lanes in bestContinuations, this one included
  bool continuation_has_links = false;  ///< the last continuation lane has outgoing links (leads somewhere)
};

/// The forward look-ahead bound of bestLanes: startLane length + tau * vMax + brakeGap(vMax) + minGap
/// (the maxBrakeDist of MSVehicle::updateBestLanes).
double best_lanes_max_brake_dist_m(double start_lane_length_m, const KraussParams& cf, double min_gap_m, double dt_s);

/// MSVehicle::updateBestLanes + updateOccupancyAndCurrentBestLane: the LaneQ of every lane of
/// route[0] (the current edge). The forward pass stops once more than 4 edges cover
/// max(maxBrakeDist, 3000 m) or more than 8 cover max(maxBrakeDist, 200 m) (SUMO 1.15 has the
/// maxBrakeDist term: tests/data/sumo/lc_lookahead); then the last edge's lanes get their offsets
/// and a backward pass adds each lane's best connected continuation.
/// `continuations`, when given, receives each lane's bestContinuations as (route edge, lane) pairs,
/// the lane itself first.
std::vector<BestLane> best_lanes(const std::vector<RouteEdge>& route, double max_brake_dist_m,
                                 std::vector<std::vector<std::pair<int, int>>>* continuations = nullptr);

/// MSVehicle::adaptBestLanesOccupation: during the changer pass, `dens_m` is the length + minGap sum
/// of the vehicles already processed (ahead of the candidate) on that lane.
inline void adapt_best_lanes_occupation(BestLane& q, double dens_m) { q.occupation_m = dens_m + q.next_occupation_m; }

/// A vehicle as the lane-change model sees it after the movement of the step.
struct LcVehicle {
  int id = -1;         ///< caller's vehicle id (used only to tell vehicles apart)
  double pos_m = 0.0;  ///< front position on its lane
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;  ///< acceleration of the last step (getAcceleration)
  double length_m = 5.0;
  double min_gap_m = 2.5;
  KraussParams cf;
  double lane_length_m = 0.0;       ///< length of the lane it is on
  double lane_max_speed_mps = 0.0;  ///< its speed limit on its lane (getVehicleMaxSpeed: limit x speed factor, capped)
  double lane_speed_limit_mps = 0.0;  ///< the lane's posted limit
  bool stopped = false;               ///< stopped at a stop (vehicles stopped in traffic are not)
};

/// A neighbour with the net gap to it (minGap already subtracted, as SUMO's pairs carry it).
struct LcNeighbour {
  bool present = false;
  LcVehicle v;
  double gap_m = 0.0;
  bool divergent_route = false;  ///< MSLCHelper::divergentRoute: routes part before the two could conflict
  int lc_state = 0;              ///< its LaneChangeState::own_state now (counter-change reservations read it)
  double lc_left_space_m = 0.0;  ///< its LaneChangeState::left_space_m now
};

/// MSVehicle::congested(): slow or on a slow lane, so overtaking on the right is allowed.
inline bool congested(const LcVehicle& v) {
  return v.speed_mps < lc2013::kCongestedSpeed_mps || v.lane_speed_limit_mps < lc2013::kCongestedLaneLimit_mps;
}

/// Net gap from `follower`'s front to `leader`'s back on parallel lanes of one edge (the gaps of
/// MSLaneChanger::getRealLeader / getRealFollower): back(leader) - front(follower) - minGap(follower).
inline double net_gap_m(const LcVehicle& follower, const LcVehicle& leader) {
  return leader.pos_m - leader.length_m - follower.pos_m - follower.min_gap_m;
}

/// MSCFModel::getSecureGap: the gap `follower` at `speed_mps` needs behind a leader at
/// `leader_speed_mps` that may brake at `leader_decel_mps2`: brakeGap(v, b, tau) - brakeGap(vL, max(b, bL), 0), >= 0.
double secure_gap_m(const KraussParams& follower, double speed_mps, double leader_speed_mps, double leader_decel_mps2,
                    double dt_s);

/// The safety part of MSLaneChanger::checkChange (instantaneous changes, action step = step, so the
/// tau remainder is 0): returns the blocked bits (LCA_BLOCKED_BY_{LEFT,RIGHT}_{LEADER,FOLLOWER},
/// LCA_OVERLAPPING) for a change by `lane_offset` (-1 right, +1 left) of `ego` between
/// `neigh_leader` and `neigh_follower`, each gap compared with secureGap / lcAssertive.
int change_blocked(int lane_offset, const LcVehicle& ego, const LaneChangeParams& ego_params,
                   const LcNeighbour& neigh_leader, const LcNeighbour& neigh_follower, double dt_s);

/// checkChange's extra check near the lane end: when less than brakeGap(v) + minGap is left on the
/// lane, the caller must also find the critical leader beyond it on the target lane.
bool needs_critical_leader_check(const LcVehicle& ego, double dt_s);

/// The critical-leader test of checkChange: the blocked-by-leader bit if `critical` (beyond the
/// lane end on the target lane, a different vehicle than the direct neighbour leader) is too close.
int critical_leader_blocked(int lane_offset, const LcVehicle& ego, const LaneChangeParams& ego_params,
                            const LcNeighbour& critical, double dt_s);

/// A vehicle's LC2013 memory between steps (the MSLCM_LC2013 members).
struct LaneChangeState {
  int own_state = 0;                       ///< myOwnState
  double speed_gain_probability = 0.0;     ///< mySpeedGainProbability: > 0 towards left, < 0 towards right
  double keep_right_probability = 0.0;     ///< myKeepRightProbability (<= 0)
  double look_ahead_speed_mps = 0.0;       ///< myLookAheadSpeed
  double left_space_m = 0.0;               ///< myLeftSpace: room left before an urgent change must be done
  double leading_blocker_length_m = 0.0;   ///< myLeadingBlockerLength: room reserved for a counter-changing leader
  std::vector<double> accel_advices_mps2;  ///< myLCAccelerationAdvices, applied by patch_speed next step
  bool dont_brake = false;                 ///< myDontBrake
};

/// Nothing in the model's memory: on a link without a lane changer patch_speed then returns the
/// wanted speed, and prepare_step changes nothing (so a caller may skip both).
inline bool at_rest(const LaneChangeState& s) {
  return s.own_state == 0 && s.speed_gain_probability == 0 && s.keep_right_probability == 0 &&
         s.look_ahead_speed_mps == 0 && s.left_space_m == 0 && s.leading_blocker_length_m == 0 &&
         s.accel_advices_mps2.empty() && !s.dont_brake;
}

/// MSLCM_LC2013::prepareStep, run at the end of each vehicle's move: keeps only a strategic wish,
/// clears the reservations and advices, and truncates both probabilities up to 1e-5 as SUMO does
/// ("work around numerical instability between builds").
void prepare_step(LaneChangeState& s);

/// MSLCM_LC2013::changed, after the vehicle changed lanes. `best_lane_offset_after` is its
/// bestLaneOffset on the new lane (the reservation is kept while it is not yet on a best lane).
void lane_changed(LaneChangeState& s, int best_lane_offset_after);

/// MSLCM_LC2013::addLCSpeedAdvice: remembers `v_safe_mps` as an acceleration from `speed_mps`.
void add_speed_advice(LaneChangeState& s, double speed_mps, double v_safe_mps, double dt_s);

/// A message from a vehicle that wants to change to a neighbour (MSLCMessager::informNeighLeader /
/// informNeighFollower), or a request to reserve room ahead for it (MSLCM_LC2013::saveBlockerLength).
struct LcMessage {
  int to_id = -1;                 ///< receiving vehicle
  double speed_mps = 0.0;         ///< the speed asked of it (numeric max = no limit)
  int flags = 0;                  ///< bits ORed into its state (LCA_AMBLOCKINGLEADER / FOLLOWER, direction)
  double reserve_length_m = 0.0;  ///< > 0: no speed advice, only reserve this much room ahead of the receiver
};

/// MSLCM_LC2013::inform: the receiver (at `receiver_speed_mps`) takes the speed as an advice and the
/// flags; a reservation raises its leading-blocker length instead.
void receive_message(LaneChangeState& receiver, double receiver_speed_mps, const LcMessage& m, double dt_s);

/// Everything _wantsChange reads for one direction.
struct LcSituation {
  int lane_offset = 0;  ///< -1 right, +1 left
  LcVehicle ego;
  LcNeighbour leader;                            ///< on the current lane
  LcNeighbour follower;                          ///< on the current lane
  LcNeighbour neigh_leader;                      ///< on the target lane
  LcNeighbour neigh_follower;                    ///< on the target lane
  const std::vector<BestLane>* best = nullptr;   ///< LaneQ per lane of the current edge, occupation set
  int lane_index = 0;                            ///< ego's lane index on the edge
  double neigh_lane_max_speed_mps = 0.0;         ///< ego's speed limit on the target lane
  double neigh_leader_lane_max_speed_mps = 0.0;  ///< the target-lane leader's limit on the target lane
  double leader_lane_max_speed_mps = 0.0;        ///< the current-lane leader's limit on its lane
  int blocked = 0;                               ///< bits from change_blocked (and critical_leader_blocked)
  LcNeighbour last_blocked;   ///< ahead on ego's lane: last vehicle that wanted in here urgently and was blocked
  LcNeighbour first_blocked;  ///< ... the first one this step (gaps unused: recomputed from positions)
};

/// What _wantsChange decided.
struct LcDecision {
  int state = 0;                    ///< LCA bits (direction, reason, urgent, stay, kept message bits)
  std::vector<LcMessage> messages;  ///< to deliver to neighbours with receive_message
};

/// MSLCM_LC2013::_wantsChange for one direction (the caller ORs `sit.blocked` into the result, as
/// checkChange does). Updates the look-ahead speed, the probabilities, the reservations and the
/// speed advices in `s`. Order: slow down for blocked vehicles, look-ahead, urgent strategic, stay
/// rules (no overtaking on the right above 60 km/h, not enough room to go and come back, do not
/// leave the best lane for a turn lane), urgent preparations (informLeader / informFollower),
/// anticipated speeds, on-ramp rule, cooperative, speed gain and keep right, non-urgent strategic.
LcDecision wants_change(const LaneChangeParams& p, LaneChangeState& s, const LcSituation& sit, double dt_s);

/// MSLCM_LC2013::anticipateFollowSpeed: the speed `ego` could keep on a lane with `leader` (or,
/// without one, a stop after `dist_m`, measured from the lane start as SUMO does), capped at `v_max_mps`.
double anticipate_follow_speed_mps(const LcVehicle& ego, const LcNeighbour& leader, double dist_m, double v_max_mps,
                                   bool accelerating_leader, double dt_s);

/// MSLCM_LC2013::patchSpeed, called from finalizeSpeed in the next step after the dawdle draw:
/// reservation for a leading blocker, then the advices, then the speed-up of blocked strategic
/// changers and blocking leaders. `speed_mps` is the speed before this step's update;
/// `edge_has_lane_changer` false clears the model memory (single-lane edges).
double patch_speed(const LaneChangeParams& p, LaneChangeState& s, const LcVehicle& ego, double min_mps,
                   double wanted_mps, double max_mps, bool edge_has_lane_changer, int best_lane_offset, double dt_s);

/// The speed bound of a vehicle on a lane it must leave (no link along its route): it stops at the
/// lane end (MSVehicle::planMoveInternal at a link end: stopSpeed with the distance left).
inline double lane_end_speed_mps(const LcVehicle& ego, double dt_s) {
  return stop_speed_mps(ego.cf, ego.speed_mps, ego.lane_length_m - ego.pos_m, dt_s);
}

/// Where a vehicle that has just changed onto a lane stands relative to an induction loop on it.
enum class LoopOnLaneChange {
  not_reached,  ///< its front is before the loop: the loop sees it later as usual
  on_loop,      ///< front at or past the loop, back before it: the loop counts it as entered now
  passed,       ///< its back is past the loop: ignored
};

/// MSInductLoop::notifyEnter for a non-junction reason (lane change), checked against SUMO 1.15 on
/// 372 loops (tests/data/sumo/lc_loops): a vehicle changing onto a loop adds to nVehEntered and,
/// when its back leaves the loop by moving, to nVehContrib; one changing away while on a loop
/// stays counted as entered but never contributes.
inline LoopOnLaneChange loop_on_lane_change(double front_pos_m, double length_m, double loop_pos_m) {
  if (front_pos_m - length_m > loop_pos_m) return LoopOnLaneChange::passed;
  return front_pos_m >= loop_pos_m ? LoopOnLaneChange::on_loop : LoopOnLaneChange::not_reached;
}

/// MSLaneChanger::change's rule for one direction: the change is made when the state wants that
/// direction and is not blocked.
inline bool change_fires(int state, int lane_offset) {
  const int dir = lane_offset < 0 ? lca::kRight : lca::kLeft;
  return (state & dir) != 0 && (state & lca::kBlocked) == 0;
}

/// MSLaneChanger::change: a vehicle that wants this direction urgently but did not change becomes
/// the target lane's lastBlocked (and firstBlocked if that is still unset).
inline bool registers_as_blocked(int state, int lane_offset) {
  const int dir = lane_offset < 0 ? lca::kRight : lca::kLeft;
  return (state & dir) != 0 && (state & lca::kUrgent) != 0;
}

/// MSLaneChanger::change when neither direction fired: both urgent means "just go right"; the
/// vehicle's own state becomes right | left.
inline int unchanged_state(int state_right, int state_left) {
  if ((state_right & lca::kUrgent) != 0 && (state_left & lca::kUrgent) != 0) state_left = 0;
  return state_right | state_left;
}

}  // namespace sasim::sim
