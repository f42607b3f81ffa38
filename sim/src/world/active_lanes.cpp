// SUMO's list of active lanes, which fixes the order of the per-lane random draws in --rng sumo mode.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

/// Lanes that gained vehicles last step join the active list, in netconvert order.
void Simulation::Impl::join_active_lanes() {
  if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
  if (joining_lanes.empty()) return;
  std::sort(joining_lanes.begin(), joining_lanes.end(), [&](int a, int b) {
    return lanes[static_cast<std::size_t>(a)].sumo_index < lanes[static_cast<std::size_t>(b)].sumo_index;
  });
  for (int l : joining_lanes) {
    lane_active[static_cast<std::size_t>(l)] = 1;
    active_lanes.push_back(l);
  }
  joining_lanes.clear();
}

void Simulation::Impl::mark_joining(int l) {
  if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
  char& a = lane_active[static_cast<std::size_t>(l)];
  if (a != 0) return;
  a = 2;
  joining_lanes.push_back(l);
}

/// After the moves and arrivals: a lane none of whose own vehicles is left drops out (and
/// rejoins at the end if others entered it); empty lanes that received vehicles join.
void Simulation::Impl::leave_active_lanes() {
  std::size_t kept = 0;
  for (int l : active_lanes) {
    bool own = false;
    for (int s : lanes[static_cast<std::size_t>(l)].vehicles)
      own = own || veh[static_cast<std::size_t>(s)].scratch.start_lane == l;
    if (own) {
      active_lanes[kept++] = l;
      continue;
    }
    lane_active[static_cast<std::size_t>(l)] = 0;
    if (!lanes[static_cast<std::size_t>(l)].vehicles.empty()) mark_joining(l);
  }
  active_lanes.resize(kept);
  for (const MoveEntry& en : scratch_entries) mark_joining(en.lane);
}

}  // namespace sasim::sim
