#include "sim/io/sumo_import.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/junction_conflict.h"

namespace sasim::sim::io {
namespace {

namespace fs = std::filesystem;

/// An element as a user finds it in the file: its tag and its id (or index) attribute.
std::string element(const pugi::xml_node& n) {
  std::string s = "<" + std::string(n.name());
  for (const char* key : {"id", "index"})
    if (const pugi::xml_attribute a = n.attribute(key)) {
      s += " " + std::string(key) + "=\"" + a.as_string() + "\"";
      break;
    }
  return s + ">";
}

struct XmlFile {
  pugi::xml_document doc;
  std::string path;
  std::vector<std::ptrdiff_t> line_starts;  // byte offset of every line, for line numbers

  explicit XmlFile(const fs::path& p) : path(p.string()) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(path + ":0: file: cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    line_starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts.push_back(static_cast<std::ptrdiff_t>(i + 1));
    const pugi::xml_parse_result r =
        doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_comments);
    if (!r) throw std::runtime_error(path + ":" + std::to_string(line_at(r.offset)) + ": XML: " + r.description());
  }
  /// 1-based line of a byte offset.
  int line_at(std::ptrdiff_t off) const {
    return static_cast<int>(std::upper_bound(line_starts.begin(), line_starts.end(), std::max<std::ptrdiff_t>(off, 0)) -
                            line_starts.begin());
  }
  /// 1-based line of a node (pugixml keeps byte offsets only).
  int line(const pugi::xml_node& n) const {
    const std::ptrdiff_t off = n.offset_debug();
    if (off < 0) return 0;
    return line_at(off);
  }
  /// `file:line: ` of the document's root element, for problems with the file as a whole.
  std::string top() const {
    const pugi::xml_node root = doc.document_element();
    return path + ":" + std::to_string(root ? line(root) : 1) + ": ";
  }
  SourceLocation at(const pugi::xml_node& n) const { return {path, line(n), element(n)}; }
  /// `file:line: <tag id="...">` of a node, the prefix of every message about it.
  std::string where(const pugi::xml_node& n) const { return path + ":" + std::to_string(line(n)) + ": " + element(n); }
};

double attr_d(const pugi::xml_node& n, const char* name, double def) {
  const pugi::xml_attribute a = n.attribute(name);
  return a ? a.as_double(def) : def;
}

/// A SUMO shape attribute, "x,y[,z] x,y[,z] ...", as points in the plane (z is not needed).
std::vector<Point2> shape_points(const std::string& text) {
  std::vector<Point2> out;
  std::istringstream in(text);
  for (std::string p; in >> p;) {
    const auto comma = p.find(',');
    if (comma == std::string::npos) continue;
    const auto second = p.find(',', comma + 1);
    out.push_back(
        {std::strtod(p.substr(0, comma).c_str(), nullptr),
         std::strtod(p.substr(comma + 1, second == std::string::npos ? std::string::npos : second - comma - 1).c_str(),
                     nullptr)});
  }
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string w; ss >> w;) out.push_back(w);
  return out;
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

/// SUMO's vehicle classes: a lane is usable by cars unless its allow list omits them or its
/// disallow list names them.
bool permits_passenger(const std::string& allow, const std::string& disallow) {
  const auto has = [](const std::string& list, const char* cls) {
    for (const std::string& w : words(list))
      if (w == cls) return true;
    return false;
  };
  if (!allow.empty() && !has(allow, "passenger") && !has(allow, "all")) return false;
  return !has(disallow, "passenger") && !has(disallow, "all");
}

/// Signal state of movement `index` in a phase; 0 when the index lies outside the state string
/// (a broken file: validation reports it).
char state_at(const PhaseSpec& ph, int index) {
  return index >= 0 && static_cast<std::size_t>(index) < ph.state.size() ? ph.state[static_cast<std::size_t>(index)]
                                                                         : '\0';
}

bool is_transition(const std::string& state) { return state.find_first_of("yYu") != std::string::npos; }
bool has_green(const std::string& state) { return state.find_first_of("Gg") != std::string::npos; }

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
std::string fmt_m(double x) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << x;
  return os.str();
}

/// `file:line: <element>: ` of a location read from XML.
std::string where_of(const SourceLocation& w) {
  return w.file + ":" + std::to_string(w.line) + ": " + (w.element.empty() ? std::string() : w.element + ": ");
}

/// A list of names, shortened after `max` entries.
std::string listing(const std::vector<std::string>& v, std::size_t max = 12) {
  std::string out;
  for (std::size_t i = 0; i < v.size() && i < max; ++i) out += (i ? ", " : "") + v[i];
  if (v.size() > max) out += ", ... (" + std::to_string(v.size()) + " in all)";
  return out;
}

/// One intersection of the actuation settings file.
struct CfgLoop {
  std::string id, lane;
  double pos = 0.0;
  SourceLocation where;
};
struct CfgPhase {
  std::string state;
  double duration_s = 0, min_s = 0, max_s = 0;
  std::vector<std::string> loops;
  SourceLocation where;
};
struct CfgIntersection {
  std::string id;
  int no = -1;
  double offset_s = 0, cycle_s = 0, extension_s = 0, gap_s = 3;
  std::vector<CfgPhase> phases;
  SourceLocation where;
};

/// One of SUMO's internal lanes: its geometry (for crossing points) and speed limit.
struct InternalLane {
  ViaGeometry geometry;
  double speed_mps = 13.89;
};

struct JunctionData {
  std::vector<std::string> int_lanes;  // request index -> first internal lane SUMO lists for it
  std::vector<std::string> responses;  // request index -> response bits (rightmost: link 0)
  std::vector<char> conts;             // request index -> its cont attribute (an internal junction)
  std::vector<std::string> foes;       // request index -> foe bits (whose internal lanes it may meet)
};

class Importer {
 public:
  explicit Importer(const SumoImportOptions& o) : opt_(o) {}

  SumoImport run(const SumoFiles& files) {
    read_net(files.net);
    for (const auto& a : files.additional) read_additional(a);
    for (const auto& r : files.routes) read_routes(r);
    if (files.flows.has_value() != files.turns.has_value())
      throw std::runtime_error("jtrrouter flows and turn ratios go together: give both");
    if (files.flows) {
      read_flows(*files.flows);
      read_turns(*files.turns);
    }
    if (files.signals) read_signal_settings(*files.signals);
    for (const std::string& id : opt_.time_gap_signals)
      if (id != "all" && !signals_.count(id))
        throw std::runtime_error(files.net.string() + ":0: --time-gap: '" + id +
                                 "' is not a signal (tlLogic id) of the network");
    const bool actuate = files.signals || !opt_.time_gap_signals.empty();
    if (actuate) actuate_all(files.signals.has_value());
    for (auto& [id, sig] : signals_) out_.scenario.signals.push_back(sig);
    derive_yields();
    derive_crossings();
    if (opt_.junction_lane_changes) junction_lane_changes();
    if (actuate) place_paper_detectors();
    if (!moved_loops_.empty()) warn("loops beyond their lane's end moved onto it: " + listing(moved_loops_));
    check_turn_walks();
    if (files.seed) out_.scenario.run.seed = *files.seed;
    if (files.end_s) out_.scenario.run.duration_s = *files.end_s;
    out_.scenario.name = files.net.stem().string();
    out_.scenario.source_file = files.net.string();
    return std::move(out_);
  }

 private:
  void warn(const std::string& s) { out_.warnings.push_back(s); }
  void note(const std::string& s) { out_.notes.push_back(s); }
  /// One warning per file listing the elements it had that the scenario cannot hold, with counts.
  void warn_not_represented(const std::string& path, const std::map<std::string, int>& skipped) {
    if (skipped.empty()) return;
    std::vector<std::string> v;
    for (const auto& [tag, count] : skipped) v.push_back(tag + " x" + std::to_string(count));
    warn(path + ": not represented: " + listing(v, 50));
  }

  const LinkSpec* link(const std::string& id) const {
    auto it = link_index_.find(id);
    return it == link_index_.end() ? nullptr : &out_.scenario.links[it->second];
  }

  // ------------------------------------------------------------------ network
  /// The internal lanes of movement `c` in driving order (one, or two when it waits inside).
  std::vector<std::string> via_parts(std::size_t c) const {
    std::vector<std::string> parts;
    for (std::string lane = conn_via_[c]; !lane.empty() && internal_lanes_.count(lane) && parts.size() < 16;) {
      parts.push_back(lane);
      auto next = internal_next_.find(lane);
      lane = next == internal_next_.end() ? std::string() : next->second;
    }
    return parts;
  }

  /// Each movement's via from its internal lanes: a movement split at an internal junction
  /// (a left turn waiting inside the junction) has several, summed in length; the lowest speed
  /// limit stands for all of them.
  void read_vias() {
    int with_via = 0, several = 0;
    for (std::size_t i = 0; i < out_.scenario.connections.size(); ++i) {
      double length = 0.0, speed = std::numeric_limits<double>::infinity();
      const std::vector<std::string> parts = via_parts(i);
      for (const std::string& lane : parts) {
        const InternalLane& il = internal_lanes_.at(lane);
        length += il.geometry.length_m;
        speed = std::min(speed, il.speed_mps);
      }
      if (parts.empty() || !(length > 0) || !(speed > 0)) continue;
      ConnectionSpec& c = out_.scenario.connections[i];
      c.via_length_m = length;
      c.via_speed_mps = speed;
      ++with_via;
      several += parts.size() > 1;
    }
    note(std::to_string(internal_edges_) + " internal edges read as the vias of " + std::to_string(with_via) +
         " movements (length and speed limit of SUMO's internal lanes; " + std::to_string(several) +
         " movements cross an internal junction: lengths summed, the lowest limit kept)");
  }

  void read_net(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node net = f.doc.child("net");
    if (!net) throw std::runtime_error(f.top() + "not a SUMO network (no <net> element)");
    std::map<std::string, int> skipped;
    std::vector<std::string> restricted, dropped_edges, other_functions;
    int minor_uncontrolled = 0;
    for (const pugi::xml_node& n : net.children()) {
      const std::string tag = n.name();
      if (n.type() != pugi::node_element) continue;
      if (tag == "junction") {
        // Internal junctions (waiting points inside a junction) go with the internal lanes.
        if (std::string(n.attribute("type").as_string()) == "internal") continue;
        out_.scenario.nodes.push_back({n.attribute("id").as_string(), attr_d(n, "x", 0), attr_d(n, "y", 0), f.at(n)});
        JunctionData& j = junctions_[n.attribute("id").as_string()];
        j.int_lanes = words(n.attribute("intLanes").as_string());
        for (const pugi::xml_node& r : n.children("request")) {
          // A junction has one request per internal lane (SUMO caps junctions at 256 links);
          // anything else is a broken file, not a reason to index far outside the table.
          const long long index = r.attribute("index").as_llong(-1);
          const std::size_t bound = std::max<std::size_t>(j.int_lanes.size(), 256);
          if (index < 0 || static_cast<unsigned long long>(index) >= bound)
            throw std::runtime_error(f.where(r) + ": index must lie in [0, " + std::to_string(bound) + "); got '" +
                                     r.attribute("index").as_string() + "'");
          const auto k = static_cast<std::size_t>(index);
          if (j.responses.size() <= k) j.responses.resize(k + 1);
          j.responses[k] = r.attribute("response").as_string();
          if (j.conts.size() <= k) j.conts.resize(k + 1, 0);
          j.conts[k] = r.attribute("cont").as_bool(false);
          if (j.foes.size() <= k) j.foes.resize(k + 1);
          j.foes[k] = r.attribute("foes").as_string();
        }
      } else if (tag == "edge") {
        const std::string function = n.attribute("function").as_string();
        if (function == "internal") {
          ++internal_edges_;
          for (const pugi::xml_node& ln : n.children("lane")) {
            InternalLane& il = internal_lanes_[ln.attribute("id").as_string()];
            il.geometry.length_m = attr_d(ln, "length", 0);
            il.geometry.width_m = attr_d(ln, "width", kDefaultLaneWidth_m);
            il.geometry.shape = shape_points(ln.attribute("shape").as_string());
            il.speed_mps = attr_d(ln, "speed", 13.89);
          }
          continue;
        }
        if (!function.empty()) {
          other_functions.push_back(std::string(n.attribute("id").as_string()) + " (" + function + ")");
          continue;
        }
        LinkSpec l;
        l.id = n.attribute("id").as_string();
        l.from_node = n.attribute("from").as_string();
        l.to_node = n.attribute("to").as_string();
        l.where = f.at(n);
        std::vector<int>& map = lane_map_[l.id];
        int lanes = 0;
        double len0 = 0;
        for (const pugi::xml_node& ln : n.children("lane")) {
          const double len = attr_d(ln, "length", 0), sp = attr_d(ln, "speed", 13.89);
          if (!permits_passenger(ln.attribute("allow").as_string(), ln.attribute("disallow").as_string())) {
            restricted.push_back(ln.attribute("id").as_string());
            map.push_back(-1);
            continue;
          }
          map.push_back(lanes);
          if (lanes == 0) {
            len0 = len;
            l.length_m = len;
            l.speed_limit_mps = sp;
          } else {
            if (std::abs(len - len0) > 0.01)
              warn(l.id + ": lanes differ in length (" + fmt(len) + " vs " + fmt(len0) + " m); using the first lane's");
            if (sp != l.speed_limit_mps) warn(l.id + ": lanes differ in speed limit; using the first lane's");
          }
          ++lanes;
        }
        if (lanes == 0) {
          dropped_edges.push_back(l.id);
          continue;
        }
        l.lanes = lanes;
        link_index_[l.id] = out_.scenario.links.size();
        out_.scenario.links.push_back(l);
      } else if (tag == "connection") {
        const std::string from = n.attribute("from").as_string();
        if (!from.empty() && from[0] == ':') {
          // Internal lane to the next part of the movement: kept to map movements to requests.
          if (n.attribute("via"))
            internal_next_[from + "_" + n.attribute("fromLane").as_string()] = n.attribute("via").as_string();
          continue;
        }
        ConnectionSpec c;
        c.from_link = from;
        c.to_link = n.attribute("to").as_string();
        const int fl = sasim_lane(c.from_link, n.attribute("fromLane").as_int());
        const int tl = sasim_lane(c.to_link, n.attribute("toLane").as_int());
        if (fl < 0 || tl < 0) {
          dropped_connections_.push_back(c.from_link + "_" + n.attribute("fromLane").as_string() + ">" + c.to_link +
                                         "_" + n.attribute("toLane").as_string());
          continue;
        }
        c.from_lane = fl;
        c.to_lane = tl;
        c.signal = n.attribute("tl").as_string();
        c.signal_index = n.attribute("linkIndex").as_int(-1);
        const std::string dir = n.attribute("dir").as_string("s");
        c.direction = dir.empty() ? 's'
                                  : (dir == "L" || dir == "l"   ? 'l'
                                     : dir == "R" || dir == "r" ? 'r'
                                     : dir == "t"               ? 't'
                                                                : 's');
        c.where = f.at(n);
        if (!c.signal.empty() && c.signal_index < 0) c.signal.clear();
        const std::string st = n.attribute("state").as_string();
        if (c.signal.empty() && (st == "m" || st == "=" || st == "w" || st == "s")) ++minor_uncontrolled;
        conn_via_.push_back(n.attribute("via").as_string());
        conn_keep_clear_.push_back(n.attribute("keepClear").as_bool(true));
        auto& order = successor_order_[c.from_link];
        if (std::find(order.begin(), order.end(), c.to_link) == order.end()) order.push_back(c.to_link);
        out_.scenario.connections.push_back(c);
      } else if (tag == "tlLogic") {
        read_tl(f, n);
      } else {
        ++skipped["<" + tag + ">"];
      }
    }
    if (internal_edges_ && opt_.junction_vias)
      read_vias();
    else if (internal_edges_)
      warn(std::to_string(internal_edges_) +
           " internal edges dropped: junctions are crossed without internal lanes, each movement is a direct "
           "lane-to-lane connection");
    if (!restricted.empty())
      warn(std::to_string(restricted.size()) +
           " lanes closed to passenger cars dropped (lanes renumbered): " + listing(restricted));
    if (!dropped_edges.empty())
      warn(std::to_string(dropped_edges.size()) +
           " edges without a lane for passenger cars dropped: " + listing(dropped_edges));
    if (!other_functions.empty())
      warn(std::to_string(other_functions.size()) + " edges of special function dropped: " + listing(other_functions));
    if (!dropped_connections_.empty())
      warn(std::to_string(dropped_connections_.size()) +
           " connections from or to dropped lanes dropped: " + listing(dropped_connections_));
    if (minor_uncontrolled)
      note(
          std::to_string(minor_uncontrolled) +
          " unsignalised minor connections (SUMO states m, =, s, w): their priority movements are listed in yields_to");
    warn_not_represented(f.path, skipped);
    for (std::size_t i = 0; i < out_.scenario.connections.size(); ++i) {
      const ConnectionSpec& c = out_.scenario.connections[i];
      if (!link(c.from_link) || !link(c.to_link))
        throw std::runtime_error(where_of(c.where) + "connection to an unknown edge");
    }
  }

  /// departLane of a <flow> or <vehicle> entering at `edge`. Absent, it stays sasim's own lane
  /// choice; SUMO lane indices are renumbered like the lanes (closed lanes are dropped, so "first"
  /// and "random" see the same lanes as SUMO's allowed ones). A value sasim does not know, or an
  /// index of a dropped lane, is reported and leaves the own choice.
  DepartLane depart_lane_of(const pugi::xml_node& n, const std::string& edge, const std::string& who) {
    const pugi::xml_attribute a = n.attribute("departLane");
    if (!a) return opt_.depart_lane.value_or(DepartLane{});
    std::optional<DepartLane> d = parse_depart_lane(a.as_string());
    if (d && d->mode == DepartLaneMode::index) {
      const int index = sasim_lane(edge, d->index);
      if (index < 0 && link(edge)) {
        warn(who + ": departLane " + a.as_string() + " is not a lane of '" + edge +
             "' open to cars; sasim's lane choice used");
        return {};
      }
      if (index >= 0) d->index = index;
    }
    if (!d) {
      warn(who + ": departLane '" + std::string(a.as_string()) + "' not represented; sasim's lane choice used");
      return {};
    }
    return *d;
  }

  /// sasim lane index of SUMO lane `index` of `edge` (-1: dropped or unknown).
  int sasim_lane(const std::string& edge, int index) const {
    auto it = lane_map_.find(edge);
    if (it == lane_map_.end() || index < 0 || index >= static_cast<int>(it->second.size())) return -1;
    return it->second[static_cast<std::size_t>(index)];
  }

  /// A SUMO lane id "<edge>_<index>" as (link, sasim lane); lane -1 if it does not exist.
  std::pair<std::string, int> split_lane(const std::string& lane) const {
    const auto us = lane.rfind('_');
    if (us == std::string::npos) return {lane, -1};
    const std::string edge = lane.substr(0, us);
    int index = -1;
    try {
      index = std::stoi(lane.substr(us + 1));
    } catch (const std::exception&) {
      return {edge, -1};
    }
    return {edge, sasim_lane(edge, index)};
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
    program_offsets_[s.id] = s.offset_s;
    for (const pugi::xml_node& p : n.children("param")) {
      const std::string k = p.attribute("key").as_string();
      const double v = p.attribute("value").as_double();
      if (k == "max-gap")
        s.sumo.max_gap_s = v;
      else if (k == "detector-gap")
        s.sumo.detector_gap_s = v;
      else if (k == "passing-time")
        s.sumo.passing_time_s = v;
      else if (k == "coordinated")
        s.sumo.coordinated = std::string(p.attribute("value").as_string()) == "true";
      else if (k == "cycleTime")
        s.cycle_s = v;
      else
        warn(s.id + ": tlLogic param '" + k + "' is ignored");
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
      ph.role = (s.kind == ControllerKind::sumo_actuated && ph.min_dur_s != ph.max_dur_s) ? PhaseRole::actuated
                                                                                          : PhaseRole::fixed;
      if (ph.role == PhaseRole::fixed) ph.min_dur_s = ph.max_dur_s = ph.duration_s;
      if (p.attribute("next")) warn(s.id + ": phase 'next' attribute ignored (phases run in order)");
      s.phases.push_back(ph);
    }
    // A program loaded later (additional files) replaces the one in the network, as in SUMO.
    signals_[s.id] = s;
  }

  // ------------------------------------------------------------------ additional files
  void read_additional(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node root = f.doc.child("additional");
    if (!root) throw std::runtime_error(f.top() + "no <additional> element");
    std::map<std::string, int> skipped;
    for (const pugi::xml_node& n : root.children()) {
      if (n.type() != pugi::node_element) continue;
      const std::string tag = n.name();
      if (tag == "tlLogic") {
        read_tl(f, n);
      } else if (tag == "inductionLoop" || tag == "e1Detector" || tag == "instantInductionLoop") {
        DetectorSpec d;
        d.id = n.attribute("id").as_string();
        const auto [edge, lane] = split_lane(n.attribute("lane").as_string());
        d.link = edge;
        d.lane = lane;
        d.pos_m = attr_d(n, "pos", 0);
        const LinkSpec* l = link(d.link);
        if (!l || d.lane < 0) {
          warn(f.where(n) + ": loop " + d.id + " on lane '" + n.attribute("lane").as_string() +
               "', which sasim does not have: dropped");
          continue;
        }
        d.pos_m = loop_pos(d.id, d.pos_m, *l);
        d.role = DetectorRole::loop;
        d.where = f.at(n);
        out_.scenario.detectors.push_back(d);
      } else if (tag == "timedEvent") {
        continue;
      } else {
        ++skipped["<" + tag + ">"];
      }
    }
    warn_not_represented(f.path, skipped);
  }

  // ------------------------------------------------------------------ demand
  VehicleTypeSpec default_type() const {
    VehicleTypeSpec t;
    t.id = "DEFAULT_VEHTYPE";
    t.accel = {2.6, 2.6};
    return t;
  }

  std::string ensure_type(const std::string& id) {
    if (id.empty() || id == "DEFAULT_VEHTYPE") {
      if (!type_ids_.count("DEFAULT_VEHTYPE")) {
        out_.scenario.vehicle_types.push_back(default_type());
        type_ids_.insert("DEFAULT_VEHTYPE");
      }
      return "DEFAULT_VEHTYPE";
    }
    return id;
  }

  void read_vtype(XmlFile& f, const pugi::xml_node& n) {
    VehicleTypeSpec t = default_type();
    t.id = n.attribute("id").as_string();
    t.where = f.at(n);
    const double a = attr_d(n, "accel", 2.6);
    t.accel = {a, a};
    t.krauss.max_accel_mps2 = a;
    t.krauss.decel_mps2 = attr_d(n, "decel", 4.5);
    t.krauss.emergency_decel_mps2 = attr_d(n, "emergencyDecel", 9.0);
    t.krauss.apparent_decel_mps2 = attr_d(n, "apparentDecel", t.krauss.decel_mps2);
    t.krauss.sigma = attr_d(n, "sigma", 0.5);
    t.krauss.tau_s = attr_d(n, "tau", 1.0);
    t.krauss.max_speed_mps = attr_d(n, "maxSpeed", 55.56);
    t.length_m = attr_d(n, "length", 5.0);
    t.min_gap_m = attr_d(n, "minGap", 2.5);
    if (n.attribute("speedFactor")) {
      bool ok = false;
      try {
        ok = parse_speed_factor(n.attribute("speedFactor").as_string(), t);
      } catch (const std::exception&) {
        ok = false;  // std::stod: not a number
      }
      if (!ok)
        throw std::runtime_error(f.where(n) + ": speedFactor '" + n.attribute("speedFactor").as_string() +
                                 "' is neither a number nor normc(mean,dev[,min,max])");
    }
    if (n.attribute("speedDev")) t.speed_factor_dev = attr_d(n, "speedDev", 0.1);
    LaneChangeParams& lc = t.lane_change;
    lc.strategic = attr_d(n, "lcStrategic", lc.strategic);
    lc.cooperative = attr_d(n, "lcCooperative", lc.cooperative);
    lc.speed_gain = attr_d(n, "lcSpeedGain", lc.speed_gain);
    lc.keep_right = attr_d(n, "lcKeepRight", lc.keep_right);
    lc.assertive = attr_d(n, "lcAssertive", lc.assertive);
    lc.lookahead_left = attr_d(n, "lcLookaheadLeft", lc.lookahead_left);
    lc.speed_gain_right = attr_d(n, "lcSpeedGainRight", lc.speed_gain_right);
    lc.overtake_right = attr_d(n, "lcOvertakeRight", lc.overtake_right);
    lc.keep_right_acceptance_time_s = attr_d(n, "lcKeepRightAcceptanceTime", lc.keep_right_acceptance_time_s);
    lc.overtake_delta_speed_factor = attr_d(n, "lcOvertakeDeltaSpeedFactor", lc.overtake_delta_speed_factor);
    lc.cooperative_speed = attr_d(n, "lcCooperativeSpeed", lc.cooperative_speed);
    const std::string lcm = n.attribute("laneChangeModel").as_string("LC2013");
    if (lcm != "LC2013" && lcm != "default") warn("vType " + t.id + ": laneChangeModel " + lcm + " replaced by LC2013");
    const std::string cf = n.attribute("carFollowModel").as_string("Krauss");
    if (cf != "Krauss") warn("vType " + t.id + ": carFollowModel " + cf + " replaced by Krauss");
    out_.scenario.vehicle_types.push_back(t);
    type_ids_.insert(t.id);
  }

  /// departSpeed: a number, or "max" / "desired" / "speedLimit" as the highest safe speed.
  void depart_speed_of(const pugi::xml_node& n, double& speed_mps, bool& max, const std::string& who) {
    const std::string ds = n.attribute("departSpeed").as_string("0");
    if (ds == "max" || ds == "desired" || ds == "speedLimit") {
      max = true;
      return;
    }
    try {
      speed_mps = std::stod(ds);
    } catch (const std::exception&) {
      warn(who + ": departSpeed '" + ds + "' replaced by 0");
    }
  }

  RouteSpec route_of(XmlFile& f, const pugi::xml_node& n, const std::string& id) {
    RouteSpec r;
    r.id = id;
    r.where = f.at(n);
    r.links = words(n.attribute("edges").as_string());
    return r;
  }

  void read_routes(const fs::path& p) {
    XmlFile f(p);
    pugi::xml_node root = f.doc.child("routes");
    if (!root) throw std::runtime_error(f.top() + "no <routes> element");
    int anon = 0;
    std::map<std::string, int> skipped;
    for (const pugi::xml_node& n : root.children()) {
      if (n.type() != pugi::node_element) continue;
      const std::string tag = n.name();
      if (tag == "vType") {
        read_vtype(f, n);
      } else if (tag == "route") {
        out_.scenario.routes.push_back(route_of(f, n, n.attribute("id").as_string()));
      } else if (tag == "flow") {
        FlowSpec fl;
        fl.id = n.attribute("id").as_string();
        fl.where = f.at(n);
        fl.type = ensure_type(n.attribute("type").as_string());
        std::string route = n.attribute("route").as_string();
        if (const pugi::xml_node inner = n.child("route")) {
          out_.scenario.routes.push_back(route_of(f, inner, fl.id + "_route" + std::to_string(anon++)));
          route = out_.scenario.routes.back().id;
        }
        if (route.empty()) throw std::runtime_error(f.where(n) + ": has no route");
        fl.routes.emplace_back(route, 1.0);
        for (const RouteSpec& r : out_.scenario.routes)
          if (r.id == route && !r.links.empty()) fl.from_link = r.links.front();
        flow_rate(f, n, fl);
        fl.depart_lane = depart_lane_of(n, fl.from_link, "flow " + fl.id);
        depart_speed_of(n, fl.depart_speed_mps, fl.depart_speed_max, "flow " + fl.id);
        for (const char* a : {"departPos", "arrivalPos", "arrivalSpeed"})
          if (n.attribute(a)) warn("flow " + fl.id + ": " + a + " ignored (sasim's flows depart at 5.1 m)");
        out_.scenario.flows.push_back(fl);
      } else if (tag == "vehicle") {
        VehicleSpec v;
        v.id = n.attribute("id").as_string();
        v.where = f.at(n);
        v.type = ensure_type(n.attribute("type").as_string());
        v.route = n.attribute("route").as_string();
        if (const pugi::xml_node inner = n.child("route")) {
          out_.scenario.routes.push_back(route_of(f, inner, v.id + "_route"));
          v.route = out_.scenario.routes.back().id;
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
        depart_speed_of(n, v.depart_speed_mps, v.depart_speed_max, "vehicle " + v.id);
        std::string first_link;  // a route given inside the vehicle is the last one read
        for (auto r = out_.scenario.routes.rbegin(); r != out_.scenario.routes.rend() && first_link.empty(); ++r)
          if (r->id == v.route && !r->links.empty()) first_link = r->links.front();
        v.depart_lane = depart_lane_of(n, first_link, "vehicle " + v.id);
        out_.scenario.vehicles.push_back(v);
      } else {
        ++skipped["<" + tag + ">"];
      }
    }
    warn_not_represented(f.path, skipped);
  }

  /// Departure rule of a SUMO flow: probability, period, vehsPerHour, or `number` vehicles
  /// spread evenly over [begin, end) at a whole-millisecond headway, as SUMO computes it.
  void flow_rate(XmlFile& f, const pugi::xml_node& n, FlowSpec& fl) {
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
    } else if (fl.number && *fl.number > 0) {
      fl.mode = FlowMode::period;
      const auto span_ms = static_cast<std::int64_t>(std::llround((fl.end_s - fl.begin_s) * 1000.0));
      fl.period_s = static_cast<double>(span_ms / *fl.number) / 1000.0;
    } else {
      throw std::runtime_error(f.where(n) + ": has no rate (probability, period, vehsPerHour or number)");
    }
  }

  /// jtrrouter's input: flows that name only their start edge; routes come from turn ratios.
  void read_flows(const fs::path& p) {
    XmlFile f(p);
    pugi::xml_node root = f.doc.child("flows");
    if (!root) root = f.doc.child("routes");
    if (!root) throw std::runtime_error(f.top() + "no <flows> or <routes> element");
    std::map<std::string, int> skipped;
    for (const pugi::xml_node& n : root.children()) {
      if (n.type() != pugi::node_element) continue;
      const std::string tag = n.name();
      if (tag == "vType") {
        read_vtype(f, n);
      } else if (tag == "flow") {
        FlowSpec fl;
        fl.id = n.attribute("id").as_string();
        fl.where = f.at(n);
        fl.type = ensure_type(n.attribute("type").as_string());
        fl.from_link = n.attribute("from").as_string();
        if (fl.from_link.empty()) throw std::runtime_error(f.where(n) + ": has no 'from' edge");
        if (!link(fl.from_link))
          throw std::runtime_error(f.where(n) + ": starts on unknown edge '" + fl.from_link + "'");
        if (n.attribute("to") || n.attribute("via"))
          warn("flow " + fl.id + ": 'to'/'via' ignored (routes come from the turn ratios)");
        flow_rate(f, n, fl);
        fl.depart_lane = depart_lane_of(n, fl.from_link, "flow " + fl.id);
        for (const char* a : {"departPos", "departSpeed", "arrivalPos", "arrivalSpeed"})
          if (n.attribute(a)) warn("flow " + fl.id + ": " + a + " ignored (sasim departs at 5.1 m with speed 0)");
        out_.scenario.flows.push_back(fl);
      } else {
        ++skipped["<" + tag + ">"];
      }
    }
    warn_not_represented(f.path, skipped);
  }

  /// Turn ratios of the first interval, in jtrrouter's old format; links reachable from the
  /// flows without ratios get jtrrouter's --turn-defaults.
  void read_turns(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node root = f.doc.child("turns");
    if (!root) throw std::runtime_error(f.top() + "no <turns> element (jtrrouter's old turn format)");
    std::map<std::string, std::vector<std::pair<std::string, double>>> defs;
    std::map<std::string, SourceLocation> def_at;
    int intervals = 0;
    std::vector<std::string> not_successor, normalised, zero_sum;
    for (const pugi::xml_node& iv : root.children("interval")) {
      if (intervals++ > 0) continue;
      for (const pugi::xml_node& fe : iv.children("fromEdge")) {
        const std::string from = fe.attribute("id").as_string();
        if (!link(from)) throw std::runtime_error(f.where(fe) + ": turn ratios for unknown edge '" + from + "'");
        auto& d = defs[from];
        def_at[from] = f.at(fe);
        for (const pugi::xml_node& te : fe.children("toEdge")) {
          const std::string to = te.attribute("id").as_string();
          const auto& succ = successor_order_[from];
          if (std::find(succ.begin(), succ.end(), to) == succ.end()) {
            not_successor.push_back(from + ">" + to);
            continue;
          }
          d.emplace_back(to, attr_d(te, "probability", 0));
        }
      }
    }
    if (intervals > 1) warn(f.path + ": only the first of " + std::to_string(intervals) + " intervals is used");
    for (const pugi::xml_node& n : root.children())
      if (n.type() == pugi::node_element && std::string(n.name()) != "interval")
        warn(f.path + ": <" + std::string(n.name()) + "> not represented");

    // Walk from every flow's start through the links vehicles can reach.
    std::vector<std::string> todo;
    std::set<std::string> seen;
    for (const FlowSpec& fl : out_.scenario.flows)
      if (fl.routes.empty() && seen.insert(fl.from_link).second) todo.push_back(fl.from_link);
    std::vector<std::string> defaulted;
    std::map<std::string, TurnSpec> turns;
    while (!todo.empty()) {
      const std::string at = todo.back();
      todo.pop_back();
      const auto& succ = successor_order_[at];
      if (succ.empty()) continue;
      TurnSpec t;
      t.at_link = at;
      auto d = defs.find(at);
      double sum = 0;
      if (d != defs.end())
        for (const auto& [to, pr] : d->second) sum += pr;
      if (d != defs.end() && sum > 0) {
        t.where = def_at[at];
        if (std::abs(sum - 1.0) > 1e-9) normalised.push_back(at + " (" + fmt(sum) + ")");
        for (const auto& [to, pr] : d->second) t.to.emplace_back(to, pr / sum);
      } else {
        // jtrrouter without (usable) ratios: the defaults for right, straight, left spread over
        // the followers in the order SUMO lists them (its connection order), each follower
        // taking the share of the default slots that fall on it.
        if (d != defs.end())
          zero_sum.push_back(at);
        else if (succ.size() > 1)
          defaulted.push_back(at);
        const std::size_t n = succ.size(), m = 3;
        for (std::size_t i = 0; i < n; ++i) {
          double share = 0;
          for (std::size_t k = i * m; k < (i + 1) * m; ++k)
            share += opt_.jtr_turn_defaults_pct[k / n] / 100.0 / static_cast<double>(n);
          t.to.emplace_back(succ[i], share);
        }
      }
      // Merge parallel entries and order them by link id, as a scenario file reads them back.
      std::map<std::string, double> merged;
      for (const auto& [to, pr] : t.to) merged[to] += pr;
      t.to.assign(merged.begin(), merged.end());
      for (const auto& [to, pr] : t.to)
        if (pr > 0 && seen.insert(to).second) todo.push_back(to);
      turns[at] = t;
    }
    // In link order so the file does not depend on the walk.
    for (const LinkSpec& l : out_.scenario.links)
      if (auto it = turns.find(l.id); it != turns.end()) out_.scenario.turns.push_back(it->second);
    if (!not_successor.empty())
      warn(f.path + ": ratios towards edges that do not follow dropped: " + listing(not_successor));
    if (!normalised.empty()) warn(f.path + ": ratios not summing to 1 scaled to 1: " + listing(normalised));
    if (!zero_sum.empty())
      note("ratios summing to 0 replaced by jtrrouter's turn defaults, as jtrrouter does: " + listing(zero_sum));
    if (!defaulted.empty())
      note(std::to_string(defaulted.size()) + " links reached without ratios get jtrrouter's turn defaults (" +
           fmt(opt_.jtr_turn_defaults_pct[0]) + "/" + fmt(opt_.jtr_turn_defaults_pct[1]) + "/" +
           fmt(opt_.jtr_turn_defaults_pct[2]) + " over the followers in SUMO's order): " + listing(defaulted));
    warn(
        "jtrrouter's loop avoidance (--allow-loops false, --remove-loops) is not reproduced: each vehicle's route is a "
        "memoryless walk of the turn ratios");
  }

  // ------------------------------------------------------------------ actuation settings
  void read_signal_settings(const fs::path& p) {
    XmlFile f(p);
    const pugi::xml_node root = f.doc.child("configuration");
    if (!root) throw std::runtime_error(f.top() + "no <configuration> element");
    for (const pugi::xml_node& n : root.children("intersection")) {
      CfgIntersection c;
      c.id = n.attribute("id").as_string();
      c.no = n.attribute("no").as_int(-1);
      c.offset_s = attr_d(n, "offset", 0);
      c.cycle_s = attr_d(n, "cycletime", 0);
      c.extension_s = attr_d(n, "extension", 0);
      c.gap_s = attr_d(n, "gap", 3);
      c.where = f.at(n);
      if (!signals_.count(c.id))
        throw std::runtime_error(f.where(n) + ": intersection '" + c.id + "' is not a signal of the network");
      for (const pugi::xml_node& ph : n.children("phase")) {
        CfgPhase cp;
        cp.state = ph.attribute("state").as_string();
        cp.duration_s = attr_d(ph, "duration", 0);
        cp.min_s = attr_d(ph, "min_green", cp.duration_s);
        cp.max_s = attr_d(ph, "max_green", cp.duration_s);
        cp.where = f.at(ph);
        for (const pugi::xml_node& lp : ph.children("inductionLoop")) {
          CfgLoop l{lp.attribute("id").as_string(), lp.attribute("lane").as_string(), attr_d(lp, "pos", 0), f.at(lp)};
          auto it = cfg_loops_.find(l.id);
          if (it != cfg_loops_.end() && (it->second.lane != l.lane || it->second.pos != l.pos))
            throw std::runtime_error(f.where(lp) + ": loop " + l.id + " given twice with different places");
          cfg_loops_.emplace(l.id, l);
          cp.loops.push_back(l.id);
        }
        c.phases.push_back(cp);
      }
      if (c.phases.empty()) throw std::runtime_error(f.where(n) + ": intersection '" + c.id + "' has no phases");
      settings_[c.id] = c;
    }
  }

  /// Index of the coordinated phase: the last green phase of the cycle, so that the actuated
  /// phases before it can extend and it takes what they leave.
  static int last_green(const std::vector<PhaseSpec>& phases) {
    for (int p = static_cast<int>(phases.size()) - 1; p > 0; --p)
      if (phases[static_cast<std::size_t>(p)].role != PhaseRole::fixed) return p;
    return -1;
  }

  /// Whether signal `id` is to become a time_gap signal when there is no settings file.
  bool chosen(const std::string& id) const {
    const auto& v = opt_.time_gap_signals;
    return std::find(v.begin(), v.end(), id) != v.end() || std::find(v.begin(), v.end(), "all") != v.end();
  }

  /// Signals become time_gap signals: from their settings, or derived from their program. With a
  /// settings file every signal does; without, those chosen in the options.
  void actuate_all(bool every_signal) {
    for (auto& [id, sig] : signals_) {
      if (!every_signal && !chosen(id)) continue;
      if (sig.phases.empty() && !settings_.count(id))
        throw std::runtime_error(where_of(sig.where) + "has no phases, so it cannot be actuated");
      const std::vector<PhaseSpec> program = sig.phases;
      std::ostringstream how;
      auto cfg = settings_.find(id);
      sig.kind = ControllerKind::time_gap;
      sig.green_end_rule = GreenEndRule::last_vehicle_clears;
      if (cfg != settings_.end()) {
        const CfgIntersection& c = cfg->second;
        sig.cycle_s = c.cycle_s;
        sig.offset_s = c.offset_s;
        sig.min_gap_s = c.gap_s;
        sig.phases.clear();
        for (std::size_t p = 0; p < c.phases.size(); ++p) {
          const CfgPhase& cp = c.phases[p];
          PhaseSpec ph;
          ph.state = cp.state;
          ph.where = cp.where;
          ph.duration_s = cp.duration_s;
          if (cp.min_s == cp.max_s) {
            ph.role = PhaseRole::fixed;
            ph.duration_s = ph.min_dur_s = ph.max_dur_s = cp.min_s;
          } else {
            ph.role = PhaseRole::actuated;
            ph.min_dur_s = cp.min_s;
            ph.max_dur_s = cp.max_s;
          }
          sig.phases.push_back(ph);
        }
        if (program.size() != c.phases.size()) {
          warn(id + ": the settings have " + std::to_string(c.phases.size()) + " phases, the network's program " +
               std::to_string(program.size()) + "; the settings are used");
        } else {
          std::vector<std::string> differ;
          for (std::size_t p = 0; p < program.size(); ++p)
            if (program[p].state != c.phases[p].state) differ.push_back(std::to_string(p));
          if (!differ.empty())
            warn(id + ": phase states " + listing(differ) +
                 " differ from the network's program; the settings' states are used");
        }
        how << "settings intersection no=" << c.no << ": cycle " << fmt(c.cycle_s) << " s, offset " << fmt(c.offset_s)
            << " s, gap " << fmt(c.gap_s) << " s (extension " << fmt(c.extension_s)
            << " s not used by the time-gap rule)";
        if (!program.empty()) {
          double prog_cycle = 0;
          for (const PhaseSpec& ph : program) prog_cycle += ph.duration_s;
          if (std::abs(prog_cycle - c.cycle_s) > 1e-9 || std::abs(sig_offset_of(id) - c.offset_s) > 1e-9)
            how << "; the network's fixed program: cycle " << fmt(prog_cycle) << " s, offset " << fmt(sig_offset_of(id))
                << " s";
        }
      } else {
        // No settings: greens become actuated between a share of their programmed duration
        // and that duration; transitions keep their durations; cycle and offset stay.
        double cycle = 0;
        for (PhaseSpec& ph : sig.phases) {
          cycle += ph.duration_s;
          ph.earliest_end_s = ph.latest_end_s = -1;
          if (is_transition(ph.state) || !has_green(ph.state)) {
            ph.role = PhaseRole::fixed;
            ph.min_dur_s = ph.max_dur_s = ph.duration_s;
          } else {
            const bool main = &ph == &sig.phases.front();
            const double share = main ? opt_.derived.main_min_share : opt_.derived.side_min_share;
            ph.role = PhaseRole::actuated;
            ph.max_dur_s = ph.duration_s;
            ph.min_dur_s =
                std::min(ph.duration_s, std::max(opt_.derived.min_green_s, std::round(share * ph.duration_s)));
            if (ph.min_dur_s == ph.max_dur_s) ph.role = PhaseRole::fixed;
          }
        }
        if (sig.cycle_s <= 0) sig.cycle_s = cycle;
        sig.min_gap_s = opt_.derived.min_gap_s;
        how << "no settings: min/max derived from the fixed program (cycle " << fmt(sig.cycle_s) << " s, offset "
            << fmt(sig.offset_s) << " s): max = programmed green, min = " << fmt(opt_.derived.main_min_share)
            << " x it for phase 0, " << fmt(opt_.derived.side_min_share) << " x it (at least "
            << fmt(opt_.derived.min_green_s) << " s) for the others; gap " << fmt(sig.min_gap_s) << " s";
      }
      if (sig.phases.front().role == PhaseRole::fixed)
        throw std::runtime_error(
            where_of(sig.phases.front().where.line ? sig.phases.front().where : sig.where) +
            "phase 0 is not actuated (its min and max green are equal), so the signal has no predicted axis");
      const int coord = last_green(sig.phases);
      if (coord <= 0)
        throw std::runtime_error(where_of(sig.where) + "no green phase after phase 0 can absorb the cycle's remainder");
      sig.phases[static_cast<std::size_t>(coord)].role = PhaseRole::coordinated;
      how << ". Phase 0 (main-street green, starts each cycle): actuated, predicted, paper detectors. Phase " << coord
          << " (last green): coordinated, absorbs the remainder.";
      // Side phases: actuated with the settings' loops, or with loops placed near the stop line.
      std::vector<std::string> side;
      for (std::size_t p = 1; p < sig.phases.size(); ++p) {
        PhaseSpec& ph = sig.phases[p];
        if (ph.role != PhaseRole::actuated) continue;
        if (cfg != settings_.end()) {
          if (p < cfg->second.phases.size())
            for (const std::string& l : cfg->second.phases[p].loops) ph.actuators.push_back(use_cfg_loop(id, l));
        } else {
          ph.actuators = side_loops(sig, static_cast<int>(p));
        }
        if (ph.actuators.empty())
          warn(id + ": phase " + std::to_string(p) + " is actuated but has no loop, so it always ends at its minimum");
        side.push_back(std::to_string(p) +
                       (cfg != settings_.end() ? " (settings' loops)"
                                               : " (loops " + fmt(opt_.placement.side_loop_m) + " m before the line)"));
      }
      if (!side.empty()) how << " Actuated side phases: " << listing(side, 20) << ".";
      out_.signal_notes[id] = how.str();
    }
    for (const auto& [id, c] : settings_) {
      (void)c;
      if (!signals_.count(id)) warn("settings for unknown signal " + id);
    }
    // The settings' loops of phase 0 and of coordinated phases actuate nothing; keep them as
    // measuring loops so that nothing from the settings disappears.
    for (const auto& [lid, l] : cfg_loops_) {
      if (used_cfg_loops_.count(lid)) continue;
      const auto [edge, lane] = split_lane(l.lane);
      const LinkSpec* lk = link(edge);
      if (!lk || lane < 0) {
        warn("settings loop " + lid + " on unknown lane " + l.lane + ": dropped");
        continue;
      }
      DetectorSpec d;
      d.id = lid;
      d.link = edge;
      d.lane = lane;
      d.pos_m = loop_pos(lid, l.pos, *lk);
      d.role = DetectorRole::loop;
      d.signal = loop_signal(lid);
      d.note =
          "settings loop of phase 0 or of the coordinated phase; the predicted phase uses the paper's detectors, so it "
          "only measures";
      d.where = l.where;
      out_.scenario.detectors.push_back(d);
    }
  }

  double sig_offset_of(const std::string& id) const {
    auto it = program_offsets_.find(id);
    return it == program_offsets_.end() ? 0.0 : it->second;
  }

  /// Signal whose settings list loop `lid` (the first one, in file order of the settings).
  std::string loop_signal(const std::string& lid) const {
    for (const auto& [sid, c] : settings_)
      for (const CfgPhase& p : c.phases)
        if (std::find(p.loops.begin(), p.loops.end(), lid) != p.loops.end()) return sid;
    return {};
  }

  /// A loop position as SUMO reads it (negative: from the lane end), kept on the lane as SUMO's
  /// friendlyPos does: the settings were made for the older network, whose lanes are up to a
  /// few metres longer.
  double loop_pos(const std::string& id, double pos, const LinkSpec& l) {
    if (pos < 0) pos += l.length_m;
    if (pos > l.length_m || pos < 0) {
      moved_loops_.push_back(id + " (" + fmt(pos) + " m on " + fmt(l.length_m) + " m)");
      pos = std::clamp(pos, 0.0, l.length_m);
    }
    return pos;
  }

  /// Adds a settings loop as an actuator (once) and returns its id.
  std::string use_cfg_loop(const std::string& signal, const std::string& lid) {
    if (used_cfg_loops_.insert(lid).second) {
      const CfgLoop& l = cfg_loops_.at(lid);
      const auto [edge, lane] = split_lane(l.lane);
      const LinkSpec* lk = link(edge);
      if (!lk || lane < 0) throw std::runtime_error(where_of(l.where) + "loop " + lid + " on unknown lane " + l.lane);
      DetectorSpec d;
      d.id = lid;
      d.link = edge;
      d.lane = lane;
      d.pos_m = loop_pos(lid, l.pos, *lk);
      d.role = DetectorRole::actuator;
      d.signal = signal;
      d.note = "settings loop, " + fmt_m(lk->length_m - d.pos_m) + " m before the stop line";
      d.where = l.where;
      out_.scenario.detectors.push_back(d);
    }
    return lid;
  }

  /// Loops for side phase `p` of a signal without settings: one per incoming lane with a
  /// protected (G) movement in it, `side_loop_m` before the stop line.
  std::vector<std::string> side_loops(const SignalSpec& sig, int p) {
    std::vector<std::string> ids;
    std::set<std::pair<std::string, int>> lanes;
    for (const ConnectionSpec& c : out_.scenario.connections) {
      if (c.signal != sig.id || c.signal_index < 0) continue;
      if (state_at(sig.phases[static_cast<std::size_t>(p)], c.signal_index) != 'G') continue;
      if (!lanes.insert({c.from_link, c.from_lane}).second) continue;
      const LinkSpec& l = *link(c.from_link);
      const std::string id = "side_" + c.from_link + "_" + std::to_string(c.from_lane);
      if (!side_loop_ids_.count(id)) {
        side_loop_ids_.insert(id);
        DetectorSpec d;
        d.id = id;
        d.link = c.from_link;
        d.lane = c.from_lane;
        d.pos_m = std::max(0.0, l.length_m - opt_.placement.side_loop_m);
        d.role = DetectorRole::actuator;
        d.signal = sig.id;
        d.note =
            "side-phase loop, " + fmt_m(l.length_m - d.pos_m) + " m before the stop line (signal without settings)";
        d.where = l.where;
        out_.scenario.detectors.push_back(d);
      }
      ids.push_back(id);
    }
    return ids;
  }

  // ------------------------------------------------------------------ conflicts
  /// yields_to of every movement that can be permissive: signalised movements that show 'g' in
  /// some phase, and unsignalised minor movements, from the junction's response matrix (the
  /// rightmost bit of a response is request 0). Requests are matched to movements through the
  /// internal lanes SUMO lists for the junction.
  void derive_yields() {
    Scenario& s = out_.scenario;
    std::map<std::string, std::pair<std::string, std::size_t>> request_of_lane;  // internal lane -> (junction, request)
    for (const auto& [jid, j] : junctions_)
      for (std::size_t i = 0; i < j.int_lanes.size(); ++i) request_of_lane[j.int_lanes[i]] = {jid, i};
    request_of_conn_.assign(s.connections.size(), {"", 0});
    int unmapped = 0;
    for (std::size_t c = 0; c < s.connections.size(); ++c) {
      // The first of the movement's internal lanes that is a request's lane.
      for (const std::string& lane : via_parts(c)) {
        if (auto it = request_of_lane.find(lane); it != request_of_lane.end()) {
          request_of_conn_[c] = it->second;
          conn_of_request_[it->second] = static_cast<int>(c);
          break;
        }
      }
      if (request_of_conn_[c].first.empty() && !conn_via_[c].empty()) ++unmapped;
    }
    std::map<std::string, const SignalSpec*> sig;
    for (const SignalSpec& g : s.signals) sig[g.id] = &g;
    int with_yields = 0, no_internal = 0, kept_clear = 0, waiting_inside = 0;
    for (std::size_t c = 0; c < s.connections.size(); ++c) {
      ConnectionSpec& cs = s.connections[c];
      const auto& [jid, req] = request_of_conn_[c];
      if (jid.empty()) {
        no_internal += conn_via_[c].empty();
        continue;
      }
      // MSRightOfWayJunction::postloadInit gives every link of a junction its logic's hasFoes (some
      // response bit set anywhere in the junction); MSVehicle::keepClear needs that and the
      // connection's keepClear (default true).
      const JunctionData& jd = junctions_.at(jid);
      const bool has_foes = std::any_of(jd.responses.begin(), jd.responses.end(),
                                        [](const std::string& r) { return r.find('1') != std::string::npos; });
      cs.keep_clear = cs.via_length_m.has_value() && conn_keep_clear_[c] && has_foes;
      kept_clear += cs.keep_clear;
      cs.waits_inside = cs.via_length_m.has_value() && req < jd.conts.size() && jd.conts[req];
      waiting_inside += cs.waits_inside;
      if (!cs.signal.empty()) {
        auto g = sig.find(cs.signal);
        if (g == sig.end()) continue;  // an unknown tlLogic: validation tells
        bool permissive = false;
        for (const PhaseSpec& ph : g->second->phases) permissive = permissive || state_at(ph, cs.signal_index) == 'g';
        if (!permissive) continue;
      }
      const JunctionData& j = junctions_.at(jid);
      if (req >= j.responses.size()) continue;
      const std::string& resp = j.responses[req];
      const std::size_t n = resp.size();
      for (std::size_t k = 0; k < n; ++k) {
        if (resp[n - 1 - k] != '1') continue;
        auto it = conn_of_request_.find({jid, k});
        if (it != conn_of_request_.end()) cs.yields_to.push_back(it->second);
      }
      std::sort(cs.yields_to.begin(), cs.yields_to.end());
      with_yields += !cs.yields_to.empty();
    }
    if (unmapped)
      warn(std::to_string(unmapped) +
           " movements could not be matched to their junction's requests: no yields_to for them");
    if (no_internal)
      note(std::to_string(no_internal) +
           " movements without internal lanes (network built without them): no yields_to derived");
    if (kept_clear)
      note(std::to_string(kept_clear) +
           " movements keep their junction clear (a junction with foes, SUMO's keepClear): vehicles wait before "
           "the via while the space beyond cannot take them");
    if (waiting_inside)
      note(std::to_string(waiting_inside) +
           " movements wait inside their junction in SUMO (cont links, waits_inside): not slowed at the line to see "
           "their foes");
    if (with_yields)
      note(std::to_string(with_yields) +
           " permissive movements (signalised 'g', or unsignalised minor) get yields_to from SUMO's junction response "
           "matrices");
  }

  /// Where each movement's via crosses the internal lanes of its foes, as SUMO's exit links hold
  /// it (MSRightOfWayJunction::postloadInit gives an exit link the internal lanes of the
  /// junction's foes matrix, and the first part of a foe it yields to that waits inside;
  /// MSLink::setRequestInformation places the crossing points). Movements that share their origin
  /// or their target with the foe meet it by another rule of SUMO's and get no crossing; nor do
  /// movements that wait inside their junction.
  void derive_crossings() {
    Scenario& s = out_.scenario;
    int with = 0, total = 0;
    for (std::size_t c = 0; c < s.connections.size(); ++c) {
      ConnectionSpec& cs = s.connections[c];
      const std::vector<std::string> own_parts = via_parts(c);
      if (!own_parts.empty()) cs.via_width_m = internal_lanes_.at(own_parts.front()).geometry.width_m;
      const auto& [jid, req] = request_of_conn_[c];
      if (jid.empty() || own_parts.size() != 1 || cs.waits_inside) continue;
      const JunctionData& j = junctions_.at(jid);
      if (req >= j.foes.size()) continue;
      const ViaGeometry& own = internal_lanes_.at(own_parts.front()).geometry;
      const std::string& foes = j.foes[req];
      const std::string response = req < j.responses.size() ? j.responses[req] : std::string();
      for (std::size_t k = 0; k < foes.size(); ++k) {
        if (foes[foes.size() - 1 - k] != '1') continue;
        auto fc = conn_of_request_.find({jid, k});
        if (fc == conn_of_request_.end() || k >= j.int_lanes.size()) continue;
        const ConnectionSpec& o = s.connections[static_cast<std::size_t>(fc->second)];
        if (o.from_link == cs.from_link && o.from_lane == cs.from_lane) continue;  // same origin
        if (o.to_link == cs.to_link && o.to_lane == cs.to_lane) continue;          // same target
        const std::vector<std::string> parts = via_parts(static_cast<std::size_t>(fc->second));
        const auto lane_at = std::find(parts.begin(), parts.end(), j.int_lanes[k]);
        if (lane_at == parts.end()) continue;
        const bool yields = k < response.size() && response[response.size() - 1 - k] == '1';
        std::vector<std::size_t> stretches{static_cast<std::size_t>(lane_at - parts.begin())};
        if (yields && lane_at != parts.begin())
          stretches.push_back(static_cast<std::size_t>(lane_at - parts.begin()) - 1);
        for (std::size_t part : stretches) {
          const ViaGeometry& foe = internal_lanes_.at(parts[part]).geometry;
          const CrossingLengths x = crossing_lengths(own, foe);
          if (!x.crosses) continue;
          ViaCrossing vc;
          vc.foe = fc->second;
          vc.behind_m = x.behind_m;
          vc.foe_at_m = foe.length_m - x.foe_behind_m;
          if (parts.size() > 1) {
            double from = 0.0;
            for (std::size_t q = 0; q < part; ++q) from += internal_lanes_.at(parts[q]).geometry.length_m;
            vc.foe_from_m = from;
            vc.foe_to_m = from + foe.length_m;
          }
          cs.crossings.push_back(vc);
          ++total;
        }
      }
      with += !cs.crossings.empty();
    }
    if (with)
      note(std::to_string(total) + " crossings of vias, on " + std::to_string(with) +
           " movements, from the shapes of SUMO's internal lanes: a vehicle treats a foe inside the junction that has "
           "not yet passed the crossing point as a leader");
  }

  /// Lane changes at junctions: whenever a lane that a movement leaves from cannot reach, on the
  /// link it enters, a lane towards some link that follows, it is also connected to the nearest
  /// lane (by index) that can. The added connections copy the movement's signal index, direction
  /// and yields_to and follow it in the list; whoever yields to the movement also yields to them.
  void junction_lane_changes() {
    Scenario& s = out_.scenario;
    std::map<std::string, std::map<int, std::set<std::string>>> towards;  // link -> lane -> links it leads to
    for (const ConnectionSpec& c : s.connections) towards[c.from_link][c.from_lane].insert(c.to_link);
    std::vector<ConnectionSpec> out;
    std::vector<std::vector<int>> group_of(s.connections.size());  // old index -> new indices of its movement lane
    std::vector<bool> done(s.connections.size(), false);
    std::vector<int> new_index(s.connections.size(), -1);  // old index -> its own new index
    int added = 0;
    for (std::size_t i = 0; i < s.connections.size(); ++i) {
      if (done[i]) continue;
      const ConnectionSpec& base = s.connections[i];
      std::vector<std::size_t> members;  // every connection of this lane into this link
      for (std::size_t j = i; j < s.connections.size(); ++j) {
        const ConnectionSpec& c = s.connections[j];
        if (c.from_link == base.from_link && c.from_lane == base.from_lane && c.to_link == base.to_link)
          members.push_back(j);
      }
      std::vector<int> group;
      std::set<int> reached;
      for (std::size_t j : members) {
        done[j] = true;
        new_index[j] = static_cast<int>(out.size());
        group.push_back(static_cast<int>(out.size()));
        reached.insert(s.connections[j].to_lane);
        out.push_back(s.connections[j]);
      }
      // Links after the entered one that the reached lanes do not lead to.
      const auto& next = towards[base.to_link];
      std::set<std::string> after, covered;
      for (const auto& [lane, links] : next) after.insert(links.begin(), links.end());
      for (int l : reached)
        if (auto it = next.find(l); it != next.end()) covered.insert(it->second.begin(), it->second.end());
      std::set<int> extra;
      for (const std::string& n2 : after) {
        if (covered.count(n2)) continue;
        int best = -1, best_dist = 0;
        for (const auto& [lane, links] : next) {
          if (!links.count(n2)) continue;
          int dist = std::numeric_limits<int>::max();
          for (int r : reached) dist = std::min(dist, std::abs(lane - r));
          if (best < 0 || dist < best_dist) {
            best = lane;
            best_dist = dist;
          }
        }
        if (best >= 0) extra.insert(best);
      }
      for (int l : extra) {
        ConnectionSpec c = base;
        c.to_lane = l;
        group.push_back(static_cast<int>(out.size()));
        out.push_back(c);
        ++added;
      }
      for (std::size_t j : members) group_of[j] = group;
    }
    for (ConnectionSpec& c : out) {
      std::vector<int> y;
      for (int j : c.yields_to)
        y.insert(y.end(), group_of[static_cast<std::size_t>(j)].begin(), group_of[static_cast<std::size_t>(j)].end());
      std::sort(y.begin(), y.end());
      y.erase(std::unique(y.begin(), y.end()), y.end());
      c.yields_to = y;
      // A crossing lies on the foe's own via: it follows that movement, not the copies of its lane.
      for (ViaCrossing& x : c.crossings) x.foe = new_index[static_cast<std::size_t>(x.foe)];
    }
    s.connections = std::move(out);
    note("junction lane changes: " + std::to_string(added) +
         " connections added, each from a lane whose movement could not otherwise reach a lane towards some next link, "
         "to the "
         "nearest lane that can (sasim does not change lanes within a link)");
  }

  // ------------------------------------------------------------------ the paper's detectors
  /// The unique upstream continuation of link `id`: the one link feeding it, provided every
  /// movement of that link leads onto `id` and no signal stands between them.
  const LinkSpec* continuation(const std::string& id) const {
    const LinkSpec* up = nullptr;
    for (const ConnectionSpec& c : out_.scenario.connections) {
      if (c.to_link != id) continue;
      if (up && up->id != c.from_link) return nullptr;
      up = link(c.from_link);
    }
    if (!up || up->id == id) return nullptr;
    for (const ConnectionSpec& c : out_.scenario.connections)
      if (c.from_link == up->id && (c.to_link != id || !c.signal.empty())) return nullptr;
    return up;
  }

  /// Lanes feeding lane `lane` of link `id` (link, lane), in connection order.
  std::vector<std::pair<std::string, int>> feeders(const std::string& id, int lane) const {
    std::vector<std::pair<std::string, int>> out;
    for (const ConnectionSpec& c : out_.scenario.connections)
      if (c.to_link == id && c.to_lane == lane &&
          std::find(out.begin(), out.end(), std::make_pair(c.from_link, c.from_lane)) == out.end())
        out.emplace_back(c.from_link, c.from_lane);
    return out;
  }

  /// `id`, or, when another signal's detector already has it, `id` qualified by the signal.
  std::string unique_id(const std::string& id, const std::string& signal) const {
    auto it = placed_signal_.find(id);
    return it == placed_signal_.end() || it->second == signal ? id : id + "_for_" + signal;
  }

  void add_loop(const std::string& id, const std::string& link_id, int lane, double pos, DetectorRole role,
                const std::string& signal, const std::string& why) {
    if (placed_signal_.count(id)) return;
    placed_signal_[id] = signal;
    DetectorSpec d;
    d.id = id;
    d.link = link_id;
    d.lane = lane;
    d.pos_m = pos;
    d.role = role;
    d.signal = signal;
    d.note = why;
    d.where = link(link_id)->where;  // problems with a placed loop are found at its edge
    out_.scenario.detectors.push_back(d);
  }

  /// Actuator, counter and stop bar on each approach of every time_gap signal's phase 0: the
  /// links with a protected (G) movement in it; on each of their lanes with a G or g movement.
  void place_paper_detectors() {
    const PaperDetectorPlacement& pl = opt_.placement;
    std::set<std::string> entry_links;
    for (const FlowSpec& f : out_.scenario.flows) entry_links.insert(f.from_link);
    for (const VehicleSpec& v : out_.scenario.vehicles)
      for (const RouteSpec& r : out_.scenario.routes)
        if (r.id == v.route && !r.links.empty()) entry_links.insert(r.links.front());
    for (SignalSpec& sig : out_.scenario.signals) {
      if (sig.kind != ControllerKind::time_gap || sig.phases.empty()) continue;
      std::vector<std::string> approaches;
      std::map<std::string, std::set<int>> lanes0;
      for (const ConnectionSpec& c : out_.scenario.connections) {
        if (c.signal != sig.id) continue;
        const char st = state_at(sig.phases.front(), c.signal_index);
        if (st == 'G' && std::find(approaches.begin(), approaches.end(), c.from_link) == approaches.end())
          approaches.push_back(c.from_link);
        if (st == 'G' || st == 'g') lanes0[c.from_link].insert(c.from_lane);
      }
      std::vector<std::string> actuators;
      for (const std::string& a : approaches) place_on_approach(sig, a, lanes0[a], entry_links, actuators);
      sig.phases.front().actuators = actuators;
      std::string& how = out_.signal_notes[sig.id];
      how += " Phase-0 approaches: " + listing(approaches, 20) + ".";
    }
    note("paper detectors: actuator " + fmt(pl.actuator_m) + " m before the stop line (within " +
         fmt(pl.actuator_min_m) + "-" + fmt(pl.actuator_max_m) + " m), counter at least " + fmt(pl.counter_gap_m) +
         " m upstream of it (at most " + fmt(pl.counter_max_m) +
         " m from the line, as far up as the link allows), stop bar " + fmt(pl.stop_bar_m) +
         " m before the line; loops stay " + fmt(pl.link_start_m) + " m from a link's start");
  }

  void place_on_approach(const SignalSpec& sig, const std::string& approach, const std::set<int>& lanes,
                         const std::set<std::string>& entry_links, std::vector<std::string>& actuators) {
    const PaperDetectorPlacement& pl = opt_.placement;
    const LinkSpec& A = *link(approach);
    // The approach and its unique upstream continuation, with each link's distance from the line.
    std::vector<const LinkSpec*> chain{&A};
    std::vector<double> from_line{0.0};
    while (from_line.back() + chain.back()->length_m < pl.counter_max_m) {
      const LinkSpec* up = continuation(chain.back()->id);
      if (!up || std::find(chain.begin(), chain.end(), up) != chain.end()) break;
      from_line.push_back(from_line.back() + chain.back()->length_m);
      chain.push_back(up);
    }
    // Actuator: on the link nearest the line that has room for it within the paper's range.
    std::size_t host = chain.size();
    double act_lo = 0, act_hi = 0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      act_lo = std::max(pl.actuator_min_m, from_line[k]);
      act_hi = std::min(pl.actuator_max_m, from_line[k] + chain[k]->length_m - pl.link_start_m);
      if (act_lo <= act_hi) {
        host = k;
        break;
      }
    }
    const std::string line = "stop line of " + sig.id;
    std::string why;
    if (host == chain.size()) {
      // Nothing upstream to use: the actuator goes as far back as the approach allows.
      host = 0;
      act_lo = act_hi = std::max(0.0, A.length_m - std::min(pl.link_start_m, A.length_m / 2));
      why = "; the " + fmt_m(A.length_m) +
            " m approach has no upstream continuation, so this is short of the paper's " + fmt(pl.actuator_min_m) +
            " m";
      warn(sig.id + ": approach " + approach + " is too short for an actuator " + fmt(pl.actuator_min_m) + "-" +
           fmt(pl.actuator_max_m) + " m before the stop line and has no upstream continuation: actuator " +
           fmt_m(act_lo) + " m before the line");
    }
    const LinkSpec& H = *chain[host];
    const double host_top =
        from_line[host] + H.length_m - pl.link_start_m;  // farthest loop position on H, from the line
    const double cnt_hi = std::min(pl.counter_max_m, host_top);
    const bool counter_on_host = act_lo + pl.counter_gap_m <= cnt_hi;
    // Vehicles entering the network on the host link would never pass a counter upstream of it,
    // and a counter beyond another signal's stop line would time vehicles before they wait there.
    const bool host_is_entry = entry_links.count(H.id) > 0;
    bool behind_signal = false;
    for (const ConnectionSpec& c : out_.scenario.connections)
      behind_signal = behind_signal || (c.to_link == H.id && !c.signal.empty());
    const bool counter_here = counter_on_host || host_is_entry || behind_signal;
    double d_act = std::clamp(pl.actuator_m, act_lo, act_hi);
    if (counter_on_host) {
      d_act = std::clamp(pl.actuator_m, act_lo, std::min(act_hi, cnt_hi - pl.counter_gap_m));
    } else if (counter_here) {
      d_act = act_lo;
    } else {
      // Counters one link up: bring the actuator close enough that the shortest feeder still
      // holds its counter the paper's distance upstream.
      const double base = from_line[host] + H.length_m;
      double reach = pl.counter_max_m;
      for (int l = 0; l < H.lanes; ++l)
        for (const auto& [fl, flane] : feeders(H.id, l))
          reach = std::min(reach, base + std::max(0.0, link(fl)->length_m - pl.link_start_m));
      d_act = std::clamp(pl.actuator_m, act_lo, std::max(act_lo, std::min(act_hi, reach - pl.counter_gap_m)));
    }
    if (host > 0) {
      why = "; on " + H.id + ", the unique upstream continuation of the " + fmt_m(from_line[host]) + " m approach " +
            approach + " (T_a-i counts the whole " + fmt_m(d_act) + " m along the lanes to the stop line)";
    }
    std::vector<int> host_lanes;
    if (host == 0)
      host_lanes.assign(lanes.begin(), lanes.end());
    else
      for (int l = 0; l < H.lanes; ++l) host_lanes.push_back(l);
    for (int l : host_lanes) {
      const std::string act = unique_id("act_" + H.id + "_" + std::to_string(l), sig.id);
      add_loop(act, H.id, l, H.length_m - (d_act - from_line[host]), DetectorRole::actuator, sig.id,
               "paper actuator, " + fmt_m(d_act) + " m before the " + line + why);
      if (std::find(actuators.begin(), actuators.end(), act) == actuators.end()) actuators.push_back(act);
      if (counter_here) {
        const double d_cnt = counter_on_host ? cnt_hi : host_top;
        std::string cwhy = "paper counter, " + fmt_m(d_cnt) + " m before the " + line + ", " + fmt_m(d_cnt - d_act) +
                           " m upstream of its actuator";
        if (!counter_on_host && host_is_entry)
          cwhy += "; short of the paper's " + fmt(pl.counter_gap_m) + " m because vehicles enter the network on " +
                  H.id + " and would miss a counter upstream";
        else if (!counter_on_host)
          cwhy += "; short of the paper's " + fmt(pl.counter_gap_m) + " m because the links upstream of " + H.id +
                  " end at another signal";
        add_loop(unique_id("cnt_" + H.id + "_" + std::to_string(l), sig.id), H.id, l,
                 H.length_m - (d_cnt - from_line[host]), DetectorRole::counter, sig.id, cwhy);
        continue;
      }
      // Counter on the lanes feeding the actuator's lane, one link up.
      const auto feed = feeders(H.id, l);
      if (feed.empty()) {
        warn(sig.id + ": no lane feeds " + H.id + "_" + std::to_string(l) +
             " and the link has no room for a counter: actuator without counter");
        continue;
      }
      for (const auto& [fl, flane] : feed) {
        const LinkSpec& F = *link(fl);
        const double base = from_line[host] + H.length_m;     // distance of F's end from the line
        const double need = d_act + pl.counter_gap_m - base;  // least distance into F from its end
        const double room = F.length_m - pl.link_start_m;
        double x = std::min(room, pl.counter_max_m - base);
        std::string cwhy;
        if (x < need) {
          x = std::max(0.0, room);
          cwhy = "; " + fl + " is too short for the paper's " + fmt(pl.counter_gap_m) + " m";
        }
        x = std::max(0.0, std::min(x, F.length_m));
        const bool branch = continuation(H.id) == nullptr;
        if (branch) cwhy += "; vehicles on this lane may also turn away from " + H.id;
        add_loop(unique_id("cnt_" + fl + "_" + std::to_string(flane), sig.id), fl, flane, F.length_m - x,
                 DetectorRole::counter, sig.id,
                 "paper counter, " + fmt_m(base + x) + " m before the " + line + ", " + fmt_m(base + x - d_act) +
                     " m upstream of its actuator, on " + fl + " upstream of the " + fmt_m(base) +
                     " m between it and the line" + cwhy);
      }
    }
    for (int l : lanes)
      add_loop(unique_id("bar_" + approach + "_" + std::to_string(l), sig.id), approach, l,
               std::max(0.0, A.length_m - pl.stop_bar_m), DetectorRole::stop_bar, sig.id, "paper stop bar");
  }

  // ------------------------------------------------------------------ checks
  /// Routes drawn from the turn ratios must end, and every lane a vehicle can be on must have a
  /// way on along each turn it can take next (the simulator chooses lanes one link ahead and
  /// never changes lane within a link).
  void check_turn_walks() {
    const Scenario& s = out_.scenario;
    if (s.turns.empty()) return;
    std::map<std::string, const TurnSpec*> turn;
    for (const TurnSpec& t : s.turns) turn[t.at_link] = &t;
    std::map<std::string, std::vector<const ConnectionSpec*>> out_of;
    for (const ConnectionSpec& c : s.connections) out_of[c.from_link].push_back(&c);
    // Links from which no sink can be reached: a vehicle there would never leave the network.
    std::set<std::string> ends;
    for (const LinkSpec& l : s.links)
      if (out_of[l.id].empty()) ends.insert(l.id);
    for (bool grew = true; grew;) {
      grew = false;
      for (const TurnSpec& t : s.turns) {
        if (ends.count(t.at_link)) continue;
        for (const auto& [to, pr] : t.to)
          if (pr > 0 && ends.count(to)) {
            ends.insert(t.at_link);
            grew = true;
            break;
          }
      }
    }
    std::vector<std::string> trapped;
    for (const TurnSpec& t : s.turns)
      if (!ends.count(t.at_link)) trapped.push_back(t.at_link);
    if (!trapped.empty()) warn("turn ratios trap vehicles (no way out of the network): " + listing(trapped));
    // Lane-level dead ends: (prev -> at -> next) with positive ratios where some lane of prev
    // that leads onto `at` reaches only lanes of `at` without a connection to `next`. Only a
    // problem where vehicles keep their lanes; with lane changing they change lanes on `at`.
    std::vector<std::string> dead;
    for (const TurnSpec& t : s.run.lane_changing ? std::vector<TurnSpec>{} : s.turns) {
      const std::string& at = t.at_link;
      for (const TurnSpec& up : s.turns) {
        double into = 0;
        for (const auto& [to, pr] : up.to)
          if (to == at) into = pr;
        if (into <= 0) continue;
        for (const auto& [next, pr] : t.to) {
          if (pr <= 0) continue;
          for (const ConnectionSpec* c : out_of[up.at_link]) {
            if (c->to_link != at) continue;
            bool ok = false;
            for (const ConnectionSpec* c2 : out_of[up.at_link])
              if (c2->from_lane == c->from_lane && c2->to_link == at)
                for (const ConnectionSpec* c3 : out_of[at])
                  ok = ok || (c3->from_lane == c2->to_lane && c3->to_link == next);
            if (!ok) {
              dead.push_back(up.at_link + "_" + std::to_string(c->from_lane) + " > " + at + " > " + next);
              break;
            }
          }
        }
      }
    }
    std::sort(dead.begin(), dead.end());
    dead.erase(std::unique(dead.begin(), dead.end()), dead.end());
    if (!dead.empty())
      warn(std::to_string(dead.size()) +
           " turn sequences a vehicle cannot follow from some lane (lane chosen one link ahead, no lane changes): " +
           listing(dead, 30));
  }

  SumoImportOptions opt_;
  SumoImport out_;
  std::map<std::string, SignalSpec> signals_;
  std::map<std::string, double> program_offsets_;
  std::map<std::string, std::size_t> link_index_;
  std::map<std::string, std::vector<int>> lane_map_;
  std::map<std::string, JunctionData> junctions_;
  std::map<std::string, std::string> internal_next_;
  std::map<std::string, InternalLane> internal_lanes_;
  std::map<std::pair<std::string, std::size_t>, int> conn_of_request_;  // (junction, request) -> movement
  std::vector<std::pair<std::string, std::size_t>> request_of_conn_;    // movement -> (junction, request)
  std::map<std::string, std::vector<std::string>> successor_order_;
  std::vector<std::string> conn_via_;
  std::vector<char> conn_keep_clear_;  // per connection: its keepClear attribute (default true)
  std::vector<std::string> dropped_connections_;
  std::map<std::string, CfgIntersection> settings_;
  std::map<std::string, CfgLoop> cfg_loops_;
  std::set<std::string> used_cfg_loops_, side_loop_ids_, type_ids_;
  std::map<std::string, std::string> placed_signal_;  // placed detector id -> its signal
  std::vector<std::string> moved_loops_;
  int internal_edges_ = 0;
};

}  // namespace

SumoFiles read_sumocfg(const std::filesystem::path& cfg) {
  XmlFile f(cfg);
  const pugi::xml_node root = f.doc.child("configuration");
  if (!root) throw std::runtime_error(f.top() + "no <configuration> element");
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
  if (nets.size() != 1) throw std::runtime_error(f.top() + "expected exactly one net-file");
  out.net = nets.front();
  out.routes = list("input", "route-files");
  out.additional = list("input", "additional-files");
  if (const pugi::xml_node s = root.child("random_number").child("seed")) out.seed = s.attribute("value").as_ullong();
  if (const pugi::xml_node e = root.child("time").child("end")) out.end_s = e.attribute("value").as_double();
  if (const pugi::xml_node t = root.child("processing").child("time-to-impatience"))
    out.time_to_impatience_s = t.attribute("value").as_double();
  return out;
}

SumoImport import_sumo(const SumoFiles& files, const SumoImportOptions& options) {
  return Importer(options).run(files);
}

ScenarioWriteOptions import_write_options(const SumoFiles& files, const SumoImport& imported,
                                          const std::string& header) {
  ScenarioWriteOptions o;
  std::ostringstream h;
  if (!header.empty()) h << header << (header.back() == '\n' ? "" : "\n") << '\n';
  auto name = [](const fs::path& p) { return p.filename().string(); };
  h << "Written by `sasim import-sumo` from " << name(files.net);
  for (const auto& r : files.routes) h << ", routes " << name(r);
  for (const auto& a : files.additional) h << ", additional " << name(a);
  if (files.flows) h << ", flows " << name(*files.flows);
  if (files.turns) h << ", turns " << name(*files.turns);
  if (files.signals) h << ", signal settings " << name(*files.signals);
  h << ".\n";
  if (!imported.notes.empty()) {
    h << "\nImport notes:\n";
    for (const std::string& n : imported.notes) h << "- " << n << '\n';
  }
  if (!imported.warnings.empty()) {
    h << "\nImport warnings (read but not represented, or changed):\n";
    for (const std::string& w : imported.warnings) {
      // Paths in messages are reduced to file names, as above.
      std::string line = w;
      std::vector<fs::path> inputs{files.net};
      inputs.insert(inputs.end(), files.routes.begin(), files.routes.end());
      inputs.insert(inputs.end(), files.additional.begin(), files.additional.end());
      for (const auto* p : {&files.flows, &files.turns, &files.signals})
        if (*p) inputs.push_back(**p);
      for (const fs::path& p : inputs) {
        // Scan forward past each replacement: the name is part of the path it replaces (and is
        // the whole of it when the file was given without a folder).
        const std::string full = p.string(), short_name = name(p);
        for (std::size_t at = 0; !full.empty() && (at = line.find(full, at)) != std::string::npos;
             at += short_name.size())
          line.replace(at, full.size(), short_name);
      }
      h << "- " << line << '\n';
    }
  }
  o.header = h.str();
  o.signal_comments = imported.signal_notes;
  return o;
}

}  // namespace sasim::sim::io
