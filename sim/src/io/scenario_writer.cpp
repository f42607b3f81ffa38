#include "sim/io/scenario_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace sasim::sim::io {
namespace {

/// Shortest decimal text that reads back to exactly `x` (TOML accepts it as integer or float).
std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  if (r.ec != std::errc()) throw std::runtime_error("cannot format a number");
  std::string text(buf, r.ptr);
  // Digits alone read back as a TOML integer, which holds no more than 64 bits: a whole number
  // that large (2^63 is written 9223372036854775808) must be marked as a float.
  if (text.find_first_not_of("-0123456789") == std::string::npos && text.size() > 15) text += ".0";
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", c);
          out += esc;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

/// A key as TOML needs it: bare when it only has letters, digits, '_' and '-', else quoted.
std::string key(const std::string& k) {
  const bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  return bare ? k : quoted(k);
}

/// One inline table, built field by field.
class Inline {
 public:
  Inline& str(const char* k, const std::string& v) { return raw(k, quoted(v)); }
  Inline& num(const char* k, double v) { return raw(k, number(v)); }
  Inline& integer(const char* k, std::int64_t v) { return raw(k, std::to_string(v)); }
  Inline& boolean(const char* k, bool v) { return raw(k, v ? "true" : "false"); }
  Inline& strings(const char* k, const std::vector<std::string>& v) {
    std::string a = "[";
    for (std::size_t i = 0; i < v.size(); ++i) a += (i ? ", " : "") + quoted(v[i]);
    return raw(k, a + "]");
  }
  /// A table of name = number pairs, in key order (the order the loader reads them back in).
  Inline& weights(const char* k, std::vector<std::pair<std::string, double>> v) {
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string t = "{ ";
    for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + key(v[i].first) + " = " + number(v[i].second);
    return raw(k, t + (v.empty() ? "}" : " }"));
  }
  Inline& raw(const char* k, const std::string& v) {
    fields_.push_back(std::string(k) + " = " + v);
    return *this;
  }
  std::string text() const {
    std::string out = "{ ";
    for (std::size_t i = 0; i < fields_.size(); ++i) out += (i ? ", " : "") + fields_[i];
    return out + " }";
  }

 private:
  std::vector<std::string> fields_;
};

/// depart_lane as the reader takes it: an integer index or a mode name; nothing for the own choice.
void depart_lane(Inline& t, const DepartLane& d) {
  if (d.mode == DepartLaneMode::index)
    t.integer("depart_lane", d.index);
  else if (d.mode != DepartLaneMode::own)
    t.str("depart_lane", depart_lane_text(d));
}

const char* role_name(PhaseRole r) {
  switch (r) {
    case PhaseRole::fixed:
      return "fixed";
    case PhaseRole::actuated:
      return "actuated";
    case PhaseRole::coordinated:
      return "coordinated";
  }
  return "fixed";
}

const char* controller_name(ControllerKind k) {
  switch (k) {
    case ControllerKind::fixed_time:
      return "fixed_time";
    case ControllerKind::time_gap:
      return "time_gap";
    case ControllerKind::sumo_actuated:
      return "sumo_actuated";
  }
  return "fixed_time";
}

/// Writes `text` as comment lines; long prose lines are wrapped at word boundaries (table rows,
/// which start with '|', are left alone).
void comment(std::ostream& os, const std::string& text) {
  constexpr std::size_t kWidth = 120;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      os << "#\n";
      continue;
    }
    if (line.size() <= kWidth || line.front() == '|') {
      os << "# " << line << '\n';
      continue;
    }
    // Continuation lines keep the indentation of a list item.
    const std::size_t lead = line.find_first_not_of(' ');
    const std::string indent(lead + (line.compare(lead, 2, "- ") == 0 ? 2 : 0), ' ');
    std::istringstream ws(line.substr(lead));
    std::string w;
    std::string current = line.substr(0, lead);
    bool first = true;
    while (ws >> w) {
      if (!first && current.size() + 1 + w.size() > kWidth) {
        os << "# " << current << '\n';
        current = indent + w;
      } else {
        current += (first ? "" : " ") + w;
      }
      first = false;
    }
    os << "# " << current << '\n';
  }
}

template <class T, class F>
void array(std::ostream& os, const char* name, const std::vector<T>& items, F&& row) {
  if (items.empty()) return;
  os << '\n' << name << " = [\n";
  for (const T& item : items) os << "  " << row(item).text() << ",\n";
  os << "]\n";
}

}  // namespace

std::string movement_name(const ConnectionSpec& c) {
  return c.from_link + "_" + std::to_string(c.from_lane) + ">" + c.to_link + "_" + std::to_string(c.to_lane);
}

std::string write_scenario_text(const Scenario& s, const ScenarioWriteOptions& o) {
  std::ostringstream os;
  if (!o.header.empty()) {
    comment(os, o.header);
    os << '\n';
  }
  Inline sc;
  sc.str("name", s.name);
  if (!o.description.empty()) sc.str("description", o.description);
  if (!o.origin.empty()) sc.str("origin", o.origin);
  if (!o.licence.empty()) sc.str("licence", o.licence);
  os << "scenario = " << sc.text() << '\n';
  Inline run;
  run.num("duration_s", s.run.duration_s)
      .integer("seed", static_cast<std::int64_t>(s.run.seed))
      .num("step_s", s.run.step_s);
  if (!s.run.lane_changing) run.boolean("lane_changing", false);
  os << "run = " << run.text() << '\n';

  array(os, "nodes", s.nodes,
        [](const NodeSpec& n) { return Inline().str("id", n.id).num("x_m", n.x_m).num("y_m", n.y_m); });
  array(os, "links", s.links, [](const LinkSpec& l) {
    return Inline()
        .str("id", l.id)
        .str("from", l.from_node)
        .str("to", l.to_node)
        .num("length_m", l.length_m)
        .num("speed_mps", l.speed_limit_mps)
        .integer("lanes", l.lanes);
  });
  array(os, "connections", s.connections, [&](const ConnectionSpec& c) {
    Inline t;
    t.str("from", c.from_link).integer("from_lane", c.from_lane).str("to", c.to_link).integer("to_lane", c.to_lane);
    if (!c.signal.empty()) t.str("signal", c.signal).integer("link_index", c.signal_index);
    t.str("dir", std::string(1, c.direction));
    if (c.via_length_m) t.num("via_length_m", *c.via_length_m);
    if (c.via_speed_mps) t.num("via_speed_mps", *c.via_speed_mps);
    if (c.keep_clear) t.boolean("keep_clear", true);
    if (c.waits_inside) t.boolean("waits_inside", true);
    if (c.via_width_m != ConnectionSpec{}.via_width_m) t.num("via_width_m", c.via_width_m);
    if (!c.crossings.empty()) {
      std::string a = "[";
      for (std::size_t i = 0; i < c.crossings.size(); ++i) {
        const ViaCrossing& x = c.crossings[i];
        if (x.foe < 0 || x.foe >= static_cast<int>(s.connections.size()))
          throw std::invalid_argument("a crossing refers to no connection");
        Inline e;
        e.str("foe", movement_name(s.connections[static_cast<std::size_t>(x.foe)]))
            .num("behind_m", x.behind_m)
            .num("foe_at_m", x.foe_at_m);
        if (x.foe_to_m) e.raw("foe_part_m", "[" + number(x.foe_from_m) + ", " + number(*x.foe_to_m) + "]");
        a += (i ? ", " : "") + e.text();
      }
      t.raw("crossings", a + "]");
    }
    if (!c.yields_to.empty()) {
      std::vector<std::string> names;
      for (int j : c.yields_to) {
        if (j < 0 || j >= static_cast<int>(s.connections.size()))
          throw std::invalid_argument("yields_to refers to no connection");
        names.push_back(movement_name(s.connections[static_cast<std::size_t>(j)]));
      }
      t.strings("yields_to", names);
    }
    return t;
  });
  array(os, "detectors", s.detectors, [](const DetectorSpec& d) {
    Inline t;
    t.str("id", d.id).str("link", d.link).integer("lane", d.lane).num("pos_m", d.pos_m).str("role", to_string(d.role));
    if (!d.signal.empty()) t.str("signal", d.signal);
    if (!d.note.empty()) t.str("note", d.note);
    return t;
  });
  array(os, "vehicle_types", s.vehicle_types, [](const VehicleTypeSpec& v) {
    Inline t;
    t.str("id", v.id);
    if (v.accel.is_fixed())
      t.num("accel_mps2", v.accel.min_mps2);
    else
      t.raw(
          "accel_mps2",
          std::string("[").append(number(v.accel.min_mps2)).append(", ").append(number(v.accel.max_mps2)).append("]"));
    t.num("decel_mps2", v.krauss.decel_mps2)
        .num("emergency_decel_mps2", v.krauss.emergency_decel_mps2)
        .num("apparent_decel_mps2", v.krauss.apparent_decel_mps2)
        .num("sigma", v.krauss.sigma)
        .num("tau_s", v.krauss.tau_s)
        .num("max_speed_mps", v.krauss.max_speed_mps)
        .num("length_m", v.length_m)
        .num("min_gap_m", v.min_gap_m)
        .num("speed_factor_mean", v.speed_factor_mean)
        .num("speed_factor_dev", v.speed_factor_dev)
        .num("speed_factor_min", v.speed_factor_min)
        .num("speed_factor_max", v.speed_factor_max)
        .num("mass_kg", v.body.mass_kg)
        .num("width_m", v.body.width_m)
        .num("height_m", v.body.height_m);
    // Lane-change settings only where they differ from SUMO's defaults, so a scenario without them
    // reads back unchanged.
    if (!v.changes_lanes) t.boolean("lane_changing", false);
    const LaneChangeParams defaults;
    for (const LaneChangeKey& k : kLaneChangeKeys)
      if (v.lane_change.*k.field != defaults.*k.field) t.num(k.key, v.lane_change.*k.field);
    return t;
  });
  array(os, "routes", s.routes, [](const RouteSpec& r) { return Inline().str("id", r.id).strings("links", r.links); });
  array(os, "turns", s.turns, [](const TurnSpec& t) { return Inline().str("at", t.at_link).weights("to", t.to); });
  array(os, "flows", s.flows, [](const FlowSpec& f) {
    Inline t;
    t.str("id", f.id).str("type", f.type).str("from", f.from_link);
    if (f.mode == FlowMode::probability)
      t.num("probability_per_s", f.probability_per_s);
    else
      t.num("period_s", f.period_s);
    t.num("begin_s", f.begin_s);
    if (std::isfinite(f.end_s)) t.num("end_s", f.end_s);
    if (f.number) t.integer("number", *f.number);
    if (f.routes.size() == 1 && f.routes.front().second == 1.0)
      t.str("routes", f.routes.front().first);
    else if (!f.routes.empty())
      t.weights("routes", f.routes);
    depart_lane(t, f.depart_lane);
    if (f.depart_speed_max)
      t.str("depart_speed_mps", "max");
    else if (f.depart_speed_mps != 0.0)
      t.num("depart_speed_mps", f.depart_speed_mps);
    return t;
  });
  array(os, "vehicles", s.vehicles, [](const VehicleSpec& v) {
    Inline t;
    t.str("id", v.id).str("type", v.type).str("route", v.route).num("depart_s", v.depart_s);
    if (v.depart_pos_m != -1.0) t.num("depart_pos_m", v.depart_pos_m);
    if (v.depart_speed_max)
      t.str("depart_speed_mps", "max");
    else if (v.depart_speed_mps != 0.0)
      t.num("depart_speed_mps", v.depart_speed_mps);
    depart_lane(t, v.depart_lane);
    return t;
  });

  for (const SignalSpec& sg : s.signals) {
    os << '\n';
    if (auto it = o.signal_comments.find(sg.id); it != o.signal_comments.end()) comment(os, it->second);
    os << "[[signals]]\nid = " << quoted(sg.id) << "\ncontroller = " << quoted(controller_name(sg.kind))
       << "\ncycle_s = " << number(sg.cycle_s) << "\noffset_s = " << number(sg.offset_s) << '\n';
    // Keys of the other controllers only when they differ from their defaults, so nothing is lost.
    const SignalSpec defaults;
    const bool time_gap = sg.kind == ControllerKind::time_gap, sumo = sg.kind == ControllerKind::sumo_actuated;
    if (time_gap || sg.min_gap_s != defaults.min_gap_s) os << "min_gap_s = " << number(sg.min_gap_s) << '\n';
    if (time_gap || sg.green_end_rule != defaults.green_end_rule)
      os << "green_end_rule = "
         << quoted(sg.green_end_rule == GreenEndRule::gap_timer ? "gap_timer" : "last_vehicle_clears") << '\n';
    if (sumo || sg.sumo.max_gap_s != defaults.sumo.max_gap_s) os << "max_gap_s = " << number(sg.sumo.max_gap_s) << '\n';
    if (sumo || sg.sumo.detector_gap_s != defaults.sumo.detector_gap_s)
      os << "detector_gap_s = " << number(sg.sumo.detector_gap_s) << '\n';
    if (sumo || sg.sumo.passing_time_s != defaults.sumo.passing_time_s)
      os << "passing_time_s = " << number(sg.sumo.passing_time_s) << '\n';
    if (sumo || sg.sumo.coordinated != defaults.sumo.coordinated)
      os << "coordinated = " << (sg.sumo.coordinated ? "true" : "false") << '\n';
    os << "phases = [\n";
    for (const PhaseSpec& p : sg.phases) {
      Inline t;
      t.str("state", p.state).num("duration_s", p.duration_s);
      // Fixed phases read back with min = max = duration; anything else is written out.
      if (p.role != PhaseRole::fixed || p.min_dur_s != p.duration_s || p.max_dur_s != p.duration_s)
        t.num("min_s", p.min_dur_s).num("max_s", p.max_dur_s);
      t.str("role", role_name(p.role));
      if (!p.actuators.empty()) t.strings("actuators", p.actuators);
      if (p.earliest_end_s >= 0) t.num("earliest_end_s", p.earliest_end_s);
      if (p.latest_end_s >= 0) t.num("latest_end_s", p.latest_end_s);
      os << "  " << t.text() << ",\n";
    }
    os << "]\n";
  }
  return os.str();
}

void write_scenario_file(const Scenario& s, const std::filesystem::path& path, const ScenarioWriteOptions& options) {
  const std::string text = write_scenario_text(s, options);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot be written");
    out << text;
    out.close();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace sasim::sim::io
