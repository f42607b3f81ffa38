// `sasim export-sumo SCENARIO.toml -o DIR`: the scenario as SUMO input (plain XML, .sumocfg,
// netconvert configuration) and, when netconvert is on PATH, the .net.xml built from it.
#include <iostream>

#include "commands.h"
#include "sim/io/scenario_file.h"
#include "sim/io/sumo_export.h"

namespace sasim::cli {

Runner add_export_command(CLI::App& app) {
  struct Options {
    std::string scenario;
    std::string out;
    std::string base;
    std::optional<std::uint64_t> seed;
    std::optional<double> duration_s;
    std::string routes = "distribution";
    std::string loops = "aggregated";
    bool fcd = false;
    bool no_net = false;
    bool internal_links = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("export-sumo", "Write a scenario as SUMO 1.15 input (plain XML, .sumocfg, netconvert call)");
  cmd->add_option("scenario", opt->scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "Output folder")->required();
  cmd->add_option("--base", opt->base, "File name prefix (default: the scenario name)");
  cmd->add_option("--seed", opt->seed, "SUMO's --seed (default: the scenario's)");
  cmd->add_option("--duration", opt->duration_s, "Simulated seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
         "--routes", opt->routes,
         "Flows drawing routes: distribution (one flow, a routeDistribution) or per-route (one flow per route)")
      ->check(CLI::IsMember({"distribution", "per-route"}))
      ->capture_default_str();
  cmd->add_option("--loops", opt->loops, "Detectors as aggregated (inductionLoop) or instant (instantInductionLoop)")
      ->check(CLI::IsMember({"aggregated", "instant"}))
      ->capture_default_str();
  cmd->add_flag("--fcd", opt->fcd, "Also ask SUMO for fcd-output");
  cmd->add_flag("--no-net", opt->no_net, "Do not run netconvert, only write its input and configuration");
  cmd->add_flag("--internal-links", opt->internal_links,
                "Build the network with internal junction lanes (not the corridor model)");
  return [opt]() -> int {
    sim::Scenario sc;
    try {
      sc = sim::io::load_scenario_file(opt->scenario);
    } catch (const sim::io::ScenarioError& e) {
      std::cerr << e.what() << '\n';
      return 1;
    }
    sim::io::SumoExportOptions eo;
    eo.base = opt->base;
    eo.seed = opt->seed;
    eo.duration_s = opt->duration_s;
    eo.route_choice = opt->routes == "per-route" ? sim::io::SumoRouteChoice::flow_per_route
                                                 : sim::io::SumoRouteChoice::route_distribution;
    eo.loops = opt->loops == "instant" ? sim::io::SumoLoopKind::instant : sim::io::SumoLoopKind::aggregated;
    eo.fcd = opt->fcd;
    eo.internal_links = opt->internal_links;
    sim::io::SumoExport ex;
    try {
      ex = sim::io::export_sumo(sc, eo);
    } catch (const std::invalid_argument& e) {
      std::cerr << opt->scenario << ": cannot be exported to SUMO: " << e.what() << '\n';
      return 1;
    }
    const bool build = !opt->no_net && sim::io::program_on_path("netconvert");
    sim::io::write_sumo_export(ex, opt->out, build);
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const std::string& a : v) s += (s.empty() ? "" : " ") + a;
      return s;
    };
    std::cout << sc.name << ": " << ex.files.size() + (build ? 1 : 0) << " files in " << opt->out << "/\n";
    for (const std::string& w : ex.warnings) std::cout << "  note: " << w << '\n';
    if (build) {
      std::cout << "  network " << ex.net_file << " built with: " << join(ex.netconvert_args) << '\n';
    } else {
      std::cout << "  build the network in that folder with: " << join(ex.netconvert_args)
                << (opt->no_net ? "" : "  (netconvert is not on PATH)") << '\n';
    }
    std::cout << "  run SUMO there with: " << join(ex.sumo_args) << '\n';
    return 0;
  };
}

}  // namespace sasim::cli
