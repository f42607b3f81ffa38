#pragma once
// Keeping junctions clear (SUMO 1.15 with internal lanes): a vehicle does not ask to enter a
// junction that has foes while the lanes beyond it, up to the last halting vehicle, have no room
// for it and the vehicles ahead of it on its lane. It waits at the stop line instead of on the
// internal lane, where it would block the crossing streams. The functions mirror
// MSVehicle::checkRewindLinkLanes, MSLane::getSpaceTillLastStanding and the link loop of
// MSVehicle::processLinkApproaches, with SUMO's operation order; they are pure so tests can call
// them directly.
#include <vector>

namespace sasim::sim {

/// One link on a vehicle's look-ahead (SUMO's DriveProcessItem), in the order the vehicle meets
/// them, with what checkRewindLinkLanes reads of the lane the link leads onto.
struct LinkAhead {
  bool has_link = true;     ///< false: the route or the lane ends here (an item without a link)
  bool has_via = false;     ///< the link leads onto a via (SUMO's internal lane)
  bool exit = false;        ///< the link leaves a via (MSLink::isExitLink)
  bool keep_clear = false;  ///< MSVehicle::keepClear: the junction has foes and keepClear holds
  bool priority = true;     ///< MSLink::havePriority (upper-case state)
  bool opened = true;       ///< the link lets the vehicle pass (MSLink::opened as far as checked)
  bool request = true;      ///< mySetRequest
  double dist_m = 0.0;      ///< myDistance: from the vehicle's front to the link
  double v_pass_mps = 0.0;  ///< myVLinkPass: the safe speed planned up to this link
  double v_wait_mps = 0.0;  ///< myVLinkWait: that speed, also stopping before the link
  // The lane the link leads onto: the via for `has_via`, else the lane after the link.
  double lane_length_m = 0.0;
  double via_brutto_m = 0.0;         ///< MSLane::getBruttoVehLenSum of the via
  double space_m = 0.0;              ///< MSLane::getSpaceTillLastStanding, the vehicle itself left out
  bool halting_on_lane = false;      ///< ... which met a halting vehicle
  bool lane_empty = true;            ///< MSLane::getLastAnyVehicle is none (or the vehicle itself)
  bool last_waits = false;           ///< that last vehicle's myHaveToWaitOnNextLink
  double available_m = 0.0;          ///< availableSpace, computed by rewind_link_requests
  bool had_stopped_vehicle = false;  ///< hadStoppedVehicle, computed by rewind_link_requests
};

/// A vehicle on a lane as getSpaceTillLastStanding sees it.
struct LaneOccupant {
  double back_m = 0.0;  ///< back position on the lane
  double speed_mps = 0.0;
  double brake_gap_m = 0.0;        ///< MSCFModel::brakeGap(speed) with its own decel and headway
  double length_with_gap_m = 0.0;  ///< length + minGap
};

/// MSLane::getSpaceTillLastStanding: walking from the lane's rear vehicle forward, the space up
/// to the first halting one (its back plus its braking distance, less the vehicles passed on the
/// way), or the lane length less all vehicles when none halts. `rear_first` leaves out the asking
/// vehicle; `halting` is set when a halting vehicle was met.
inline double space_till_last_standing_m(double lane_length_m, const std::vector<LaneOccupant>& rear_first,
                                         bool& halting) {
  double lengths = 0.0;
  for (const LaneOccupant& o : rear_first) {
    if (o.speed_mps < 0.1) {  // SUMO_const_haltingSpeed
      halting = true;
      return o.back_m + o.brake_gap_m - lengths;
    }
    lengths += o.length_with_gap_m;
  }
  return lane_length_m - lengths;
}

/// MSVehicle::checkRewindLinkLanes: the space available behind each link (the lanes beyond,
/// less what already stands or queues there and `lengths_in_front_m`, the vehicles ahead on the
/// vehicle's own lane), carried back over the links the vehicle may continue through. When some
/// vehicle ahead halts or a link is closed and a link that must be kept clear lacks
/// `length_with_gap_m` of space, that link and the later ones lose their pass speed (it becomes
/// the wait speed) and, where the vehicle can still brake (`brake_gap_m`, at its comfortable
/// deceleration without headway), their request; a vehicle already on a via never gives up the
/// link out of it. Returns the first link affected, -1 for none.
inline int rewind_link_requests(std::vector<LinkAhead>& items, double lengths_in_front_m, double length_with_gap_m,
                                double ego_length_m, double brake_gap_m, bool on_via) {
  constexpr double kPositionEps_m = 0.1;
  double seen = -lengths_in_front_m;
  bool found_stopped = false;
  for (LinkAhead& it : items) {
    if (!it.has_link || found_stopped) {
      if (!found_stopped)
        it.available_m += seen;
      else
        it.available_m = seen;
      continue;
    }
    if (it.has_via) {
      if (it.keep_clear) {
        seen = seen - it.via_brutto_m;
      } else {
        seen = seen + it.space_m;
        found_stopped = found_stopped || it.halting_on_lane;
      }
      it.available_m = seen;
      continue;
    }
    if (it.lane_empty) {
      if (it.lane_length_m > ego_length_m || it.keep_clear) seen += it.lane_length_m;
      it.available_m = seen;
    } else {
      seen += it.space_m;
      if (it.halting_on_lane) {
        found_stopped = true;
        it.had_stopped_vehicle = true;
      }
      it.available_m = seen;
      if (it.last_waits) {
        found_stopped = true;
        it.had_stopped_vehicle = true;
      }
    }
  }
  // Which links let the vehicle continue: their space is that of the next one.
  for (int i = static_cast<int>(items.size()) - 1; i > 0; --i) {
    LinkAhead& item = items[static_cast<std::size_t>(i - 1)];
    const LinkAhead& next = items[static_cast<std::size_t>(i)];
    const bool can_leave_junction = !item.has_via || !next.has_link || next.request;
    // The upcoming link (item 0) is checked when the vehicle moves; later ones by their state.
    const bool opened = item.has_link && can_leave_junction && (item.priority || i == 1 || item.opened);
    const bool allows_continuation = (!item.has_link || opened) && !item.had_stopped_vehicle;
    if (!opened && item.has_link) found_stopped = true;
    if (allows_continuation) item.available_m = next.available_m;
  }
  int removal = -1;
  for (int i = 0; found_stopped && i < static_cast<int>(items.size()) && removal < 0; ++i) {
    const LinkAhead& it = items[static_cast<std::size_t>(i)];
    if (!it.has_link) continue;
    if (it.available_m - length_with_gap_m < 0 && it.keep_clear) removal = i;
  }
  if (removal < 0 || (removal == 0 && on_via)) return -1;
  for (int k = removal; k < static_cast<int>(items.size()); ++k) {
    LinkAhead& it = items[static_cast<std::size_t>(k)];
    if (!it.has_link) break;
    it.v_pass_mps = it.v_wait_mps;
    // Always leave a junction one has asked to enter.
    if (it.dist_m >= brake_gap_m + kPositionEps_m &&
        (!it.exit || k == 0 || !items[static_cast<std::size_t>(k - 1)].request))
      it.request = false;
  }
  return removal;
}

/// The safe speed from the links ahead (the link loop of MSVehicle::processLinkApproaches): the
/// pass speed of each link the vehicle may pass, up to the first it may not (no request, or not
/// opened), whose wait speed ends it; `waits` tells the vehicle stops there
/// (myHaveToWaitOnNextLink).
inline double link_approach_speed_mps(const std::vector<LinkAhead>& items, double v_mps, bool& waits) {
  waits = false;
  for (const LinkAhead& it : items) {
    if (it.has_link && it.request && it.opened) {
      v_mps = it.v_pass_mps;
      continue;
    }
    v_mps = it.v_wait_mps;
    waits = it.has_link;
    break;
  }
  return v_mps;
}

}  // namespace sasim::sim
