// Construction of the runtime network and the lookups every stage shares.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

/// The runtime lanes and connections, from the network description (which is kept for hosts).
void Simulation::Impl::build_network() {
  for (const LinkInfo& l : net.links) links.push_back({l.lanes, l.turn, l.sink, l.lanes.size() > 1});
  for (const LaneInfo& l : net.lanes) {
    RtLane lane;
    lane.link = l.link;
    lane.index = l.index;
    lane.length_m = l.length_m;
    lane.speed_mps = l.speed_mps;
    lane.out = l.out;
    lane.sumo_rng = l.sumo_index % kSumoLaneRngs;
    lane.sumo_index = l.sumo_index;
    lanes.push_back(std::move(lane));
  }
  for (const ConnectionInfo& c : net.connections)
    conns.push_back({c.from_lane, c.to_lane, c.signal, c.signal_index, c.merge_peers, c.yields_to});
}

void Simulation::Impl::build_detectors_and_signals() {
  for (std::size_t d = 0; d < det_info.size(); ++d)
    lanes[static_cast<std::size_t>(det_info[d].lane)].detectors.push_back(static_cast<int>(d));
  for (RtLane& ln : lanes)
    std::stable_sort(ln.detectors.begin(), ln.detectors.end(), [&](int a, int b) {
      return det_info[static_cast<std::size_t>(a)].pos_m < det_info[static_cast<std::size_t>(b)].pos_m;
    });
  loop_state.assign(det_info.size(), LoopState{});
  on_det.assign(det_info.size(), {});
  for (std::size_t s = 0; s < sc.signals.size(); ++s)
    signals.push_back(make_controller(sc.signals[s], net.wiring[s], kDt));
}

double Simulation::Impl::lane_max(const RtVeh& v, int lane) const {
  return std::min(lanes[static_cast<std::size_t>(lane)].speed_mps * v.speed_factor, v.kp.max_speed_mps);
}

/// Back of vehicle `w` measured on lane `lane` (which is w's lane or one it still covers).
double Simulation::Impl::back_on_lane(const RtVeh& w, int lane) const {
  double back = w.pos_m - w.length_m;
  for (int r = w.ri; r > 0 && w.route.lanes[static_cast<std::size_t>(r)] != lane; --r)
    back += lanes[static_cast<std::size_t>(w.route.lanes[static_cast<std::size_t>(r - 1)])].length_m;
  return back;
}

char Simulation::Impl::link_state(int conn) const {
  const RtConn& c = conns[static_cast<std::size_t>(conn)];
  if (c.signal < 0) return 'G';
  return signals[static_cast<std::size_t>(c.signal)]->link_state(c.sig_index);
}

int Simulation::Impl::conn_between(int from_lane, int to_lane) const {
  for (int c : lanes[static_cast<std::size_t>(from_lane)].out)
    if (conns[static_cast<std::size_t>(c)].to_lane == to_lane) return c;
  return -1;
}

}  // namespace sasim::sim
