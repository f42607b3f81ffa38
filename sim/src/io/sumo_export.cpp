#include "sim/io/sumo_export.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/io/results.h"
#include "sim/world.h"

extern char** environ;

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

/// Shortest text that reads back to the same double, so SUMO parses sasim's exact values.
std::string num(double x) {
  if (x == 0.0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// `name="value"` with the value escaped.
std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_escape(value) + "\"";
}
std::string attr(const std::string& name, double value) { return attr(name, num(value)); }

std::string lane_id(const std::string& link, int lane) { return link + "_" + std::to_string(lane); }

/// Smallest number of decimals (2, SUMO's default, up to 17) at which every value prints and
/// reads back unchanged: netconvert writes lengths and speeds into the .net.xml with it.
int net_precision(const Scenario& s) {
  for (int p = 2; p <= 17; ++p) {
    bool exact = true;
    for (const LinkSpec& l : s.links) {
      for (double v : {l.length_m, l.speed_limit_mps}) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "%.*f", p, v);
        exact = exact && std::strtod(buf, nullptr) == v;
      }
    }
    if (exact) return p;
  }
  return 17;
}

/// One route a flow's vehicles can take, with its share of the flow.
struct FlowRoute {
  std::string id;
  double share = 0.0;
};

class Exporter {
 public:
  Exporter(const Scenario& s, const SumoExportOptions& o) : s_(s), o_(o) {
    out_.base = o.base.empty() ? s.name : o.base;
    if (out_.base.empty()) out_.base = "scenario";
    for (const LinkSpec& l : s.links) link_[l.id] = &l;
    for (const NodeSpec& n : s.nodes) node_[n.id] = &n;
    for (const TurnSpec& t : s.turns) turn_[t.at_link] = &t;
    for (const ConnectionSpec& c : s.connections) successors_[c.from_link].insert(c.to_link);
    seed_ = o.seed.value_or(s.run.seed);
    duration_s_ = o.duration_s.value_or(s.run.duration_s);
  }

  SumoExport run() {
    assign_signal_nodes();
    const std::string b = out_.base;
    out_.net_file = b + ".net.xml";
    out_.netconvert_config = b + ".netccfg";
    out_.sumo_config = b + ".sumocfg";
    if (o_.tripinfo) out_.tripinfo_file = b + ".tripinfo.xml";
    if (o_.fcd) out_.fcd_file = b + ".fcd.xml";
    if (o_.tls_outputs && !signal_nodes_.empty()) {
      out_.tls_switches_file = b + ".tls-switches.xml";
      out_.tls_states_file = b + ".tls-states.xml";
    }
    if (!s_.detectors.empty() || (o_.mirror_actuated_loops && has_actuated())) out_.loops_file = b + ".loops.xml";
    add(b + ".nod.xml", nodes());
    add(b + ".edg.xml", edges());
    add(b + ".con.xml", connections());
    add(b + ".tll.xml", programs());
    add(b + ".rou.xml", routes());
    add(b + ".add.xml", additional());
    add(out_.netconvert_config, netconvert_config());
    add(out_.sumo_config, sumo_config());
    out_.netconvert_args = {"netconvert", "-c", out_.netconvert_config};
    out_.sumo_args = {"sumo", "-c", out_.sumo_config};
    return std::move(out_);
  }

 private:
  void add(std::string name, std::string content) { out_.files.push_back({std::move(name), std::move(content)}); }
  void warn(std::string w) { out_.warnings.push_back(std::move(w)); }

  bool has_actuated() const {
    return std::any_of(s_.signals.begin(), s_.signals.end(),
                       [](const SignalSpec& g) { return g.kind == ControllerKind::sumo_actuated; });
  }

  /// A SUMO traffic light sits on the nodes where its movements meet; a node serves one light.
  void assign_signal_nodes() {
    for (const ConnectionSpec& c : s_.connections) {
      if (c.signal.empty()) continue;
      const std::string& node = link_.at(c.from_link)->to_node;
      auto [it, fresh] = node_signal_.emplace(node, c.signal);
      if (!fresh && it->second != c.signal)
        throw std::invalid_argument("node '" + node + "' has movements of signals '" + it->second + "' and '" +
                                    c.signal + "'; a SUMO junction is controlled by one traffic light");
      signal_nodes_[c.signal].insert(node);
    }
    for (const ConnectionSpec& c : s_.connections) {
      const std::string& node = link_.at(c.from_link)->to_node;
      if (c.signal.empty() && node_signal_.count(node))
        throw std::invalid_argument("movement " + lane_id(c.from_link, c.from_lane) + " -> " +
                                    lane_id(c.to_link, c.to_lane) + " at signalised node '" + node +
                                    "' has no signal; SUMO controls every movement of a traffic-light junction");
    }
    for (const SignalSpec& g : s_.signals)
      if (!signal_nodes_.count(g.id)) warn("signal '" + g.id + "' controls no movement and is not exported");
  }

  std::string nodes() {
    std::set<std::string> yielding, junctions;
    for (const ConnectionSpec& c : s_.connections) {
      junctions.insert(link_.at(c.from_link)->to_node);
      if (!c.yields_to.empty()) yielding.insert(link_.at(c.from_link)->to_node);
    }
    std::ostringstream os;
    os << "<nodes>\n";
    for (const NodeSpec& n : s_.nodes) {
      os << "    <node" << attr("id", n.id) << attr("x", n.x_m) << attr("y", n.y_m);
      if (auto it = node_signal_.find(n.id); it != node_signal_.end()) {
        os << attr("type", "traffic_light") << attr("tl", it->second);
      } else if (yielding.count(n.id)) {
        // sasim's yield relations have no plain-XML form; netconvert derives SUMO's own.
        os << attr("type", "priority");
        warn("node '" + n.id +
             "': yielding movements are exported as a SUMO priority junction; its right of way comes from netconvert, "
             "not from yields_to");
      } else if (junctions.count(n.id)) {
        // sasim lets every uncontrolled movement go without yielding: SUMO's unregulated junction.
        os << attr("type", "unregulated");
      }
      os << "/>\n";
    }
    os << "</nodes>\n";
    return os.str();
  }

  std::string edges() {
    std::ostringstream os;
    os << "<edges>\n";
    for (const LinkSpec& l : s_.links) {
      const NodeSpec* a = node_.at(l.from_node);
      const NodeSpec* b = node_.at(l.to_node);
      if (a->x_m == b->x_m && a->y_m == b->y_m)
        throw std::invalid_argument(
            "link '" + l.id + "': nodes '" + a->id + "' and '" + b->id +
            "' have the same coordinates; netconvert needs distinct positions (the length is exported separately)");
      // The length is given explicitly: the corridor model's lengths, not the drawn geometry.
      os << "    <edge" << attr("id", l.id) << attr("from", l.from_node) << attr("to", l.to_node)
         << attr("numLanes", std::to_string(l.lanes)) << attr("speed", l.speed_limit_mps) << attr("length", l.length_m)
         << "/>\n";
    }
    os << "</edges>\n";
    return os.str();
  }

  std::string connections() {
    std::ostringstream os;
    os << "<connections>\n";
    for (const ConnectionSpec& c : s_.connections) {
      os << "    <connection" << attr("from", c.from_link) << attr("to", c.to_link)
         << attr("fromLane", std::to_string(c.from_lane)) << attr("toLane", std::to_string(c.to_lane));
      // netconvert gives the internal lane exactly this length and speed limit.
      if (c.via_length_m) os << attr("length", *c.via_length_m) << attr("speed", *c.via_speed_mps);
      // SUMO keeps every junction with foes clear unless told otherwise; sasim only where asked.
      if (c.via_length_m && !c.keep_clear) os << attr("keepClear", "false");
      os << "/>\n";
    }
    // A sink link has no movements in sasim; without these netconvert would invent some.
    std::map<std::string, std::vector<std::string>> leaving;
    for (const LinkSpec& l : s_.links) leaving[l.from_node].push_back(l.id);
    for (const LinkSpec& l : s_.links) {
      if (successors_.count(l.id)) continue;
      for (const std::string& next : leaving[l.to_node])
        os << "    <delete" << attr("from", l.id) << attr("to", next) << "/>\n";
    }
    os << "</connections>\n";
    return os.str();
  }

  /// The static equivalent of a time_gap program: every actuated green at its minimum, the
  /// coordinated phase filling the cycle.
  std::vector<double> time_gap_static_durations(const SignalSpec& g) {
    std::vector<double> d;
    double others = 0.0;
    for (const PhaseSpec& p : g.phases) {
      const double v = p.role == PhaseRole::fixed ? p.duration_s : p.min_dur_s;
      d.push_back(v);
      if (p.role != PhaseRole::coordinated) others += v;
    }
    const double cycle = effective_cycle_s(g);
    for (std::size_t i = 0; i < g.phases.size(); ++i)
      if (g.phases[i].role == PhaseRole::coordinated) d[i] = std::max(g.phases[i].min_dur_s, cycle - others);
    return d;
  }

  std::string programs() {
    std::ostringstream os;
    os << "<tlLogics>\n";
    for (const SignalSpec& g : s_.signals) {
      if (!signal_nodes_.count(g.id)) continue;
      const bool actuated = g.kind == ControllerKind::sumo_actuated;
      os << "    <tlLogic" << attr("id", g.id) << attr("type", actuated ? "actuated" : "static")
         << attr("programID", "0") << attr("offset", g.offset_s) << ">\n";
      std::vector<double> durations;
      for (const PhaseSpec& p : g.phases) durations.push_back(p.duration_s);
      if (g.kind == ControllerKind::time_gap) {
        durations = time_gap_static_durations(g);
        std::string list;
        for (double d : durations) list += (list.empty() ? "" : "/") + num(d);
        warn("signal '" + g.id + "': the time_gap controller has no SUMO equivalent; exported as a static program (" +
             list + " s, actuated greens at their minimum) for a host that sets the state every step");
      }
      if (actuated) {
        os << "        <param key=\"max-gap\"" << attr("value", g.sumo.max_gap_s) << "/>\n";
        os << "        <param key=\"detector-gap\"" << attr("value", g.sumo.detector_gap_s) << "/>\n";
        os << "        <param key=\"passing-time\"" << attr("value", g.sumo.passing_time_s) << "/>\n";
        if (g.sumo.coordinated) os << "        <param key=\"coordinated\" value=\"true\"/>\n";
        if (g.cycle_s > 0) os << "        <param key=\"cycleTime\"" << attr("value", g.cycle_s) << "/>\n";
      }
      for (std::size_t i = 0; i < g.phases.size(); ++i) {
        const PhaseSpec& p = g.phases[i];
        os << "        <phase" << attr("duration", durations[i]) << attr("state", p.state);
        if (actuated && p.role != PhaseRole::fixed) {
          os << attr("minDur", p.min_dur_s) << attr("maxDur", p.max_dur_s);
          if (p.earliest_end_s >= 0) os << attr("earliestEnd", p.earliest_end_s);
          if (p.latest_end_s >= 0) os << attr("latestEnd", p.latest_end_s);
        }
        os << "/>\n";
      }
      os << "    </tlLogic>\n";
    }
    for (const ConnectionSpec& c : s_.connections) {
      if (c.signal.empty()) continue;
      os << "    <connection" << attr("from", c.from_link) << attr("to", c.to_link)
         << attr("fromLane", std::to_string(c.from_lane)) << attr("toLane", std::to_string(c.to_lane))
         << attr("tl", c.signal) << attr("linkIndex", std::to_string(c.signal_index)) << "/>\n";
    }
    os << "</tlLogics>\n";
    return os.str();
  }

  /// Every path a flow's vehicles can take by the turning fractions, walked as sasim walks
  /// them (one draw per link until a link without movements), with the product of fractions.
  void turn_paths(const std::string& link, std::vector<std::string>& path, double share,
                  std::vector<std::pair<std::vector<std::string>, double>>& out) {
    path.push_back(link);
    auto t = turn_.find(link);
    if (!successors_.count(link) || t == turn_.end()) {
      out.emplace_back(path, share);
    } else {
      if (path.size() > s_.links.size())
        throw std::invalid_argument("turning fractions from '" + path.front() +
                                    "' form a loop; give the flow explicit routes");
      for (const auto& [next, fraction] : t->second->to)
        if (fraction > 0) turn_paths(next, path, share * fraction, out);
      if (out.size() > 100000)
        throw std::invalid_argument("turning fractions from '" + path.front() + "' give too many routes to export");
    }
    path.pop_back();
  }

  static std::string edge_list(const std::vector<std::string>& links) {
    std::string e;
    for (const std::string& l : links) e += (e.empty() ? "" : " ") + l;
    return e;
  }

  std::string routes() {
    std::ostringstream os;
    os << "<routes>\n";
    for (const VehicleTypeSpec& t : s_.vehicle_types) {
      const KraussParams& k = t.krauss;
      double accel = t.accel.min_mps2;
      if (!t.accel.is_fixed()) {
        accel = 0.5 * (t.accel.min_mps2 + t.accel.max_mps2);
        warn("vehicle type '" + t.id + "': SUMO has no per-vehicle acceleration range; exported with the midpoint " +
             num(accel) + " m/s^2");
      }
      os << "    <vType" << attr("id", t.id) << attr("accel", accel) << attr("decel", k.decel_mps2)
         << attr("emergencyDecel", k.emergency_decel_mps2) << attr("apparentDecel", k.apparent_decel_mps2)
         << attr("sigma", k.sigma) << attr("tau", k.tau_s) << attr("length", t.length_m) << attr("minGap", t.min_gap_m)
         << attr("maxSpeed", k.max_speed_mps)
         << attr("speedFactor", "normc(" + num(t.speed_factor_mean) + "," + num(t.speed_factor_dev) + "," +
                                    num(t.speed_factor_min) + "," + num(t.speed_factor_max) + ")")
         << attr("carFollowModel", "Krauss") << attr("emissionClass", "HBEFA3/PC_G_EU4")
         << attr("width", t.body.width_m) << attr("height", t.body.height_m);
      if (t.body.mass_kg != BodyParams{}.mass_kg) {
        os << attr("mass", t.body.mass_kg);
        warn("vehicle type '" + t.id +
             "': SUMO 1.15 accepts the vType mass, but its effect on the HBEFA3 coasting cut-off is not verified");
      }
      os << "/>\n";
    }
    for (const RouteSpec& r : s_.routes)
      os << "    <route" << attr("id", r.id) << attr("edges", edge_list(r.links)) << "/>\n";
    std::set<std::string> route_ids;
    for (const RouteSpec& r : s_.routes) route_ids.insert(r.id);

    // Routes of each flow and how a vehicle picks one.
    std::vector<std::vector<FlowRoute>> flow_routes(s_.flows.size());
    for (std::size_t i = 0; i < s_.flows.size(); ++i) {
      const FlowSpec& f = s_.flows[i];
      if (!f.routes.empty()) {
        double total = 0.0;
        for (const auto& [id, w] : f.routes) total += w;
        for (const auto& [id, w] : f.routes)
          if (w > 0) flow_routes[i].push_back({id, w / total});
        continue;
      }
      std::vector<std::pair<std::vector<std::string>, double>> paths;
      std::vector<std::string> path;
      turn_paths(f.from_link, path, 1.0, paths);
      for (std::size_t k = 0; k < paths.size(); ++k) {
        std::string id = f.id + "_route" + std::to_string(k);
        while (route_ids.count(id)) id += "_";
        route_ids.insert(id);
        os << "    <route" << attr("id", id) << attr("edges", edge_list(paths[k].first)) << "/>\n";
        flow_routes[i].push_back({id, paths[k].second});
      }
    }
    for (std::size_t i = 0; i < s_.flows.size(); ++i) {
      if (o_.route_choice != SumoRouteChoice::route_distribution || flow_routes[i].size() < 2) continue;
      os << "    <routeDistribution" << attr("id", s_.flows[i].id + "_routes") << ">\n";
      for (const FlowRoute& r : flow_routes[i])
        os << "        <route" << attr("refId", r.id) << attr("probability", r.share) << "/>\n";
      os << "    </routeDistribution>\n";
    }

    // SUMO reads route files in departure order (an unsorted flow is dropped); flows that start
    // together keep the scenario order, which is the order SUMO draws their arrivals in.
    struct Item {
      double begin_s;
      bool vehicle;
      std::size_t index;
    };
    std::vector<Item> items;
    for (std::size_t i = 0; i < s_.flows.size(); ++i) items.push_back({s_.flows[i].begin_s, false, i});
    for (std::size_t i = 0; i < s_.vehicles.size(); ++i) items.push_back({s_.vehicles[i].depart_s, true, i});
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.begin_s < b.begin_s; });
    for (std::size_t i = 1; i < s_.flows.size(); ++i)
      if (s_.flows[i].begin_s < s_.flows[i - 1].begin_s) {
        warn("flows are not in order of begin_s; SUMO needs them sorted, which changes the order of its arrival draws");
        break;
      }
    if (!s_.flows.empty() && !s_.vehicles.empty())
      warn(
          "listed vehicles draw their speed factors when SUMO parses them, flow vehicles when they are created; with "
          "both, "
          "--rng sumo runs do not reproduce SUMO's speed factors");
    for (const Item& it : items) {
      if (it.vehicle) {
        vehicle(os, s_.vehicles[it.index]);
      } else {
        flow(os, s_.flows[it.index], flow_routes[it.index]);
      }
    }
    os << "</routes>\n";
    return os.str();
  }

  /// departLane for an entry link: the scenario's mode when it has one (the same rule in SUMO).
  /// Otherwise SUMO's "first" is lane 0; on several lanes "best" comes closest to sasim's least
  /// occupied lane that continues along the route.
  static std::string depart_speed(double speed_mps, bool max) {
    if (max) return attr("departSpeed", "max");
    return speed_mps > 0 ? attr("departSpeed", speed_mps) : "";
  }

  std::string depart_lane(const std::string& link, const DepartLane& d, const std::string& who) {
    if (d.mode != DepartLaneMode::own) return attr("departLane", depart_lane_text(d));
    if (link_.at(link)->lanes < 2) return "";
    warn(who + ": enters a multi-lane link; SUMO's departLane=\"best\" stands in for sasim's lane choice");
    return attr("departLane", "best");
  }

  void flow(std::ostream& os, const FlowSpec& f, const std::vector<FlowRoute>& routes) {
    const double end_s = std::min(f.end_s, duration_s_);
    auto open = [&](const std::string& id, const std::string& route) {
      os << "    <flow" << attr("id", id) << attr("type", f.type) << attr("route", route) << attr("begin", f.begin_s);
    };
    auto rate = [&](double share) {
      if (f.mode == FlowMode::probability) {
        os << attr("end", end_s) << attr("probability", f.probability_per_s * share);
        return;
      }
      const double period_s = static_cast<double>(std::llround(f.period_s * 1000.0)) / 1000.0 / share;
      // SUMO takes either an end or a number: the number of departures before the end.
      const std::int64_t period_ms = std::llround(f.period_s * 1000.0);
      const std::int64_t begin_ms = std::llround(f.begin_s * 1000.0);
      std::int64_t n_before_end = 0;
      if (std::isfinite(end_s) && period_ms > 0) {
        const double span_ms = end_s * 1000.0 - static_cast<double>(begin_ms);
        n_before_end =
            span_ms <= 0 ? 0 : static_cast<std::int64_t>(std::ceil(span_ms / static_cast<double>(period_ms)));
      }
      if (f.number && (!std::isfinite(end_s) || *f.number <= n_before_end) && share == 1.0) {
        os << attr("number", std::to_string(*f.number));
      } else {
        if (f.number && share != 1.0)
          warn("flow '" + f.id + "': number is not split among its routes; the routes' flows run to the end");
        os << attr("end", end_s);
      }
      os << attr("period", period_s);
    };
    const std::string lane = depart_lane(f.from_link, f.depart_lane, "flow '" + f.id + "'") +
                             depart_speed(f.depart_speed_mps, f.depart_speed_max);
    if (routes.size() == 1) {
      open(f.id, routes.front().id);
      rate(1.0);
      os << lane << "/>\n";
    } else if (o_.route_choice == SumoRouteChoice::route_distribution) {
      open(f.id, f.id + "_routes");
      rate(1.0);
      os << lane << "/>\n";
    } else {
      for (std::size_t k = 0; k < routes.size(); ++k) {
        open(f.id + "_" + std::to_string(k), routes[k].id);
        rate(routes[k].share);
        os << lane << "/>\n";
      }
    }
  }

  void vehicle(std::ostream& os, const VehicleSpec& v) {
    std::string first_link;
    for (const RouteSpec& r : s_.routes)
      if (r.id == v.route && !r.links.empty()) first_link = r.links.front();
    os << "    <vehicle" << attr("id", v.id) << attr("type", v.type) << attr("route", v.route)
       << attr("depart", v.depart_s);
    if (v.depart_pos_m >= 0) os << attr("departPos", v.depart_pos_m);
    os << depart_speed(v.depart_speed_mps, v.depart_speed_max);
    if (!first_link.empty()) os << depart_lane(first_link, v.depart_lane, "vehicle '" + v.id + "'");
    os << "/>\n";
  }

  std::string additional() {
    std::ostringstream os;
    os << "<additional>\n";
    const bool instant = o_.loops == SumoLoopKind::instant;
    for (const DetectorSpec& d : s_.detectors) {
      os << "    <" << (instant ? "instantInductionLoop" : "inductionLoop") << attr("id", d.id)
         << attr("lane", lane_id(d.link, d.lane)) << attr("pos", d.pos_m);
      if (!instant) os << attr("period", o_.loop_period_s);
      os << attr("file", out_.loops_file) << "/>\n";
    }
    if (o_.mirror_actuated_loops && has_actuated()) {
      // sasim places these loops as SUMO does; instant twins expose their events.
      const Simulation probe(s_, RunOptions{});
      for (const DetectorInfo& d : probe.detectors()) {
        if (!d.automatic) continue;
        os << "    <instantInductionLoop" << attr("id", d.id)
           << attr("lane", probe.lanes()[static_cast<std::size_t>(d.lane)].id) << attr("pos", d.pos_m)
           << attr("file", out_.loops_file) << "/>\n";
      }
    }
    if (!out_.tls_switches_file.empty()) {
      for (const SignalSpec& g : s_.signals) {
        if (!signal_nodes_.count(g.id)) continue;
        os << "    <timedEvent type=\"SaveTLSSwitchTimes\"" << attr("source", g.id)
           << attr("dest", out_.tls_switches_file) << "/>\n";
        os << "    <timedEvent type=\"SaveTLSSwitchStates\"" << attr("source", g.id)
           << attr("dest", out_.tls_states_file) << "/>\n";
      }
    }
    os << "</additional>\n";
    return os.str();
  }

  /// Internal lanes when asked for, and always for a scenario whose movements have vias.
  bool internal_links() const {
    return o_.internal_links || std::any_of(s_.connections.begin(), s_.connections.end(),
                                            [](const ConnectionSpec& c) { return c.via_length_m.has_value(); });
  }

  std::string netconvert_config() {
    const std::string b = out_.base;
    std::ostringstream os;
    os << "<configuration>\n    <input>\n"
       << "        <node-files" << attr("value", b + ".nod.xml") << "/>\n"
       << "        <edge-files" << attr("value", b + ".edg.xml") << "/>\n"
       << "        <connection-files" << attr("value", b + ".con.xml") << "/>\n"
       << "        <tllogic-files" << attr("value", b + ".tll.xml") << "/>\n"
       << "    </input>\n    <output>\n"
       << "        <output-file" << attr("value", out_.net_file) << "/>\n";
    if (const int p = net_precision(s_); p != 2)
      os << "        <precision" << attr("value", std::to_string(p)) << "/>\n";
    os << "    </output>\n    <processing>\n"
       << "        <offset.disable-normalization value=\"true\"/>\n"
       << "    </processing>\n    <junctions>\n"
       << "        <no-internal-links" << attr("value", internal_links() ? "false" : "true") << "/>\n"
       << "        <no-turnarounds value=\"true\"/>\n"
       << "    </junctions>\n</configuration>\n";
    int without_via = 0;
    for (const ConnectionSpec& c : s_.connections) without_via += !c.via_length_m;
    if (internal_links() && without_via)
      warn("internal links: netconvert gives " + std::to_string(without_via) +
           " movements without a via a junction lane of its own length and turning speed, which sasim does not have");
    return os.str();
  }

  std::string sumo_config() {
    std::ostringstream os;
    os << "<configuration>\n    <input>\n"
       << "        <net-file" << attr("value", out_.net_file) << "/>\n"
       << "        <route-files" << attr("value", out_.base + ".rou.xml") << "/>\n"
       << "        <additional-files" << attr("value", out_.base + ".add.xml") << "/>\n"
       << "    </input>\n    <time>\n"
       << "        <begin value=\"0\"/>\n"
       << "        <end" << attr("value", duration_s_) << "/>\n"
       << "        <step-length value=\"1\"/>\n"
       << "    </time>\n";
    if (o_.time_to_teleport_s || !o_.collision_action.empty()) {
      os << "    <processing>\n";
      if (o_.time_to_teleport_s) os << "        <time-to-teleport" << attr("value", *o_.time_to_teleport_s) << "/>\n";
      if (!o_.collision_action.empty())
        os << "        <collision.action" << attr("value", o_.collision_action) << "/>\n";
      os << "    </processing>\n";
    }
    os << "    <random_number>\n        <seed" << attr("value", std::to_string(seed_)) << "/>\n    </random_number>\n"
       << "    <output>\n        <precision" << attr("value", std::to_string(o_.precision)) << "/>\n";
    if (o_.fcd) {
      // 1.15 aborts when `id` is in the attribute list; the id is always written anyway.
      os << "        <fcd-output" << attr("value", out_.fcd_file) << "/>\n"
         << "        <fcd-output.attributes value=\"pos,speed,lane\"/>\n";
    }
    if (o_.tripinfo) {
      os << "        <tripinfo-output" << attr("value", out_.tripinfo_file) << "/>\n"
         << "        <tripinfo-output.write-unfinished value=\"true\"/>\n";
    }
    os << "    </output>\n";
    if (o_.tripinfo) os << "    <emissions>\n        <device.emissions.probability value=\"1\"/>\n    </emissions>\n";
    os << "    <report>\n        <no-step-log value=\"true\"/>\n    </report>\n</configuration>\n";
    return os.str();
  }

  const Scenario& s_;
  const SumoExportOptions& o_;
  SumoExport out_;
  std::uint64_t seed_ = 0;
  double duration_s_ = 0.0;
  std::map<std::string, const LinkSpec*> link_;
  std::map<std::string, const NodeSpec*> node_;
  std::map<std::string, const TurnSpec*> turn_;
  std::map<std::string, std::set<std::string>> successors_;
  std::map<std::string, std::string> node_signal_;
  std::map<std::string, std::set<std::string>> signal_nodes_;
};

/// netconvert's "generated on" comment holds the date and the staging paths; without it the
/// network is the same bytes for the same input.
std::string strip_generated_header(const std::string& text) {
  const auto start = text.find("<!-- generated on");
  if (start == std::string::npos) return text;
  const auto end = text.find("-->", start);
  if (end == std::string::npos) return text;
  std::size_t stop = end + 3;
  while (stop < text.size() && (text[stop] == '\n' || text[stop] == '\r')) ++stop;
  return text.substr(0, start) + text.substr(stop);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A private folder that is removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sasim-sumo-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
      throw std::runtime_error("cannot create a temporary folder: " + std::string(std::strerror(errno)));
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

SumoExport export_sumo(const Scenario& s, const SumoExportOptions& options) { return Exporter(s, options).run(); }

void write_sumo_export(const SumoExport& e, const fs::path& dir, bool build_net) {
  std::string net;
  if (build_net) {
    TempDir stage;
    for (const SumoExportFile& f : e.files) {
      std::ofstream os(stage.path() / f.name, std::ios::binary);
      os << f.content;
      if (!os) throw std::runtime_error((stage.path() / f.name).string() + ": cannot be written");
    }
    std::vector<std::string> argv = e.netconvert_args;
    argv.back() = (stage.path() / argv.back()).string();
    const ProgramRun r = run_program(argv);
    if (r.exit_code != 0)
      throw std::runtime_error("netconvert failed (exit " + std::to_string(r.exit_code) + "):\n" + r.output);
    net = strip_generated_header(read_text(stage.path() / e.net_file));
  }
  try {
    AtomicFileSet files(dir);
    for (const SumoExportFile& f : e.files) files.open(f.name) << f.content;
    if (build_net) files.open(e.net_file) << net;
    files.commit();
  } catch (const std::exception& ex) {
    throw std::runtime_error(dir.string() + ": cannot write the SUMO files: " + ex.what());
  }
}

bool program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path || name.empty()) return false;
  std::stringstream ss(path);
  std::string d;
  while (std::getline(ss, d, ':')) {
    // An empty PATH entry means the current directory.
    const fs::path p = (d.empty() ? fs::path(".") : fs::path(d)) / name;
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0) return true;
  }
  return false;
}

ProgramRun run_program(const std::vector<std::string>& argv) {
  ProgramRun out;
  if (argv.empty()) return out;
  TempDir tmp;
  const fs::path log = tmp.path() / "output";
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  const bool has_home = std::any_of(env_store.begin(), env_store.end(),
                                    [](const std::string& v) { return v.rfind("SUMO_HOME=", 0) == 0; });
  if (!has_home && fs::is_directory("/usr/share/sumo")) env_store.emplace_back("SUMO_HOME=/usr/share/sumo");
  std::vector<char*> envp;
  for (std::string& v : env_store) envp.push_back(v.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (std::string& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, cargv[0], &fa, nullptr, cargv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    out.exit_code = 127;
    out.output = argv[0] + ": cannot be started: " + std::strerror(rc);
    return out;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      out.output = "waitpid failed: " + std::string(std::strerror(errno));
      return out;
    }
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  std::error_code ec;
  if (fs::exists(log, ec)) out.output = read_text(log);
  return out;
}

}  // namespace sasim::sim::io
