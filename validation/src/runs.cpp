#include "validation/runs.h"

#include <chrono>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "sim/io/results.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

/// SUMO's "Duration: 1.23s" (or "...ms") from --duration-log.statistics; -1 when absent.
double reported_duration_s(const std::string& log) {
  static const std::regex re(R"(Duration: ([0-9.]+)(ms|s))");
  std::smatch m;
  if (!std::regex_search(log, m, re)) return -1.0;
  const double v = std::stod(m[1].str());
  return m[2].str() == "ms" ? v / 1000.0 : v;
}

/// Lanes of the first movement that is 'G' in phase 0: its green intervals are phase 0's.
std::pair<std::string, std::string> phase0_movement(const sim::Scenario& sc, const std::string& signal) {
  for (const sim::SignalSpec& g : sc.signals) {
    if (g.id != signal || g.phases.empty()) continue;
    for (const sim::ConnectionSpec& c : sc.connections) {
      if (c.signal != signal || c.signal_index < 0) continue;
      if (g.phases[0].state[static_cast<std::size_t>(c.signal_index)] == 'G')
        return {c.from_link + "_" + std::to_string(c.from_lane), c.to_link + "_" + std::to_string(c.to_lane)};
    }
  }
  throw std::invalid_argument("signal '" + signal + "' has no movement that is green in phase 0");
}

double phase0_max_s(const sim::Scenario& sc, const std::string& signal) {
  for (const sim::SignalSpec& g : sc.signals)
    if (g.id == signal && !g.phases.empty())
      return g.phases[0].role == sim::PhaseRole::fixed ? g.phases[0].duration_s : g.phases[0].max_dur_s;
  throw std::invalid_argument("no signal '" + signal + "'");
}

void add_greens(RunMetrics& m, const std::vector<double>& durations, double max_s) {
  double sum = 0.0;
  int max_outs = 0;
  for (double d : durations) {
    sum += d;
    max_outs += d >= max_s - 1e-6;
  }
  m.greens = static_cast<int>(durations.size());
  if (m.greens > 0) {
    m.mean_green_s = sum / m.greens;
    m.max_out_share = static_cast<double>(max_outs) / m.greens;
    m.gap_out_share = 1.0 - m.max_out_share;
  }
}

}  // namespace

SumoRun run_in_sumo(const sim::Scenario& sc, const sim::io::SumoExportOptions& options, const fs::path& dir) {
  SumoRun out;
  const sim::io::SumoExport ex = sim::io::export_sumo(sc, options);
  out.export_warnings = ex.warnings;
  sim::io::write_sumo_export(ex, dir, true);
  const fs::path abs = fs::absolute(dir);
  std::vector<std::string> argv = ex.sumo_args;
  argv.back() = (abs / argv.back()).string();
  argv.push_back("--duration-log.statistics");
  argv.push_back("true");
  const auto t0 = std::chrono::steady_clock::now();
  const sim::io::ProgramRun r = sim::io::run_program(argv);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.log = r.output;
  if (r.exit_code != 0)
    throw std::runtime_error("sumo failed in " + abs.string() + " (exit " + std::to_string(r.exit_code) + "):\n" +
                             r.output);
  out.sim_s = reported_duration_s(r.output);
  out.collisions = count_of(r.output, "collision with vehicle");
  out.teleports = count_of(r.output, "Teleporting vehicle");
  static const std::regex collision(R"(collision with vehicle[^\n]*time=([0-9.]+))");
  std::smatch m;
  if (std::regex_search(r.output, m, collision)) out.first_collision_s = std::stod(m[1].str());
  if (!ex.tripinfo_file.empty()) out.trips = read_tripinfo(abs / ex.tripinfo_file);
  if (!ex.fcd_file.empty()) out.fcd = read_fcd(abs / ex.fcd_file);
  if (!ex.tls_states_file.empty()) out.tls_states = read_tls_states(abs / ex.tls_states_file);
  if (!ex.tls_switches_file.empty()) out.tls_greens = read_tls_switches(abs / ex.tls_switches_file);
  if (!ex.loops_file.empty() && options.loops == sim::io::SumoLoopKind::instant && fs::exists(abs / ex.loops_file))
    out.loop_crossings = read_instant_loops(abs / ex.loops_file);
  return out;
}

NativeRun run_in_sasim(const sim::Scenario& sc, const sim::RunOptions& options) {
  NativeRun out;
  const auto t0 = std::chrono::steady_clock::now();
  sim::Simulation sim(sc, options);
  std::vector<std::string> last(static_cast<std::size_t>(sim.signal_count()));
  while (!sim.done()) {
    sim.step();
    const double t = static_cast<double>(sim.next_step() - 1);
    for (int i = 0; i < sim.signal_count(); ++i) {
      const sim::SignalController& g = sim.signal(i);
      if (g.state() == last[static_cast<std::size_t>(i)]) continue;
      last[static_cast<std::size_t>(i)] = g.state();
      out.tls_states.push_back({t, g.id(), g.phase(), g.state()});
    }
  }
  sim.finish();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.trips = sim.trips();
  out.arrived = sim.counters().arrived;
  for (const sim::TrajectoryRow& r : sim.trajectories())
    out.fcd.push_back({static_cast<long>(r.step), sim::vehicle_id(sc, r.key),
                       sim.lanes()[static_cast<std::size_t>(r.lane)].id, r.pos_m, r.speed_mps});
  for (const sim::LoopEvent& e : sim.detector_log())
    out.loop_crossings.push_back({sim.detectors()[static_cast<std::size_t>(e.detector)].id,
                                  sim::vehicle_id(sc, e.vehicle), e.time_s, e.entered});
  for (int i = 0; i < sim.signal_count(); ++i) {
    std::vector<sim::GreenRecord> g;
    for (const sim::GreenRecord& r : sim.signal(i).greens())
      if (r.phase == 0) g.push_back(r);
    out.greens.push_back(std::move(g));
  }
  return out;
}

RunMetrics metrics_of(const SumoRun& r, const sim::Scenario& sc, const std::string& signal) {
  RunMetrics m;
  double tt = 0.0, wt = 0.0, fuel = 0.0;
  int n = 0;
  for (const SumoTrip& t : r.trips) {
    if (t.arrival_s < 0) continue;
    ++n;
    tt += t.duration_s;
    wt += t.waiting_time_s;
    fuel += t.fuel_mg;
  }
  if (n > 0) {
    m.mean_travel_time_s = tt / n;
    m.mean_waiting_time_s = wt / n;
  }
  m.throughput = n;
  m.total_fuel_kg = fuel / 1e6;
  m.collisions = r.collisions;
  const auto [from, to] = phase0_movement(sc, signal);
  std::vector<double> d;
  for (const TlsGreen& g : r.tls_greens)
    if (g.signal == signal && g.from_lane == from && g.to_lane == to) d.push_back(g.end_s - g.begin_s);
  add_greens(m, d, phase0_max_s(sc, signal));
  return m;
}

RunMetrics metrics_of(const NativeRun& r, const sim::Scenario& sc, const std::string& signal) {
  RunMetrics m;
  double tt = 0.0, wt = 0.0, fuel = 0.0;
  for (const sim::TripRecord& t : r.trips) {
    tt += t.travel_time_s;
    wt += t.waiting_time_s;
    fuel += t.fuel_mg;
  }
  const double n = static_cast<double>(r.trips.size());
  if (n > 0) {
    m.mean_travel_time_s = tt / n;
    m.mean_waiting_time_s = wt / n;
  }
  m.throughput = n;
  m.total_fuel_kg = fuel / 1e6;
  std::size_t index = 0;
  for (; index < sc.signals.size() && sc.signals[index].id != signal; ++index) {}
  if (index == sc.signals.size()) throw std::invalid_argument("no signal '" + signal + "'");
  std::vector<double> d;
  for (const sim::GreenRecord& g : r.greens[index]) d.push_back(g.end_s - g.start_s);
  add_greens(m, d, phase0_max_s(sc, signal));
  return m;
}

}  // namespace sasim::validation
