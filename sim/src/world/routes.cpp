// Routes and the lane a vehicle takes on each link of its route.
#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace sasim::sim {

void Simulation::Impl::draw_route(RtVeh& v, const FlowSpec& f) {
  KeyedStream ks({opt.seed, opt.replication, v.key, Purpose::route});
  if (!f.routes.empty()) {
    double total = 0.0;
    for (const auto& r : f.routes) total += r.second;
    double u = ks.uniform() * total;
    const RouteSpec* chosen = &sc.routes[static_cast<std::size_t>(route_idx.at(f.routes.back().first))];
    for (const auto& r : f.routes) {
      if (u < r.second) {
        chosen = &sc.routes[static_cast<std::size_t>(route_idx.at(r.first))];
        break;
      }
      u -= r.second;
    }
    for (const std::string& l : chosen->links) v.route.links.push_back(link_index.at(l));
  } else {
    int link = link_index.at(f.from_link);
    v.route.links.push_back(link);
    // Walk the turning fractions until a link without successors (bounded against loops).
    for (int guard = 0; guard < 10000 && !links[static_cast<std::size_t>(link)].sink; ++guard) {
      const int t = links[static_cast<std::size_t>(link)].turn;
      if (t < 0) break;
      const TurnSpec& ts = sc.turns[static_cast<std::size_t>(t)];
      double u = ks.uniform();
      std::string next = ts.to.back().first;
      for (const auto& [to, frac] : ts.to) {
        if (u < frac) {
          next = to;
          break;
        }
        u -= frac;
      }
      link = link_index.at(next);
      v.route.links.push_back(link);
    }
  }
  v.route.lanes.assign(v.route.links.size(), -1);
}

/// Which lanes of each route link can continue the route to its end (backwards over the
/// connections), as bit masks by lane index.
void Simulation::Impl::compute_usable(RtVeh& v) {
  const std::size_t n = v.route.links.size();
  v.route.usable.assign(n, 0);
  if (n == 0) return;
  for (int l : links[static_cast<std::size_t>(v.route.links[n - 1])].lanes)
    v.route.usable[n - 1] |= std::uint64_t{1} << lanes[static_cast<std::size_t>(l)].index;
  for (std::size_t r = n - 1; r-- > 0;) {
    for (int l : links[static_cast<std::size_t>(v.route.links[r])].lanes) {
      for (int c : lanes[static_cast<std::size_t>(l)].out) {
        const RtLane& to = lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)];
        if (to.link == v.route.links[r + 1] && (v.route.usable[r + 1] >> to.index & 1))
          v.route.usable[r] |= std::uint64_t{1} << lanes[static_cast<std::size_t>(l)].index;
      }
    }
  }
}

/// Lane of route index `ri`, chosen now if still open: a lane of that link with a connection
/// towards the following link, the least occupied one (lowest index on ties).
int Simulation::Impl::lane_at(RtVeh& v, int ri) {
  int& chosen = v.route.lanes[static_cast<std::size_t>(ri)];
  if (chosen >= 0) return chosen;
  if (ri == 0 && v.depart_lane.mode != DepartLaneMode::own) {
    chosen = depart_lane_choice(v);
    if (chosen >= 0) ++lanes[static_cast<std::size_t>(chosen)].claims;
    return chosen;
  }
  if (v.changes_lanes && ri > 0) {
    // A vehicle that changes lanes enters the next link by a connection from the lane it is on
    // (its lane changes fix what that lane cannot reach); -1: that lane does not lead on.
    const int from = v.route.lanes[static_cast<std::size_t>(ri - 1)];
    const int entered = from < 0 ? -1 : entered_lane(v, ri, from);
    if (entered < 0) return -1;
    chosen = entered;
    if (ri > v.ri || !v.inserted) ++lanes[static_cast<std::size_t>(entered)].claims;
    return chosen;
  }
  const RtLink& link = links[static_cast<std::size_t>(v.route.links[static_cast<std::size_t>(ri)])];
  const bool last = ri + 1 == static_cast<int>(v.route.links.size());
  const int prev_lane = ri > 0 ? v.route.lanes[static_cast<std::size_t>(ri - 1)] : -1;
  const std::uint64_t usable = v.route.usable.empty() ? 0 : v.route.usable[static_cast<std::size_t>(ri)];
  int best = -1;
  std::size_t best_count = 0;
  for (int pass = 0; pass < 2 && best < 0; ++pass) {
    // First only lanes that can follow the whole remaining route; failing that, any lane
    // that reaches the next link.
    for (int l : link.lanes) {
      if (prev_lane >= 0 && conn_between(prev_lane, l) < 0) continue;
      const int index = lanes[static_cast<std::size_t>(l)].index;
      if (pass == 0 && usable != 0 && !(usable >> index & 1)) continue;
      if (!last) {
        const int next_link = v.route.links[static_cast<std::size_t>(ri + 1)];
        bool ok = false;
        for (int c : lanes[static_cast<std::size_t>(l)].out)
          ok = ok || lanes[static_cast<std::size_t>(conns[static_cast<std::size_t>(c)].to_lane)].link == next_link;
        if (!ok) continue;
      }
      // Vehicles on the lane and those that have chosen it already: choosing by occupancy
      // alone would send every vehicle of a platoon to the same, still empty, lane.
      const RtLane& ln = lanes[static_cast<std::size_t>(l)];
      const std::size_t n = ln.vehicles.size() + static_cast<std::size_t>(ln.claims);
      if (best < 0 || n < best_count) {
        best = l;
        best_count = n;
      }
    }
  }
  // No lane of the link is reached from the lane the vehicle is on: a route drawn by turning
  // fractions that a vehicle keeping its lanes cannot follow. It stops at the end of its lane,
  // as one that must change lanes does (listed routes are refused by validation instead).
  if (best < 0) return -1;
  chosen = best;
  if (ri > v.ri || !v.inserted) ++lanes[static_cast<std::size_t>(best)].claims;
  return chosen;
}

/// Forgets the lanes a vehicle chose ahead of its position (insertion failed, or it left).
void Simulation::Impl::release_claims(RtVeh& v, int from_ri) {
  for (std::size_t r = static_cast<std::size_t>(std::max(0, from_ri)); r < v.route.lanes.size(); ++r) {
    if (v.route.lanes[r] >= 0) --lanes[static_cast<std::size_t>(v.route.lanes[r])].claims;
    v.route.lanes[r] = -1;
  }
}

}  // namespace sasim::sim
