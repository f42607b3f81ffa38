// `sasim validate`: runs the SUMO cross-checks of validation/ (exact mode, distribution check,
// the reference figures, wall time) and writes validation/report.md.
#include <cstdio>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "commands.h"
#include "sim/io/results.h"
#include "validation/validate.h"

namespace sasim::cli {

Runner add_validate_command(CLI::App& app) {
  struct Options {
    std::string report;
    std::string work;
    int seeds = 40;
    unsigned jobs = 0;
    bool quick = false;
    bool exact_only = false;
    bool no_timing = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Compare sasim with SUMO 1.15 (needs sumo and netconvert on PATH) and write a report");
  cmd->add_option("--report", opt->report, "Report file (default: validation/report.md of the source tree)");
  cmd->add_option("--work", opt->work,
                  "Keep SUMO's files of failed cases in this folder (default: a temporary folder)");
  cmd->add_option("--seeds", opt->seeds, "Distribution check: seeds per side and demand")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--jobs,-j", opt->jobs, "Parallel runs (default: all cores); results do not depend on it");
  cmd->add_flag("--quick", opt->quick,
                "Two seeds per exact case, 5 per side in the distribution check with tolerances of at least 3 standard "
                "errors (as CI)");
  cmd->add_flag("--exact-only", opt->exact_only, "Only the exact-mode cases");
  cmd->add_flag("--no-timing", opt->no_timing, "Skip the wall-time comparison");
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress lines");
  return [opt]() -> int {
    validation::ValidationOptions vo;
    vo.validation_dir = std::filesystem::path(SASIM_SOURCE_DIR) / "validation";
    vo.work_dir = opt->work;
    vo.seeds = opt->quick ? 5 : opt->seeds;
    vo.reduced_exact = opt->quick;
    // Five seeds cannot resolve the stated tolerances everywhere: allow three standard errors.
    vo.noise_sigmas = opt->quick ? 3.0 : 0.0;
    vo.jobs = opt->jobs ? opt->jobs : std::max(1u, std::thread::hardware_concurrency());
    vo.distribution = !opt->exact_only;
    vo.reference = !opt->exact_only;
    vo.timing = !opt->exact_only && !opt->no_timing;
    if (!opt->quiet) vo.progress = [](const std::string& s) { std::cerr << "  " << s << '\n'; };
    const validation::ValidationReport r = validation::run_validation(vo);
    const std::filesystem::path report =
        opt->report.empty() ? vo.validation_dir / "report.md" : std::filesystem::path(opt->report);
    sim::io::AtomicFileSet files(report.parent_path().empty() ? std::filesystem::path(".") : report.parent_path());
    files.open(report.filename().string()) << validation::report_markdown(r);
    files.commit();
    const validation::ValidationReport::CheckCount n = r.count();
    std::cout << "validation against " << r.sumo_version << ": " << n.checks - n.failed << " of " << n.checks
              << " checks pass (" << sim::io::fixed(r.wall_s, 0) << " s)\n  report: " << report.string() << '\n';
    return r.passed() ? 0 : 1;
  };
}

}  // namespace sasim::cli
