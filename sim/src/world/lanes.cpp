// Construction of the runtime network and the lookups every stage shares.
#include <algorithm>
#include <cctype>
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
    if (l.internal) {
      lane.internal = true;
      lane.via_conn = l.via_of;
      lane.via_to = net.connections[static_cast<std::size_t>(l.via_of)].to_lane;
      has_vias = true;
    }
    lanes.push_back(std::move(lane));
  }
  for (const ConnectionInfo& c : net.connections)
    conns.push_back(
        {c.from_lane, c.to_lane, c.signal, c.signal_index, c.merge_peers, c.yields_to, c.via_lane, c.keep_clear,
         c.waits_inside, {}});
  for (std::size_t i = 0; i < conns.size(); ++i) {
    const ConnectionInfo& c = net.connections[i];
    for (const ViaCrossing& x : c.crossings) {
      const ConnectionInfo& f = net.connections[static_cast<std::size_t>(x.foe)];
      const double foe_len = lanes[static_cast<std::size_t>(f.via_lane)].length_m;
      const double to = x.foe_to_m.value_or(foe_len);
      conns[i].crossings.push_back(
          {x.foe, f.via_lane, x.behind_m, x.foe_at_m, x.foe_from_m, to, to < foe_len, f.via_width_m, c.via_width_m});
    }
  }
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
  int r = w.ri;
  for (int l = w.lane; l != lane;) {
    l = path_prev(w, l, r);
    if (l < 0) break;
    back += lanes[static_cast<std::size_t>(l)].length_m;
  }
  return back;
}

int Simulation::Impl::path_prev(const RtVeh& v, int lane, int& r) const {
  if (lanes[static_cast<std::size_t>(lane)].internal) return v.route.lanes[static_cast<std::size_t>(r)];
  if (r <= 0) return -1;
  const int prev = v.route.lanes[static_cast<std::size_t>(--r)];
  // A link a teleport skipped has no lane chosen: the vehicle came from off the lanes.
  if (prev < 0) return -1;
  if (has_vias) {
    const int c = conn_between(prev, lane);
    if (c >= 0 && conns[static_cast<std::size_t>(c)].via >= 0) return conns[static_cast<std::size_t>(c)].via;
  }
  return prev;
}

double Simulation::Impl::via_after(const RtVeh& v, int r) const {
  if (!has_vias || r + 1 >= static_cast<int>(v.route.lanes.size())) return 0.0;
  const int from = v.route.lanes[static_cast<std::size_t>(r)], to = v.route.lanes[static_cast<std::size_t>(r + 1)];
  if (from < 0 || to < 0) return 0.0;
  const int c = conn_between(from, to);
  return c >= 0 && conns[static_cast<std::size_t>(c)].via >= 0
             ? lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].via)].length_m
             : 0.0;
}

bool Simulation::Impl::has_priority(int conn) const {
  const RtConn& c = conns[static_cast<std::size_t>(conn)];
  return std::isupper(static_cast<unsigned char>(link_state(conn))) && (c.signal >= 0 || c.yields_to.empty());
}

int Simulation::Impl::conn_onto_link(int lane, int link) const {
  for (int c : lanes[static_cast<std::size_t>(lane)].out)
    if (lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)].link == link) return c;
  return -1;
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
