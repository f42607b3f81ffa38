// Stage 5 of the step: vehicles that reached the end of their route, and their trip records.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

void Simulation::Impl::arrivals(std::int64_t k) {
  bool any = false;
  for (RtLane& ln : lanes) {
    while (!ln.vehicles.empty()) {
      const int s = ln.vehicles.front();
      RtVeh& v = veh[static_cast<std::size_t>(s)];
      if (v.ri + 1 != static_cast<int>(v.route.links.size()) || !(v.pos_m > ln.length_m - kPositionEps_m)) break;
      ln.vehicles.erase(ln.vehicles.begin());
      std::vector<int> kept = v.route.lanes;
      release_claims(v, v.ri + 1);
      v.route.lanes = std::move(kept);  // the trip record needs them; only the claims go
      for (auto& list : on_det)
        list.erase(std::remove_if(list.begin(), list.end(), [&](const OnDetector& o) { return o.slot == s; }),
                   list.end());
      finish_trip(s, k);
      any = true;
    }
  }
  // Without an arrival the lanes are as move_all left them, partial occupants included.
  if (any) update_partials();
}

/// The trip ends now (arrival, or teleported past its last link): its record, and the slot freed.
void Simulation::Impl::finish_trip(int slot, std::int64_t k) {
  RtVeh& v = veh[static_cast<std::size_t>(slot)];
  trips.push_back(trip_record(v, static_cast<double>(k)));
  v.alive = false;
  v.teleporting = false;
  ++count.arrived;
  free_slots.push_back(slot);
}

std::string Simulation::Impl::vehicle_id(const RtVeh& v) const {
  return v.flow >= 0 ? sc.flows[static_cast<std::size_t>(v.flow)].id + "." + std::to_string(v.index_in_flow)
                     : sc.vehicles[static_cast<std::size_t>(v.index_in_flow)].id;
}

TripRecord Simulation::Impl::trip_record(const RtVeh& v, double arrival_s) const {
  TripRecord t;
  t.id = vehicle_id(v);
  t.key = v.key;
  t.type = sc.vehicle_types[static_cast<std::size_t>(v.type)].id;
  t.equipped = v.equipped;
  t.depart_s = v.inserted ? v.trip.depart_s : -1.0;
  t.depart_delay_s = v.inserted ? v.trip.depart_s - v.depart_sched_s : 0.0;
  t.arrival_s = arrival_s;
  t.travel_time_s = arrival_s >= 0 ? arrival_s - v.trip.depart_s : 0.0;
  double len = 0.0;
  for (std::size_t r = 0; r < v.route.lanes.size(); ++r) {
    if (v.route.lanes[r] >= 0) {
      len += lanes[static_cast<std::size_t>(v.route.lanes[r])].length_m;
    } else if (v.inserted && static_cast<int>(r) <= v.ri) {
      // Teleported over (or teleporting on) it: routeLength is the route's length all the same.
      len += lanes[static_cast<std::size_t>(links[static_cast<std::size_t>(v.route.links[r])].lanes.front())].length_m;
    }
    if (has_vias) len += via_after(v, static_cast<int>(r));  // tripinfo's routeLength counts internal lanes
  }
  t.route_length_m = len;
  t.waiting_time_s = v.trip.waiting_s;
  t.waiting_count = v.trip.waiting_count;
  t.time_loss_s = v.trip.time_loss_s;
  t.fuel_mg = v.trip.fuel_mg[static_cast<std::size_t>(opt.fuel_cutoff)];
  t.fuel_by_rule_mg = v.trip.fuel_mg;
  t.fuel_at_link_entry_mg = v.trip.fuel_at_link_entry;
  t.speed_factor = v.speed_factor;
  t.max_accel_mps2 = v.kp.max_accel_mps2;
  t.crossings = v.trip.crossings;
  return t;
}

}  // namespace sasim::sim
