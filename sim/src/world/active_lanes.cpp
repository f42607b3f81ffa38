// SUMO's list of active lanes (MSEdgeControl::myActiveLanes), which fixes the order of the
// per-lane random draws in --rng sumo mode and the order in which edges change lanes. Lanes of
// multi-lane links join at the front of the list, the others at its back; a lane leaves it when
// none of its own vehicles is left after the moves.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

namespace {
void activate(std::vector<int>& active, std::vector<char>& state, int lane, bool multi_lane) {
  state[static_cast<std::size_t>(lane)] = 1;
  if (multi_lane)
    active.insert(active.begin(), lane);
  else
    active.push_back(lane);
}
}  // namespace

/// The start of a step (MSEdgeControl::patchActiveLanes, then planMovements): lanes that received
/// inserted vehicles join in netconvert order; lanes left empty by lane changes drop out.
void Simulation::Impl::join_active_lanes() {
  if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
  if (!joining_lanes.empty()) {
    std::sort(joining_lanes.begin(), joining_lanes.end(), [&](int a, int b) {
      return lanes[static_cast<std::size_t>(a)].sumo_index < lanes[static_cast<std::size_t>(b)].sumo_index;
    });
    for (int l : joining_lanes) {
      if (lane_active[static_cast<std::size_t>(l)] == 1) continue;
      lane_active[static_cast<std::size_t>(l)] = 0;
      if (lanes[static_cast<std::size_t>(l)].vehicles.empty()) continue;
      activate(active_lanes, lane_active, l, has_lane_changer(l));
    }
    joining_lanes.clear();
  }
  std::erase_if(active_lanes, [&](int l) {
    if (!lanes[static_cast<std::size_t>(l)].vehicles.empty()) return false;
    lane_active[static_cast<std::size_t>(l)] = 0;
    return true;
  });
}

/// A lane that received an inserted vehicle joins at the start of the next step.
void Simulation::Impl::mark_joining(int l) {
  if (lane_active.empty()) lane_active.assign(lanes.size(), 0);
  char& a = lane_active[static_cast<std::size_t>(l)];
  if (a != 0) return;
  a = 2;
  joining_lanes.push_back(l);
}

/// After the moves and arrivals (the end of MSEdgeControl::executeMovements): a lane none of whose
/// own vehicles is left drops out; then the lanes vehicles moved onto join, in netconvert order,
/// if they are not in the list.
void Simulation::Impl::leave_active_lanes() {
  std::erase_if(active_lanes, [&](int l) {
    for (int s : lanes[static_cast<std::size_t>(l)].vehicles)
      if (veh[static_cast<std::size_t>(s)].scratch.start_lane == l) return false;
    lane_active[static_cast<std::size_t>(l)] = 0;
    return true;
  });
  std::vector<int>& entered = scratch_entered_lanes;
  entered.clear();
  for (const MoveEntry& en : scratch_entries) entered.push_back(en.lane);
  std::sort(entered.begin(), entered.end(), [&](int a, int b) {
    return lanes[static_cast<std::size_t>(a)].sumo_index < lanes[static_cast<std::size_t>(b)].sumo_index;
  });
  entered.erase(std::unique(entered.begin(), entered.end()), entered.end());
  for (int l : entered) {
    if (lane_active[static_cast<std::size_t>(l)] == 1) continue;
    if (lanes[static_cast<std::size_t>(l)].vehicles.empty()) continue;
    activate(active_lanes, lane_active, l, has_lane_changer(l));
  }
}

}  // namespace sasim::sim
