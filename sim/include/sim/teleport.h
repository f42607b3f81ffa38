#pragma once
// Vehicles stuck too long leave the lanes and go on along their route out of sight until there
// is room for them again, as SUMO 1.15 teleports them: MSLane::executeMovements takes a lane's
// front vehicle off once it has been halting longer than --time-to-teleport, and
// MSVehicleTransfer::checkInsertions puts it back on the first link of its route that admits
// it (MSLane::freeInsertion), moving it on one link per that link's current travel time.
// Pure functions, so tests can call them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "sim/krauss.h"
#include "sim/link_gap.h"

namespace sasim::sim {

/// --time-to-teleport's default in SUMO 1.15 (MSGlobals::gTimeToGridlock).
inline constexpr double kTimeToTeleport_s = 300.0;
/// MSVehicleTransfer::TeleportMinSpeed: the slowest a teleporting vehicle is taken to move on.
inline constexpr double kTeleportMinSpeed_mps = 1.0;

/// Why SUMO took a vehicle off (its warning's and statistic-output's names).
enum class TeleportReason : std::uint8_t {
  jam,         ///< blocked by the vehicles ahead
  yield,       ///< waiting at a link without priority (a minor movement or a red light)
  wrong_lane,  ///< its lane has no link onto the route's next link
};

/// Whether a vehicle halting for `halted_s` without a break has waited too long: longer than
/// `time_to_teleport_s`, in SUMO's whole milliseconds (0 or less: never).
inline bool stuck_too_long(double halted_s, double time_to_teleport_s) {
  return time_to_teleport_s > 0.0 && to_ms(halted_s) > to_ms(time_to_teleport_s);
}

/// The reason SUMO names for a stuck vehicle: `leads_on` whether its lane has a link onto the next
/// link of its route (internal lanes and the last link always do), `link_has_priority` whether
/// that link has right of way now (MSLink::havePriority: an upper-case state).
inline TeleportReason teleport_reason(bool leads_on, bool link_has_priority) {
  if (!leads_on) return TeleportReason::wrong_lane;
  return link_has_priority ? TeleportReason::jam : TeleportReason::yield;
}

/// One lane of a link, as MSEdge::getMeanSpeed reads it.
struct LaneSpeeds {
  int vehicles = 0;            ///< vehicles with their front on the lane
  double speed_sum_mps = 0.0;  ///< the sum of their speeds
  double limit_mps = 0.0;      ///< the lane's speed limit
};

/// MSEdge::getMeanSpeed: the lanes' mean speeds weighted by their vehicles, an empty lane counting
/// once with its speed limit.
inline double edge_mean_speed_mps(std::span<const LaneSpeeds> lanes) {
  double sum = 0.0, weight = 0.0;
  for (const LaneSpeeds& l : lanes) {
    const double mean = l.vehicles > 0 ? l.speed_sum_mps / l.vehicles : l.limit_mps;
    const double n = std::max(1, l.vehicles);
    sum += n * mean;
    weight += n;
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

/// When a teleporting vehicle that found no room on a link of `length_m` moves on to the next one
/// (MSVehicleTransfer's proceed time): now plus the link's current travel time at no less than
/// kTeleportMinSpeed_mps (MSEdge::getCurrentTravelTime), in whole milliseconds.
inline double teleport_proceed_s(double now_s, double length_m, double mean_speed_mps) {
  return now_s + time_to_steps_s(length_m / std::max(kTeleportMinSpeed_mps, mean_speed_mps));
}

}  // namespace sasim::sim
