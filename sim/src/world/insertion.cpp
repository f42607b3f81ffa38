// Stage 6 of the step: demand (flows and listed vehicles) and insertion at the entries.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

int Simulation::Impl::new_slot() {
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
void Simulation::Impl::create_vehicle(int flow, double depart_sched_s, std::size_t explicit_index) {
  const int s = new_slot();
  RtVeh& v = veh[static_cast<std::size_t>(s)];
  v.alive = true;
  v.serial = count.generated;
  v.flow = flow;
  std::string type;
  v.depart_lane =
      flow >= 0 ? sc.flows[static_cast<std::size_t>(flow)].depart_lane : sc.vehicles[explicit_index].depart_lane;
  if (v.depart_lane.mode == DepartLaneMode::random) random_pending.push_back(s);
  if (flow >= 0) {
    v.index_in_flow = flow_generated[static_cast<std::size_t>(flow)]++;
    v.key = VehicleKey::of_flow(static_cast<std::uint64_t>(flow), static_cast<std::uint64_t>(v.index_in_flow));
    type = sc.flows[static_cast<std::size_t>(flow)].type;
    v.depart_speed_mps = sc.flows[static_cast<std::size_t>(flow)].depart_speed_mps;
    v.depart_speed_max = sc.flows[static_cast<std::size_t>(flow)].depart_speed_max;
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
  v.changes_lanes = lane_changing && ty.changes_lanes;
  if (flow >= 0) {
    draw_route(v, sc.flows[static_cast<std::size_t>(flow)]);
  } else {
    for (const std::string& l :
         sc.routes[static_cast<std::size_t>(route_idx.at(sc.vehicles[explicit_index].route))].links)
      v.route.links.push_back(link_index.at(l));
    v.route.lanes.assign(v.route.links.size(), -1);
  }
  compute_usable(v);
  ++count.generated;
  const int entry = v.route.links.front();
  if (pending_by_link.empty()) pending_by_link.resize(links.size());
  if (std::find(entry_order.begin(), entry_order.end(), entry) == entry_order.end()) entry_order.push_back(entry);
  pending_by_link[static_cast<std::size_t>(entry)].push_back(s);
  ++pending_count;
}

void Simulation::Impl::generate(std::int64_t k) {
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

void Simulation::Impl::insertion(std::int64_t k) {
  generate(k);
  draw_depart_lanes(k);
  for (int entry : entry_order) {
    std::deque<int>& queue = pending_by_link[static_cast<std::size_t>(entry)];
    std::uint64_t refused = 0;  // lanes (by index) refused this step: SUMO's myFailedInsertionMemory
    for (std::size_t qi = 0; qi < queue.size();) {
      const int slot = queue[qi];
      RtVeh& v = veh[static_cast<std::size_t>(slot)];
      const int lane = lane_at(v, 0);
      if (lane < 0) {  // departLane gives no lane now (SUMO: getDepartLane returned nullptr)
        ++qi;
        continue;
      }
      RtLane& ln = lanes[static_cast<std::size_t>(lane)];
      const double depart_pos = v.depart_pos_m >= 0 ? v.depart_pos_m : v.length_m + kPositionEps_m;
      double depart_speed = v.depart_speed_max ? lane_max(v, lane) : v.depart_speed_mps;
      if ((refused >> ln.index & 1) || !insertion_free(v, lane, 0, depart_pos, depart_speed, v.depart_speed_max)) {
        // Its lanes are chosen anew next step. With sasim's own lane choice a blocked vehicle also
        // blocks those behind it; with a departLane mode only its lane refuses the others (SUMO).
        release_claims(v, 0);
        if (v.depart_lane.mode == DepartLaneMode::own) break;
        refused |= std::uint64_t{1} << ln.index;
        ++qi;
        continue;
      }
      v.lane = lane;
      v.ri = 0;
      --lanes[static_cast<std::size_t>(lane)].claims;  // it is on the lane now, no longer a claim
      v.pos_m = depart_pos;
      v.speed_mps = depart_speed;
      v.prev_speed_mps = depart_speed;
      v.inserted = true;
      v.trip.depart_s = static_cast<double>(k);
      ln.vehicles.push_back(slot);
      if (opt.rng == RngMode::sumo) mark_joining(lane);
      ++count.inserted;
      --pending_count;
      queue.erase(queue.begin() + static_cast<std::ptrdiff_t>(qi));
    }
  }
  std::erase_if(random_pending, [&](int s) { return veh[static_cast<std::size_t>(s)].inserted; });
  // Then the teleporting vehicles (MSNet::simulationStep calls MSVehicleTransfer::checkInsertions
  // after MSInsertionControl::emitVehicles).
  if (!transfer.empty()) reinsert_teleported(k);
}

/// SUMO's insertion test for departSpeed 0 (sumo-internals §2 and the rear check found
/// against 1.15): the leader's back must be at least minGap ahead of the new front, and an
/// upstream vehicle heading onto the lane must keep its braking distance to the new back.
bool Simulation::Impl::insertion_free(RtVeh& v, int lane, int ri, double depart_pos, double& depart_speed,
                                      bool patch_speed, int ahead) {
  const RtLane& ln = lanes[static_cast<std::size_t>(lane)];
  // The leader: the lane's rear vehicle (ahead -1), the one at index `ahead`, or only the vehicle
  // still covering the lane's end (-2).
  int leader = ahead >= 0 ? ln.vehicles[static_cast<std::size_t>(ahead)]
                          : (ahead == -1 && !ln.vehicles.empty() ? ln.vehicles.back() : ln.partial);
  double lead_gap = 0.0;
  if (leader >= 0) {
    lead_gap = back_on_lane(veh[static_cast<std::size_t>(leader)], lane) - depart_pos - v.min_gap_m;
  } else if (ri + 1 < static_cast<int>(v.route.links.size())) {
    // A lane that does not lead on (next < 0) has no leader beyond its end: the vehicle stops there.
    if (int next = lane_at(v, ri + 1); next >= 0) {
      double ahead_m = ln.length_m - depart_pos;
      if (has_vias) {
        // The via comes first; past an empty one the lane after it.
        const int via = conns[static_cast<std::size_t>(conn_between(lane, next))].via;
        if (via >= 0) {
          const RtLane& vl = lanes[static_cast<std::size_t>(via)];
          if (!vl.vehicles.empty() || vl.partial >= 0)
            next = via;
          else
            ahead_m += vl.length_m;
        }
      }
      const RtLane& nl = lanes[static_cast<std::size_t>(next)];
      leader = nl.vehicles.empty() ? nl.partial : nl.vehicles.back();
      if (leader >= 0) lead_gap = ahead_m + back_on_lane(veh[static_cast<std::size_t>(leader)], next) - v.min_gap_m;
    }
  }
  if (leader >= 0 && lead_gap < 0) return false;
  if (leader >= 0 && depart_speed > 0) {
    // A moving insertion must be safe behind the leader; "max" lowers the speed instead.
    const RtVeh& w = veh[static_cast<std::size_t>(leader)];
    const double safe =
        max_safe_follow_speed_mps(v.kp, lead_gap, depart_speed, w.speed_mps, w.kp.apparent_decel_mps2, kDt);
    if (safe < depart_speed) {
      if (!patch_speed) return false;
      depart_speed = safe;
    }
  }
  const double new_back = depart_pos - v.length_m;
  bool rear_free = true;
  for_each_upstream_follower(lane, [&](const RtVeh& f, double to_lane_m) {
    const double gap_back = to_lane_m + new_back - f.min_gap_m;
    if (gap_back < brake_gap_m(f.speed_mps, f.kp.decel_mps2, f.kp.tau_s, kDt)) rear_free = false;
  });
  return rear_free;
}

}  // namespace sasim::sim
