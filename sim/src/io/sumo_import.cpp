#include "sim/io/sumo_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

struct XmlFile {
  pugi::xml_document doc;
  std::string path;
  std::string text;

  explicit XmlFile(const fs::path& p) : path(p.string()) {
    const pugi::xml_parse_result r = doc.load_file(p.c_str(), pugi::parse_default | pugi::parse_comments);
    if (!r) throw std::runtime_error(path + ": " + r.description() + " at byte " + std::to_string(r.offset));
  }
  /// 1-based line of a node (pugixml keeps byte offsets only).
  int line(const pugi::xml_node& n) {
    if (text.empty()) {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
    const std::ptrdiff_t off = n.offset_debug();
    if (off < 0) return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + std::min<std::ptrdiff_t>(off, static_cast<std::ptrdiff_t>(text.size())), '\n'));
  }
  SourceLocation at(const pugi::xml_node& n) { return {path, line(n)}; }
};

double attr_d(const pugi::xml_node& n, const char* name, double def) {
  const pugi::xml_attribute a = n.attribute(name);
  return a ? a.as_double(def) : def;
}

/// Parses SUMO's distribution strings such as normc(1,0.1,0.2,2) or a plain number.
bool parse_speed_factor(const std::string& s, VehicleTypeSpec& t) {
  const auto open = s.find('(');
  if (open == std::string::npos) {
    t.speed_factor_mean = std::stod(s);
    t.speed_factor_dev = 0.0;
    return true;
  }
  std::vector<double> v;
  std::stringstream ss(s.substr(open + 1, s.find(')') - open - 1));
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  if (s.rfind("normc", 0) != 0 || v.size() < 2) return false;
  t.speed_factor_mean = v[0];
  t.speed_factor_dev = v[1];
  if (v.size() >= 4) {
    t.speed_factor_min = v[2];
    t.speed_factor_max = v[3];
  }
  return true;
}

class Importer {
 public:
  SumoImport run(const SumoFiles& files) {
    read_net(files.net);
    for (const auto& a : files.additional) read_additional(a);
    for (const auto& r : files.routes) read_routes(r);
    for (auto& [id, sig] : signals_) out_.scenario.signals.push_back(sig);
    if (files.seed) out_.scenario.run.seed = *files.seed;
    if (files.end_s) out_.scenario.run.duration_s = *files.end_s;
    out_.scenario.name = files.net.stem().string();
    out_.scenario.source_file = files.net.string();
    return std::move(out_);
  }

 private:
  void warn(const std::string& s) { out_.warnings.push_back(s); }

  void read_net(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node net = f.doc.child("net");
    if (!net) throw std::runtime_error(f.path + ": not a SUMO network (no <net> element)");
    std::set<std::string> seen_unknown;
    for (const pugi::xml_node& n : net.children()) {
      const std::string tag = n.name();
      if (tag == "junction") {
        if (std::string(n.attribute("type").as_string()) == "internal") continue;
        out_.scenario.nodes.push_back({n.attribute("id").as_string(), attr_d(n, "x", 0), attr_d(n, "y", 0), f.at(n)});
      } else if (tag == "edge") {
        if (n.attribute("function") && std::string(n.attribute("function").as_string()) == "internal") {
          ++internal_edges_;
          continue;
        }
        LinkSpec l;
        l.id = n.attribute("id").as_string();
        l.from_node = n.attribute("from").as_string();
        l.to_node = n.attribute("to").as_string();
        l.where = f.at(n);
        int lanes = 0;
        double len0 = 0;
        for (const pugi::xml_node& ln : n.children("lane")) {
          const double len = attr_d(ln, "length", 0), sp = attr_d(ln, "speed", 13.89);
          if (lanes == 0) {
            len0 = len;
            l.length_m = len;
            l.speed_limit_mps = sp;
          } else {
            if (std::abs(len - len0) > 0.01) warn(l.id + ": lanes differ in length (" + std::to_string(len) + " vs " + std::to_string(len0) + "); using lane 0's");
            if (sp != l.speed_limit_mps) warn(l.id + ": lanes differ in speed limit; using lane 0's");
          }
          const std::string allow = ln.attribute("allow").as_string();
          const std::string disallow = ln.attribute("disallow").as_string();
          if (!allow.empty() && allow.find("passenger") == std::string::npos)
            warn(l.id + "_" + std::to_string(lanes) + ": lane restricted to '" + allow + "'; sasim lets cars use it");
          (void)disallow;
          ++lanes;
        }
        l.lanes = lanes;
        out_.scenario.links.push_back(l);
        link_ids_.insert(l.id);
      } else if (tag == "connection") {
        const std::string from = n.attribute("from").as_string();
        if (!from.empty() && from[0] == ':') continue;  // internal
        ConnectionSpec c;
        c.from_link = from;
        c.to_link = n.attribute("to").as_string();
        c.from_lane = n.attribute("fromLane").as_int();
        c.to_lane = n.attribute("toLane").as_int();
        c.signal = n.attribute("tl").as_string();
        c.signal_index = n.attribute("linkIndex").as_int(-1);
        const std::string dir = n.attribute("dir").as_string("s");
        c.direction = dir.empty() ? 's' : (dir == "L" || dir == "l" ? 'l' : dir == "R" || dir == "r" ? 'r' : dir == "t" ? 't' : 's');
        c.where = f.at(n);
        if (!c.signal.empty() && c.signal_index < 0) c.signal.clear();
        const std::string st = n.attribute("state").as_string();
        if (c.signal.empty() && (st == "m" || st == "=" || st == "w" || st == "s"))
          minor_uncontrolled_.insert(c.from_link + "->" + c.to_link);
        out_.scenario.connections.push_back(c);
      } else if (tag == "tlLogic") {
        read_tl(f, n);
      } else if (tag == "location" || tag == "type" || tag == "roundabout" || tag == "param") {
        continue;
      } else if (seen_unknown.insert(tag).second) {
        warn(f.path + ": <" + tag + "> elements are not represented");
      }
    }
    if (internal_edges_) warn(std::to_string(internal_edges_) + " internal edges ignored: junctions are crossed without internal lanes");
    if (!minor_uncontrolled_.empty())
      warn(std::to_string(minor_uncontrolled_.size()) + " unsignalised minor connections are treated as priority (no yielding)");
  }

  void read_tl(XmlFile& f, const pugi::xml_node& n) {
    SignalSpec s;
    s.id = n.attribute("id").as_string();
    s.where = f.at(n);
    const std::string type = n.attribute("type").as_string("static");
    if (type == "static") {
      s.kind = ControllerKind::fixed_time;
    } else if (type == "actuated") {
      s.kind = ControllerKind::sumo_actuated;
    } else {
      warn(s.id + ": tlLogic type '" + type + "' is run as a static program");
      s.kind = ControllerKind::fixed_time;
    }
    s.offset_s = attr_d(n, "offset", 0);
    for (const pugi::xml_node& p : n.children("param")) {
      const std::string k = p.attribute("key").as_string();
      const double v = p.attribute("value").as_double();
      if (k == "max-gap") s.sumo.max_gap_s = v;
      else if (k == "detector-gap") s.sumo.detector_gap_s = v;
      else if (k == "passing-time") s.sumo.passing_time_s = v;
      else if (k == "coordinated") s.sumo.coordinated = std::string(p.attribute("value").as_string()) == "true";
      else if (k == "cycleTime") s.cycle_s = v;
      else warn(s.id + ": tlLogic param '" + k + "' is ignored");
    }
    for (const pugi::xml_node& p : n.children("phase")) {
      PhaseSpec ph;
      ph.where = f.at(p);
      ph.state = p.attribute("state").as_string();
      ph.duration_s = attr_d(p, "duration", 0);
      ph.min_dur_s = attr_d(p, "minDur", ph.duration_s);
      ph.max_dur_s = attr_d(p, "maxDur", ph.duration_s);
      ph.earliest_end_s = attr_d(p, "earliestEnd", -1);
      ph.latest_end_s = attr_d(p, "latestEnd", -1);
      ph.role = (s.kind == ControllerKind::sumo_actuated && ph.min_dur_s != ph.max_dur_s) ? PhaseRole::actuated : PhaseRole::fixed;
      if (ph.role == PhaseRole::fixed) ph.min_dur_s = ph.max_dur_s = ph.duration_s;
      if (p.attribute("next")) warn(s.id + ": phase 'next' attribute ignored (phases run in order)");
      s.phases.push_back(ph);
    }
    // A program loaded later (additional files) replaces the one in the network, as in SUMO.
    signals_[s.id] = s;
  }

  void read_additional(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node root = f.doc.child("additional");
    if (!root) throw std::runtime_error(f.path + ": no <additional> element");
    for (const pugi::xml_node& n : root.children()) {
      const std::string tag = n.name();
      if (tag == "tlLogic") {
        read_tl(f, n);
      } else if (tag == "inductionLoop" || tag == "e1Detector" || tag == "instantInductionLoop") {
        DetectorSpec d;
        d.id = n.attribute("id").as_string();
        const std::string lane = n.attribute("lane").as_string();
        const auto us = lane.rfind('_');
        d.link = lane.substr(0, us);
        d.lane = us == std::string::npos ? 0 : std::stoi(lane.substr(us + 1));
        d.pos_m = attr_d(n, "pos", 0);
        if (d.pos_m < 0) {
          // Negative positions count from the lane end, as in SUMO.
          for (const LinkSpec& l : out_.scenario.links)
            if (l.id == d.link) d.pos_m += l.length_m;
        }
        d.role = DetectorRole::loop;
        d.where = f.at(n);
        out_.scenario.detectors.push_back(d);
      } else if (tag == "timedEvent") {
        continue;
      } else {
        warn(f.path + ": <" + tag + "> is not represented");
      }
    }
  }

  VehicleTypeSpec default_type() const {
    VehicleTypeSpec t;
    t.id = "DEFAULT_VEHTYPE";
    t.accel = {2.6, 2.6};
    return t;
  }

  const std::string& ensure_type(const std::string& id) {
    if (id.empty() || id == "DEFAULT_VEHTYPE") {
      if (!type_ids_.count("DEFAULT_VEHTYPE")) {
        out_.scenario.vehicle_types.push_back(default_type());
        type_ids_.insert("DEFAULT_VEHTYPE");
      }
      static const std::string def = "DEFAULT_VEHTYPE";
      return def;
    }
    return id;
  }

  void read_routes(const fs::path& p) {
    XmlFile f(p);
    pugi::xml_node root = f.doc.child("routes");
    if (!root) throw std::runtime_error(f.path + ": no <routes> element");
    int anon = 0;
    for (const pugi::xml_node& n : root.children()) {
      const std::string tag = n.name();
      if (tag == "vType") {
        VehicleTypeSpec t = default_type();
        t.id = n.attribute("id").as_string();
        t.where = f.at(n);
        const double a = attr_d(n, "accel", 2.6);
        t.accel = {a, a};
        t.krauss.accel_mps2 = a;
        t.krauss.decel_mps2 = attr_d(n, "decel", 4.5);
        t.krauss.emergency_decel_mps2 = attr_d(n, "emergencyDecel", 9.0);
        t.krauss.apparent_decel_mps2 = attr_d(n, "apparentDecel", t.krauss.decel_mps2);
        t.krauss.sigma = attr_d(n, "sigma", 0.5);
        t.krauss.tau_s = attr_d(n, "tau", 1.0);
        t.krauss.max_speed_mps = attr_d(n, "maxSpeed", 55.56);
        t.length_m = attr_d(n, "length", 5.0);
        t.min_gap_m = attr_d(n, "minGap", 2.5);
        if (n.attribute("speedFactor")) {
          if (!parse_speed_factor(n.attribute("speedFactor").as_string(), t))
            throw std::runtime_error(f.path + ":" + std::to_string(f.line(n)) + ": vType " + t.id + ": unsupported speedFactor");
        }
        if (n.attribute("speedDev")) t.speed_factor_dev = attr_d(n, "speedDev", 0.1);
        const std::string cf = n.attribute("carFollowModel").as_string("Krauss");
        if (cf != "Krauss") warn("vType " + t.id + ": carFollowModel " + cf + " replaced by Krauss");
        out_.scenario.vehicle_types.push_back(t);
        type_ids_.insert(t.id);
      } else if (tag == "route") {
        RouteSpec r;
        r.id = n.attribute("id").as_string();
        r.where = f.at(n);
        std::stringstream ss(n.attribute("edges").as_string());
        std::string e;
        while (ss >> e) r.links.push_back(e);
        out_.scenario.routes.push_back(r);
      } else if (tag == "flow") {
        FlowSpec fl;
        fl.id = n.attribute("id").as_string();
        fl.where = f.at(n);
        fl.type = ensure_type(n.attribute("type").as_string());
        std::string route = n.attribute("route").as_string();
        if (const pugi::xml_node inner = n.child("route")) {
          RouteSpec r;
          r.id = fl.id + "_route" + std::to_string(anon++);
          r.where = f.at(inner);
          std::stringstream ss(inner.attribute("edges").as_string());
          std::string e;
          while (ss >> e) r.links.push_back(e);
          out_.scenario.routes.push_back(r);
          route = r.id;
        }
        if (route.empty()) throw std::runtime_error(f.path + ":" + std::to_string(f.line(n)) + ": flow " + fl.id + " has no route");
        fl.routes.emplace_back(route, 1.0);
        for (const RouteSpec& r : out_.scenario.routes)
          if (r.id == route && !r.links.empty()) fl.from_link = r.links.front();
        fl.begin_s = attr_d(n, "begin", 0);
        fl.end_s = attr_d(n, "end", 86400.0);
        if (n.attribute("number")) fl.number = n.attribute("number").as_llong();
        if (n.attribute("probability")) {
          fl.mode = FlowMode::probability;
          fl.probability_per_s = attr_d(n, "probability", 0);
        } else if (n.attribute("period")) {
          fl.mode = FlowMode::period;
          fl.period_s = attr_d(n, "period", 0);
        } else if (n.attribute("vehsPerHour")) {
          fl.mode = FlowMode::period;
          fl.period_s = std::round(3600000.0 / attr_d(n, "vehsPerHour", 1)) / 1000.0;
        } else {
          throw std::runtime_error(f.path + ":" + std::to_string(f.line(n)) + ": flow " + fl.id + " has no rate");
        }
        for (const char* a : {"departLane", "departPos", "departSpeed", "arrivalPos", "arrivalSpeed"})
          if (n.attribute(a)) warn("flow " + fl.id + ": " + a + " ignored (sasim departs at 5.1 m with speed 0)");
        out_.scenario.flows.push_back(fl);
      } else if (tag == "vehicle") {
        VehicleSpec v;
        v.id = n.attribute("id").as_string();
        v.where = f.at(n);
        v.type = ensure_type(n.attribute("type").as_string());
        v.route = n.attribute("route").as_string();
        if (const pugi::xml_node inner = n.child("route")) {
          RouteSpec r;
          r.id = v.id + "_route";
          r.where = f.at(inner);
          std::stringstream ss(inner.attribute("edges").as_string());
          std::string e;
          while (ss >> e) r.links.push_back(e);
          out_.scenario.routes.push_back(r);
          v.route = r.id;
        }
        v.depart_s = attr_d(n, "depart", 0);
        const std::string dp = n.attribute("departPos").as_string("base");
        if (dp != "base") {
          try {
            v.depart_pos_m = std::stod(dp);
          } catch (const std::exception&) {
            warn("vehicle " + v.id + ": departPos '" + dp + "' replaced by base");
          }
        }
        const std::string ds = n.attribute("departSpeed").as_string("0");
        if (ds == "max" || ds == "desired" || ds == "speedLimit") {
          v.depart_speed_max = true;
        } else {
          try {
            v.depart_speed_mps = std::stod(ds);
          } catch (const std::exception&) {
            warn("vehicle " + v.id + ": departSpeed '" + ds + "' replaced by 0");
          }
        }
        const std::string dl = n.attribute("departLane").as_string("first");
        if (dl != "first" && dl != "free" && dl != "best" && dl != "0") ++depart_lane_notes_;
        out_.scenario.vehicles.push_back(v);
      } else {
        warn(f.path + ": <" + tag + "> is not represented");
      }
    }
    if (depart_lane_notes_) warn(std::to_string(depart_lane_notes_) + " vehicles' departLane replaced by sasim's lane choice");
  }

  int depart_lane_notes_ = 0;
  SumoImport out_;
  std::map<std::string, SignalSpec> signals_;
  std::set<std::string> link_ids_, type_ids_, minor_uncontrolled_;
  int internal_edges_ = 0;
};

}  // namespace

SumoFiles read_sumocfg(const std::filesystem::path& cfg) {
  XmlFile f(cfg);
  const pugi::xml_node root = f.doc.child("configuration");
  if (!root) throw std::runtime_error(f.path + ": no <configuration> element");
  SumoFiles out;
  const fs::path dir = cfg.parent_path();
  auto list = [&](const char* section, const char* key) {
    std::vector<fs::path> v;
    const std::string s = root.child(section).child(key).attribute("value").as_string();
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (!item.empty()) v.push_back(dir / item);
    }
    return v;
  };
  auto nets = list("input", "net-file");
  if (nets.size() != 1) throw std::runtime_error(f.path + ": expected exactly one net-file");
  out.net = nets.front();
  out.routes = list("input", "route-files");
  out.additional = list("input", "additional-files");
  if (const pugi::xml_node s = root.child("random_number").child("seed")) out.seed = s.attribute("value").as_ullong();
  if (const pugi::xml_node e = root.child("time").child("end")) out.end_s = e.attribute("value").as_double();
  return out;
}

SumoImport import_sumo(const SumoFiles& files) { return Importer().run(files); }

}  // namespace sasim::sim::io
