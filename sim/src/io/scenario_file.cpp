#include "sim/io/scenario_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <toml++/toml.h>

namespace sasim::sim::io {
namespace {

std::vector<ScenarioIssue> one_issue(const std::string& file, int line, const std::string& field,
                                     const std::string& msg) {
  ScenarioIssue i;
  i.where.file = file;
  i.where.line = line;
  i.field = field;
  i.message = msg;
  return {i};
}

std::string join_issues(const std::vector<ScenarioIssue>& issues) {
  std::string out;
  for (const ScenarioIssue& i : issues) {
    if (!out.empty()) out += '\n';
    out += to_string(i);
  }
  return out;
}

/// Reads one TOML table into a spec, recording problems instead of throwing so that a user
/// sees every mistake of a file in one go.
class Reader {
 public:
  Reader(std::string file, std::vector<ScenarioIssue>& issues) : file_(std::move(file)), issues_(issues) {}

  SourceLocation at(const toml::node& n) const { return {file_, static_cast<int>(n.source().begin.line)}; }

  void issue(const toml::node& n, const std::string& field, const std::string& msg) {
    issues_.push_back({at(n), field, msg});
  }

  /// Flags keys of `t` not in `known`: a misspelt field would otherwise be silently ignored.
  void only(const toml::table& t, const std::string& path, std::initializer_list<const char*> known) {
    std::set<std::string> k(known.begin(), known.end());
    for (const auto& [key, value] : t) {
      if (!k.count(std::string(key.str())))
        issue(value, path.empty() ? std::string(key.str()) : path + "." + std::string(key.str()), "unknown field");
    }
  }

  double num(const toml::table& t, const std::string& path, const char* key, double def, bool required = false) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) issues_.push_back({at(t), path + "." + key, "is required"});
      return def;
    }
    if (auto v = n->value<double>()) return *v;
    issue(*n, path + "." + key, "expected a number");
    return def;
  }

  std::int64_t integer(const toml::table& t, const std::string& path, const char* key, std::int64_t def) {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (n->is_integer()) return n->as_integer()->get();
    issue(*n, path + "." + key, "expected an integer");
    return def;
  }

  /// An integer that must fit the simulator's int indices (lanes, movement indices).
  int index(const toml::table& t, const std::string& path, const char* key, int def) {
    const std::int64_t v = integer(t, path, key, def);
    if (v < -1'000'000 || v > 1'000'000) {
      issue(*t.get(key), path + "." + key, "is out of range: " + std::to_string(v));
      return def;
    }
    return static_cast<int>(v);
  }

  std::string str(const toml::table& t, const std::string& path, const char* key, const std::string& def,
                  bool required = false) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) issues_.push_back({at(t), path + "." + key, "is required"});
      return def;
    }
    if (auto v = n->value<std::string>()) return *v;
    issue(*n, path + "." + key, "expected a string");
    return def;
  }

  bool boolean(const toml::table& t, const std::string& path, const char* key, bool def) {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (auto v = n->value<bool>()) return *v;
    issue(*n, path + "." + key, "expected true or false");
    return def;
  }

  std::vector<std::string> strings(const toml::table& t, const std::string& path, const char* key) {
    std::vector<std::string> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) {
      issue(*n, path + "." + key, "expected an array of strings");
      return out;
    }
    for (const toml::node& e : *a) {
      if (auto v = e.value<std::string>()) {
        out.push_back(*v);
      } else {
        issue(e, path + "." + key, "expected a string");
      }
    }
    return out;
  }

  /// Iterates an array of tables `key` of `root`, calling f(table, path) for each.
  template <class F>
  void each(const toml::table& root, const char* key, F&& f) {
    const toml::node* n = root.get(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) {
      issue(*n, key, "expected an array of tables ([[" + std::string(key) + "]])");
      return;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string path = std::string(key) + "[" + std::to_string(i) + "]";
      if (const toml::table* t = e.as_table()) {
        f(*t, path);
      } else {
        issue(e, path, "expected a table");
      }
    }
  }

 private:
  std::string file_;
  std::vector<ScenarioIssue>& issues_;
};

Scenario parse(const toml::table& root, const std::string& file) {
  std::vector<ScenarioIssue> issues;
  Reader r(file, issues);
  std::vector<std::pair<std::size_t, double>> by_distance;  // detector index, distance to the stop line
  Scenario s;
  s.source_file = file;
  r.only(root, "",
         {"scenario", "run", "nodes", "links", "connections", "signals", "detectors", "vehicle_types", "routes",
          "turns", "flows", "vehicles"});
  for (const char* key : {"scenario", "run"})
    if (const toml::node* n = root.get(key); n && !n->is_table())
      r.issue(*n, key, "expected a table ([" + std::string(key) + "])");
  if (const toml::table* t = root["scenario"].as_table()) {
    r.only(*t, "scenario", {"name", "description", "origin", "licence"});
    s.name = r.str(*t, "scenario", "name", "");
  }
  if (s.name.empty()) s.name = std::filesystem::path(file).stem().string();
  if (const toml::table* t = root["run"].as_table()) {
    r.only(*t, "run", {"duration_s", "seed", "step_s", "lane_changing"});
    s.run.where = r.at(*t);
    if (const toml::node* d = t->get("duration_s")) s.run.where = r.at(*d);
    s.run.duration_s = r.num(*t, "run", "duration_s", s.run.duration_s);
    const std::int64_t seed = r.integer(*t, "run", "seed", static_cast<std::int64_t>(s.run.seed));
    if (seed < 0) r.issue(*t->get("seed"), "run.seed", "must not be negative");
    s.run.seed = static_cast<std::uint64_t>(seed);
    s.run.step_s = r.num(*t, "run", "step_s", 1.0);
    s.run.lane_changing = r.boolean(*t, "run", "lane_changing", s.run.lane_changing);
  }
  r.each(root, "nodes", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"id", "x_m", "y_m"});
    s.nodes.push_back({r.str(t, p, "id", "", true), r.num(t, p, "x_m", 0), r.num(t, p, "y_m", 0), r.at(t)});
  });
  r.each(root, "links", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"id", "from", "to", "length_m", "speed_mps", "lanes"});
    LinkSpec l;
    l.id = r.str(t, p, "id", "", true);
    l.from_node = r.str(t, p, "from", "", true);
    l.to_node = r.str(t, p, "to", "", true);
    l.length_m = r.num(t, p, "length_m", 0, true);
    l.speed_limit_mps = r.num(t, p, "speed_mps", 0, true);
    l.lanes = r.index(t, p, "lanes", 1);
    l.where = r.at(t);
    s.links.push_back(l);
  });
  // Movement references "<from link>_<lane>><to link>_<lane>", resolved once all connections are read.
  struct YieldRefs {
    std::size_t connection;
    std::string path;
    const toml::node* at;
    std::vector<std::string> refs;
  };
  std::vector<YieldRefs> yield_refs;
  // Crossings name their foe the same way; resolved with the yields.
  struct CrossingRef {
    std::size_t connection;
    std::size_t crossing;
    std::string path;
    const toml::node* at;
    std::string foe;
  };
  std::vector<CrossingRef> crossing_refs;
  r.each(root, "connections", [&](const toml::table& t, const std::string& p) {
    r.only(t, p,
           {"from", "from_lane", "to", "to_lane", "signal", "link_index", "dir", "yields_to", "via_length_m",
            "via_speed_mps", "keep_clear", "waits_inside", "via_width_m", "crossings"});
    ConnectionSpec c;
    c.from_link = r.str(t, p, "from", "", true);
    c.from_lane = r.index(t, p, "from_lane", 0);
    c.to_link = r.str(t, p, "to", "", true);
    c.to_lane = r.index(t, p, "to_lane", 0);
    c.signal = r.str(t, p, "signal", "");
    c.signal_index = r.index(t, p, "link_index", -1);
    const std::string dir = r.str(t, p, "dir", "s");
    if (dir.size() != 1 || std::string("srlt").find(dir[0]) == std::string::npos)
      r.issue(t, p + ".dir", "must be one of s, r, l, t");
    c.direction = dir.empty() ? 's' : dir[0];
    if (t.contains("via_length_m")) c.via_length_m = r.num(t, p, "via_length_m", 0);
    if (t.contains("via_speed_mps")) c.via_speed_mps = r.num(t, p, "via_speed_mps", 0);
    c.keep_clear = r.boolean(t, p, "keep_clear", false);
    c.waits_inside = r.boolean(t, p, "waits_inside", false);
    c.via_width_m = r.num(t, p, "via_width_m", c.via_width_m);
    c.where = r.at(t);
    if (const toml::node* xs = t.get("crossings")) {
      const toml::array* a = xs->as_array();
      if (!a) r.issue(*xs, p + ".crossings", "expected an array of tables { foe, behind_m, foe_at_m }");
      for (std::size_t i = 0; a && i < a->size(); ++i) {
        const std::string q = p + ".crossings[" + std::to_string(i) + "]";
        const toml::table* x = a->get(i)->as_table();
        if (!x) {
          r.issue(*a->get(i), q, "expected a table { foe, behind_m, foe_at_m }");
          continue;
        }
        r.only(*x, q, {"foe", "behind_m", "foe_at_m", "foe_part_m"});
        ViaCrossing vc;
        vc.behind_m = r.num(*x, q, "behind_m", 0, true);
        vc.foe_at_m = r.num(*x, q, "foe_at_m", 0, true);
        if (const toml::node* part = x->get("foe_part_m")) {
          const toml::array* pa = part->as_array();
          const auto from = pa && pa->size() == 2 ? pa->get(0)->value<double>() : std::nullopt;
          const auto to = pa && pa->size() == 2 ? pa->get(1)->value<double>() : std::nullopt;
          if (!from || !to)
            r.issue(*part, q + ".foe_part_m", "expected [from, to] in metres along the foe's via");
          else {
            vc.foe_from_m = *from;
            vc.foe_to_m = *to;
          }
        }
        crossing_refs.push_back(
            {s.connections.size(), c.crossings.size(), q + ".foe", x, r.str(*x, q, "foe", "", true)});
        c.crossings.push_back(vc);
      }
    }
    if (const toml::node* y = t.get("yields_to"))
      yield_refs.push_back({s.connections.size(), p + ".yields_to", y, r.strings(t, p, "yields_to")});
    s.connections.push_back(c);
  });
  {
    std::map<std::tuple<std::string, int, std::string, int>, int> by_lanes;
    for (std::size_t i = 0; i < s.connections.size(); ++i) {
      const ConnectionSpec& c = s.connections[i];
      by_lanes.emplace(std::make_tuple(c.from_link, c.from_lane, c.to_link, c.to_lane), static_cast<int>(i));
    }
    // A lane is named <link>_<index>; the index follows the last underscore.
    auto split_lane = [](const std::string& lane, std::string& link, int& index) {
      const auto us = lane.rfind('_');
      if (us == std::string::npos || us == 0 || us + 1 == lane.size()) return false;
      if (lane.find_first_not_of("0123456789", us + 1) != std::string::npos || lane.size() - us - 1 > 6) return false;
      link = lane.substr(0, us);
      index = std::stoi(lane.substr(us + 1));
      return true;
    };
    // The connection a movement name refers to, or -1 with the problem recorded.
    const auto movement = [&](const std::string& ref, const toml::node& at, const std::string& path) {
      const auto gt = ref.rfind('>');
      std::string from, to;
      int from_lane = 0, to_lane = 0;
      if (gt == std::string::npos || !split_lane(ref.substr(0, gt), from, from_lane) ||
          !split_lane(ref.substr(gt + 1), to, to_lane)) {
        r.issue(at, path, "'" + ref + "' is not a movement <from link>_<lane>><to link>_<lane>");
        return -1;
      }
      auto it = by_lanes.find({from, from_lane, to, to_lane});
      if (it == by_lanes.end()) {
        r.issue(at, path, "no connection '" + ref + "'");
        return -1;
      }
      return it->second;
    };
    for (const YieldRefs& y : yield_refs)
      for (const std::string& ref : y.refs)
        if (const int c = movement(ref, *y.at, y.path); c >= 0) s.connections[y.connection].yields_to.push_back(c);
    for (const CrossingRef& x : crossing_refs) {
      if (x.foe.empty()) continue;  // already reported as required
      if (const int c = movement(x.foe, *x.at, x.path); c >= 0)
        s.connections[x.connection].crossings[x.crossing].foe = c;
    }
  }
  r.each(root, "detectors", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"id", "link", "lane", "pos_m", "distance_to_stopline_m", "role", "signal", "note"});
    DetectorSpec d;
    d.id = r.str(t, p, "id", "", true);
    d.link = r.str(t, p, "link", "", true);
    d.lane = r.index(t, p, "lane", 0);
    d.where = r.at(t);
    const bool has_pos = t.contains("pos_m"), has_dist = t.contains("distance_to_stopline_m");
    if (has_pos == has_dist) r.issue(t, p + ".pos_m", "give exactly one of pos_m and distance_to_stopline_m");
    d.pos_m = r.num(t, p, "pos_m", 0);
    if (has_dist) {
      // Resolved against the link length once links are known (below).
      by_distance.emplace_back(s.detectors.size(), r.num(t, p, "distance_to_stopline_m", 0));
    }
    const std::string role = r.str(t, p, "role", "loop");
    if (role == "loop")
      d.role = DetectorRole::loop;
    else if (role == "stop_bar")
      d.role = DetectorRole::stop_bar;
    else if (role == "actuator")
      d.role = DetectorRole::actuator;
    else if (role == "counter")
      d.role = DetectorRole::counter;
    else
      r.issue(t, p + ".role", "must be one of loop, stop_bar, actuator, counter; got '" + role + "'");
    d.signal = r.str(t, p, "signal", "");
    d.note = r.str(t, p, "note", "");
    s.detectors.push_back(d);
  });
  r.each(root, "signals", [&](const toml::table& t, const std::string& p) {
    r.only(t, p,
           {"id", "controller", "cycle_s", "offset_s", "min_gap_s", "green_end_rule", "max_gap_s", "detector_gap_s",
            "passing_time_s", "coordinated", "phases"});
    SignalSpec sg;
    sg.id = r.str(t, p, "id", "", true);
    sg.where = r.at(t);
    const std::string kind = r.str(t, p, "controller", "fixed_time");
    if (kind == "fixed_time")
      sg.kind = ControllerKind::fixed_time;
    else if (kind == "time_gap")
      sg.kind = ControllerKind::time_gap;
    else if (kind == "sumo_actuated")
      sg.kind = ControllerKind::sumo_actuated;
    else
      r.issue(t, p + ".controller", "must be one of fixed_time, time_gap, sumo_actuated; got '" + kind + "'");
    sg.cycle_s = r.num(t, p, "cycle_s", 0);
    sg.offset_s = r.num(t, p, "offset_s", 0);
    sg.min_gap_s = r.num(t, p, "min_gap_s", 3.0);
    const std::string rule = r.str(t, p, "green_end_rule", "last_vehicle_clears");
    if (rule == "last_vehicle_clears")
      sg.green_end_rule = GreenEndRule::last_vehicle_clears;
    else if (rule == "gap_timer")
      sg.green_end_rule = GreenEndRule::gap_timer;
    else
      r.issue(t, p + ".green_end_rule", "must be last_vehicle_clears or gap_timer");
    sg.sumo.max_gap_s = r.num(t, p, "max_gap_s", 3.0);
    sg.sumo.detector_gap_s = r.num(t, p, "detector_gap_s", 2.0);
    sg.sumo.passing_time_s = r.num(t, p, "passing_time_s", 1.9);
    sg.sumo.coordinated = r.boolean(t, p, "coordinated", false);
    r.each(t, "phases", [&](const toml::table& pt, const std::string& pp0) {
      const std::string pp = p + "." + pp0;
      r.only(pt, pp, {"state", "duration_s", "min_s", "max_s", "role", "actuators", "earliest_end_s", "latest_end_s"});
      PhaseSpec ph;
      ph.where = r.at(pt);
      ph.state = r.str(pt, pp, "state", "", true);
      ph.duration_s = r.num(pt, pp, "duration_s", 0);
      ph.min_dur_s = r.num(pt, pp, "min_s", ph.duration_s);
      ph.max_dur_s = r.num(pt, pp, "max_s", ph.duration_s);
      const bool ranged = pt.contains("min_s") || pt.contains("max_s");
      const std::string role = r.str(pt, pp, "role", ranged ? "actuated" : "fixed");
      if (role == "fixed")
        ph.role = PhaseRole::fixed;
      else if (role == "actuated")
        ph.role = PhaseRole::actuated;
      else if (role == "coordinated")
        ph.role = PhaseRole::coordinated;
      else
        r.issue(pt, pp + ".role", "must be fixed, actuated or coordinated; got '" + role + "'");
      if (ph.role != PhaseRole::fixed && ph.duration_s == 0) ph.duration_s = ph.min_dur_s;
      ph.actuators = r.strings(pt, pp, "actuators");
      ph.earliest_end_s = r.num(pt, pp, "earliest_end_s", -1);
      ph.latest_end_s = r.num(pt, pp, "latest_end_s", -1);
      sg.phases.push_back(ph);
    });
    s.signals.push_back(sg);
  });
  r.each(root, "vehicle_types", [&](const toml::table& t, const std::string& p) {
    r.only(t, p,
           {"id",
            "accel_mps2",
            "decel_mps2",
            "emergency_decel_mps2",
            "apparent_decel_mps2",
            "sigma",
            "tau_s",
            "max_speed_mps",
            "length_m",
            "min_gap_m",
            "speed_factor_mean",
            "speed_factor_dev",
            "speed_factor_min",
            "speed_factor_max",
            "mass_kg",
            "width_m",
            "height_m",
            "lane_changing",
            "lc_strategic",
            "lc_cooperative",
            "lc_speed_gain",
            "lc_keep_right",
            "lc_assertive",
            "lc_lookahead_left",
            "lc_speed_gain_right",
            "lc_keep_right_acceptance_time_s",
            "lc_overtake_delta_speed_factor",
            "lc_cooperative_speed"});
    VehicleTypeSpec v;
    v.id = r.str(t, p, "id", "", true);
    v.where = r.at(t);
    if (const toml::array* a = t["accel_mps2"].as_array()) {
      if (a->size() != 2 || !a->get(0)->value<double>() || !a->get(1)->value<double>()) {
        r.issue(*a, p + ".accel_mps2", "expected a number or a [min, max] range");
      } else {
        v.accel = {*a->get(0)->value<double>(), *a->get(1)->value<double>()};
      }
    } else {
      const double a0 = r.num(t, p, "accel_mps2", v.krauss.max_accel_mps2);
      v.accel = {a0, a0};
    }
    v.krauss.max_accel_mps2 = v.accel.min_mps2;
    v.krauss.decel_mps2 = r.num(t, p, "decel_mps2", v.krauss.decel_mps2);
    v.krauss.emergency_decel_mps2 = r.num(t, p, "emergency_decel_mps2", v.krauss.emergency_decel_mps2);
    v.krauss.apparent_decel_mps2 = r.num(t, p, "apparent_decel_mps2", v.krauss.decel_mps2);
    v.krauss.sigma = r.num(t, p, "sigma", v.krauss.sigma);
    v.krauss.tau_s = r.num(t, p, "tau_s", v.krauss.tau_s);
    v.krauss.max_speed_mps = r.num(t, p, "max_speed_mps", v.krauss.max_speed_mps);
    v.length_m = r.num(t, p, "length_m", v.length_m);
    v.min_gap_m = r.num(t, p, "min_gap_m", v.min_gap_m);
    v.speed_factor_mean = r.num(t, p, "speed_factor_mean", v.speed_factor_mean);
    v.speed_factor_dev = r.num(t, p, "speed_factor_dev", v.speed_factor_dev);
    v.speed_factor_min = r.num(t, p, "speed_factor_min", v.speed_factor_min);
    v.speed_factor_max = r.num(t, p, "speed_factor_max", v.speed_factor_max);
    v.body.mass_kg = r.num(t, p, "mass_kg", v.body.mass_kg);
    v.body.width_m = r.num(t, p, "width_m", v.body.width_m);
    v.body.height_m = r.num(t, p, "height_m", v.body.height_m);
    v.changes_lanes = r.boolean(t, p, "lane_changing", v.changes_lanes);
    for (const LaneChangeKey& k : kLaneChangeKeys) v.lane_change.*k.field = r.num(t, p, k.key, v.lane_change.*k.field);
    s.vehicle_types.push_back(v);
  });
  r.each(root, "routes", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"id", "links"});
    s.routes.push_back({r.str(t, p, "id", "", true), r.strings(t, p, "links"), r.at(t)});
  });
  r.each(root, "turns", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"at", "to"});
    TurnSpec ts;
    ts.at_link = r.str(t, p, "at", "", true);
    ts.where = r.at(t);
    if (const toml::table* to = t["to"].as_table()) {
      for (const auto& [k, v] : *to) {
        if (auto f = v.value<double>())
          ts.to.emplace_back(std::string(k.str()), *f);
        else
          r.issue(v, p + ".to." + std::string(k.str()), "expected a number");
      }
    } else {
      r.issue(t, p + ".to", "expected a table of link = fraction");
    }
    s.turns.push_back(ts);
  });
  // departSpeed: a number or "max" (the highest safe speed up to the lane's limit).
  auto depart_speed = [&](const toml::table& t, const std::string& p, double& speed_mps, bool& max) {
    if (const toml::node* n = t.get("depart_speed_mps"); n && n->is_string()) {
      if (*n->value<std::string>() == "max")
        max = true;
      else
        r.issue(*n, p + ".depart_speed_mps", "expected a number or \"max\"");
    } else {
      speed_mps = r.num(t, p, "depart_speed_mps", 0);
    }
  };
  // departLane: a lane index or a mode name, as SUMO writes it.
  auto depart_lane = [&](const toml::table& t, const std::string& p) {
    DepartLane d;
    const toml::node* n = t.get("depart_lane");
    if (!n) return d;
    std::optional<DepartLane> got;
    if (n->is_integer()) {
      const std::int64_t i = *n->value<std::int64_t>();
      if (i >= 0 && i <= std::numeric_limits<int>::max()) got = DepartLane{DepartLaneMode::index, static_cast<int>(i)};
    } else if (n->is_string()) {
      got = parse_depart_lane(*n->value<std::string>());
    }
    if (got)
      d = *got;
    else
      r.issue(*n, p + ".depart_lane",
              "expected a lane index (0 = rightmost) or one of first, free, best, random, allowed");
    return d;
  };
  r.each(root, "flows", [&](const toml::table& t, const std::string& p) {
    r.only(t, p,
           {"id", "type", "from", "probability_per_s", "period_s", "vehs_per_hour", "begin_s", "end_s", "number",
            "routes", "depart_lane", "depart_speed_mps"});
    FlowSpec f;
    f.id = r.str(t, p, "id", "", true);
    f.type = r.str(t, p, "type", "", true);
    f.from_link = r.str(t, p, "from", "", true);
    f.where = r.at(t);
    const int modes = t.contains("probability_per_s") + t.contains("period_s") + t.contains("vehs_per_hour");
    if (modes != 1) r.issue(t, p, "give exactly one of probability_per_s, period_s, vehs_per_hour");
    if (t.contains("probability_per_s")) {
      f.mode = FlowMode::probability;
      f.probability_per_s = r.num(t, p, "probability_per_s", 0);
    } else if (t.contains("period_s")) {
      f.mode = FlowMode::period;
      f.period_s = r.num(t, p, "period_s", 0);
    } else if (t.contains("vehs_per_hour")) {
      f.mode = FlowMode::period;
      const double vph = r.num(t, p, "vehs_per_hour", 0);
      if (!(vph > 0)) r.issue(*t.get("vehs_per_hour"), p + ".vehs_per_hour", "must be positive");
      // SUMO stores the headway in whole milliseconds.
      f.period_s = vph > 0 ? std::round(3600000.0 / vph) / 1000.0 : 0.0;
    }
    f.begin_s = r.num(t, p, "begin_s", 0);
    f.end_s = r.num(t, p, "end_s", std::numeric_limits<double>::infinity());
    if (t.contains("number")) f.number = r.integer(t, p, "number", 0);
    if (const toml::node* rn = t.get("routes")) {
      if (const toml::table* rt = rn->as_table()) {
        for (const auto& [k, v] : *rt) {
          if (auto w = v.value<double>())
            f.routes.emplace_back(std::string(k.str()), *w);
          else
            r.issue(v, p + ".routes." + std::string(k.str()), "expected a weight");
        }
      } else if (rn->is_string()) {
        f.routes.emplace_back(*rn->value<std::string>(), 1.0);
      } else {
        r.issue(*rn, p + ".routes", "expected a route id or a table of route = weight");
      }
    }
    f.depart_lane = depart_lane(t, p);
    depart_speed(t, p, f.depart_speed_mps, f.depart_speed_max);
    s.flows.push_back(f);
  });
  r.each(root, "vehicles", [&](const toml::table& t, const std::string& p) {
    r.only(t, p, {"id", "type", "route", "depart_s", "depart_pos_m", "depart_speed_mps", "depart_lane"});
    VehicleSpec v;
    v.id = r.str(t, p, "id", "", true);
    v.type = r.str(t, p, "type", "", true);
    v.route = r.str(t, p, "route", "", true);
    v.depart_s = r.num(t, p, "depart_s", 0);
    v.depart_pos_m = r.num(t, p, "depart_pos_m", -1);
    depart_speed(t, p, v.depart_speed_mps, v.depart_speed_max);
    v.depart_lane = depart_lane(t, p);
    v.where = r.at(t);
    s.vehicles.push_back(v);
  });
  // Detectors given by distance to the stop line.
  for (const auto& [index, dist] : by_distance) {
    DetectorSpec& d = s.detectors[index];
    d.pos_m = std::numeric_limits<double>::quiet_NaN();
    for (const LinkSpec& l : s.links)
      if (l.id == d.link) d.pos_m = l.length_m - dist;
  }
  if (!issues.empty()) throw ScenarioError(std::move(issues));
  std::vector<ScenarioIssue> problems = validate(s);
  if (!problems.empty()) throw ScenarioError(std::move(problems));
  return s;
}

Scenario parse_text(const std::string& text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(
        one_issue(name, static_cast<int>(e.source().begin.line), "syntax", std::string(e.description())));
  }
  return parse(root, name);
}

}  // namespace

ScenarioError::ScenarioError(std::vector<ScenarioIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

Scenario load_scenario_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(one_issue(path.string(), 0, "file", "cannot be read"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_text(ss.str(), path.string());
}

Scenario load_scenario_text(const std::string& text, const std::string& name) { return parse_text(text, name); }

}  // namespace sasim::sim::io
