// `sasim run SCENARIO.toml`: one simulation run, results to a folder.
#include <chrono>
#include <iostream>

#include "commands.h"
#include "sim/io/atspm.h"
#include "sim/io/results.h"
#include "sim/io/scenario_file.h"
#include "sim/world.h"
#include "study/twin.h"

namespace sasim::cli {

Runner add_run_command(CLI::App& app) {
  struct Options {
    std::string scenario;
    std::optional<std::uint64_t> seed;
    std::string rng = "keyed";
    std::string out = "out";
    bool fcd = false;
    bool tripinfo = false;
    std::optional<double> duration_s;
    std::string merge = "zipper";
    bool events = false;
    std::optional<double> advise;
    std::string predictor = "A";
    std::string fuel_cutoff = "coasting";
    double time_to_impatience_s = sim::RunOptions{}.time_to_impatience_s;
    double time_to_teleport_s = sim::RunOptions{}.time_to_teleport_s;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate one scenario and write trips, signal cycles and detector events");
  cmd->add_option("scenario", opt->scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", opt->seed, "Random seed (default: the scenario's)");
  cmd->add_option("--rng", opt->rng, "Random numbers: keyed (common random numbers) or sumo (SUMO 1.15's generators)")
      ->check(CLI::IsMember({"keyed", "sumo"}));
  cmd->add_option("--out", opt->out, "Output folder")->capture_default_str();
  cmd->add_flag("--fcd", opt->fcd, "Also write per-step trajectories (fcd.csv)");
  cmd->add_flag("--tripinfo", opt->tripinfo, "Also write SUMO-style tripinfo.xml");
  cmd->add_option("--duration", opt->duration_s, "Simulated seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--merge", opt->merge,
                  "Merging streams: zipper (yield to whoever is nearer) or none (as SUMO without internal links)")
      ->check(CLI::IsMember({"zipper", "none"}));
  cmd->add_flag("--events", opt->events, "Also write every signal's ATSPM high-resolution controller log (events.csv)");
  cmd->add_option("--advise", opt->advise,
                  "Run the speed advisory with this share of equipped vehicles (0..1) and write its SPaT predictions "
                  "(predictions.csv)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--predictor", opt->predictor, "Predictor feeding the advisory: A or B<eta> (e.g. B0.8)")
      ->capture_default_str();
  cmd->add_option("--fuel-cutoff", opt->fuel_cutoff,
                  "HBEFA3 fuel cut-off behind trips.csv: coasting (SUMO >= 1.14) or any_deceleration (SUMO <= 1.13)")
      ->check(CLI::IsMember({"coasting", "any_deceleration"}))
      ->capture_default_str();
  cmd->add_option("--time-to-impatience", opt->time_to_impatience_s,
                  "Seconds of waiting after which a yielding vehicle counts fully on its foes braking for it, as "
                  "SUMO's option of that name (0: never impatient)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--time-to-teleport", opt->time_to_teleport_s,
                  "Seconds a lane's front vehicle may halt before it is taken off and goes on along its route "
                  "until there is room, as SUMO's option of that name (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return [opt]() -> int {
    sim::Scenario sc;
    try {
      sc = sim::io::load_scenario_file(opt->scenario);
    } catch (const sim::io::ScenarioError& e) {
      std::cerr << e.what() << '\n';
      return 1;
    }
    for (const sim::ScenarioIssue& w : sim::scenario_warnings(sc))
      std::cerr << "warning: " << sim::to_string(w) << '\n';
    sim::RunOptions ro;
    ro.seed = opt->seed.value_or(sc.run.seed);
    ro.rng = opt->rng == "sumo" ? sim::RngMode::sumo : sim::RngMode::keyed;
    ro.merge = opt->merge == "none" ? sim::MergeModel::none : sim::MergeModel::zipper;
    ro.record_trajectories = opt->fcd;
    ro.time_to_impatience_s = opt->time_to_impatience_s;
    ro.time_to_teleport_s = opt->time_to_teleport_s;
    if (opt->duration_s) ro.duration_s = *opt->duration_s;
    ro.fuel_cutoff =
        opt->fuel_cutoff == "any_deceleration" ? sim::FuelCutoff::any_deceleration : sim::FuelCutoff::coasting;
    study::TwinConfig cfg;
    if (opt->advise) {
      if (opt->predictor == "A") {
        cfg.predictor.kind = sas::PredictorKind::algorithm_a;
      } else if (opt->predictor.size() > 1 && opt->predictor[0] == 'B') {
        cfg.predictor.kind = sas::PredictorKind::algorithm_b;
        try {
          cfg.predictor.eta = std::stod(opt->predictor.substr(1));
        } catch (const std::exception&) {
          cfg.predictor.eta = -1.0;
        }
      } else {
        cfg.predictor.eta = -1.0;
      }
      if (!(cfg.predictor.eta >= 0.0 && cfg.predictor.eta <= 1.0)) {
        std::cerr << "--predictor: must be A or B<eta> with eta in [0, 1], got '" << opt->predictor << "'\n";
        return 1;
      }
      ro.equipped_share = *opt->advise;
      cfg.record_spat = true;
    }
    const auto t0 = std::chrono::steady_clock::now();
    sim::Simulation simulation(sc, ro);
    // Signal phases seen step by step, for the controller log.
    struct PhaseHook final : sim::StepHook {
      sim::io::PhaseLog log;
      void before_plan(sim::Simulation& s) override { log.observe(s); }
    } phases;
    study::RunRecord advisory;
    if (opt->advise) {
      advisory = study::run_with_advisory(simulation, sc, cfg, true, {}, opt->events ? &phases : nullptr);
    } else {
      if (opt->events) simulation.set_hook(&phases);
      simulation.run();
      simulation.finish();
      simulation.set_hook(nullptr);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim::io::AtomicFileSet files(opt->out);
    sim::io::add_run_outputs(files, sc, simulation, {opt->fcd, opt->tripinfo});
    if (opt->events)
      sim::io::write_atspm_csv(files.open("events.csv"), sim::io::atspm_events(sc, simulation, phases.log));
    if (opt->advise)
      study::write_predictions(files.open("predictions.csv"), advisory.spat, study::served_signals(sc), "", "", true);
    files.commit();
    const sim::io::RunSummary r = sim::io::summarize(simulation);
    std::cout << sc.name << ": " << simulation.next_step() << " s simulated in " << sim::io::fixed(wall, 3)
              << " s wall (" << r.vehicle_steps << " vehicle-steps)\n"
              << "  vehicles: " << r.inserted << " inserted, " << r.arrived << " arrived, " << r.running
              << " still driving, " << r.waiting_to_enter << " waiting to enter\n";
    if (r.teleports() > 0)
      std::cout << "  teleported after halting " << sim::io::fixed(ro.time_to_teleport_s, 0) << " s: " << r.teleports()
                << " (jam " << r.teleports_jam << ", yield " << r.teleports_yield << ", wrong lane "
                << r.teleports_wrong_lane << ")\n";
    std::cout
              << "  mean travel time " << sim::io::fixed(r.mean_travel_time_s, 1) << " s, waiting "
              << sim::io::fixed(r.mean_waiting_time_s, 1) << " s, total fuel "
              << sim::io::fixed(r.total_fuel_g / 1000.0, 2) << " kg\n";
    for (const auto& s : r.signals)
      std::cout << "  signal " << s.id << ": " << s.greens << " greens, mean " << sim::io::fixed(s.mean_green_s, 1)
                << " s; omit/gap-out/max-out " << s.omit << '/' << s.gap_out << '/' << s.max_out << '\n';
    std::cout << "  results in " << files.dir().string() << "/\n";
    return 0;
  };
}

}  // namespace sasim::cli
