#include "sim/io/results.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace sasim::sim::io {

AtomicFileSet::AtomicFileSet(std::filesystem::path dir) : dir_(std::move(dir)) {}

AtomicFileSet::~AtomicFileSet() {
  if (committed_) return;
  for (auto& [name, f] : files_) {
    f.second.reset();
    std::error_code ec;
    std::filesystem::remove(f.first, ec);
  }
}

std::ofstream& AtomicFileSet::open(const std::string& name) {
  auto it = files_.find(name);
  if (it != files_.end()) return *it->second.second;
  std::filesystem::create_directories(dir_);
  // A hidden, process-unique temporary name next to the final one, so the rename is atomic.
  const std::filesystem::path tmp = dir_ / ("." + name + ".tmp-" + std::to_string(::getpid()));
  auto stream = std::make_unique<std::ofstream>(tmp, std::ios::binary | std::ios::trunc);
  if (!*stream) throw std::runtime_error(tmp.string() + ": cannot be written");
  auto& ref = *stream;
  files_.emplace(name, std::make_pair(tmp, std::move(stream)));
  return ref;
}

void AtomicFileSet::commit() {
  for (auto& [name, f] : files_) {
    f.second->flush();
    if (!*f.second) throw std::runtime_error((dir_ / name).string() + ": write failed");
    f.second->close();
  }
  for (auto& [name, f] : files_) std::filesystem::rename(f.first, dir_ / name);
  committed_ = true;
}

std::string fixed(double x, int digits) {
  // std::to_chars prints exactly what printf's %.*f does (both round the exact binary value
  // correctly) at a fraction of its cost: result files hold millions of numbers.
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, digits);
  std::string out;
  if (r.ec == std::errc()) {
    out.assign(buf, r.ptr);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);  // beyond 64 characters: printf truncates
    out = buf;
  }
  if (out == "-0" || out.rfind("-0.", 0) == 0) {
    // Never print negative zero: it would make equal results differ byte-wise.
    bool all_zero = out.find_first_not_of("-0.") == std::string::npos;
    if (all_zero) out.erase(0, 1);
  }
  return out;
}

RunSummary summarize(const Simulation& sim) {
  RunSummary r;
  const auto c = sim.counters();
  r.generated = c.generated;
  r.inserted = c.inserted;
  r.arrived = c.arrived;
  r.running = c.running;
  r.waiting_to_enter = c.waiting_to_enter;
  r.vehicle_steps = c.vehicle_steps;
  r.teleports_jam = c.teleports_jam;
  r.teleports_yield = c.teleports_yield;
  r.teleports_wrong_lane = c.teleports_wrong_lane;
  double tt = 0, wt = 0, tl = 0, fuel = 0;
  for (const TripRecord& t : sim.trips()) {
    tt += t.travel_time_s;
    wt += t.waiting_time_s;
    tl += t.time_loss_s;
    fuel += t.fuel_mg;
  }
  const double n = static_cast<double>(sim.trips().size());
  if (n > 0) {
    r.mean_travel_time_s = tt / n;
    r.mean_waiting_time_s = wt / n;
    r.mean_time_loss_s = tl / n;
  }
  r.total_fuel_g = fuel / 1000.0;
  for (int s = 0; s < sim.signal_count(); ++s) {
    const SignalController& sig = sim.signal(s);
    RunSummary::SignalStats st;
    st.id = sig.id();
    double sum = 0;
    const bool any_actuated = std::any_of(sig.phases().begin(), sig.phases().end(),
                                          [](const PhaseInfo& p) { return p.role == PhaseRole::actuated; });
    for (const GreenRecord& g : sig.greens()) {
      if (any_actuated ? !g.actuated : g.phase != 0) continue;
      ++st.greens;
      sum += g.end_s - g.start_s;
      st.omit += g.termination == Termination::omit;
      st.gap_out += g.termination == Termination::gap_out;
      st.max_out += g.termination == Termination::max_out;
    }
    if (st.greens) st.mean_green_s = sum / static_cast<double>(st.greens);
    r.signals.push_back(st);
  }
  return r;
}

namespace {

void write_trips(std::ostream& os, const std::vector<TripRecord>& trips) {
  os << "id,type,equipped,depart_s,depart_delay_s,arrival_s,travel_time_s,route_length_m,waiting_time_s,waiting_count,"
        "time_loss_s,fuel_mg,speed_factor,accel_mps2\n";
  for (const TripRecord& t : trips) {
    os << t.id << ',' << t.type << ',' << (t.equipped ? 1 : 0) << ',' << fixed(t.depart_s, 2) << ','
       << fixed(t.depart_delay_s, 3) << ',' << fixed(t.arrival_s, 2) << ',' << fixed(t.travel_time_s, 2) << ','
       << fixed(t.route_length_m, 2) << ',' << fixed(t.waiting_time_s, 2) << ',' << t.waiting_count << ','
       << fixed(t.time_loss_s, 4) << ',' << fixed(t.fuel_mg, 4) << ',' << fixed(t.speed_factor, 4) << ','
       << fixed(t.max_accel_mps2, 4) << '\n';
  }
}

void write_crossings(std::ostream& os, const std::vector<TripRecord>& trips, const Simulation& sim) {
  os << "id,signal,time_s,cycle,phase,state\n";
  for (const TripRecord& t : trips)
    for (const SignalCrossing& x : t.crossings)
      os << t.id << ',' << sim.signal(x.signal).id() << ',' << fixed(x.time_s, 4) << ',' << x.cycle << ',' << x.phase
         << ',' << x.state << '\n';
}

void write_greens(std::ostream& os, const Simulation& sim) {
  os << "signal,cycle,phase,start_s,end_s,duration_s,actuated,termination,actuations_s\n";
  for (int s = 0; s < sim.signal_count(); ++s) {
    const SignalController& sig = sim.signal(s);
    for (const GreenRecord& g : sig.greens()) {
      os << sig.id() << ',' << g.cycle << ',' << g.phase << ',' << fixed(g.start_s, 2) << ',' << fixed(g.end_s, 2)
         << ',' << fixed(g.end_s - g.start_s, 2) << ',' << (g.actuated ? 1 : 0) << ','
         << (g.actuated ? to_string(g.termination) : "") << ',';
      for (std::size_t i = 0; i < g.actuations_s.size(); ++i) os << (i ? ";" : "") << fixed(g.actuations_s[i], 4);
      os << '\n';
    }
  }
}

void write_events(std::ostream& os, const Scenario& s, const Simulation& sim) {
  os << "time_s,detector,role,vehicle,event,speed_mps\n";
  const auto& dets = sim.detectors();
  for (const LoopEvent& e : sim.detector_log()) {
    const DetectorInfo& d = dets[static_cast<std::size_t>(e.detector)];
    os << fixed(e.time_s, 4) << ',' << d.id << ',' << to_string(d.role) << ',' << vehicle_id(s, e.vehicle) << ','
       << (e.entered ? "enter" : "leave") << ',' << fixed(e.speed_mps, 4) << '\n';
  }
}

void write_fcd(std::ostream& os, const Scenario& s, const Simulation& sim) {
  os << "time_s,vehicle,lane,pos_m,speed_mps,accel_mps2,fuel_mgps\n";
  const auto& lanes = sim.lanes();
  for (const TrajectoryRow& r : sim.trajectories())
    os << r.step << ',' << vehicle_id(s, r.key) << ',' << lanes[static_cast<std::size_t>(r.lane)].id << ','
       << fixed(r.pos_m, 6) << ',' << fixed(r.speed_mps, 6) << ',' << fixed(r.accel_mps2, 6) << ','
       << fixed(r.fuel_rate_mgps, 6) << '\n';
}

/// Lane changing can happen: it is on and some link has more than one lane.
bool lane_changes_possible(const Scenario& s) {
  return s.run.lane_changing &&
         std::any_of(s.links.begin(), s.links.end(), [](const LinkSpec& l) { return l.lanes > 1; });
}

void write_lanechanges(std::ostream& os, const Scenario& s, const Simulation& sim) {
  os << "time_s,vehicle,link,from_lane,to_lane,pos_m,speed_mps,reason\n";
  const auto& lanes = sim.lanes();
  const Network& net = sim.network();
  for (const LaneChangeRecord& c : sim.lane_changes())
    os << c.step << ',' << vehicle_id(s, c.key) << ',' << net.links[static_cast<std::size_t>(c.link)].id << ','
       << lanes[static_cast<std::size_t>(c.from_lane)].id << ',' << lanes[static_cast<std::size_t>(c.to_lane)].id << ','
       << fixed(c.pos_m, 6) << ',' << fixed(c.speed_mps, 6) << ',' << c.reason << '\n';
}

void write_tripinfo_xml(std::ostream& os, const std::vector<TripRecord>& trips) {
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<tripinfos>\n";
  for (const TripRecord& t : trips) {
    os << "    <tripinfo id=\"" << t.id << "\" depart=\"" << fixed(t.depart_s, 2) << "\" departDelay=\""
       << fixed(t.depart_delay_s, 2) << "\" arrival=\"" << fixed(t.arrival_s, 2) << "\" duration=\""
       << fixed(t.travel_time_s, 2) << "\" routeLength=\"" << fixed(t.route_length_m, 2) << "\" waitingTime=\""
       << fixed(t.waiting_time_s, 2) << "\" waitingCount=\"" << t.waiting_count << "\" timeLoss=\""
       << fixed(t.time_loss_s, 2) << "\" vType=\"" << t.type << "\" speedFactor=\"" << fixed(t.speed_factor, 2)
       << "\">\n        <emissions fuel_abs=\"" << fixed(t.fuel_mg, 6) << "\"/>\n    </tripinfo>\n";
  }
  os << "</tripinfos>\n";
}

void write_summary(std::ostream& os, const Scenario& s, const Simulation& sim) {
  const RunSummary r = summarize(sim);
  os << "{\n  \"scenario\": \"" << s.name << "\",\n  \"steps\": " << sim.next_step()
     << ",\n  \"vehicles\": {\"generated\": " << r.generated << ", \"inserted\": " << r.inserted
     << ", \"arrived\": " << r.arrived << ", \"running\": " << r.running
     << ", \"waiting_to_enter\": " << r.waiting_to_enter
     << "},\n  \"mean_travel_time_s\": " << fixed(r.mean_travel_time_s, 4)
     << ",\n  \"mean_waiting_time_s\": " << fixed(r.mean_waiting_time_s, 4)
     << ",\n  \"mean_time_loss_s\": " << fixed(r.mean_time_loss_s, 4)
     << ",\n  \"total_fuel_g\": " << fixed(r.total_fuel_g, 4);
  // Only when some vehicle was teleported, as SUMO's statistic-output names the reasons.
  if (r.teleports() > 0)
    os << ",\n  \"teleports\": {\"total\": " << r.teleports() << ", \"jam\": " << r.teleports_jam
       << ", \"yield\": " << r.teleports_yield << ", \"wrong_lane\": " << r.teleports_wrong_lane << "}";
  if (lane_changes_possible(s)) {
    // Counts by SUMO's reason names, in name order.
    std::map<std::string, std::int64_t> by_reason;
    for (const LaneChangeRecord& c : sim.lane_changes()) ++by_reason[c.reason];
    os << ",\n  \"lane_changes\": {\"total\": " << sim.lane_changes().size() << ", \"by_reason\": {";
    bool first = true;
    for (const auto& [reason, n] : by_reason) {
      os << (first ? "" : ", ") << '"' << reason << "\": " << n;
      first = false;
    }
    os << "}}";
  }
  os << ",\n  \"signals\": [";
  for (std::size_t i = 0; i < r.signals.size(); ++i) {
    const auto& g = r.signals[i];
    os << (i ? "," : "") << "\n    {\"id\": \"" << g.id << "\", \"greens\": " << g.greens
       << ", \"mean_green_s\": " << fixed(g.mean_green_s, 4) << ", \"omit\": " << g.omit
       << ", \"gap_out\": " << g.gap_out << ", \"max_out\": " << g.max_out << "}";
  }
  os << "\n  ]\n}\n";
}

}  // namespace

void add_run_outputs(AtomicFileSet& files, const Scenario& s, const Simulation& sim, const OutputOptions& opt) {
  write_trips(files.open("trips.csv"), sim.trips());
  write_crossings(files.open("crossings.csv"), sim.trips(), sim);
  write_greens(files.open("greens.csv"), sim);
  write_events(files.open("detector_events.csv"), s, sim);
  write_summary(files.open("summary.json"), s, sim);
  if (opt.fcd) write_fcd(files.open("fcd.csv"), s, sim);
  if (lane_changes_possible(s)) write_lanechanges(files.open("lanechanges.csv"), s, sim);
  if (opt.tripinfo_xml) write_tripinfo_xml(files.open("tripinfo.xml"), sim.trips());
}

}  // namespace sasim::sim::io
