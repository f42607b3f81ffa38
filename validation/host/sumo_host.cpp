#include "sumo_host.h"

#include <libsumo/libsumo.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "sim/io/results.h"
#include "sim/io/sumo_export.h"
#include "sim/rng.h"
#include "sim/network.h"
#include "sim/signal.h"
#include "sim/vehicle.h"
#include "sim/time_gap_rule.h"
#include "study/advisory_driver.h"

namespace sasim::validation {

HostWiring host_wiring(const sim::Scenario& sc) {
  HostWiring w{sim::describe_network(sc), {}};
  w.served = study::discover(sc, w.network);
  return w;
}

void check_published_network(const sim::Scenario& sc, const std::filesystem::path& net_file) {
  pugi::xml_document doc;
  if (!doc.load_file(net_file.c_str())) throw std::runtime_error(net_file.string() + ": cannot read the SUMO network");
  std::set<std::string> lanes, signals;
  for (const pugi::xml_node& e : doc.child("net").children("edge"))
    for (const pugi::xml_node& l : e.children("lane")) lanes.insert(l.attribute("id").value());
  for (const pugi::xml_node& t : doc.child("net").children("tlLogic")) signals.insert(t.attribute("id").value());
  for (const sim::SignalSpec& sig : sc.signals)
    if (!signals.count(sig.id))
      throw std::runtime_error(net_file.string() + ": has no traffic light '" + sig.id + "' of the scenario (" +
                               sig.where.file + ":" + std::to_string(sig.where.line) + ")");
  for (const sim::DetectorSpec& d : sc.detectors)
    if (!lanes.count(d.link + "_" + std::to_string(d.lane)))
      throw std::runtime_error(net_file.string() + ": has no lane '" + d.link + "_" + std::to_string(d.lane) +
                               "' for detector '" + d.id + "' of the scenario (" + d.where.file + ":" +
                               std::to_string(d.where.line) + ")");
}

std::uint32_t sumo_seed(std::uint64_t seed, std::uint64_t replication) {
  // SUMO takes a non-negative int; a mixed value keeps nearby replications' streams unrelated.
  return static_cast<std::uint32_t>(sim::mix64(sim::mix64(seed ^ 0x53554d4fULL) ^ replication) & 0x7fffffffULL);
}

namespace {

namespace fs = std::filesystem;
using study::Served;

/// SUMO and netconvert look up their schemas and data under SUMO_HOME; Debian installs them here.
void ensure_sumo_home() {
  if (!std::getenv("SUMO_HOME") && fs::exists("/usr/share/sumo")) ::setenv("SUMO_HOME", "/usr/share/sumo", 0);
}

/// A folder of the caller's, or a temporary one removed with this object.
class WorkDir {
 public:
  explicit WorkDir(const fs::path& chosen) : path_(chosen), owned_(chosen.empty()) {
    if (owned_) {
      std::string tmpl = (fs::temp_directory_path() / "sasim_sumo_XXXXXX").string();
      if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary folder");
      path_ = tmpl;
    }
    fs::create_directories(path_);
  }
  ~WorkDir() {
    std::error_code ec;
    if (owned_) fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool owned_;
};

/// A vehicle SUMO has inserted and not yet arrived.
struct Live {
  std::string id;
  std::uint64_t key = 0;
  sim::VehicleTraits traits;
  double decel_mps2 = 4.5;
  std::vector<std::string> route;
  int route_index = 0;
  int lane_index = 0;
  double pos_m = 0.0;
  double speed_mps = 0.0;
  std::size_t trip = 0;  ///< index into the trip records
  // where the vehicle was when the last step began
  std::size_t start_link = 0;
  int start_lane = 0;
  double start_pos_m = 0.0;
  // On the published network a vehicle crosses the stop line when it enters the junction's
  // internal lane, before its route index moves on: crossings up to this route index are recorded.
  int crossed_to = -1;
  bool on_internal = false;
  double first_stop_s = -1.0;  ///< first halt since the last signal crossing (ATSPM arrival), < 0 none
};

/// One run of a scenario in SUMO, stepped by the host.
class SteppedSumoRun {
 public:
  SteppedSumoRun(const sim::Scenario& sc, const study::TwinConfig& cfg, bool advise, const std::vector<double>& oracle,
                 const SumoHostOptions& options)
      : sc_(sc),
        wiring_(host_wiring(sc)),
        net_(wiring_.network),
        cfg_(cfg),
        ro_(study::run_options(cfg)),
        advise_(advise),
        options_(options),
        work_(options.work_dir) {
    ensure_sumo_home();
    for (const sim::SignalSpec& s : sc_.signals)
      if (s.kind == sim::ControllerKind::sumo_actuated)
        throw std::invalid_argument("signal " + s.id +
                                    ": the SUMO host runs sasim's time-gap and fixed-time controllers; "
                                    "a SUMO-actuated signal is SUMO's own logic and needs no host");
    // Served signals, detector indices and controller wiring from the network description the
    // native host steps over.
    driver_.emplace(wiring_.served, cfg_, advise_, oracle);
    for (const study::Served& sv : driver_->served())
      for (const study::ServedApproach& ap : sv.approaches) is_counter_.insert(ap.counters.begin(), ap.counters.end());
    build_controllers();
    const double duration = cfg_.duration_s >= 0 ? cfg_.duration_s : sc_.run.duration_s;
    steps_ = static_cast<std::int64_t>(std::ceil(duration - 1e-9));
    if (options_.published.net_file.empty()) {
      export_inputs(duration);
    } else {
      published_ = true;
      published_inputs(duration);
    }
  }

  study::RunRecord run(SumoRunStats* stats) {
    const auto t0 = std::chrono::steady_clock::now();
    load();
    for (std::int64_t k = 0; k < steps_; ++k) step(k);
    for (auto& c : controllers_) c->finish(static_cast<double>(steps_));
    libsumo::Simulation::close();
    loaded_ = false;
    study::RunRecord r = record();
    stats_.steps = steps_;
    stats_.commanded_vehicles = static_cast<std::int64_t>(ever_commanded_.size());
    stats_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = stats_;
    return r;
  }

  ~SteppedSumoRun() {
    if (loaded_) {
      try {
        libsumo::Simulation::close();
      } catch (...) {}
    }
  }

 private:
  void build_controllers() {
    for (std::size_t s = 0; s < sc_.signals.size(); ++s)
      controllers_.push_back(sim::make_controller(sc_.signals[s], net_.wiring[s], 1.0));
    loops_.assign(sc_.detectors.size(), sim::LoopState{});
    on_loop_.assign(sc_.detectors.size(), {});
  }

  /// SUMO's inputs from sasim's exporter: the network without internal links, a placeholder
  /// program per signal with sasim's link indices, loops at sasim's detector positions and the
  /// flows with one route distribution each, so SUMO names vehicles "<flow>.<n>" as sasim does.
  void export_inputs(double duration_s) {
    sim::io::SumoExportOptions eo;
    eo.base = "host";
    eo.seed = sumo_seed(cfg_.seed, cfg_.replication);
    eo.duration_s = duration_s;
    eo.tls_outputs = false;  // the controller's own records are the green times
    eo.loop_period_s = std::max(1.0, duration_s);
    eo.time_to_teleport_s = -1.0;  // sasim never teleports a waiting vehicle
    eo.collision_action = options_.collision_action;
    const sim::io::SumoExport e = sim::io::export_sumo(sc_, eo);
    sim::io::write_sumo_export(e, work_.path(), true);
    sumo_config_ = work_.path() / e.sumo_config;
    trip_file_ = work_.path() / e.tripinfo_file;
  }

  /// SUMO's published inputs with induction loops where the scenario's detectors are.
  void published_inputs(double duration_s) {
    const SumoHostOptions::Published& p = options_.published;
    for (const fs::path& f : p.route_files)
      if (!fs::exists(f)) throw std::runtime_error(f.string() + ": no such routes file");
    check_published_network(sc_, p.net_file);
    const fs::path loops = work_.path() / "host.loops.add.xml";
    {
      std::ofstream os(loops);
      os << "<additional>\n";
      for (const sim::DetectorSpec& d : sc_.detectors)
        os << "  <inductionLoop id=\"" << d.id << "\" lane=\"" << d.link << '_' << d.lane << "\" pos=\""
           << sim::io::fixed(d.pos_m, 6) << "\" freq=\"86400\" file=\"NUL\"/>\n";
      os << "</additional>\n";
      if (!os) throw std::runtime_error(loops.string() + ": write failed");
    }
    trip_file_ = work_.path() / "host.tripinfo.xml";
    std::string routes;
    for (const fs::path& f : p.route_files) routes += (routes.empty() ? "" : ",") + f.string();
    sumo_args_ = {"-n",
                  p.net_file.string(),
                  "-r",
                  routes,
                  "-a",
                  loops.string(),
                  "--begin",
                  "0",
                  "--end",
                  sim::io::fixed(duration_s, 0),
                  "--seed",
                  std::to_string(sumo_seed(cfg_.seed, cfg_.replication)),
                  "--time-to-teleport",
                  sim::io::fixed(p.time_to_teleport_s, 0),
                  "--device.emissions.probability",
                  "1",
                  "--tripinfo-output",
                  trip_file_.string(),
                  "--tripinfo-output.write-unfinished",
                  "true",
                  "--collision.action",
                  options_.collision_action};
    sumo_args_.insert(sumo_args_.end(), p.extra_args.begin(), p.extra_args.end());
  }

  void load() {
    std::error_code ec;
    fs::remove(trip_file_, ec);
    std::vector<std::string> args =
        sumo_args_.empty() ? std::vector<std::string>{"-c", sumo_config_.string()} : sumo_args_;
    for (const char* a : {"--xml-validation", "never", "--no-warnings", "true", "--duration-log.disable", "true",
                          "--no-step-log", "true"})
      args.emplace_back(a);
    libsumo::Simulation::load(args);
    loaded_ = true;
    // SUMO's link order for each signal, so the controller's state string can be permuted.
    sumo_link_.assign(sc_.signals.size(), {});
    for (std::size_t s = 0; s < sc_.signals.size(); ++s) {
      const std::string& id = sc_.signals[s].id;
      const std::size_t width = sc_.signals[s].phases.front().state.size();
      std::vector<int>& perm = sumo_link_[s];
      perm.assign(width, -1);
      const auto links = libsumo::TrafficLight::getControlledLinks(id);
      for (const sim::ConnectionInfo& c : net_.connections) {
        if (c.signal != static_cast<int>(s)) continue;
        const std::string& from = net_.lanes[static_cast<std::size_t>(c.from_lane)].id;
        const std::string& to = net_.lanes[static_cast<std::size_t>(c.to_lane)].id;
        for (std::size_t j = 0; j < links.size(); ++j)
          for (const libsumo::TraCILink& l : links[j])
            if (l.fromLane == from && l.toLane == to)
              perm[static_cast<std::size_t>(c.signal_index)] = static_cast<int>(j);
      }
      if (links.size() != width || std::find(perm.begin(), perm.end(), -1) != perm.end())
        throw std::runtime_error("signal " + id + ": SUMO's controlled links do not match the scenario's movements");
    }
    sumo_state_.assign(sc_.signals.size(), std::string());
  }

  void step(std::int64_t k) {
    const double now = static_cast<double>(k);
    // 1. Controllers decide from what the loops saw up to the end of the previous step.
    const sim::DetectorInput in{loops_, events_};
    for (std::size_t s = 0; s < controllers_.size(); ++s) {
      controllers_[s]->begin_step(k, in);
      const std::string& st = controllers_[s]->state();
      std::string sumo(st.size(), 'r');
      for (std::size_t i = 0; i < st.size(); ++i) sumo[static_cast<std::size_t>(sumo_link_[s][i])] = st[i];
      if (sumo != sumo_state_[s]) {
        libsumo::TrafficLight::setRedYellowGreenState(sc_.signals[s].id, sumo);
        sumo_state_[s] = sumo;
      }
      stats_.state_mismatches += libsumo::TrafficLight::getRedYellowGreenState(sc_.signals[s].id) != sumo;
    }
    // 2. The advisory sees the signals as switched, then advises (as the native before_plan).
    driver_->observe(now,
                     [&](int s) -> const sim::SignalController& { return *controllers_[static_cast<std::size_t>(s)]; });
    if (advise_) advise(now);
    // 3. SUMO moves every vehicle through step k.
    vehicle_steps_ += static_cast<std::int64_t>(live_.size());
    libsumo::Simulation::step();
    if (libsumo::Simulation::getTime() != now + 1.0)
      throw std::runtime_error("SUMO's clock is at " + std::to_string(libsumo::Simulation::getTime()) + " after step " +
                               std::to_string(k));
    stats_.collisions += libsumo::Simulation::getCollidingVehiclesNumber();
    stats_.teleports += libsumo::Simulation::getStartingTeleportNumber();
    stats_.emergency_stops += libsumo::Simulation::getEmergencyStoppingVehiclesNumber();
    // 4. Read the movement back: arrivals, positions and crossings, insertions, detectors.
    for (const std::string& id : libsumo::Simulation::getArrivedIDList()) arrive(id, k);
    for (auto& [id, v] : live_) observe(v, k);
    for (const std::string& id : libsumo::Simulation::getDepartedIDList()) depart(id);
    read_detectors(k);
    after_step();
  }

  /// Speed commands for equipped vehicles heading for a served signal (the native host's
  /// before_plan, with libsumo's next-signal query in place of the simulator's).
  void advise(double now) {
    equipped_.clear();
    handles_.clear();
    // In the native host's order (lanes in scenario order, front first), so that the advisory
    // sees the same sequence of calls on both hosts.
    struct Order {
      std::size_t link;
      int lane;
      double pos_m;
      const Live* v;
    };
    std::vector<Order> order;
    for (const auto& [key, id] : equipped_live_) {
      const Live& v = live_.at(id);
      order.push_back({link_of(v.route[static_cast<std::size_t>(v.route_index)]), v.lane_index, v.pos_m, &v});
    }
    std::sort(order.begin(), order.end(), [](const Order& a, const Order& b) {
      if (a.link != b.link) return a.link < b.link;
      if (a.lane != b.lane) return a.lane < b.lane;
      return a.pos_m > b.pos_m;
    });
    for (const Order& o : order) {
      const Live& v = *o.v;
      const auto next = libsumo::Vehicle::getNextTLS(v.id);
      study::EquippedVehicle ev;
      ev.key = v.key;
      ev.handle = static_cast<int>(handles_.size());
      ev.lane = net_.lane(v.route[static_cast<std::size_t>(v.route_index)], v.lane_index);
      if (!next.empty() && next.front().dist <= study::kAdviceHorizon_m) {
        ev.next_signal = signal_index(next.front().id);
        ev.distance_m = next.front().dist;
        ev.movement = next.front().tlIndex;
      }
      ev.speed_mps = v.speed_mps;
      ev.limit_mps = libsumo::Vehicle::getAllowedSpeed(v.id);
      ev.max_accel_mps2 = v.traits.max_accel_mps2;
      ev.decel_mps2 = v.decel_mps2;
      handles_.push_back(v.id);
      equipped_.push_back(ev);
    }
    std::set<std::string> commanded;
    for (const sas::SpeedCommand& cmd : driver_->advise(now, equipped_)) {
      const std::string& id = handles_.at(static_cast<std::size_t>(cmd.handle));
      // Speed mode 31 (SUMO's default) keeps the command within safe speed, acceleration and
      // deceleration, as the native host's command does; the command holds until released.
      libsumo::Vehicle::setSpeed(id, std::max(0.0, cmd.speed_mps));
      commanded.insert(id);
      ever_commanded_.insert(id);
      ++stats_.commands;
    }
    for (const std::string& id : commanded_)
      if (!commanded.count(id) && live_.count(id)) {
        libsumo::Vehicle::setSpeed(id, -1);
        ++stats_.releases;
      }
    commanded_ = std::move(commanded);
  }

  std::size_t link_of(const std::string& link_id) const {
    return static_cast<std::size_t>(net_.link_index.at(link_id));
  }
  double link_length_m(const std::string& link_id) const { return sc_.links[link_of(link_id)].length_m; }

  int signal_index(const std::string& tls) const {
    const auto it = net_.signal_index.find(tls);
    return it == net_.signal_index.end() ? -1 : it->second;
  }

  void depart(const std::string& id) {
    const auto key = sim::vehicle_key(sc_, id);
    if (!key) throw std::runtime_error("SUMO inserted vehicle '" + id + "', which the scenario does not define");
    const sim::VehicleTypeSpec& ty = sim::vehicle_type(sc_, *key);
    const std::string& type = ty.id;
    Live v;
    v.id = id;
    v.key = *key;
    v.traits = sim::draw_vehicle_traits(ro_, ty, *key);
    v.decel_mps2 = ty.krauss.decel_mps2;
    // Inserted at the end of this step, the vehicle first moves in the next one: an
    // acceleration set now governs its whole trip, as sasim's drawn value does.
    if (v.traits.max_accel_mps2 != ty.krauss.max_accel_mps2) libsumo::Vehicle::setAccel(id, v.traits.max_accel_mps2);
    v.route = libsumo::Vehicle::getRoute(id);
    v.route_index = libsumo::Vehicle::getRouteIndex(id);
    v.lane_index = libsumo::Vehicle::getLaneIndex(id);
    v.pos_m = libsumo::Vehicle::getLanePosition(id);
    v.speed_mps = libsumo::Vehicle::getSpeed(id);
    sim::TripRecord t;
    t.id = id;
    t.key = *key;
    t.type = type;
    t.equipped = v.traits.equipped;
    t.max_accel_mps2 = v.traits.max_accel_mps2;
    v.trip = trips_.size();
    trips_.push_back(std::move(t));
    if (v.traits.equipped) equipped_live_[*key] = id;
    live_[id] = std::move(v);
    ++stats_.inserted;
  }

  void arrive(const std::string& id, std::int64_t k) {
    auto it = live_.find(id);
    if (it == live_.end()) return;
    Live& v = it->second;
    // A vehicle may reach the end of its route in the step it crosses its last junction.
    cross(v, static_cast<int>(v.route.size()) - 1, v.speed_mps, k);
    equipped_live_.erase(v.key);
    live_.erase(it);
    ++stats_.arrived;
  }

  void observe(Live& v, std::int64_t k) {
    v.start_link = link_of(v.route[static_cast<std::size_t>(v.route_index)]);
    v.start_lane = v.lane_index;
    v.start_pos_m = v.pos_m;
    const int ri = libsumo::Vehicle::getRouteIndex(v.id);
    const double speed = libsumo::Vehicle::getSpeed(v.id);
    v.speed_mps = speed;
    const std::string lane = published_ ? libsumo::Vehicle::getLaneID(v.id) : std::string();
    const bool internal = !lane.empty() && lane.front() == ':';
    // On the published network, entering a junction's internal lane passes the stop line of the
    // link the vehicle came from; its lane and position on the link stay those before the
    // junction until it reaches the next link.
    if (internal && !v.on_internal && ri + 1 < static_cast<int>(v.route.size())) cross(v, ri + 1, speed, k);
    if (!internal && ri > v.route_index) cross(v, ri, speed, k);
    v.on_internal = internal;
    // A halt (below 0.1 m/s, as the native simulator counts it) after the crossing belongs to the next approach.
    if (speed < 0.1 && v.first_stop_s < 0) v.first_stop_s = static_cast<double>(k) + 1.0;
    v.route_index = ri;
    if (internal) return;
    v.lane_index = libsumo::Vehicle::getLaneIndex(v.id);
    v.pos_m = libsumo::Vehicle::getLanePosition(v.id);
  }

  /// The scenario movement from `from` (lane `lane`, or any lane when it is not known) to `to`:
  /// the last one listed from that lane, else the first one listed between the two links.
  std::optional<std::size_t> connection(const std::string& from, int lane, const std::string& to) const {
    const auto to_it = net_.link_index.find(to), from_it = net_.link_index.find(from);
    if (to_it == net_.link_index.end() || from_it == net_.link_index.end()) return std::nullopt;
    const int to_link = to_it->second, from_link = from_it->second;
    const auto leads_to = [&](int c) {
      return net_.lanes[static_cast<std::size_t>(net_.connections[static_cast<std::size_t>(c)].to_lane)].link ==
             to_link;
    };
    if (const int l = lane >= 0 ? net_.lane(from, lane) : -1; l >= 0) {
      const std::vector<int>& out = net_.lanes[static_cast<std::size_t>(l)].out;
      for (auto c = out.rbegin(); c != out.rend(); ++c)
        if (leads_to(*c)) return static_cast<std::size_t>(*c);
    }
    for (std::size_t c = 0; c < net_.connections.size(); ++c)
      if (net_.lanes[static_cast<std::size_t>(net_.connections[c].from_lane)].link == from_link &&
          leads_to(static_cast<int>(c)))
        return c;
    return std::nullopt;
  }

  /// Records the signalised stop lines between v's last route position and route index `to`,
  /// timed as the native simulator times them: k + (distance to the line) / (new speed).
  void cross(Live& v, int to, double speed, std::int64_t k) {
    double seen = link_length_m(v.route[static_cast<std::size_t>(v.route_index)]) - v.pos_m;
    for (int r = v.route_index; r < to; ++r) {
      const std::string& from = v.route[static_cast<std::size_t>(r)];
      const std::string& next = v.route[static_cast<std::size_t>(r + 1)];
      if (r + 1 <= v.crossed_to) {  // recorded when the vehicle entered the junction
        seen += link_length_m(next);
        continue;
      }
      if (const auto c = connection(from, r == v.route_index ? v.lane_index : -1, next)) {
        const sim::ConnectionSpec& cs = sc_.connections[*c];
        if (!cs.signal.empty()) {
          const int s = signal_index(cs.signal);
          const sim::SignalController& ctl = *controllers_[static_cast<std::size_t>(s)];
          sim::SignalCrossing x;
          x.signal = s;
          x.time_s = static_cast<double>(k) + std::min(1.0, std::max(0.0, speed > 0 ? seen / speed : 1.0));
          x.cycle = ctl.cycle_index();
          x.phase = ctl.phase();
          x.state = ctl.link_state(cs.signal_index);
          x.arrival_s = v.first_stop_s >= 0 ? std::min(v.first_stop_s, x.time_s) : x.time_s;
          v.first_stop_s = -1.0;
          stats_.red_crossings += sim::is_red(x.state);
          ++stats_.crossings;
          trips_[v.trip].crossings.push_back(x);
        }
      }
      seen += link_length_m(next);
    }
    v.crossed_to = std::max(v.crossed_to, to);
  }

  /// Loop entries and exits of movement step k from SUMO's per-step vehicle data, whose times
  /// are already sasim's (step label k plus the fraction of the step, checked against the
  /// vehicles' positions); a vehicle standing on a loop is reported again each step and is
  /// passed on once. Events are listed in the order the native simulator detects them (entries
  /// by the vehicle's lane at the step's start in scenario order, front vehicle first; then
  /// exits by loop, in order of entry), so that equal times keep the native host's order.
  void read_detectors(std::int64_t k) {
    struct Entry {
      std::size_t link;
      int lane;
      double pos_m;
      double det_pos_m;
      sim::LoopEvent e;
    };
    struct Exit {
      std::size_t det;
      std::uint64_t seq;
      sim::LoopEvent e;
    };
    std::vector<Entry> entries;
    std::vector<Exit> exits;
    const double step_end_s = static_cast<double>(k) + 1.0;
    for (std::size_t d = 0; d < sc_.detectors.size(); ++d) {
      auto& on = on_loop_[d];
      std::set<std::string> reported;
      for (const libsumo::TraCIVehicleData& vd : libsumo::InductionLoop::getVehicleData(sc_.detectors[d].id)) {
        auto v = live_.find(vd.id);
        const auto key = sim::vehicle_key(sc_, vd.id);
        if (!key) continue;
        reported.insert(vd.id);
        const double speed = v != live_.end() ? v->second.speed_mps : 0.0;
        if (vd.entryTime >= 0 && !on.count(vd.id)) {
          on[vd.id] = ++entry_seq_;
          const Live* lv = v != live_.end() ? &v->second : nullptr;
          // A vehicle that changed lanes onto the loop after moving is reported with the time its
          // front passed the loop's position on its old lane; to the controller it arrives now.
          const double entry_s = published_ && vd.entryTime < static_cast<double>(k) ? step_end_s : vd.entryTime;
          entries.push_back({lv ? lv->start_link : 0,
                             lv ? lv->start_lane : 0,
                             lv ? lv->start_pos_m : 0.0,
                             sc_.detectors[d].pos_m,
                             {static_cast<int>(d), *key, entry_s, speed, true}});
        }
        if (vd.leaveTime >= 0 && on.count(vd.id)) {
          exits.push_back({d,
                           on[vd.id],
                           {static_cast<int>(d), *key, std::max(vd.leaveTime, static_cast<double>(k)), speed, false}});
          on.erase(vd.id);
        }
      }
      // A vehicle that changed lanes away while on the loop is no longer reported, and SUMO never
      // reports it leaving: it leaves the loop now.
      if (published_)
        for (auto it = on.begin(); it != on.end();) {
          if (reported.count(it->first)) {
            ++it;
            continue;
          }
          if (const auto key = sim::vehicle_key(sc_, it->first))
            exits.push_back({d, it->second, {static_cast<int>(d), *key, step_end_s, 0.0, false}});
          it = on.erase(it);
        }
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      if (a.link != b.link) return a.link < b.link;
      if (a.lane != b.lane) return a.lane < b.lane;
      if (a.pos_m != b.pos_m) return a.pos_m > b.pos_m;
      return a.det_pos_m < b.det_pos_m;
    });
    std::sort(exits.begin(), exits.end(),
              [](const Exit& a, const Exit& b) { return a.det != b.det ? a.det < b.det : a.seq < b.seq; });
    events_.clear();
    for (const Entry& x : entries) events_.push_back(x.e);
    for (const Exit& x : exits) events_.push_back(x.e);
    std::stable_sort(events_.begin(), events_.end(),
                     [](const sim::LoopEvent& a, const sim::LoopEvent& b) { return a.time_s < b.time_s; });
    for (const sim::LoopEvent& e : events_) {
      if (e.time_s < static_cast<double>(k) - 1e-9 || e.time_s > static_cast<double>(k) + 1.0 + 1e-9)
        throw std::runtime_error("detector " + sc_.detectors[static_cast<std::size_t>(e.detector)].id +
                                 ": event of vehicle " + sim::vehicle_id(sc_, e.vehicle) + " at " +
                                 std::to_string(e.time_s) + " s outside movement step " + std::to_string(k));
      sim::LoopState& ls = loops_[static_cast<std::size_t>(e.detector)];
      if (e.entered) {
        ++ls.vehicles_on;
        ls.last_enter_s = e.time_s;
      } else {
        --ls.vehicles_on;
        ls.last_leave_s = e.time_s;
      }
    }
  }

  /// Detector events to the advisory, through the driver both hosts share.
  void after_step() {
    driver_->on_events(events_, [&](std::uint64_t key) -> std::optional<study::CountedVehicle> {
      const auto id = key_to_live(key);
      if (!id) return std::nullopt;
      return study::CountedVehicle{live_.at(*id).traits};
    });
    for (const sim::LoopEvent& e : events_) stats_.counter_events += e.entered && is_counter_.count(e.detector);
  }

  std::optional<std::string> key_to_live(std::uint64_t key) const {
    const std::string id = sim::vehicle_id(sc_, key);
    if (!live_.count(id)) return std::nullopt;
    return id;
  }

  /// The run's record: trips from SUMO's tripinfo (fuel, times, waiting) joined with the
  /// host's crossings and draws, greens from the controllers, labels from the advisory.
  study::RunRecord record() {
    pugi::xml_document doc;
    if (!doc.load_file(trip_file_.c_str()))
      throw std::runtime_error("cannot read SUMO's tripinfo " + trip_file_.string());
    std::unordered_map<std::string, std::size_t> by_id;
    for (std::size_t i = 0; i < trips_.size(); ++i) by_id[trips_[i].id] = i;
    for (const pugi::xml_node ti : doc.child("tripinfos").children("tripinfo")) {
      auto it = by_id.find(ti.attribute("id").value());
      if (it == by_id.end()) continue;
      sim::TripRecord& t = trips_[it->second];
      t.depart_s = ti.attribute("depart").as_double();
      t.depart_delay_s = ti.attribute("departDelay").as_double();
      const double arrival = ti.attribute("arrival").as_double(-1.0);
      t.arrival_s = arrival >= 0 ? arrival : -1.0;
      t.travel_time_s = arrival >= 0 ? ti.attribute("duration").as_double() : 0.0;
      t.route_length_m = ti.attribute("routeLength").as_double();
      t.waiting_time_s = ti.attribute("waitingTime").as_double();
      t.waiting_count = ti.attribute("waitingCount").as_int();
      t.time_loss_s = ti.attribute("timeLoss").as_double();
      t.speed_factor = ti.attribute("speedFactor").as_double(1.0);
      t.fuel_mg = ti.child("emissions").attribute("fuel_abs").as_double();
    }
    study::RunRecord r;
    r.trips = trips_;
    const std::vector<Served>& served = driver_->served();
    for (std::size_t i = 0; i < served.size(); ++i)
      for (const sim::GreenRecord& g : controllers_[static_cast<std::size_t>(served[i].signal)]->greens()) {
        if (g.phase != served[i].actuated_phase) continue;
        r.greens.push_back(g);
        r.greens_signal.push_back(i);
      }
    r.labels = driver_->layer().final_labels();
    r.advised = driver_->layer().advised();
    r.predictions = driver_->layer().greens();
    driver_->fill(r);
    r.replans = driver_->layer().total_replans();
    r.vehicle_steps = vehicle_steps_;
    return r;
  }

  const sim::Scenario& sc_;
  const HostWiring wiring_;
  const sim::Network& net_;
  study::TwinConfig cfg_;
  sim::RunOptions ro_;
  bool advise_;
  SumoHostOptions options_;
  WorkDir work_;
  fs::path sumo_config_, trip_file_;
  std::vector<std::string> sumo_args_;
  bool published_ = false;  ///< SUMO runs the published inputs (internal lanes) rather than the export  ///< SUMO's
                            ///< command line for published inputs (else the export's config)
  bool loaded_ = false;
  std::int64_t steps_ = 0;

  std::optional<study::AdvisoryDriver> driver_;
  std::set<int> is_counter_;
  std::vector<study::EquippedVehicle> equipped_;
  std::vector<std::string> handles_;

  std::vector<std::unique_ptr<sim::SignalController>> controllers_;
  std::vector<std::vector<int>> sumo_link_;  ///< per signal: SUMO link index of each sasim movement
  std::vector<std::string> sumo_state_;
  std::vector<sim::LoopState> loops_;
  std::vector<std::map<std::string, std::uint64_t>> on_loop_;  ///< per loop: vehicles on it, by entry sequence
  std::uint64_t entry_seq_ = 0;
  std::vector<sim::LoopEvent> events_;

  std::map<std::string, Live> live_;
  std::map<std::uint64_t, std::string> equipped_live_;
  std::set<std::string> commanded_, ever_commanded_;
  std::vector<sim::TripRecord> trips_;
  SumoRunStats stats_;
  std::int64_t vehicle_steps_ = 0;  ///< vehicles moved, summed over steps (as the native counter)
};

}  // namespace

study::RunRecord run_once_sumo(const sim::Scenario& sc, const study::TwinConfig& cfg, bool advise,
                               const std::vector<double>& oracle_green_s, const SumoHostOptions& options,
                               SumoRunStats* stats) {
  SteppedSumoRun run(sc, cfg, advise, oracle_green_s, options);
  return run.run(stats);
}

study::TwinMeasures run_twin_sumo(const sim::Scenario& sc, const study::TwinConfig& cfg, const SumoHostOptions& options,
                                  study::RunRecord* sas_on, study::RunRecord* sas_off, SumoRunStats* stats_on,
                                  SumoRunStats* stats_off) {
  const std::vector<std::string> names = study::served_signals(sc);
  study::TwinConfig off_cfg = cfg;
  off_cfg.penetration = 0.0;  // as in the studies: without advice the equipped flag changes nothing
  // Each twin in a folder of its own when the caller keeps the files.
  SumoHostOptions off_options = options, on_options = options;
  if (!options.work_dir.empty()) {
    off_options.work_dir = options.work_dir / "no-sas";
    on_options.work_dir = options.work_dir / "sas";
  }
  const study::RunRecord off = run_once_sumo(sc, off_cfg, false, {}, off_options, stats_off);
  const study::RunRecord on = run_once_sumo(sc, cfg, true, study::pack_greens(off, names.size()), on_options, stats_on);
  study::TwinMeasures m = study::compare(sc, on, off, names);
  if (sas_on) *sas_on = on;
  if (sas_off) *sas_off = off;
  return m;
}

}  // namespace sasim::validation
