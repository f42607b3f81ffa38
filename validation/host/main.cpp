// sasim_sumo_host: the paper's controller, Algorithm A and the speed advisory hosted in SUMO.
//   run SCENARIO.toml --seed N --penetration P --predictor A --out DIR   one twin pair in SUMO
//   study STUDY.toml --out DIR [-r R] [--native-out DIR]                 a study grid in SUMO
//   compare NATIVE_DIR SUMO_DIR [--out FILE] [--notes FILE]              both hosts side by side
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "host_compare.h"
#include "host_study.h"
#include "sim/io/results.h"
#include "sim/io/scenario_file.h"

namespace {

namespace fs = std::filesystem;
using namespace sasim;

study::Progress progress_display(bool quiet) {
  if (quiet || !::isatty(2)) return {};
  const auto t0 = std::chrono::steady_clock::now();
  return [t0](std::size_t done, std::size_t total) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r  %zu / %zu replications, %.0f s elapsed   ", done, total, el);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

fs::path plot_script() { return fs::path(SASIM_SOURCE_DIR) / "tools/plot/plot_study.py"; }

void print_summary(const validation::HostStudy& h, const fs::path& out) {
  std::cout << "  " << h.host << ": " << h.result.cells.size() << " cells x " << h.result.spec.replications
            << " replications, wall time " << sim::io::fixed(h.result.wall_s, 1) << " s";
  if (h.host == "sumo")
    std::cout << " (" << h.runs << " SUMO runs; " << h.totals.red_crossings << " red crossings, "
              << h.totals.state_mismatches << " state mismatches, " << h.totals.collisions << " collision reports)";
  std::cout << "\n  report: " << (out / "report.md").string() << '\n';
}

int run_command(const std::string& scenario, std::uint64_t seed, double penetration, const std::string& predictor,
                const std::string& accel, std::optional<double> demand, std::optional<double> duration,
                const fs::path& out, bool keep_inputs, bool native,
                const validation::SumoHostOptions::Published& published) {
  // A published network that lacks one of the scenario's signals or detector lanes stops the
  // run before anything is written.
  if (!published.net_file.empty())
    validation::check_published_network(sim::io::load_scenario_file(scenario), published.net_file);
  // A twin pair is a study of one cell and one replication: the study file written here is
  // read by the study loader, so predictors and accelerations are parsed exactly as in studies.
  fs::create_directories(out);
  const fs::path file = out / "twin-study.toml";
  {
    std::ofstream os(file);
    os << "# One twin pair, written by sasim_sumo_host run.\n[study]\nname = \"twin\"\nnetwork = \""
       << fs::absolute(scenario).string() << "\"\nreplications = 1\nseed = " << seed << "\n";
    if (duration) os << "duration_s = " << *duration << "\n";
    os << "\n[grid]\n";
    if (demand) os << "demand_per_s = [" << *demand << "]\n";
    os << "penetration = [" << penetration << "]\nacceleration = [\"" << accel << "\"]\npredictor = [\"" << predictor
       << "\"]\n";
  }
  study::StudySpec spec;
  try {
    spec = study::load_study(file);
    sim::io::load_scenario_file(spec.network);
  } catch (const sim::io::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  validation::SumoHostOptions options;
  if (keep_inputs) options.work_dir = out / "sumo-inputs";
  options.published = published;
  const validation::HostStudy h = validation::run_study_sumo(spec, {}, options);
  validation::write_host_study(h, out, {});
  print_summary(h, out);
  if (native) {
    const validation::HostStudy n = validation::run_study_native(spec, 1, {});
    validation::write_host_study(n, out / "native", {});
    print_summary(n, out / "native");
  }
  return 0;
}

int study_command(const std::string& file, std::optional<std::size_t> replications, const fs::path& out,
                  const std::string& native_out, unsigned jobs, bool quiet,
                  const validation::SumoHostOptions::Published& published) {
  study::StudySpec spec;
  sim::Scenario network;
  try {
    spec = study::load_study(file);
    network = sim::io::load_scenario_file(spec.network);
  } catch (const sim::io::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  if (!published.net_file.empty()) validation::check_published_network(network, published.net_file);
  if (replications) spec.replications = *replications;
  std::cout << "study " << spec.name << ": " << spec.replications << " replications per cell in SUMO"
            << (published.net_file.empty() ? "" : " on " + published.net_file.filename().string() + " as published")
            << '\n';
  validation::SumoHostOptions options;
  options.published = published;
  const validation::HostStudy h = validation::run_study_sumo(spec, progress_display(quiet), options);
  validation::write_host_study(h, out, plot_script());
  print_summary(h, out);
  if (!native_out.empty()) {
    const unsigned j = jobs ? jobs : std::max(1u, std::thread::hardware_concurrency());
    std::cout << "the same study on sasim's own simulator, " << j << " thread" << (j > 1 ? "s" : "") << '\n';
    const validation::HostStudy n = validation::run_study_native(spec, j, progress_display(quiet));
    validation::write_host_study(n, native_out, plot_script());
    print_summary(n, native_out);
  }
  return 0;
}

int compare_command(const fs::path& native_dir, const fs::path& sumo_dir, const fs::path& out,
                    const std::string& notes) {
  std::string notes_md;
  if (!notes.empty()) {
    std::ifstream in(notes);
    if (!in) {
      std::cerr << "cannot read " << notes << '\n';
      return 1;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    notes_md = ss.str();
  }
  const auto rows = validation::compare_hosts(native_dir, sumo_dir);
  validation::write_host_report(rows, native_dir, sumo_dir, notes_md, out);
  std::size_t judged = 0, agree = 0;
  for (const auto& r : rows)
    if (r.tolerance.max_abs_diff >= 0) {
      ++judged;
      agree += r.within;
    }
  std::cout << agree << " of " << judged << " figures agree within tolerance; report: " << out.string() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sasim's controller, predictors and speed advisory hosted in SUMO 1.15 through libsumo"};
  app.require_subcommand(1);

  struct {
    std::string scenario, predictor = "A", accel = "fixed", out = "out/sumo-twin";
    std::uint64_t seed = 1;
    double penetration = 0.6;
    std::optional<double> demand, duration;
    bool keep = false, native = false;
  } run;
  CLI::App* r = app.add_subcommand("run", "One twin pair (SAS on / off) in SUMO, with the study tables of one cell");
  r->add_option("scenario", run.scenario, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  r->add_option("--seed", run.seed, "Seed of the twin pair")->capture_default_str();
  r->add_option("--penetration", run.penetration, "Share of equipped vehicles")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  r->add_option("--predictor", run.predictor, "Predictor: A, B<eta> or oracle (as in study files)")
      ->capture_default_str();
  r->add_option("--accel", run.accel, "fixed, random_known or random_unknown")->capture_default_str();
  r->add_option("--demand", run.demand, "Probability per second of every flow (default: the scenario's)")
      ->check(CLI::Range(0.0, 1.0));
  r->add_option("--duration", run.duration, "Simulated seconds (default: the scenario's)")->check(CLI::PositiveNumber);
  r->add_option("--out", run.out, "Output folder")->capture_default_str();
  r->add_flag("--keep-inputs", run.keep, "Keep the SUMO inputs and tripinfo in <out>/sumo-inputs");
  r->add_flag("--native", run.native, "Also run the twin on sasim's own simulator, into <out>/native");

  struct {
    std::string file, out = "results/sumo-study", native_out;
    std::optional<std::size_t> replications;
    unsigned jobs = 0;
    bool quiet = false;
  } st;
  CLI::App* s = app.add_subcommand("study", "A study grid in SUMO (and optionally on sasim's simulator too)");
  s->add_option("study", st.file, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  s->add_option("--out", st.out, "Output folder for the SUMO host")->capture_default_str();
  s->add_option("--replications,-r", st.replications, "Override the study's number of replications")
      ->check(CLI::PositiveNumber);
  s->add_option("--native-out", st.native_out, "Also run the study on sasim's own simulator into this folder");
  s->add_option("--jobs,-j", st.jobs, "Threads for the native host (default: all cores)");
  s->add_flag("--quiet,-q", st.quiet, "No progress display");

  struct {
    std::string native_dir, sumo_dir, out = "validation/host-report.md", notes;
  } cmp;
  CLI::App* c = app.add_subcommand("compare", "Put a study's results from both hosts side by side, with tolerances");
  c->add_option("native_dir", cmp.native_dir, "Study output of sasim's own simulator")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("sumo_dir", cmp.sumo_dir, "Study output of the SUMO host")->required()->check(CLI::ExistingDirectory);
  c->add_option("--out", cmp.out, "Markdown report to write")->capture_default_str();
  c->add_option("--notes", cmp.notes, "Markdown appended to the report (findings)")->check(CLI::ExistingFile);

  // SUMO's own inputs instead of the export of the scenario (both subcommands).
  validation::SumoHostOptions::Published published;
  std::vector<std::string> route_files;
  for (CLI::App* sub : {r, s}) {
    sub->add_option("--net", published.net_file,
                    "Run SUMO on this network as published (internal lanes, SUMO's lane changing); the scenario must "
                    "be its import")
        ->check(CLI::ExistingFile);
    sub->add_option("--routes", route_files,
                    "With --net: SUMO routes or flows files (vehicle ids <flow>.<n> of the scenario's flows)")
        ->check(CLI::ExistingFile);
    sub->add_option("--time-to-teleport", published.time_to_teleport_s, "With --net: SUMO's --time-to-teleport")
        ->capture_default_str();
    sub->add_option("--sumo-arg", published.extra_args,
                    "With --net: a further SUMO option (repeat: --sumo-arg=--ignore-junction-blocker --sumo-arg=10)")
        ->allow_extra_args(false);
  }

  CLI11_PARSE(app, argc, argv);
  for (const std::string& f : route_files) published.route_files.emplace_back(f);
  if (!published.net_file.empty() && published.route_files.empty()) {
    std::cerr << "--net needs --routes\n";
    return 1;
  }
  try {
    if (app.got_subcommand("run"))
      return run_command(run.scenario, run.seed, run.penetration, run.predictor, run.accel, run.demand, run.duration,
                         run.out, run.keep, run.native, published);
    if (app.got_subcommand("study"))
      return study_command(st.file, st.replications, st.out, st.native_out, st.jobs, st.quiet, published);
    if (app.got_subcommand("compare")) return compare_command(cmp.native_dir, cmp.sumo_dir, cmp.out, cmp.notes);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
