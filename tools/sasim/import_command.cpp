// `sasim import-sumo NET.xml ... -o SCENARIO.toml`: a SUMO network and its demand as a sasim
// scenario file.
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "sim/io/scenario_file.h"
#include "sim/io/scenario_writer.h"
#include "sim/io/sumo_import.h"

namespace sasim::cli {

Runner add_import_command(CLI::App& app) {
  struct Options {
    std::string net;
    std::vector<std::string> routes, additional;
    std::string flows, turns, signals, header, out, name;
    std::optional<double> duration_s;
    std::optional<std::uint64_t> seed;
    bool junction_lane_changes = false;
    bool no_vias = false;
    std::string depart_lane;
    std::vector<std::string> time_gap;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "import-sumo", "Convert a SUMO network (and routes, or jtrrouter flows and turns) into a scenario file");
  cmd->add_option("net", opt->net, "SUMO network (.net.xml)")->required()->check(CLI::ExistingFile);
  auto* routes = cmd->add_option("--routes", opt->routes, "Route files: vehicles, flows with routes, vTypes")
                     ->check(CLI::ExistingFile);
  auto* flows = cmd->add_option("--flows", opt->flows, "jtrrouter flow definitions (routed by --turns)")
                    ->check(CLI::ExistingFile);
  auto* turns = cmd->add_option("--turns", opt->turns, "jtrrouter turn ratios (old fromEdge/toEdge format)")
                    ->check(CLI::ExistingFile);
  flows->needs(turns);
  turns->needs(flows);
  routes->excludes(flows);
  cmd->add_option("--signals", opt->signals,
                  "Actuation settings per intersection; every signal becomes time-gap actuated")
      ->check(CLI::ExistingFile);
  cmd->add_option("--time-gap", opt->time_gap,
                  "Make this signal (tlLogic id; repeatable; 'all' for every one) time-gap actuated, min/max green "
                  "derived from its "
                  "programme, with the paper's actuator, counter and stop-bar loops on its phase-0 approaches, so a "
                  "study can serve it")
      ->excludes("--signals");
  cmd->add_option("--additional", opt->additional, "Additional files: induction loops, tlLogics")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--junction-lane-changes", opt->junction_lane_changes,
                "Connect lanes so that every turn of the next junction is reachable from every lane, as if "
                "vehicles changed lanes right after a junction (only for runs with lane changing off, "
                "run.lane_changing = false; not needed otherwise)");
  cmd->add_option("--depart-lane", opt->depart_lane,
                  "departLane for flows and vehicles that give none (an index, first, free, best, random or "
                  "allowed; jtrrouter's routes of the Montgomery flows use free)");
  cmd->add_flag("--no-vias", opt->no_vias,
                "Drop the internal lanes: junctions without length (as SUMO with --no-internal-links) instead of "
                "vias with the internal lanes' length and speed");
  cmd->add_option("--header", opt->header, "Text file written first in the scenario as a comment (provenance, licence)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--name", opt->name, "Scenario name (default: the network file's stem)");
  cmd->add_option("--duration", opt->duration_s, "Simulated seconds (default 3600)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opt->seed, "Random seed (default 42)");
  cmd->add_option("-o,--out", opt->out, "Scenario file to write")->required();
  return [opt]() -> int {
    sim::io::SumoFiles files;
    files.net = opt->net;
    for (const auto& r : opt->routes) files.routes.emplace_back(r);
    for (const auto& a : opt->additional) files.additional.emplace_back(a);
    if (!opt->flows.empty()) files.flows = opt->flows;
    if (!opt->turns.empty()) files.turns = opt->turns;
    if (!opt->signals.empty()) files.signals = opt->signals;
    sim::io::SumoImportOptions io;
    io.junction_lane_changes = opt->junction_lane_changes;
    io.junction_vias = !opt->no_vias;
    if (!opt->depart_lane.empty()) {
      io.depart_lane = sim::parse_depart_lane(opt->depart_lane);
      if (!io.depart_lane)
        throw std::runtime_error("--depart-lane: '" + opt->depart_lane + "' is not a lane index or mode");
    }
    io.time_gap_signals = opt->time_gap;
    sim::io::SumoImport imp = sim::io::import_sumo(files, io);
    if (!opt->name.empty()) imp.scenario.name = opt->name;
    if (opt->duration_s) imp.scenario.run.duration_s = *opt->duration_s;
    if (opt->seed) imp.scenario.run.seed = *opt->seed;
    std::string header;
    if (!opt->header.empty()) {
      std::ifstream in(opt->header, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      header = ss.str();
    }
    // A scenario the simulator would refuse is not written. Its items still carry the SUMO
    // file, line and element they came from, so the problems are told there.
    if (const std::vector<sim::ScenarioIssue> issues = sim::validate(imp.scenario); !issues.empty()) {
      for (const sim::ScenarioIssue& i : issues) std::cerr << sim::to_string(i) << '\n';
      std::cerr << "sasim: nothing written: the SUMO input gives a scenario that cannot be run (" << issues.size()
                << " problems above)\n";
      return 1;
    }
    const sim::io::ScenarioWriteOptions wo = sim::io::import_write_options(files, imp, header);
    const std::string text = sim::io::write_scenario_text(imp.scenario, wo);
    // What is written must also read back as it was meant.
    try {
      sim::io::load_scenario_text(text, opt->out);
    } catch (const sim::io::ScenarioError& e) {
      std::cerr << "sasim: nothing written: the scenario text does not read back (a fault of the writer):\n"
                << e.what() << '\n';
      return 1;
    }
    sim::io::write_scenario_file(imp.scenario, opt->out, wo);
    for (const std::string& w : imp.warnings) std::cerr << "warning: " << w << '\n';
    const sim::Scenario& s = imp.scenario;
    std::cout << opt->out << ": " << s.nodes.size() << " nodes, " << s.links.size() << " links, "
              << s.connections.size() << " connections, " << s.signals.size() << " signals, " << s.detectors.size()
              << " detectors, " << s.flows.size() << " flows, " << s.turns.size() << " turn tables, "
              << s.vehicles.size() << " vehicles; " << imp.warnings.size() << " warnings\n";
    return 0;
  };
}

}  // namespace sasim::cli
