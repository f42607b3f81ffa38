#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "sim/scenario.h"
#include "sim/signal.h"

namespace sasim::sim {

std::string to_string(const ScenarioIssue& issue) {
  std::ostringstream os;
  os << (issue.where.file.empty() ? "<scenario>" : issue.where.file) << ':' << issue.where.line << ": ";
  if (!issue.where.element.empty()) os << issue.where.element << ": ";
  os << issue.field << ": " << issue.message;
  return os.str();
}

namespace {

/// Least deceleration: SUMO's brake gap counts whole braking steps in an int.
constexpr double kMinDecel_mps2 = 0.01;
/// Least headway of a period flow (36000 veh/h): a lane takes one vehicle per 1 s step.
constexpr double kMinPeriod_s = 0.1;

class Checker {
 public:
  explicit Checker(const Scenario& s) : s_(s) {}

  std::vector<ScenarioIssue> run() {
    check_run();
    if (s_.links.empty()) add(file_level(), "links", "the scenario has no links: there is nothing to simulate");
    check_nodes_links();
    check_connections();
    check_detectors();
    check_signals();
    check_types();
    check_routes_turns_flows();
    check_reachability();
    return std::move(issues_);
  }

 private:
  void add(const SourceLocation& w, const std::string& field, const std::string& msg) {
    SourceLocation at = w;
    if (at.file.empty()) at.file = s_.source_file;
    issues_.push_back({at, field, msg});
  }
  static std::string idx(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }
  static bool finite(double x) { return std::isfinite(x); }
  /// Whether `x` lies in [lo, hi]; false for NaN.
  static bool within(double x, double lo, double hi) { return x >= lo && x <= hi; }
  /// Where an issue about the whole file goes: its [run] table, else its first line.
  SourceLocation file_level() const { return s_.run.where.line ? s_.run.where : SourceLocation{s_.source_file, 1}; }
  /// A time in [0, kMaxTime_s] s; NaN and infinity are refused.
  void time(const SourceLocation& w, const std::string& field, double x) {
    if (!within(x, 0.0, kMaxTime_s))
      add(w, field, "must be a number of seconds in [0, " + num(kMaxTime_s) + "]; got " + num(x));
  }

  void check_run() {
    const SourceLocation w = file_level();
    if (!(s_.run.duration_s > 0) || !finite(s_.run.duration_s))
      add(w, "run.duration_s", "must be a positive number of seconds");
    else if (s_.run.duration_s > kMaxTime_s)
      add(w, "run.duration_s", "must be at most " + num(kMaxTime_s) + " s; got " + num(s_.run.duration_s));
    if (s_.run.step_s != 1.0) add(w, "run.step_s", "the simulator runs at a 1 s step; got " + num(s_.run.step_s));
  }

  static std::string num(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  }

  void check_nodes_links() {
    for (std::size_t i = 0; i < s_.nodes.size(); ++i) {
      const NodeSpec& n = s_.nodes[i];
      if (n.id.empty()) add(n.where, idx("nodes", i) + ".id", "is empty");
      if (!node_ids_.insert(n.id).second) add(n.where, idx("nodes", i) + ".id", "duplicate node id '" + n.id + "'");
      // Coordinates only place the network (exports, figures): any finite value will do.
      if (!finite(n.x_m)) add(n.where, idx("nodes", i) + ".x_m", "must be a finite coordinate; got " + num(n.x_m));
      if (!finite(n.y_m)) add(n.where, idx("nodes", i) + ".y_m", "must be a finite coordinate; got " + num(n.y_m));
    }
    for (std::size_t i = 0; i < s_.links.size(); ++i) {
      const LinkSpec& l = s_.links[i];
      const std::string f = idx("links", i);
      if (l.id.empty()) add(l.where, f + ".id", "is empty");
      if (links_.count(l.id)) add(l.where, f + ".id", "duplicate link id '" + l.id + "'");
      links_[l.id] = &l;
      if (!node_ids_.count(l.from_node)) add(l.where, f + ".from", "unknown node '" + l.from_node + "'");
      if (!node_ids_.count(l.to_node)) add(l.where, f + ".to", "unknown node '" + l.to_node + "'");
      if (!(l.length_m > 0) || !finite(l.length_m))
        add(l.where, f + ".length_m", "must be positive; got " + num(l.length_m));
      else if (l.length_m > kMaxLength_m)
        add(l.where, f + ".length_m", "must be at most " + num(kMaxLength_m) + " m; got " + num(l.length_m));
      if (!(l.speed_limit_mps > 0) || !finite(l.speed_limit_mps))
        add(l.where, f + ".speed_mps", "must be positive; got " + num(l.speed_limit_mps));
      else if (l.speed_limit_mps > kMaxSpeed_mps)
        add(l.where, f + ".speed_mps", "must be at most " + num(kMaxSpeed_mps) + " m/s; got " + num(l.speed_limit_mps));
      if (l.lanes < 1 || l.lanes > kMaxLanes)
        add(l.where, f + ".lanes",
            "must be between 1 and " + std::to_string(kMaxLanes) + "; got " + std::to_string(l.lanes));
    }
  }

  const LinkSpec* link(const std::string& id) const {
    auto it = links_.find(id);
    return it == links_.end() ? nullptr : it->second;
  }

  /// A via is given whole (length and speed) or not at all.
  void check_via(const ConnectionSpec& c, const std::string& f) {
    if (c.via_length_m.has_value() != c.via_speed_mps.has_value())
      add(c.where, f + (c.via_length_m ? ".via_speed_mps" : ".via_length_m"),
          "give both via_length_m and via_speed_mps, or neither");
    if (c.via_length_m && (!(*c.via_length_m > 0) || !finite(*c.via_length_m)))
      add(c.where, f + ".via_length_m", "must be positive and finite; got " + num(*c.via_length_m));
    if (c.via_speed_mps && (!(*c.via_speed_mps > 0) || !finite(*c.via_speed_mps)))
      add(c.where, f + ".via_speed_mps", "must be positive and finite; got " + num(*c.via_speed_mps));
    if (c.keep_clear && !c.via_length_m)
      add(c.where, f + ".keep_clear", "a junction is kept clear on its vias: give via_length_m and via_speed_mps");
    if (c.waits_inside && !c.via_length_m)
      add(c.where, f + ".waits_inside", "a movement waits inside its junction on its via: give via_length_m and via_speed_mps");
  }

  void check_connections() {
    std::set<std::tuple<std::string, int, std::string, int>> seen;
    for (std::size_t i = 0; i < s_.connections.size(); ++i) {
      const ConnectionSpec& c = s_.connections[i];
      const std::string f = idx("connections", i);
      const LinkSpec* a = link(c.from_link);
      const LinkSpec* b = link(c.to_link);
      if (!a) add(c.where, f + ".from", "unknown link '" + c.from_link + "'");
      if (!b) add(c.where, f + ".to", "unknown link '" + c.to_link + "'");
      if (a && (c.from_lane < 0 || c.from_lane >= a->lanes))
        add(c.where, f + ".from_lane",
            "lane " + std::to_string(c.from_lane) + " does not exist on link '" + a->id + "'");
      if (b && (c.to_lane < 0 || c.to_lane >= b->lanes))
        add(c.where, f + ".to_lane", "lane " + std::to_string(c.to_lane) + " does not exist on link '" + b->id + "'");
      if (a && b && a->to_node != b->from_node)
        add(c.where, f,
            "link '" + a->id + "' ends at node '" + a->to_node + "' but '" + b->id + "' starts at '" + b->from_node +
                "'");
      if (!seen.insert({c.from_link, c.from_lane, c.to_link, c.to_lane}).second)
        add(c.where, f, "duplicate connection");
      if (c.signal.empty() && c.signal_index >= 0) add(c.where, f + ".link_index", "given without a signal");
      if (!c.signal.empty()) {
        if (c.signal_index < 0)
          add(c.where, f + ".link_index", "a signalised connection needs its index in the state string");
        signal_refs_.push_back(i);
      }
      if (a && b) successors_[a->id].insert(b->id);
      check_via(c, f);
    }
    // Yielding is a relation between movements that meet at one junction.
    for (std::size_t i = 0; i < s_.connections.size(); ++i) {
      const ConnectionSpec& c = s_.connections[i];
      const std::string f = idx("connections", i) + ".yields_to";
      const LinkSpec* a = link(c.from_link);
      for (int j : c.yields_to) {
        if (j < 0 || j >= static_cast<int>(s_.connections.size())) {
          add(c.where, f, "index " + std::to_string(j) + " is not a connection");
        } else if (static_cast<std::size_t>(j) == i) {
          add(c.where, f, "a movement cannot yield to itself");
        } else if (const LinkSpec* b = link(s_.connections[static_cast<std::size_t>(j)].from_link);
                   a && b && a->to_node != b->to_node) {
          add(c.where, f,
              "connection " + std::to_string(j) + " does not meet it: it enters node '" + b->to_node + "', this one '" +
                  a->to_node + "'");
        }
      }
      check_crossings(c, i);
    }
  }

  /// A crossing joins two vias of one junction, at points that lie on them.
  void check_crossings(const ConnectionSpec& c, std::size_t i) {
    const std::string base = idx("connections", i);
    if (!(c.via_width_m > 0) || !finite(c.via_width_m))
      add(c.where, base + ".via_width_m", "must be positive and finite; got " + num(c.via_width_m));
    if (c.crossings.empty()) return;
    if (!c.via_length_m)
      add(c.where, base + ".crossings", "a crossing lies on the via: give via_length_m and via_speed_mps");
    if (c.waits_inside)
      add(c.where, base + ".crossings",
          "a movement that waits inside its junction meets its foes at its waiting point, which sasim does not model: "
          "give it no crossings");
    const LinkSpec* a = link(c.from_link);
    for (std::size_t k = 0; k < c.crossings.size(); ++k) {
      const ViaCrossing& x = c.crossings[k];
      const std::string f = base + ".crossings[" + std::to_string(k) + "]";
      if (x.foe < 0 || x.foe >= static_cast<int>(s_.connections.size())) {
        add(c.where, f + ".foe", "index " + std::to_string(x.foe) + " is not a connection");
        continue;
      }
      const ConnectionSpec& o = s_.connections[static_cast<std::size_t>(x.foe)];
      if (static_cast<std::size_t>(x.foe) == i) add(c.where, f + ".foe", "a via does not cross itself");
      if (const LinkSpec* b = link(o.from_link); a && b && a->to_node != b->to_node)
        add(c.where, f + ".foe", "the foe enters node '" + b->to_node + "', this movement '" + a->to_node + "'");
      if (!o.via_length_m) {
        add(c.where, f + ".foe", "the foe has no via to cross");
        continue;
      }
      if (c.via_length_m && (!(x.behind_m >= 0) || x.behind_m > *c.via_length_m))
        add(c.where, f + ".behind_m",
            "must lie on the via, between 0 and " + num(*c.via_length_m) + " m; got " + num(x.behind_m));
      const double to = x.foe_to_m.value_or(*o.via_length_m);
      if (!(x.foe_from_m >= 0) || !(to > x.foe_from_m) || to > *o.via_length_m)
        add(c.where, f + ".foe_part_m",
            "must be a stretch [from, to] of the foe's via (0 to " + num(*o.via_length_m) + " m); got [" +
                num(x.foe_from_m) + ", " + num(to) + "]");
      else if (!(x.foe_at_m >= 0) || x.foe_at_m > to - x.foe_from_m)
        add(c.where, f + ".foe_at_m",
            "must lie on the foe's stretch, between 0 and " + num(to - x.foe_from_m) + " m; got " + num(x.foe_at_m));
    }
  }

  void check_detectors() {
    std::set<std::string> ids;
    for (std::size_t i = 0; i < s_.detectors.size(); ++i) {
      const DetectorSpec& d = s_.detectors[i];
      const std::string f = idx("detectors", i);
      if (!ids.insert(d.id).second) add(d.where, f + ".id", "duplicate detector id '" + d.id + "'");
      detectors_[d.id] = &d;
      const LinkSpec* l = link(d.link);
      if (!l) {
        add(d.where, f + ".link", "unknown link '" + d.link + "'");
        continue;
      }
      if (d.lane < 0 || d.lane >= l->lanes)
        add(d.where, f + ".lane", "lane " + std::to_string(d.lane) + " does not exist on '" + l->id + "'");
      if (!(d.pos_m >= 0) || d.pos_m > l->length_m)
        add(d.where, f + ".pos_m",
            "position " + num(d.pos_m) + " m is outside link '" + l->id + "' (length " + num(l->length_m) + " m)");
    }
  }

  void check_signals() {
    std::map<std::string, const SignalSpec*> sigs;
    for (std::size_t i = 0; i < s_.signals.size(); ++i) {
      const SignalSpec& sg = s_.signals[i];
      const std::string f = idx("signals", i);
      if (sigs.count(sg.id)) add(sg.where, f + ".id", "duplicate signal id '" + sg.id + "'");
      sigs[sg.id] = &sg;
      if (sg.phases.empty()) {
        add(sg.where, f + ".phases", "a signal needs at least one phase");
        continue;
      }
      const std::size_t n = sg.phases[0].state.size();
      double sum_min = 0, sum_max = 0, sum_dur = 0;
      int coordinated = 0, actuated = 0;
      for (std::size_t p = 0; p < sg.phases.size(); ++p) {
        const PhaseSpec& ph = sg.phases[p];
        const std::string pf = f + ".phases[" + std::to_string(p) + "]";
        const SourceLocation& w = ph.where.line ? ph.where : sg.where;
        if (ph.state.size() != n)
          add(w, pf + ".state",
              "has " + std::to_string(ph.state.size()) + " movements, phase 0 has " + std::to_string(n));
        if (ph.state.find_first_not_of("rygGsuoO") != std::string::npos)
          add(w, pf + ".state", "unknown state character in '" + ph.state + "' (SUMO's r y g G s u o O)");
        if (ph.duration_s < 0)
          add(w, pf + ".duration_s", "is negative: " + num(ph.duration_s));
        else
          time(w, pf + ".duration_s", ph.duration_s);
        if (ph.min_dur_s < 0)
          add(w, pf + ".min_s", "is negative: " + num(ph.min_dur_s));
        else
          time(w, pf + ".min_s", ph.min_dur_s);
        if (ph.max_dur_s < 0)
          add(w, pf + ".max_s", "is negative: " + num(ph.max_dur_s));
        else
          time(w, pf + ".max_s", ph.max_dur_s);
        if (ph.earliest_end_s != -1.0) time(w, pf + ".earliest_end_s", ph.earliest_end_s);
        if (ph.latest_end_s != -1.0) time(w, pf + ".latest_end_s", ph.latest_end_s);
        if (ph.role == PhaseRole::fixed) {
          if (!(ph.duration_s > 0)) add(w, pf + ".duration_s", "a fixed phase needs a positive duration");
          sum_min += ph.duration_s;
          sum_max += ph.duration_s;
        } else {
          if (ph.min_dur_s > ph.max_dur_s)
            add(w, pf + ".min_s", "min " + num(ph.min_dur_s) + " s exceeds max " + num(ph.max_dur_s) + " s");
          sum_min += ph.min_dur_s;
          sum_max += ph.max_dur_s;
          coordinated += ph.role == PhaseRole::coordinated;
          actuated += ph.role == PhaseRole::actuated;
        }
        sum_dur += ph.duration_s > 0 ? ph.duration_s : ph.min_dur_s;
        if (!ph.actuators.empty() && !(sg.kind == ControllerKind::time_gap && ph.role == PhaseRole::actuated))
          add(w, pf + ".actuators", "only actuated phases of time_gap signals have actuators");
        for (std::size_t a = 0; a < ph.actuators.size(); ++a) {
          auto it = detectors_.find(ph.actuators[a]);
          if (it == detectors_.end()) {
            add(w, pf + ".actuators", "unknown detector '" + ph.actuators[a] + "'");
          } else if (it->second->role != DetectorRole::actuator) {
            add(w, pf + ".actuators", "detector '" + ph.actuators[a] + "' is not an actuator");
          }
        }
      }
      if (sg.kind == ControllerKind::fixed_time && (actuated || coordinated))
        add(sg.where, f + ".controller", "a fixed_time signal cannot have actuated or coordinated phases");
      // The cycle the controller runs (phases without a duration count 0 s there).
      const double cycle = effective_cycle_s(sg);
      if (sg.cycle_s < 0)
        add(sg.where, f + ".cycle_s", "is negative: " + num(sg.cycle_s));
      else
        time(sg.where, f + ".cycle_s", sg.cycle_s);
      // At a 1 s step a shorter cycle would run several cycles within one step.
      if (cycle > 0 && cycle < 1.0)
        add(sg.where, f + ".cycle_s", "the cycle must last at least the 1 s step; it lasts " + num(cycle) + " s");
      if (sg.kind == ControllerKind::fixed_time && sg.cycle_s > 0 && std::abs(sum_dur - sg.cycle_s) > 1e-9)
        add(sg.where, f + ".cycle_s", "phases last " + num(sum_dur) + " s but the cycle is " + num(sg.cycle_s) + " s");
      if (sg.kind == ControllerKind::time_gap && !(sg.cycle_s > 0))
        add(sg.where, f + ".cycle_s", "a time_gap signal needs its fixed cycle length");
      if (!(cycle > 0) && finite(cycle))
        add(sg.where, f + ".cycle_s", "the cycle is 0 s: give cycle_s or phase durations");
      if (sg.kind == ControllerKind::sumo_actuated) {
        if (!(sg.sumo.max_gap_s > 0) || sg.sumo.max_gap_s > kMaxTime_s)
          add(sg.where, f + ".max_gap_s", "must be positive and finite; got " + num(sg.sumo.max_gap_s));
        if (!within(sg.sumo.detector_gap_s, 0.0, kMaxTime_s))
          add(sg.where, f + ".detector_gap_s",
              "must not be negative, and be finite; got " + num(sg.sumo.detector_gap_s));
        if (!(sg.sumo.passing_time_s > 0) || sg.sumo.passing_time_s > kMaxTime_s)
          add(sg.where, f + ".passing_time_s", "must be positive and finite; got " + num(sg.sumo.passing_time_s));
      }
      if (sg.kind == ControllerKind::time_gap) {
        if (sum_min > cycle + 1e-9 || sum_max < cycle - 1e-9)
          add(sg.where, f + ".phases",
              "phases do not fill the cycle: their durations span [" + num(sum_min) + ", " + num(sum_max) +
                  "] s, the cycle is " + num(cycle) + " s");
        if (coordinated != 1) add(sg.where, f + ".phases", "a time_gap signal needs exactly one coordinated phase");
        if (!(sg.min_gap_s > 0) || sg.min_gap_s > kMaxTime_s)
          add(sg.where, f + ".min_gap_s", "must be positive and finite; got " + num(sg.min_gap_s));
      }
      if (!within(sg.offset_s, -kMaxTime_s, kMaxTime_s))
        add(sg.where, f + ".offset_s",
            "must be a finite number of seconds within " + num(kMaxTime_s) + "; got " + num(sg.offset_s));
      signal_width_[sg.id] = n;
    }
    for (std::size_t i : signal_refs_) {
      const ConnectionSpec& c = s_.connections[i];
      auto it = signal_width_.find(c.signal);
      if (it == signal_width_.end()) {
        add(c.where, idx("connections", i) + ".signal", "unknown signal '" + c.signal + "'");
      } else if (c.signal_index >= static_cast<int>(it->second)) {
        add(c.where, idx("connections", i) + ".link_index",
            "index " + std::to_string(c.signal_index) + " is beyond the signal's " + std::to_string(it->second) +
                " movements");
      }
    }
    for (std::size_t i = 0; i < s_.detectors.size(); ++i) {
      const DetectorSpec& d = s_.detectors[i];
      if (!d.signal.empty() && !signal_width_.count(d.signal))
        add(d.where, idx("detectors", i) + ".signal", "unknown signal '" + d.signal + "'");
    }
  }

  void check_types() {
    for (std::size_t i = 0; i < s_.vehicle_types.size(); ++i) {
      const VehicleTypeSpec& t = s_.vehicle_types[i];
      const std::string f = idx("vehicle_types", i);
      if (t.id.empty()) add(t.where, f + ".id", "is empty");
      if (!types_.insert(t.id).second) add(t.where, f + ".id", "duplicate vehicle type id '" + t.id + "'");
      // Upper bounds far beyond any vehicle: they keep the physics finite.
      auto pos = [&](double x, const char* name, double max) {
        if (!(x > 0) || !finite(x))
          add(t.where, f + "." + name, "must be positive; got " + num(x));
        else if (x > max)
          add(t.where, f + "." + name, "must be at most " + num(max) + "; got " + num(x));
      };
      pos(t.krauss.decel_mps2, "decel_mps2", 1000);
      pos(t.krauss.emergency_decel_mps2, "emergency_decel_mps2", 1000);
      pos(t.krauss.apparent_decel_mps2, "apparent_decel_mps2", 1000);
      // SUMO's brake gap counts whole braking steps in an int: speed / decel must stay far below 2^31.
      for (const auto& [x, name] : {std::pair{t.krauss.decel_mps2, "decel_mps2"},
                                    std::pair{t.krauss.emergency_decel_mps2, "emergency_decel_mps2"},
                                    std::pair{t.krauss.apparent_decel_mps2, "apparent_decel_mps2"}})
        if (x > 0 && x < kMinDecel_mps2)
          add(t.where, f + "." + name, "must be at least " + num(kMinDecel_mps2) + " m/s²; got " + num(x));
      pos(t.krauss.tau_s, "tau_s", 1000);
      pos(t.krauss.max_speed_mps, "max_speed_mps", kMaxSpeed_mps);
      pos(t.length_m, "length_m", 1000);
      pos(t.accel.min_mps2, "accel_mps2", 1000);
      pos(t.body.mass_kg, "mass_kg", 1e6);
      pos(t.body.width_m, "width_m", 100);
      pos(t.body.height_m, "height_m", 100);
      if (!(t.accel.max_mps2 >= t.accel.min_mps2) || t.accel.max_mps2 > 1000)
        add(t.where, f + ".accel_mps2", "range must be ordered and at most 1000; got max " + num(t.accel.max_mps2));
      if (!within(t.min_gap_m, 0, 1000))
        add(t.where, f + ".min_gap_m", "must lie in [0, 1000] m; got " + num(t.min_gap_m));
      if (!within(t.krauss.sigma, 0, 1)) add(t.where, f + ".sigma", "must lie in [0, 1]; got " + num(t.krauss.sigma));
      // validate(LaneChangeParams) starts each problem with SUMO's attribute name (lcStrategic: ...).
      const LaneChangeParams& lc = t.lane_change;
      for (const LaneChangeKey& k : kLaneChangeKeys)
        if (!within(lc.*k.field, -1e6, 1e6))
          add(t.where, f + "." + k.key, "must be a finite number; got " + num(lc.*k.field));
      for (const std::string& problem : validate(lc)) add(t.where, f + ".lane_change", problem);
      if (!within(t.speed_factor_dev, 0, 100))
        add(t.where, f + ".speed_factor_dev", "must lie in [0, 100]; got " + num(t.speed_factor_dev));
      if (!(t.speed_factor_mean > 0) || t.speed_factor_mean > 100)
        add(t.where, f + ".speed_factor_mean", "must be positive and at most 100; got " + num(t.speed_factor_mean));
      if (!within(t.speed_factor_min, -100, 100))
        add(t.where, f + ".speed_factor_min", "must be a finite number; got " + num(t.speed_factor_min));
      if (!within(t.speed_factor_max, -100, 100))
        add(t.where, f + ".speed_factor_max", "must be a finite number; got " + num(t.speed_factor_max));
      if (t.speed_factor_min > t.speed_factor_max)
        add(t.where, f + ".speed_factor_min", "exceeds speed_factor_max");
      else if (!speed_factor_reachable(t.speed_factor_mean, t.speed_factor_dev, t.speed_factor_min, t.speed_factor_max))
        add(t.where, f + ".speed_factor_min",
            "the window [" + num(t.speed_factor_min) + ", " + num(t.speed_factor_max) +
                "] holds less than 1e-4 of the normal(" + num(t.speed_factor_mean) + ", " + num(t.speed_factor_dev) +
                ") draws, so drawing a speed factor would not end");
    }
  }

  void check_routes_turns_flows() {
    std::map<std::string, const RouteSpec*> routes;
    for (std::size_t i = 0; i < s_.routes.size(); ++i) {
      const RouteSpec& r = s_.routes[i];
      const std::string f = idx("routes", i);
      if (r.id.empty()) add(r.where, f + ".id", "is empty");
      if (routes.count(r.id)) add(r.where, f + ".id", "duplicate route id '" + r.id + "'");
      routes[r.id] = &r;
      if (r.links.empty()) add(r.where, f + ".links", "a route needs at least one link");
      for (std::size_t k = 0; k < r.links.size(); ++k) {
        if (!link(r.links[k])) {
          add(r.where, f + ".links", "unknown link '" + r.links[k] + "'");
        } else if (k > 0 && !successors_[r.links[k - 1]].count(r.links[k])) {
          add(r.where, f + ".links", "no connection from '" + r.links[k - 1] + "' to '" + r.links[k] + "'");
        }
      }
      if (!lanes_connect(r.links, !rigid_routes_.count(r.id)))
        add(r.where, f + ".links", "no sequence of connected lanes follows this route");
    }
    for (std::size_t i = 0; i < s_.turns.size(); ++i) {
      const TurnSpec& t = s_.turns[i];
      const std::string f = idx("turns", i);
      if (!link(t.at_link)) add(t.where, f + ".at", "unknown link '" + t.at_link + "'");
      if (turns_.count(t.at_link)) add(t.where, f + ".at", "turning fractions at '" + t.at_link + "' are given twice");
      double sum = 0;
      for (const auto& [to, frac] : t.to) {
        if (!within(frac, 0, 1)) add(t.where, f + ".to." + to, "fraction must lie in [0, 1]; got " + num(frac));
        sum += frac;
        if (!successors_[t.at_link].count(to))
          add(t.where, f + ".to." + to, "no connection from '" + t.at_link + "' to '" + to + "'");
      }
      if (t.to.empty() || !(std::abs(sum - 1.0) <= 1e-6))
        add(t.where, f + ".to", "fractions must sum to 1; they sum to " + num(sum));
      turns_[t.at_link] = &t;
    }
    std::set<std::string> flow_ids;
    for (std::size_t i = 0; i < s_.flows.size(); ++i) {
      const FlowSpec& fl = s_.flows[i];
      const std::string f = idx("flows", i);
      if (fl.id.empty()) add(fl.where, f + ".id", "is empty");
      if (!flow_ids.insert(fl.id).second) add(fl.where, f + ".id", "duplicate flow id '" + fl.id + "'");
      if (fl.mode == FlowMode::probability && fl.number) add(fl.where, f + ".number", "applies to period flows only");
      if (!types_.count(fl.type)) add(fl.where, f + ".type", "unknown vehicle type '" + fl.type + "'");
      if (!link(fl.from_link)) add(fl.where, f + ".from", "unknown link '" + fl.from_link + "'");
      depart_speed(fl.where, f, fl.depart_speed_mps);
      if (fl.mode == FlowMode::probability && (!(fl.probability_per_s >= 0) || fl.probability_per_s > 1))
        add(fl.where, f + ".probability_per_s", "must lie in [0, 1]; got " + num(fl.probability_per_s));
      if (fl.mode == FlowMode::period && (!(fl.period_s > 0) || fl.period_s > kMaxTime_s))
        add(fl.where, f + ".period_s", "must be positive and finite; got " + num(fl.period_s));
      else if (fl.mode == FlowMode::period && fl.period_s < kMinPeriod_s)
        add(fl.where, f + ".period_s",
            "must be at least " + num(kMinPeriod_s) + " s; got " + num(fl.period_s) +
                " (a lane takes at most one vehicle per 1 s step: shorter headways only grow the queue of vehicles "
                "waiting to enter)");
      if (fl.begin_s < 0)
        add(fl.where, f + ".begin_s", "is negative");
      else
        time(fl.where, f + ".begin_s", fl.begin_s);
      if (!(fl.end_s >= fl.begin_s)) add(fl.where, f + ".end_s", "is before begin_s (or not a number)");
      if (fl.number && *fl.number < 0) add(fl.where, f + ".number", "is negative");
      for (const auto& [rid, w] : fl.routes) {
        auto it = routes.find(rid);
        if (it == routes.end()) {
          add(fl.where, f + ".routes", "unknown route '" + rid + "'");
        } else if (!it->second->links.empty() && it->second->links.front() != fl.from_link) {
          add(fl.where, f + ".routes", "route '" + rid + "' does not start at '" + fl.from_link + "'");
        }
        if (!(w >= 0) || !finite(w))
          add(fl.where, f + ".routes", "weight of '" + rid + "' must be a finite non-negative number; got " + num(w));
      }
      double weights = 0;
      for (const auto& [rid, w] : fl.routes) weights += w;
      if (!fl.routes.empty() && !(weights > 0))
        add(fl.where, f + ".routes", "the route weights sum to 0: no route can be drawn");
      if (fl.routes.empty() && link(fl.from_link)) check_turn_walk(fl, f);
      std::vector<const RouteSpec*> flow_routes;
      for (const auto& [rid, w] : fl.routes)
        if (auto it = routes.find(rid); it != routes.end() && !it->second->links.empty() && w > 0)
          flow_routes.push_back(it->second);
      if (fl.routes.empty() || !flow_routes.empty())
        check_depart_lane(fl.where, f, fl.depart_lane, fl.from_link, flow_routes);
    }
    double last_depart = -1;
    std::set<std::string> vehicle_ids;
    for (std::size_t i = 0; i < s_.vehicles.size(); ++i) {
      const VehicleSpec& v = s_.vehicles[i];
      const std::string f = idx("vehicles", i);
      if (v.id.empty()) add(v.where, f + ".id", "is empty");
      if (!vehicle_ids.insert(v.id).second) add(v.where, f + ".id", "duplicate vehicle id '" + v.id + "'");
      if (!types_.count(v.type)) add(v.where, f + ".type", "unknown vehicle type '" + v.type + "'");
      auto it = routes.find(v.route);
      if (it == routes.end()) add(v.where, f + ".route", "unknown route '" + v.route + "'");
      if (v.depart_s < 0)
        add(v.where, f + ".depart_s", "is negative");
      else
        time(v.where, f + ".depart_s", v.depart_s);
      if (v.depart_s < last_depart) add(v.where, f + ".depart_s", "vehicles must be listed in departure order");
      last_depart = v.depart_s;
      depart_speed(v.where, f, v.depart_speed_mps);
      if (!finite(v.depart_pos_m)) add(v.where, f + ".depart_pos_m", "is not a finite number");
      if (it != routes.end() && !it->second->links.empty()) {
        const LinkSpec* l = link(it->second->links.front());
        if (l && v.depart_pos_m > l->length_m)
          add(v.where, f + ".depart_pos_m", "is beyond the end of '" + l->id + "'");
        check_depart_lane(v.where, f, v.depart_lane, it->second->links.front(), {it->second});
      }
    }
  }

  void depart_speed(const SourceLocation& where, const std::string& f, double speed_mps) {
    if (speed_mps < 0)
      add(where, f + ".depart_speed_mps", "is negative");
    else if (!within(speed_mps, 0, kMaxSpeed_mps))
      add(where, f + ".depart_speed_mps", "must be at most " + num(kMaxSpeed_mps) + " m/s; got " + num(speed_mps));
  }

  /// Some vehicle may keep its lanes from link to link (no lane changing within links).
  bool keeps_lanes() const {
    return !s_.run.lane_changing || std::any_of(s_.vehicle_types.begin(), s_.vehicle_types.end(),
                                                [](const VehicleTypeSpec& t) { return !t.changes_lanes; });
  }

  /// Whether some lane sequence follows `route` through the connections (backwards: a lane is
  /// usable if it connects to a usable lane of the next link).
  /// `changes_lanes`: every vehicle on the route changes lanes within links.
  bool lanes_connect(const std::vector<std::string>& route, bool changes_lanes) const {
    if (route.empty()) return false;
    const std::optional<std::set<int>> usable = usable_lanes(route, changes_lanes);
    return !usable || !usable->empty();
  }

  /// The lanes of route.front() from which some lane sequence follows `route` (with lane changes
  /// within links when `changes_lanes`); nullopt when its last link is unknown (reported elsewhere).
  std::optional<std::set<int>> usable_lanes(const std::vector<std::string>& route, bool changes_lanes = false) const {
    const LinkSpec* last = link(route.back());
    if (!last) return std::nullopt;
    std::set<int> usable;
    for (int k = 0; k < last->lanes; ++k) usable.insert(k);
    for (std::size_t i = route.size() - 1; i-- > 0;) {
      std::set<int> prev;
      for (const ConnectionSpec& c : s_.connections)
        if (c.from_link == route[i] && c.to_link == route[i + 1] && usable.count(c.to_lane)) prev.insert(c.from_lane);
      if (prev.empty()) return std::set<int>{};
      // Vehicles that change lanes reach every lane of a link from any of its lanes.
      const LinkSpec* here = link(route[i]);
      if (changes_lanes && here)
        for (int k = 0; k < here->lanes; ++k) prev.insert(k);
      usable = std::move(prev);
    }
    return usable;
  }

  /// departLane: the index must exist; and where vehicles keep their lanes, every lane the mode
  /// can choose (an index, "first": lane 0, "free" / "random": any, "allowed": those that reach the
  /// next link) must follow each of `routes` ("best" chooses among those that follow it furthest).
  /// For a flow by turning fractions (`routes` empty) the lanes must reach every next link.
  void check_depart_lane(const SourceLocation& where, const std::string& f, const DepartLane& d,
                         const std::string& entry, const std::vector<const RouteSpec*>& routes) {
    const LinkSpec* l = link(entry);
    if (d.mode == DepartLaneMode::own || d.mode == DepartLaneMode::best || !l) return;
    if (d.mode == DepartLaneMode::index && d.index >= l->lanes) {
      add(where, f + ".depart_lane",
          "lane " + std::to_string(d.index) + " does not exist: '" + entry + "' has " + std::to_string(l->lanes) +
              " lane" + (l->lanes == 1 ? "" : "s"));
      return;
    }
    if (!keeps_lanes()) return;  // a lane change reaches the lanes that go on
    auto reaches = [&](int lane, const std::string& to) {
      for (const ConnectionSpec& c : s_.connections)
        if (c.from_link == entry && c.from_lane == lane && c.to_link == to) return true;
      return false;
    };
    struct Target {
      std::string what;
      std::set<int> ok;  // lanes that can go on
      std::string next;  // the link after the entry ("" none)
    };
    std::vector<Target> targets;
    if (routes.empty()) {
      auto it = turns_.find(entry);
      if (it == turns_.end()) return;
      for (const auto& [to, frac] : it->second->to) {
        if (!(frac > 0)) continue;
        Target t{"link '" + to + "'", {}, to};
        for (int k = 0; k < l->lanes; ++k)
          if (reaches(k, to)) t.ok.insert(k);
        targets.push_back(t);
      }
    } else {
      for (const RouteSpec* r : routes)
        if (auto u = usable_lanes(r->links))
          targets.push_back({"route '" + r->id + "'", *u, r->links.size() > 1 ? r->links[1] : ""});
    }
    for (const Target& t : targets) {
      for (int k = 0; k < l->lanes; ++k) {
        const bool chosen = d.mode == DepartLaneMode::index     ? k == d.index
                            : d.mode == DepartLaneMode::first   ? k == 0
                            : d.mode == DepartLaneMode::allowed ? t.next.empty() || reaches(k, t.next)
                                                                : true;
        if (chosen && !t.ok.count(k)) {
          add(where, f + ".depart_lane",
              "\"" + depart_lane_text(d) + "\" can insert on lane " + std::to_string(k) + " of '" + entry +
                  "', which cannot continue to " + t.what + " without a lane change (vehicles do not change lanes)");
          return;
        }
      }
    }
  }

  /// Without explicit routes every link reachable by the turning fractions must either end
  /// the trip (no successors) or have fractions.
  void check_turn_walk(const FlowSpec& fl, const std::string& f) {
    std::set<std::string> seen{fl.from_link};
    std::vector<std::string> todo{fl.from_link};
    while (!todo.empty()) {
      const std::string l = todo.back();
      todo.pop_back();
      if (successors_[l].empty()) continue;
      auto it = turns_.find(l);
      if (it == turns_.end()) {
        add(fl.where, f + ".from", "vehicles reach link '" + l + "', which has successors but no turning fractions");
        continue;
      }
      for (const auto& [to, frac] : it->second->to)
        if (frac > 0 && seen.insert(to).second) todo.push_back(to);
    }
  }

  /// A lane that no connection enters, on a link that other links lead to, can never carry
  /// traffic: almost always a mistake in the lane assignment.
  void check_reachability() {
    std::map<std::string, std::set<int>> entered, has_in;
    for (const ConnectionSpec& c : s_.connections) {
      entered[c.to_link].insert(c.to_lane);
    }
    for (std::size_t i = 0; i < s_.links.size(); ++i) {
      const LinkSpec& l = s_.links[i];
      auto it = entered.find(l.id);
      if (it == entered.end()) continue;
      for (int k = 0; k < l.lanes; ++k)
        if (!it->second.count(k))
          add(l.where, idx("links", i) + ".lanes",
              "lane " + std::to_string(k) + " of '" + l.id + "' is unreachable: no connection enters it");
    }
  }

  const Scenario& s_;
  /// Routes some vehicle drives without changing lanes (all of them when lane changing is off):
  /// these must be followable lane by lane.
  const std::set<std::string> rigid_routes_ = [this] {
    std::set<std::string> rigid_types, out;
    for (const VehicleTypeSpec& t : s_.vehicle_types)
      if (!s_.run.lane_changing || !t.changes_lanes) rigid_types.insert(t.id);
    for (const RouteSpec& r : s_.routes)
      if (!s_.run.lane_changing) out.insert(r.id);
    for (const FlowSpec& f : s_.flows)
      if (rigid_types.count(f.type))
        for (const auto& [route, weight] : f.routes) out.insert(route);
    for (const VehicleSpec& v : s_.vehicles)
      if (rigid_types.count(v.type)) out.insert(v.route);
    return out;
  }();
  std::vector<ScenarioIssue> issues_;
  std::set<std::string> node_ids_, types_;
  std::map<std::string, const LinkSpec*> links_;
  std::map<std::string, const DetectorSpec*> detectors_;
  std::map<std::string, std::set<std::string>> successors_;
  std::map<std::string, std::size_t> signal_width_;
  std::map<std::string, const TurnSpec*> turns_;
  std::vector<std::size_t> signal_refs_;
};

}  // namespace

std::vector<ScenarioIssue> validate(const Scenario& s) { return Checker(s).run(); }

bool speed_factor_reachable(double mean, double dev, double min, double max) {
  if (!(dev > 0)) return true;  // no spread: the mean is taken as it is, without re-drawing
  const double k = 1.0 / (dev * std::sqrt(2.0));
  const double mass = 0.5 * (std::erfc((min - mean) * k) - std::erfc((max - mean) * k));
  return mass >= 1e-4;
}

std::vector<ScenarioIssue> scenario_warnings(const Scenario& s) {
  std::vector<ScenarioIssue> out;
  const SourceLocation at = s.run.where.line ? s.run.where : SourceLocation{s.source_file, 1};
  if (s.flows.empty() && s.vehicles.empty())
    out.push_back({at, "flows", "the scenario has no demand (no flows, no vehicles): no vehicle will drive"});
  if (s.signals.empty()) out.push_back({at, "signals", "the scenario has no signal"});
  return out;
}

const char* to_string(DetectorRole role) {
  switch (role) {
    case DetectorRole::loop:
      return "loop";
    case DetectorRole::stop_bar:
      return "stop_bar";
    case DetectorRole::actuator:
      return "actuator";
    case DetectorRole::counter:
      return "counter";
  }
  return "loop";
}

}  // namespace sasim::sim
