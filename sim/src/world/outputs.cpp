// Stage 7 of the step: per-step outputs.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

void Simulation::Impl::record_trajectories(std::int64_t k) {
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    for (int s : lanes[l].vehicles) {
      const RtVeh& v = veh[static_cast<std::size_t>(s)];
      const bool moved = v.trip.depart_s < static_cast<double>(k);
      const double a = moved ? (v.speed_mps - v.prev_speed_mps) / kDt : 0.0;
      const double fuel = fuel_rate_mgps(v.speed_mps, a, 0.0, sc.vehicle_types[static_cast<std::size_t>(v.type)].body);
      traj.push_back({k, v.key, static_cast<int>(l), v.pos_m, v.speed_mps, a, fuel});
    }
  }
}

}  // namespace sasim::sim
