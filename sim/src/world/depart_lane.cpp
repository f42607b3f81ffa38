// The entry lane of vehicles with a departLane mode: the world's lanes read into the plain data of
// sim/depart_lane.h.

#include "sim/lane_change.h"
#include "world/state.h"

namespace sasim::sim {

/// The bestLanes lengths of the entry link's lanes for `v`'s route (MSVehicle::updateBestLanes as
/// getDepartLane calls it, from the entry link's first lane).
std::vector<double> Simulation::Impl::entry_best_lengths(const RtVeh& v) const {
  const Impl& m = *this;
  std::vector<RouteEdge> route;
  for (std::size_t r = 0; r < v.route.links.size(); ++r) {
    const RtLink& link = m.links[static_cast<std::size_t>(v.route.links[r])];
    RouteEdge e;
    e.length_m = m.lanes[static_cast<std::size_t>(link.lanes.front())].length_m;
    e.lanes.resize(link.lanes.size());
    for (int l : link.lanes) {
      const RtLane& ln = m.lanes[static_cast<std::size_t>(l)];
      RouteLane& rl = e.lanes[static_cast<std::size_t>(ln.index)];
      rl.has_links = !ln.out.empty();
      if (r + 1 == v.route.links.size()) continue;
      for (int c : ln.out) {
        const RtConn& conn = m.conns[static_cast<std::size_t>(c)];
        const RtLane& to = m.lanes[static_cast<std::size_t>(conn.to_lane)];
        if (to.link != v.route.links[r + 1]) continue;
        rl.next_lanes.push_back(to.index);
        rl.next_priority.push_back(m.has_priority(c));
      }
    }
    route.push_back(std::move(e));
  }
  const double start_length = route.front().length_m;
  std::vector<double> out;
  for (const BestLane& q : best_lanes(route, best_lanes_max_brake_dist_m(start_length, v.kp, v.min_gap_m, kDt)))
    out.push_back(q.length_m);
  return out;
}

int Simulation::Impl::depart_lane_choice(RtVeh& v) {
  const int entry = v.route.links.front();
  const RtLink& link = links[static_cast<std::size_t>(entry)];
  std::vector<int> by_index(link.lanes.size());
  for (int l : link.lanes) by_index[static_cast<std::size_t>(lanes[static_cast<std::size_t>(l)].index)] = l;
  const bool has_next = v.route.links.size() > 1;
  std::vector<DepartLaneInput> in(by_index.size());
  for (std::size_t i = 0; i < by_index.size(); ++i) {
    const RtLane& ln = lanes[static_cast<std::size_t>(by_index[i])];
    DepartLaneInput& d = in[i];
    double brutto_m = 0.0;
    for (int s : ln.vehicles)
      brutto_m += veh[static_cast<std::size_t>(s)].length_m + veh[static_cast<std::size_t>(s)].min_gap_m;
    const RtVeh* rear = ln.vehicles.empty() ? nullptr : &veh[static_cast<std::size_t>(ln.vehicles.back())];
    std::optional<double> partial_back;
    if (ln.partial >= 0) partial_back = back_on_lane(veh[static_cast<std::size_t>(ln.partial)], by_index[i]);
    d.brutto_occupancy = brutto_occupancy(brutto_m, ln.length_m, partial_back, rear != nullptr,
                                          rear ? rear->pos_m : 0.0, rear ? rear->length_m : 0.0);
    d.has_last = rear != nullptr;
    d.last_pos_m = rear ? rear->pos_m : 0.0;
    if (has_next) {
      d.leads_to_next = false;
      for (int c : ln.out)
        d.leads_to_next =
            d.leads_to_next ||
            lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)].link == v.route.links[1];
    }
  }
  if (v.depart_lane.mode == DepartLaneMode::best) {
    if (v.depart_best_m.empty()) v.depart_best_m = entry_best_lengths(v);
    for (std::size_t i = 0; i < in.size(); ++i) in[i].best_length_m = v.depart_best_m[i];
  }
  DepartLaneQuery q;
  q.lane = v.depart_lane;
  q.edge_length_m = lanes[static_cast<std::size_t>(by_index.front())].length_m;
  // getDepartPosBound: a given position bounds both ways; the default ("base") gives 0 and the length.
  q.depart_pos_lower_m = v.depart_pos_m >= 0 ? v.depart_pos_m : 0.0;
  q.depart_pos_upper_m = v.depart_pos_m >= 0 ? v.depart_pos_m : q.edge_length_m;
  q.route_has_next = has_next;
  q.random_draw = v.depart_draw;
  const int index = depart_lane(q, in);
  return index < 0 ? -1 : by_index[static_cast<std::size_t>(index)];
}

void Simulation::Impl::draw_depart_lanes(std::int64_t k) {
  for (int s : random_pending) {
    RtVeh& v = veh[static_cast<std::size_t>(s)];
    // Every lane admits every vehicle here (no lane permissions), so all lanes are "allowed".
    const auto n = static_cast<int>(links[static_cast<std::size_t>(v.route.links.front())].lanes.size());
    if (opt.rng == RngMode::sumo) {
      v.depart_draw = random_index(n, [&] { return default_rng(); });
    } else {
      // Keyed by the step: every attempt draws afresh, as in SUMO, without any shared stream.
      KeyedStream ks({opt.seed, opt.replication, v.key, Purpose::depart_lane}, static_cast<std::uint64_t>(k) << 32);
      v.depart_draw = random_index(n, [&] { return static_cast<std::uint32_t>(ks.bits() >> 32); });
    }
  }
}

}  // namespace sasim::sim
