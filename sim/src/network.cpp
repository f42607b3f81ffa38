#include "sim/network.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "sim/time_gap_rule.h"

namespace sasim::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double lane_start_to_line(const Network& net, int lane, int signal, int depth) {
  const LaneInfo& ln = net.lanes[static_cast<std::size_t>(lane)];
  double best = kInf;
  for (int c : ln.out) {
    const ConnectionInfo& rc = net.connections[static_cast<std::size_t>(c)];
    if (rc.signal == signal) return ln.length_m;
    if (depth < 4) {
      const double via = rc.via_lane >= 0 ? net.lanes[static_cast<std::size_t>(rc.via_lane)].length_m : 0.0;
      best = std::min(best, ln.length_m + via + lane_start_to_line(net, rc.to_lane, signal, depth + 1));
    }
  }
  return best;
}

/// SUMO's automatic loop per incoming lane of an actuated logic (sumo-internals §4.2): at
/// min(detector-gap * speed, (minDur / passing-time + 0.5) * 7.5) before the stop line; a
/// loop serves a phase when every movement from its lane is 'G' in it.
void place_sumo_detectors(Network& net, const SignalSpec& sig, int s) {
  ControllerWiring& w = net.wiring[static_cast<std::size_t>(s)];
  std::map<int, std::vector<int>> lane_conns;  // incoming lane -> its connections of this signal
  for (std::size_t c = 0; c < net.connections.size(); ++c)
    if (net.connections[c].signal == s) lane_conns[net.connections[c].from_lane].push_back(static_cast<int>(c));
  for (const auto& [lane, cs] : lane_conns) {
    double min_dur = kInf;
    std::vector<int> served;
    for (std::size_t p = 0; p < sig.phases.size(); ++p) {
      const PhaseSpec& ph = sig.phases[p];
      if (ph.role == PhaseRole::fixed) continue;
      bool all_major = true, any_green = false;
      for (int c : cs) {
        const char st = ph.state[static_cast<std::size_t>(net.connections[static_cast<std::size_t>(c)].signal_index)];
        all_major = all_major && st == 'G';
        any_green = any_green || st == 'G' || st == 'g';
      }
      if (any_green) min_dur = std::min(min_dur, ph.min_dur_s);
      if (all_major) served.push_back(static_cast<int>(p));
    }
    if (min_dur == kInf) continue;
    const LaneInfo& ln = net.lanes[static_cast<std::size_t>(lane)];
    const double dist =
        std::min(sig.sumo.detector_gap_s * ln.speed_mps, (min_dur / sig.sumo.passing_time_s + 0.5) * 7.5);
    DetectorInfo info;
    info.id = sig.id + "_auto_" + ln.id;
    info.lane = lane;
    info.pos_m = std::max(0.0, ln.length_m - dist);
    info.role = DetectorRole::actuator;
    info.signal = s;
    info.automatic = true;
    const int d = static_cast<int>(net.detectors.size());
    net.detectors.push_back(info);
    for (int p : served) w.phase_detectors[static_cast<std::size_t>(p)].push_back(d);
  }
}

/// One internal lane per connection with a via, after all link lanes (so a scenario without vias
/// numbers its lanes as before). Named as netconvert names them: ":<node>_<n>_<k>", n the
/// position of the first of a run of movements between the same two links at that node, k the
/// position in that run; they come first in SUMO's lane order, by node id.
void add_internal_lanes(const Scenario& sc, Network& net) {
  std::map<std::string, int> at_node;              // movements seen so far per node
  std::vector<std::pair<std::string, int>> order;  // (node, n * 1000 + k) per internal lane
  const ConnectionSpec* run_start = nullptr;
  int run_n = 0, run_k = 0;
  for (std::size_t i = 0; i < sc.connections.size(); ++i) {
    const ConnectionSpec& c = sc.connections[i];
    const std::string& node = sc.links[static_cast<std::size_t>(net.link_index.at(c.from_link))].to_node;
    const int n = at_node[node]++;
    const bool same_run = run_start && run_start->from_link == c.from_link && run_start->to_link == c.to_link;
    if (!same_run) {
      run_start = &c;
      run_n = n;
      run_k = 0;
    } else {
      ++run_k;
    }
    if (!c.via_length_m) continue;
    ConnectionInfo& rc = net.connections[i];
    const LaneInfo& from = net.lanes[static_cast<std::size_t>(rc.from_lane)];
    LaneInfo lane;
    lane.link = from.link;
    lane.index = from.index;
    lane.length_m = *c.via_length_m;
    lane.speed_mps = *c.via_speed_mps;
    lane.id = ":" + node + "_" + std::to_string(run_n) + "_" + std::to_string(run_k);
    lane.internal = true;
    lane.via_of = static_cast<int>(i);
    rc.via_lane = static_cast<int>(net.lanes.size());
    rc.keep_clear = c.keep_clear;
    order.emplace_back(node, run_n * 1000 + run_k);
    net.lanes.push_back(std::move(lane));
  }
  if (order.empty()) return;
  const int first = static_cast<int>(net.lanes.size() - order.size());
  std::vector<int> idx(order.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    return order[static_cast<std::size_t>(a)] < order[static_cast<std::size_t>(b)];
  });
  for (LaneInfo& l : net.lanes)
    if (!l.internal) l.sumo_index += static_cast<int>(order.size());
  for (std::size_t n = 0; n < idx.size(); ++n)
    net.lanes[static_cast<std::size_t>(first + idx[n])].sumo_index = static_cast<int>(n);
}

void build_lanes_and_connections(const Scenario& sc, Network& net) {
  for (std::size_t i = 0; i < sc.links.size(); ++i) net.link_index[sc.links[i].id] = static_cast<int>(i);
  net.links.resize(sc.links.size());
  for (std::size_t i = 0; i < sc.links.size(); ++i) {
    const LinkSpec& l = sc.links[i];
    net.links[i].id = l.id;
    for (int k = 0; k < l.lanes; ++k) {
      LaneInfo lane;
      lane.link = static_cast<int>(i);
      lane.index = k;
      lane.length_m = l.length_m;
      lane.speed_mps = l.speed_limit_mps;
      lane.id = l.id + "_" + std::to_string(k);
      net.links[i].lanes.push_back(static_cast<int>(net.lanes.size()));
      net.lanes.push_back(std::move(lane));
    }
  }
  // SUMO numbers lanes in the order netconvert writes them: edges sorted by id.
  std::vector<int> order(net.lanes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const LaneInfo& la = net.lanes[static_cast<std::size_t>(a)];
    const LaneInfo& lb = net.lanes[static_cast<std::size_t>(b)];
    const std::string& ida = sc.links[static_cast<std::size_t>(la.link)].id;
    const std::string& idb = sc.links[static_cast<std::size_t>(lb.link)].id;
    return ida != idb ? ida < idb : la.index < lb.index;
  });
  for (std::size_t n = 0; n < order.size(); ++n)
    net.lanes[static_cast<std::size_t>(order[n])].sumo_index = static_cast<int>(n);

  for (std::size_t i = 0; i < sc.signals.size(); ++i) net.signal_index[sc.signals[i].id] = static_cast<int>(i);
  for (const ConnectionSpec& c : sc.connections) {
    ConnectionInfo rc;
    const LinkInfo& from = net.links[static_cast<std::size_t>(net.link_index.at(c.from_link))];
    rc.from_lane = from.lanes[static_cast<std::size_t>(c.from_lane)];
    rc.to_lane =
        net.links[static_cast<std::size_t>(net.link_index.at(c.to_link))].lanes[static_cast<std::size_t>(c.to_lane)];
    rc.signal = c.signal.empty() ? -1 : net.signal_index.at(c.signal);
    rc.signal_index = c.signal_index;
    rc.yields_to = c.yields_to;
    rc.waits_inside = c.waits_inside;
    rc.crossings = c.crossings;
    rc.via_width_m = c.via_width_m;
    const int id = static_cast<int>(net.connections.size());
    net.lanes[static_cast<std::size_t>(rc.from_lane)].out.push_back(id);
    net.lanes[static_cast<std::size_t>(rc.to_lane)].in.push_back(rc.from_lane);
    net.links[static_cast<std::size_t>(net.link_index.at(c.from_link))].sink = false;
    net.connections.push_back(std::move(rc));
  }
  add_internal_lanes(sc, net);
  auto& conns = net.connections;
  for (std::size_t a = 0; a < conns.size(); ++a)
    for (std::size_t b = 0; b < conns.size(); ++b)
      if (a != b && conns[a].to_lane == conns[b].to_lane && conns[a].from_lane != conns[b].from_lane)
        conns[a].merge_peers.push_back(static_cast<int>(b));
  for (std::size_t t = 0; t < sc.turns.size(); ++t)
    net.links[static_cast<std::size_t>(net.link_index.at(sc.turns[t].at_link))].turn = static_cast<int>(t);
}

void build_detectors_and_wiring(const Scenario& sc, Network& net) {
  for (const DetectorSpec& d : sc.detectors) {
    DetectorInfo info;
    info.id = d.id;
    info.lane = net.lane(d.link, d.lane);
    info.pos_m = d.pos_m;
    info.role = d.role;
    info.signal = d.signal.empty() ? -1 : net.signal_index.at(d.signal);
    net.detector_index[d.id] = static_cast<int>(net.detectors.size());
    net.detectors.push_back(info);
  }
  net.wiring.assign(sc.signals.size(), {});
  for (std::size_t s = 0; s < sc.signals.size(); ++s) {
    const SignalSpec& sig = sc.signals[s];
    ControllerWiring& w = net.wiring[s];
    w.phase_detectors.resize(sig.phases.size());
    if (sig.kind == ControllerKind::time_gap) {
      for (std::size_t p = 0; p < sig.phases.size(); ++p)
        for (const std::string& a : sig.phases[p].actuators) w.phase_detectors[p].push_back(net.detector_index.at(a));
    } else if (sig.kind == ControllerKind::sumo_actuated) {
      place_sumo_detectors(net, sig, static_cast<int>(s));
    }
  }
  for (DetectorInfo& d : net.detectors)
    if (d.signal >= 0) d.to_stop_line_m = net.lane_start_to_line_m(d.lane, d.signal) - d.pos_m;
  std::vector<double> tai(net.detectors.size(), 0.0);
  for (std::size_t d = 0; d < net.detectors.size(); ++d)
    tai[d] = actuator_to_stop_line_s(net.detectors[d], net.lanes[static_cast<std::size_t>(net.detectors[d].lane)]);
  for (ControllerWiring& w : net.wiring) w.detector_tai_s = tai;
}

}  // namespace

int Network::lane(const std::string& link_id, int index) const {
  const auto it = link_index.find(link_id);
  if (it == link_index.end()) return -1;
  const std::vector<int>& ls = links[static_cast<std::size_t>(it->second)].lanes;
  return index >= 0 && index < static_cast<int>(ls.size()) ? ls[static_cast<std::size_t>(index)] : -1;
}

double Network::lane_start_to_line_m(int lane, int signal) const { return lane_start_to_line(*this, lane, signal, 0); }

double distance_to_stop_line_m(const DetectorInfo& d, const LaneInfo& lane) {
  // Also across links when the loop sits upstream of a short approach.
  return std::isfinite(d.to_stop_line_m) ? d.to_stop_line_m : lane.length_m - d.pos_m;
}

double actuator_to_stop_line_s(const DetectorInfo& d, const LaneInfo& lane) {
  return ceil_to_step_s(distance_to_stop_line_m(d, lane) / lane.speed_mps);
}

Network describe_network(const Scenario& sc) {
  Network net;
  build_lanes_and_connections(sc, net);
  build_detectors_and_wiring(sc, net);
  return net;
}

}  // namespace sasim::sim
