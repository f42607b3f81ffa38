// Induction loops: entries during the move and leaves after it.
#include <algorithm>
#include <cmath>

#include "sim/lane_change.h"
#include "world/state.h"

namespace sasim::sim {

void Simulation::Impl::entries_between(int slot, int lane, double old_pos, double new_pos, int ri, std::int64_t k) {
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

void Simulation::Impl::leave_loops_silently(int slot, int lane) {
  const RtVeh& v = veh[static_cast<std::size_t>(slot)];
  const auto forget = [&](int d, bool this_route_index) {
    auto& list = on_det[static_cast<std::size_t>(d)];
    for (auto it = list.begin(); it != list.end();) {
      if (it->slot == slot && (!this_route_index || it->route_index == v.ri)) {
        it = list.erase(it);
        --loop_state[static_cast<std::size_t>(d)].vehicles_on;
      } else {
        ++it;
      }
    }
  };
  if (lane >= 0) {
    // A lane change: the loops of the lane it leaves, at its route index there.
    for (int d : lanes[static_cast<std::size_t>(lane)].detectors) forget(d, true);
  } else {
    for (std::size_t d = 0; d < on_det.size(); ++d) forget(static_cast<int>(d), false);
  }
}

void Simulation::Impl::enter_loops_in_place(int slot, int lane, std::int64_t k) {
  const RtVeh& v = veh[static_cast<std::size_t>(slot)];
  for (int d : lanes[static_cast<std::size_t>(lane)].detectors) {
    const double dp = det_info[static_cast<std::size_t>(d)].pos_m;
    if (loop_on_lane_change(v.pos_m, v.length_m, dp) != LoopOnLaneChange::on_loop) continue;
    // The change ends the step's move, at the time the move's events end.
    const double t = static_cast<double>(k) + kDt;
    events_step.push_back({d, v.key, t, v.speed_mps, true});
    LoopState& ls = loop_state[static_cast<std::size_t>(d)];
    ++ls.vehicles_on;
    ls.last_enter_s = t;
    on_det[static_cast<std::size_t>(d)].push_back({slot, v.ri});
  }
}

void Simulation::Impl::detect_leaves(std::int64_t k) {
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

}  // namespace sasim::sim
