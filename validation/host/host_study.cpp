#include "host_study.h"

#include <fstream>

#include "sim/io/results.h"

namespace sasim::validation {

namespace {

void add(SumoRunStats& total, const SumoRunStats& s) {
  total.steps += s.steps;
  total.inserted += s.inserted;
  total.arrived += s.arrived;
  total.state_mismatches += s.state_mismatches;
  total.crossings += s.crossings;
  total.red_crossings += s.red_crossings;
  total.counter_events += s.counter_events;
  total.commands += s.commands;
  total.commanded_vehicles += s.commanded_vehicles;
  total.releases += s.releases;
  total.collisions += s.collisions;
  total.teleports += s.teleports;
  total.emergency_stops += s.emergency_stops;
  total.wall_s += s.wall_s;
}

}  // namespace

HostStudy run_study_sumo(const study::StudySpec& spec, const study::Progress& progress,
                         const SumoHostOptions& options) {
  HostStudy h;
  h.host = "sumo";
  h.workers = 1;
  // One worker thread: the runs share libsumo's single simulation.
  h.result = study::run_study(
      spec, 1, progress,
      [&](const sim::Scenario& sc, const study::TwinConfig& cfg, bool advise, const std::vector<double>& oracle) {
        SumoRunStats st;
        study::RunRecord r = run_once_sumo(sc, cfg, advise, oracle, options, &st);
        add(h.totals, st);
        ++h.runs;
        return r;
      });
  return h;
}

HostStudy run_study_native(const study::StudySpec& spec, unsigned jobs, const study::Progress& progress) {
  HostStudy h;
  h.host = "native";
  h.workers = std::max(1u, jobs);
  h.result = study::run_study(spec, h.workers, progress);
  return h;
}

void write_host_study(const HostStudy& s, const std::filesystem::path& dir, const std::filesystem::path& plot_script) {
  study::write_study(s.result, dir, plot_script);
  using sim::io::fixed;
  const SumoRunStats& t = s.totals;
  sim::io::AtomicFileSet files(dir);
  std::ofstream& os = files.open("host.json");
  os << "{\n  \"host\": \"" << s.host << "\",\n  \"study\": \"" << s.result.spec.name
     << "\",\n  \"replications\": " << s.result.spec.replications << ",\n  \"wall_s\": " << fixed(s.result.wall_s, 2)
     << ",\n  \"workers\": " << s.workers;
  if (s.host == "sumo") {
    os << ",\n  \"runs\": " << s.runs << ",\n  \"sumo\": {\"steps\": " << t.steps << ", \"inserted\": " << t.inserted
       << ", \"arrived\": " << t.arrived << ", \"state_mismatches\": " << t.state_mismatches
       << ", \"crossings\": " << t.crossings << ", \"red_crossings\": " << t.red_crossings
       << ", \"counter_events\": " << t.counter_events << ", \"commands\": " << t.commands
       << ", \"commanded_vehicles\": " << t.commanded_vehicles << ", \"releases\": " << t.releases
       << ", \"collisions\": " << t.collisions << ", \"teleports\": " << t.teleports
       << ", \"emergency_stops\": " << t.emergency_stops << ", \"run_wall_s\": " << fixed(t.wall_s, 2) << "}";
  }
  os << "\n}\n";
  files.commit();
}

}  // namespace sasim::validation
