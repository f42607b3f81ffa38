// Vehicles stuck too long: taken off their lane after the moves, put back on a later link of their
// route before the insertions (sim/teleport.h; SUMO's MSVehicleTransfer).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/lane_change.h"
#include "world/state.h"

namespace sasim::sim {

void Simulation::Impl::teleport_stuck(std::int64_t k) {
  if (opt.time_to_teleport_s <= 0.0) return;
  bool any = false;
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    RtLane& ln = lanes[l];
    if (ln.vehicles.empty()) continue;
    // Only the lane's front vehicle: the ones behind it wait for it, not for themselves.
    const int s = ln.vehicles.front();
    RtVeh& v = veh[static_cast<std::size_t>(s)];
    if (!stuck_too_long(v.trip.halted_s, opt.time_to_teleport_s)) continue;
    const bool last = v.ri + 1 >= static_cast<int>(v.route.links.size());
    bool leads_on = true, priority = true;
    if (!ln.internal && !last) {
      const int conn = conn_onto_link(static_cast<int>(l), v.route.links[static_cast<std::size_t>(v.ri + 1)]);
      leads_on = conn >= 0;
      if (leads_on) priority = has_priority(conn);
    }
    switch (teleport_reason(leads_on, priority)) {
      case TeleportReason::jam: ++count.teleports_jam; break;
      case TeleportReason::yield: ++count.teleports_yield; break;
      case TeleportReason::wrong_lane: ++count.teleports_wrong_lane; break;
    }
    ln.vehicles.erase(ln.vehicles.begin());
    leave_loops_silently(s);
    release_claims(v, v.ri + 1);
    v.waits_at_link = false;
    // Its waiting starts afresh: put back at a standstill at the front of a lane it would otherwise
    // be taken off again at once. (No reference case shows whether SUMO 1.15 resets it too.)
    v.trip.halted_s = 0.0;
    any = true;
    if (last) {  // teleported beyond its last link: it has arrived
      finish_trip(s, k);
      continue;
    }
    // It leaves for the next link of its route at once (MSVehicleTransfer::add).
    ++v.ri;
    v.lane = -1;
    v.teleporting = true;
    v.teleport_proceed_s = -1.0;
    transfer.insert(std::upper_bound(transfer.begin(), transfer.end(), s,
                                     [&](int a, int b) {
                                       return veh[static_cast<std::size_t>(a)].serial <
                                              veh[static_cast<std::size_t>(b)].serial;
                                     }),
                    s);
  }
  if (any) update_partials();
}

void Simulation::Impl::reinsert_teleported(std::int64_t k) {
  const double now = static_cast<double>(k);
  bool any = false;
  // In the order the vehicles were created (MSVehicleTransfer sorts by numerical id).
  for (std::size_t i = 0; i < transfer.size();) {
    const int s = transfer[i];
    RtVeh& v = veh[static_cast<std::size_t>(s)];
    const int link_idx = v.route.links[static_cast<std::size_t>(v.ri)];
    const RtLink& link = links[static_cast<std::size_t>(link_idx)];
    if (reinsert(s, k)) {
      transfer.erase(transfer.begin() + static_cast<std::ptrdiff_t>(i));
      any = true;
      continue;
    }
    // No room: it goes on out of sight, one link per that link's current travel time.
    const auto proceed_from_here = [&] {
      std::vector<LaneSpeeds> speeds;
      for (int l : link.lanes) {
        LaneSpeeds ls;
        ls.limit_mps = lanes[static_cast<std::size_t>(l)].speed_mps;
        for (int w : lanes[static_cast<std::size_t>(l)].vehicles) {
          ++ls.vehicles;
          ls.speed_sum_mps += veh[static_cast<std::size_t>(w)].speed_mps;
        }
        speeds.push_back(ls);
      }
      return teleport_proceed_s(now, lanes[static_cast<std::size_t>(link.lanes.front())].length_m,
                                edge_mean_speed_mps(speeds));
    };
    if (v.teleport_proceed_s < 0.0) {
      v.teleport_proceed_s = proceed_from_here();
    } else if (v.teleport_proceed_s < now) {
      if (v.ri + 1 >= static_cast<int>(v.route.links.size())) {  // beyond its last link: arrived
        transfer.erase(transfer.begin() + static_cast<std::ptrdiff_t>(i));
        finish_trip(s, k);
        continue;
      }
      // Timed by the link it was on, as SUMO does.
      v.teleport_proceed_s = proceed_from_here();
      ++v.ri;
    }
    ++i;
  }
  if (any) update_partials();
}

/// MSVehicleTransfer::checkInsertions' attempt for one vehicle: the lane of its link towards the
/// next one with the most room behind its last vehicle (MSEdge::getFreeLane from position 0), and
/// on it MSLane::freeInsertion: fully on the lane at its start, or else in the first gap between
/// two of its vehicles (from the rear) that fits it, at the speed limit, lowered as the vehicles
/// ahead require.
bool Simulation::Impl::reinsert(int slot, std::int64_t k) {
  RtVeh& v = veh[static_cast<std::size_t>(slot)];
  const int ri = v.ri;
  const bool last = ri + 1 >= static_cast<int>(v.route.links.size());
  const RtLink& link = links[static_cast<std::size_t>(v.route.links[static_cast<std::size_t>(ri)])];
  int lane = -1;
  double largest_gap = 0.0;
  for (int l : link.lanes) {
    const RtLane& ln = lanes[static_cast<std::size_t>(l)];
    if (!last && conn_onto_link(l, v.route.links[static_cast<std::size_t>(ri + 1)]) < 0) continue;
    const double gap = ln.vehicles.empty() ? ln.length_m : veh[static_cast<std::size_t>(ln.vehicles.back())].pos_m;
    if (gap > largest_gap) {
      largest_gap = gap;
      lane = l;
    }
  }
  if (lane < 0) return false;
  RtLane& ln = lanes[static_cast<std::size_t>(lane)];
  const double max_speed = std::min(ln.speed_mps, v.kp.max_speed_mps);
  const double min_pos = std::min(ln.length_m, v.length_m);
  // The vehicle takes this lane at this route index (it is there, so no claim on it).
  v.route.lanes[static_cast<std::size_t>(ri)] = lane;
  double pos = min_pos, speed = max_speed;
  if (ln.vehicles.empty()) {
    // Far enough ahead of the vehicles coming onto the lane: the largest secure gap they miss
    // behind the new back (MSLane::getMissingRearGap); no room for it on the lane, no insertion.
    double missing = 0.0;
    for_each_upstream_follower(lane, [&](const RtVeh& f, double to_lane_m) {
      const double gap = to_lane_m + (min_pos - v.length_m) - f.min_gap_m;
      missing = std::max(missing, secure_gap_m(f.kp, f.speed_mps, max_speed, v.kp.decel_mps2, kDt) - gap);
    });
    if (min_pos + missing > ln.length_m) {
      v.route.lanes[static_cast<std::size_t>(ri)] = -1;
      return false;
    }
    pos = min_pos + missing;
  }
  bool ok = insertion_free(v, lane, ri, pos, speed, true, -1);
  // The gaps between the lane's vehicles, rear first: behind each leader the secure gap at the
  // leader's speed, before each follower its secure gap at the teleporting vehicle's speed.
  for (std::size_t f = ln.vehicles.size(); !ok && f-- > 0;) {
    const RtVeh& follower = veh[static_cast<std::size_t>(ln.vehicles[f])];
    const RtVeh* leader = f > 0 ? &veh[static_cast<std::size_t>(ln.vehicles[f - 1])]
                                : (ln.partial >= 0 ? &veh[static_cast<std::size_t>(ln.partial)] : nullptr);
    double gap_speed = max_speed;
    double front_max = ln.length_m;
    if (leader) {
      gap_speed = std::min(leader->speed_mps, max_speed);
      front_max = back_on_lane(*leader, lane) -
                  (secure_gap_m(v.kp, gap_speed, leader->speed_mps, leader->kp.decel_mps2, kDt) + v.min_gap_m);
    }
    const double back_min = follower.pos_m + follower.min_gap_m +
                            secure_gap_m(follower.kp, follower.speed_mps, v.speed_mps, v.kp.decel_mps2, kDt) +
                            v.length_m;
    if (!(front_max > min_pos && back_min + kPositionEps_m < front_max)) continue;
    pos = back_min + kPositionEps_m;
    speed = gap_speed;
    ok = insertion_free(v, lane, ri, pos, speed, true, f > 0 ? static_cast<int>(f) - 1 : -2);
  }
  if (!ok) {
    v.route.lanes[static_cast<std::size_t>(ri)] = -1;
    release_claims(v, ri + 1);
    return false;
  }
  v.lane = lane;
  v.pos_m = pos;
  v.speed_mps = speed;
  v.prev_speed_mps = speed;
  v.teleporting = false;
  // Into the lane's list at its place, front first.
  const auto at = std::find_if(ln.vehicles.begin(), ln.vehicles.end(),
                               [&](int w) { return veh[static_cast<std::size_t>(w)].pos_m < pos; });
  ln.vehicles.insert(at, slot);
  if (opt.rng == RngMode::sumo) mark_joining(lane);
  enter_loops_in_place(slot, lane, k);
  return true;
}

}  // namespace sasim::sim
