// Stages 3 and 4 of the step: speed bounds, dawdling and commands; the move, its crossings and its accounting.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

double Simulation::Impl::dawdle_draw(const RtVeh& v) {
  if (opt.rng == RngMode::sumo)
    return sumo_uniform(lane_rngs[static_cast<std::size_t>(lanes[static_cast<std::size_t>(v.lane)].sumo_rng)]);
  return keyed_uniform_from_prefix(v.dawdle_stream, static_cast<std::uint64_t>(step));
}

/// Bounds, dawdling (one draw per vehicle, also when commanded) and commands of one lane's
/// vehicles, front to back.
void Simulation::Impl::finalize_lane(int l) {
  for (int s : lanes[static_cast<std::size_t>(l)].vehicles) {
    RtVeh& v = veh[static_cast<std::size_t>(s)];
    v.scratch.start_lane = v.lane;
    const double r = dawdle_draw(v);
    const double lm = lane_max(v, v.lane);
    const SpeedBounds b = speed_bounds(v.kp, v.speed_mps, v.scratch.v_plan, lm, kDt);
    double vn = std::max(b.min_mps, dawdle_mps(v.kp, b.max_mps, r, kDt));
    if (v.changes_lanes) {
      // MSCFModel::finalizeSpeed: the lane-change model patches the dawdled speed with last step's
      // advices (cooperation for blocked changes); a single-lane link clears its memory.
      const bool changer = has_lane_changer(v.lane);
      if (changer || !at_rest(v.lc))
        vn = patch_speed(sc.vehicle_types[static_cast<std::size_t>(v.type)].lane_change, v.lc, lc_view(s), b.min_mps,
                         vn, b.max_mps, changer, 0, kDt);
    }
    // The least speed to carry a vehicle over a yellow it cannot stop for never exceeds the safe
    // speed: a leader that has just crossed the line still binds, and the vehicle follows it
    // without dawdling (end of MSVehicle::processLinkApproaches: vSafe + NUMERICAL_EPS <
    // vSafeMin and no comfortable stop -> vSafeMin = vSafe; executeMove then takes
    // max(vNext, vSafeMin) only when vNext > 0).
    const double pass_min =
        v.scratch.v_plan + kNumericalEps < v.scratch.pass_min_mps ? v.scratch.v_plan : v.scratch.pass_min_mps;
    if (vn > 0) vn = std::max(vn, pass_min);
    if (!std::isnan(v.scratch.command)) {
      vn = std::max(b.min_mps,
                    std::min({v.scratch.command, v.scratch.v_plan, max_next_speed_mps(v.kp, v.speed_mps, kDt)}));
      v.scratch.command = std::numeric_limits<double>::quiet_NaN();
    }
    // SUMO snaps speeds below NUMERICAL_EPS_SPEED to a standstill (MSVehicle::executeMove).
    v.scratch.v_next = vn < kNumericalEpsSpeed ? 0.0 : vn;
  }
}

void Simulation::Impl::move_all(std::int64_t k) {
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
      v.speed_mps = v.scratch.v_next;
      v.pos_m += v.speed_mps * kDt;
      double accounted_speed = v.speed_mps;
      if (v.scratch.closed_at_lane_end && v.pos_m > lanes[l].length_m) {
        // Even emergency braking cannot stop before a red line: SUMO halts the vehicle at the
        // lane end (and books the step with the speed it had planned).
        v.pos_m = lanes[l].length_m;
        v.speed_mps = 0.0;
      }
      entries_between(s, v.lane, old_local, v.pos_m, v.ri, k);
      while (v.pos_m > lanes[static_cast<std::size_t>(v.lane)].length_m &&
             v.ri + 1 < static_cast<int>(v.route.links.size())) {
        const int from_lane = v.lane;
        const RtLane& from = lanes[static_cast<std::size_t>(from_lane)];
        const double from_len = from.length_m;
        int next = from.internal ? from.via_to : lane_at(v, v.ri + 1);
        if (next < 0) {
          // The lane does not lead on (planning stopped the vehicle at its end).
          v.pos_m = from_len;
          v.speed_mps = 0.0;
          break;
        }
        if (!from.internal) {
          const int conn = conn_between(from_lane, next);
          record_crossing(v, conn, k, from_len - old_local);
          // Onto the via first; the route index moves on when the vehicle leaves it.
          if (conns[static_cast<std::size_t>(conn)].via >= 0) {
            next = conns[static_cast<std::size_t>(conn)].via;
            v.junction_entry_step = step;
          }
        }
        v.pos_m -= from_len;
        old_local -= from_len;
        v.lane = next;
        if (!lanes[static_cast<std::size_t>(next)].internal) {
          ++v.ri;
          --lanes[static_cast<std::size_t>(next)].claims;
          // A new link, new bestLanes: the lanes beyond it are chosen again from its continuation.
          if (v.changes_lanes) release_claims(v, v.ri + 1);
        }
        entries_between(s, next, old_local, v.pos_m, v.ri, k);
      }
      if (v.lane != static_cast<int>(l)) {
        ++leaving;
        entries.push_back({s, v.lane, v.pos_m});
      }
      account(v, old_speed, accounted_speed, k);
      if (v.changes_lanes && !at_rest(v.lc))
        prepare_step(v.lc);  // MSVehicle::executeMove ends with the model's prepareStep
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
double Simulation::Impl::local_pos(const RtVeh& v, int ri, int ref_ri, double ref_pos) const {
  double p = ref_pos;
  if (ref_ri == v.ri && lanes[static_cast<std::size_t>(v.lane)].internal)
    p += lanes[static_cast<std::size_t>(v.route.lanes[static_cast<std::size_t>(ref_ri)])].length_m;
  for (int r = ref_ri; r < ri; ++r) {
    p -= lanes[static_cast<std::size_t>(v.route.lanes[static_cast<std::size_t>(r)])].length_m;
    if (has_vias) p -= via_after(v, r);
  }
  for (int r = ri; r < ref_ri; ++r) {
    p += lanes[static_cast<std::size_t>(v.route.lanes[static_cast<std::size_t>(r)])].length_m;
    if (has_vias) p += via_after(v, r);
  }
  return p;
}

void Simulation::Impl::record_crossing(RtVeh& v, int conn, std::int64_t k, double seen_old) {
  const RtConn& c = conns[static_cast<std::size_t>(conn)];
  if (c.signal < 0) return;
  const SignalController& sig = *signals[static_cast<std::size_t>(c.signal)];
  SignalCrossing x;
  x.signal = c.signal;
  x.time_s = static_cast<double>(k) + std::min(kDt, std::max(0.0, seen_old / v.speed_mps));
  x.cycle = sig.cycle_index();
  x.phase = sig.phase();
  x.state = sig.link_state(c.sig_index);
  x.arrival_s = v.trip.first_stop_s >= 0 ? std::min(v.trip.first_stop_s, x.time_s) : x.time_s;
  x.route_index = v.ri + 1;
  v.trip.first_stop_s = -1.0;
  v.trip.crossing_fuel_due = true;
  v.trip.crossings.push_back(x);
}

void Simulation::Impl::account(RtVeh& v, double old_speed, double booked_speed, std::int64_t k) {
  ++count.vehicle_steps;
  if (v.speed_mps < kHaltingSpeed_mps) {
    v.trip.waiting_s += kDt;
    if (!v.trip.waiting_now) ++v.trip.waiting_count;
    if (v.trip.first_stop_s < 0) v.trip.first_stop_s = static_cast<double>(k) + kDt;
    v.trip.waiting_now = true;
  } else {
    v.trip.waiting_now = false;
  }
  // MSVehicle::updateWaitingTime counts a speed of exactly the halting speed as halting.
  v.trip.halted_s = v.speed_mps <= kHaltingSpeed_mps ? v.trip.halted_s + kDt : 0.0;
  const double s = booked_speed;
  const double vmax = lane_max(v, v.lane);
  if (vmax > 0) v.trip.time_loss_s += kDt * (1 - s / vmax);
  // Each type's fuel model, its body constants worked out once (the same bits as fuel_rate_mgps).
  if (fuel_models.empty())
    for (const VehicleTypeSpec& ty : sc.vehicle_types) fuel_models.emplace_back(0.0, ty.body);
  // The emission device sees the speed after the lane-end clamp, tripinfo's time loss the one
  // before it (both as in SUMO 1.15).
  if (v.trip.fuel_at_link_entry.empty()) v.trip.fuel_at_link_entry.push_back({});
  const std::array<double, kFuelCutoffs> rate =
      fuel_models[static_cast<std::size_t>(v.type)].fuel_rates_mgps(v.speed_mps, (v.speed_mps - old_speed) / kDt);
  for (std::size_t r = 0; r < kFuelCutoffs; ++r) v.trip.fuel_mg[r] += rate[r] * kDt;
  // Marks for fuel over parts of the route: the step's fuel counts up to where it ended.
  while (v.trip.fuel_at_link_entry.size() <= static_cast<std::size_t>(v.ri))
    v.trip.fuel_at_link_entry.push_back(v.trip.fuel_mg);
  if (v.trip.crossing_fuel_due) {
    v.trip.crossings.back().fuel_mg = v.trip.fuel_mg;
    v.trip.crossing_fuel_due = false;
  }
}

void Simulation::Impl::update_partials() {
  for (RtLane& ln : lanes) ln.partial = -1;
  for (const RtLane& ln : lanes) {
    if (ln.vehicles.empty()) continue;
    const int s = ln.vehicles.back();
    const RtVeh& v = veh[static_cast<std::size_t>(s)];
    double back = v.pos_m - v.length_m;
    int r = v.ri;
    for (int l = v.lane; back < 0;) {
      l = path_prev(v, l, r);
      if (l < 0) break;
      lanes[static_cast<std::size_t>(l)].partial = s;
      back += lanes[static_cast<std::size_t>(l)].length_m;
    }
  }
}

}  // namespace sasim::sim
