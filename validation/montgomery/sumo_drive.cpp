// Runs the original Montgomery County network in SUMO 1.15 (internal lanes, SUMO's lane changing)
// with sasim's signal controllers switching its lights, so that SUMO and sasim can be compared
// under the same control and the same vehicles. The controllers are sim::make_controller's, fed
// from SUMO induction loops placed where the scenario's detectors are; nothing else of sasim
// runs. Writes greens.csv (sasim's columns) and SUMO's tripinfo.
//
//   sumo_drive SCENARIO.toml NET.xml ROUTES.xml OUT_DIR [END_S] [SEED]
//
// The scenario must be the import of NET.xml (its signal link indices are SUMO's linkIndex, its
// lane ids SUMO's), e.g. networks/montgomery.toml; its demand is not used, ROUTES.xml is.
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sim/io/scenario_file.h"
#include "sim/network.h"
#include "sim/signal.h"

namespace fs = std::filesystem;
using namespace sasim;

namespace {

const char* termination_name(sim::Termination t) {
  switch (t) {
    case sim::Termination::omit:
      return "omit";
    case sim::Termination::gap_out:
      return "gap-out";
    case sim::Termination::max_out:
      return "max-out";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: sumo_drive SCENARIO.toml NET.xml ROUTES.xml OUT_DIR [END_S] [SEED]\n";
    return 2;
  }
  const sim::Scenario sc = sim::io::load_scenario_file(argv[1]);
  const fs::path out = argv[4];
  const int end_s = argc > 5 ? std::stoi(argv[5]) : static_cast<int>(sc.run.duration_s);
  const std::string seed = argc > 6 ? argv[6] : "42";
  fs::create_directories(out);

  // The scenario's detectors as SUMO loops (ids kept; SUMO ids may not contain some characters,
  // so they are numbered).
  {
    std::ofstream add(out / "loops.add.xml");
    add << "<additional>\n";
    for (std::size_t d = 0; d < sc.detectors.size(); ++d) {
      const sim::DetectorSpec& det = sc.detectors[d];
      add << "  <inductionLoop id=\"d" << d << "\" lane=\"" << det.link << '_' << det.lane << "\" pos=\"" << det.pos_m
          << "\" freq=\"86400\" file=\"NUL\" friendlyPos=\"true\"/>\n";
    }
    add << "</additional>\n";
  }

  // Controllers wired from the network description the native simulator steps over (T_a-i along
  // the lanes to the stop line).
  const sim::Network net = sim::describe_network(sc);
  std::vector<std::unique_ptr<sim::SignalController>> ctl;
  for (std::size_t s = 0; s < sc.signals.size(); ++s)
    ctl.push_back(sim::make_controller(sc.signals[s], net.wiring[s], 1.0));

  libsumo::Simulation::load({"-n",
                             argv[2],
                             "-r",
                             argv[3],
                             "-a",
                             (out / "loops.add.xml").string(),
                             "--begin",
                             "0",
                             "--end",
                             std::to_string(end_s),
                             "--seed",
                             seed,
                             "--time-to-teleport",
                             "300",
                             "--no-step-log",
                             "true",
                             "--device.emissions.probability",
                             "1",
                             "--tripinfo-output",
                             (out / "tripinfo.xml").string(),
                             "--tripinfo-output.write-unfinished",
                             "true",
                             "--duration-log.statistics",
                             "true",
                             "--statistic-output",
                             (out / "statistics.xml").string()});

  std::vector<sim::LoopState> loops(sc.detectors.size());
  std::vector<sim::LoopEvent> events;
  std::vector<std::set<std::pair<std::string, long long>>> seen(sc.detectors.size());
  std::vector<std::string> shown(sc.signals.size());
  for (int k = 0; k < end_s; ++k) {
    // Signals decide from the loops' events of the previous step, as in sasim's step.
    const sim::DetectorInput in{loops, events};
    for (std::size_t s = 0; s < ctl.size(); ++s) {
      ctl[s]->begin_step(k, in);
      if (ctl[s]->state() != shown[s]) {
        libsumo::TrafficLight::setRedYellowGreenState(sc.signals[s].id, ctl[s]->state());
        shown[s] = ctl[s]->state();
      }
    }
    libsumo::Simulation::step();
    events.clear();
    for (std::size_t d = 0; d < sc.detectors.size(); ++d) {
      int on = 0;
      for (const libsumo::TraCIVehicleData& v : libsumo::InductionLoop::getVehicleData("d" + std::to_string(d))) {
        if (v.leaveTime < 0) ++on;
        // A vehicle standing on a loop is listed every step; its entry counts once.
        const long long entry_ms = std::llround(v.entryTime * 1000.0);
        if (seen[d].insert({v.id, entry_ms}).second) {
          events.push_back({static_cast<int>(d), 0, v.entryTime, 0.0, true});
          loops[d].last_enter_s = v.entryTime;
        }
        if (v.leaveTime >= 0) loops[d].last_leave_s = std::max(loops[d].last_leave_s, v.leaveTime);
      }
      loops[d].vehicles_on = on;
    }
    std::stable_sort(events.begin(), events.end(),
                     [](const sim::LoopEvent& a, const sim::LoopEvent& b) { return a.time_s < b.time_s; });
  }
  libsumo::Simulation::close();

  std::ofstream g(out / "greens.csv");
  g << "signal,cycle,phase,start_s,end_s,duration_s,actuated,termination\n";
  for (std::size_t s = 0; s < ctl.size(); ++s)
    for (const sim::GreenRecord& r : ctl[s]->greens()) {
      char line[256];
      std::snprintf(line, sizeof line, "%s,%lld,%d,%.2f,%.2f,%.2f,%d,%s\n", sc.signals[s].id.c_str(),
                    static_cast<long long>(r.cycle), r.phase, r.start_s, r.end_s, r.end_s - r.start_s,
                    r.actuated ? 1 : 0, r.actuated ? termination_name(r.termination) : "");
      g << line;
    }
  std::cout << "sumo_drive: " << end_s << " s, greens and tripinfo in " << out.string() << '\n';
  return 0;
}
