#include "validation/validate.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <mutex>
#include <thread>

#include "sim/io/results.h"
#include "sim/io/scenario_file.h"
#include "sim/io/sumo_export.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;
using sim::io::fixed;

std::string sci(double x) {
  if (x == 0.0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", x);
  return buf;
}

std::string signed_fixed(double x, int digits) {
  std::string s = fixed(x, digits);
  if (s[0] != '-') s.insert(s.begin(), '+');
  return s;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  const unsigned n = std::thread::hardware_concurrency();
  return (model.empty() ? std::string("unknown CPU") : model) + ", " + std::to_string(n) + " hardware threads";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// A folder for SUMO's files: the given one, or a temporary one removed with this object.
class WorkDir {
 public:
  explicit WorkDir(const fs::path& given) {
    if (!given.empty()) {
      path_ = given;
      fs::create_directories(path_);
      return;
    }
    std::string tmpl = (fs::temp_directory_path() / "sasim-validate-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary folder");
    path_ = tmpl;
    owned_ = true;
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
  bool owned_ = false;
};

std::string folder_name(const ExactCase& c) {
  return c.scenario_label + "-" + c.demand + "-seed" + std::to_string(c.seed);
}

std::string tolerance_text(const MetricCheck& c) {
  switch (c.kind) {
    case ToleranceKind::relative:
      return "±" + fixed(100.0 * c.tolerance, c.noise_limited ? 1 : 0) + " %" + (c.noise_limited ? " (noise)" : "");
    case ToleranceKind::absolute:
      return "±" + fixed(c.tolerance, c.noise_limited ? 2 : 1) + " " + c.unit + (c.noise_limited ? " (noise)" : "");
    case ToleranceKind::points:
      return "±" + fixed(c.tolerance, c.noise_limited ? 1 : 0) + " points" + (c.noise_limited ? " (noise)" : "");
  }
  return "";
}

std::string difference_text(const MetricCheck& c) {
  switch (c.kind) {
    case ToleranceKind::relative:
      return signed_fixed(100.0 * c.difference, 2) + " %";
    case ToleranceKind::absolute:
      return signed_fixed(c.difference, 2) + " " + c.unit;
    case ToleranceKind::points:
      return signed_fixed(c.difference, 1) + " points";
  }
  return "";
}

int value_digits(const MetricCheck& c) { return c.unit == "veh" ? 0 : (c.unit == "%" ? 1 : 2); }

std::string sample_text(const Sample& s, int digits) { return fixed(s.mean, digits) + " ± " + fixed(s.sd, digits); }

}  // namespace

std::vector<ReferenceFigures> issue_reference_figures() {
  return {{"low", 110.7, 39.2, 40, 0}, {"medium", 119.0, 41.2, 38, 2}, {"high", 302.5, 47.8, 1, 39}};
}

ValidationReport::CheckCount ValidationReport::count() const {
  CheckCount n;
  for (const ExactResult& e : exact) {
    ++n.checks;
    n.failed += !e.passed(exact_tolerance);
  }
  for (const DemandResult& d : distribution)
    for (const MetricCheck& c : d.checks) {
      ++n.checks;
      n.failed += !c.pass;
    }
  return n;
}

bool ValidationReport::passed() const { return count().failed == 0; }

ValidationReport run_validation(const ValidationOptions& o) {
  if (!sim::io::program_on_path("sumo") || !sim::io::program_on_path("netconvert"))
    throw std::runtime_error("sumo and netconvert must be on PATH (Debian: apt-get install sumo)");
  const auto t0 = std::chrono::steady_clock::now();
  ValidationReport r;
  r.options = o;
  r.sumo_version = first_line(sim::io::run_program({"sumo", "--version"}).output);
  r.machine = machine_description();
  WorkDir work(o.work_dir);
  auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  const fs::path scenarios = o.validation_dir / "scenarios";
  const fs::path simple = scenarios / "simple-intersection-sumo-actuated.toml";
  const sim::Scenario simple_sc = sim::io::load_scenario_file(simple);

  if (o.timing) {
    // First, so that none of the other runs competes for the processor.
    say("timing: the 1 h simple network at medium demand, seed 42");
    TimingResult& t = r.timing;
    t.scenario =
        "validation/scenarios/simple-intersection-sumo-actuated.toml, medium demand (0.1 veh/s per approach), seed 42, "
        "3600 s";
    t.repeats = 3;
    sim::Scenario sc = at_demand(simple_sc, {"medium", 0.1});
    std::vector<double> ours, sumo_wall, sumo_loop;
    for (int i = 0; i < t.repeats; ++i) {
      const auto a = std::chrono::steady_clock::now();
      sim::RunOptions ro;
      ro.seed = 42;
      sim::Simulation s(sc, ro);
      s.run();
      ours.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
      t.sasim_vehicle_steps = s.counters().vehicle_steps;
      const fs::path dir = work.path() / ("timing-" + std::to_string(i));
      const SumoRun run = run_in_sumo(sc, distribution_export_options(42), dir);
      sumo_wall.push_back(run.wall_s);
      sumo_loop.push_back(run.sim_s);
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
    t.sasim_wall_s = median(ours);
    t.sumo_wall_s = median(sumo_wall);
    t.sumo_loop_s = median(sumo_loop);
  }

  if (o.exact) {
    const std::vector<ExactCase> cases = exact_cases(scenarios, o.reduced_exact);
    r.exact.resize(cases.size());
    std::vector<std::function<void()>> tasks;
    std::mutex m;
    std::size_t done = 0;
    for (std::size_t i = 0; i < cases.size(); ++i)
      tasks.push_back([&, i] {
        const fs::path dir = work.path() / ("exact-" + folder_name(cases[i]));
        r.exact[i] = run_exact_case(cases[i], dir, r.exact_tolerance);
        std::error_code ec;
        if (r.exact[i].passed(r.exact_tolerance)) fs::remove_all(dir, ec);
        std::lock_guard<std::mutex> lock(m);
        say("exact " + cases[i].name() + ": " + (r.exact[i].passed(r.exact_tolerance) ? "pass" : "FAIL") + " (" +
            std::to_string(++done) + "/" + std::to_string(cases.size()) + ")");
      });
    run_parallel(std::move(tasks), o.jobs);
    const std::vector<ExactCase> turning = merge_residual_cases(scenarios);
    r.merge_residual.resize(turning.size());
    tasks.clear();
    for (std::size_t i = 0; i < turning.size(); ++i)
      tasks.push_back([&, i] {
        const fs::path dir = work.path() / ("residual-" + folder_name(turning[i]));
        r.merge_residual[i] = run_exact_case(turning[i], dir, r.exact_tolerance);
        std::error_code ec;
        fs::remove_all(dir, ec);
        say("merge residual " + turning[i].name());
      });
    run_parallel(std::move(tasks), o.jobs);
  }

  if (o.distribution) {
    DistributionOptions d;
    d.scenario = simple;
    d.seeds = o.seeds;
    d.noise_sigmas = o.noise_sigmas;
    d.jobs = o.jobs;
    d.work_dir = work.path();
    d.progress = o.progress;
    r.distribution_options = d;
    r.distribution = run_distribution_check(d);
  }

  if (o.reference) {
    const std::vector<ReferenceFigures> figs = issue_reference_figures();
    const std::vector<Demand> demands = DistributionOptions{}.demands;
    r.reference.resize(figs.size());
    std::vector<std::function<void()>> tasks;
    for (std::size_t i = 0; i < figs.size(); ++i)
      tasks.push_back([&, i] {
        const sim::Scenario sc = at_demand(simple_sc, demands[i]);
        const fs::path dir = work.path() / ("reference-" + figs[i].demand);
        r.reference[i] = {figs[i], metrics_of(run_in_sumo(sc, distribution_export_options(42), dir), sc, "C")};
        std::error_code ec;
        fs::remove_all(dir, ec);
      });
    say("reference: SUMO at seed 42");
    run_parallel(std::move(tasks), o.jobs);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string report_markdown(const ValidationReport& r) {
  std::ostringstream os;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  int checks = 0, passed = 0;
  for (const ExactResult& e : r.exact) {
    ++checks;
    passed += e.passed(r.exact_tolerance);
  }
  for (const DemandResult& d : r.distribution)
    for (const MetricCheck& c : d.checks) {
      ++checks;
      passed += c.pass;
    }
  os << "# sasim against SUMO 1.15: validation report\n\n"
     << "Written by `sasim validate` on " << date << " (" << r.sumo_version << "; " << r.machine << "; "
     << fixed(r.wall_s, 0) << " s wall, " << r.options.jobs << " job" << (r.options.jobs == 1 ? "" : "s")
     << "). What is checked and why is explained in "
     << "[README.md](README.md).\n\n"
     << "**Result: " << (r.passed() ? "PASS" : "FAIL") << "**, " << passed << " of " << checks << " checks pass.\n\n";

  if (!r.exact.empty()) {
    const ExactTolerance& t = r.exact_tolerance;
    os << "## 1. Exact mode\n\n"
       << "sasim with `--rng sumo` and `MergeModel::none` against SUMO on the exported scenario, every vehicle at "
          "every step "
       << "(fcd with `--precision 6`), every signal state change (SaveTLSSwitchStates), every loop entry and exit "
       << "(instantInductionLoop, at the scenario's loops and at the automatic loops of actuated signals) and every "
          "finished "
       << "trip's depart, arrival, waiting time and fuel (tripinfo). Each case runs 900 s; demand scales the file's "
          "arrival "
       << "probabilities by 1/3, 1 and 2. Tolerances: position " << sci(t.pos_m) << " m, speed " << sci(t.speed_mps)
       << " m/s, loop crossing time " << sci(t.loop_time_s) << " s, fuel " << sci(t.fuel_rel)
       << " relative; vehicle-steps, lanes, switches, crossings and trips must all be the same. The differences left "
          "are "
          "the 6-decimal print rounding of SUMO's files (at most 5e-7).\n\n"
       << "| case | vehicle-steps sasim / SUMO | max Δpos (m) | max Δspeed (m/s) | switches sasim / SUMO | loop "
          "crossings sasim / "
          "SUMO | max Δt crossing (s) | finished trips sasim / SUMO | max fuel diff (rel.) | result |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ExactResult& e : r.exact) {
      const bool ok = e.passed(t);
      os << "| " << e.c.name() << " | ";
      if (!e.error.empty()) {
        os << "error: " << first_line(e.error) << " | | | | | | | | **fail** |\n";
        continue;
      }
      os << e.sasim_rows << " / " << e.sumo_rows << " | " << sci(e.max_pos_err_m) << " | " << sci(e.max_speed_err_mps)
         << " | " << e.sasim_switches << " / " << e.sumo_switches << " | " << e.sasim_crossings << " / "
         << e.sumo_crossings << " | " << sci(e.max_crossing_err_s) << " | " << e.sasim_trips << " / " << e.sumo_trips
         << " | " << sci(e.max_fuel_rel) << " | " << (ok ? "pass" : "**fail**: " + e.first_difference) << " |\n";
    }
    os << '\n';
  }

  if (!r.merge_residual.empty()) {
    os << "### Where exact agreement ends: turning traffic\n\n"
       << "The simple network with its turns, each flow split into one flow per route so that both sides draw routes "
          "alike, 1 h (information, not a pass criterion; see README.md §2.3). Right turns and opposing left turns "
          "share "
          "an exit lane in the same green; without internal links SUMO lets them collide and teleports the colliding "
          "vehicle to the end of its route, which sasim does not do. Up to SUMO's first collision both agree to the "
          "print "
          "rounding; from there on the lane random-number generators are consumed differently.\n\n"
       << "| case | SUMO collisions | first collision (s) | first difference (s) | first difference "
          "|\n|---|---|---|---|---|\n";
    for (const ExactResult& e : r.merge_residual) {
      os << "| " << e.c.name() << " | ";
      if (!e.error.empty()) {
        os << "error: " << first_line(e.error) << " | | | |\n";
        continue;
      }
      os << e.collisions << " | " << (e.first_collision_s < 0 ? std::string("none") : fixed(e.first_collision_s, 0))
         << " | " << (e.first_difference_s < 0 ? std::string("none") : fixed(e.first_difference_s, 0)) << " | "
         << (e.first_difference.empty() ? std::string("identical") : e.first_difference) << " |\n";
    }
    os << '\n';
  }

  if (!r.distribution.empty()) {
    const DistributionOptions& d = r.distribution_options;
    os << "## 2. Distribution check\n\n"
       << "`validation/scenarios/simple-intersection-sumo-actuated.toml` (the simple network with the paper's Table I "
          "program "
          "as a coordinated SUMO actuated signal, 90 s cycle), 1 h, "
       << d.seeds << " seeds per side (1 to " << d.seeds << "): sasim with keyed random numbers and `MergeModel::"
       << (d.merge == sim::MergeModel::none ? "none" : "zipper")
       << "`, SUMO with its own generators and its defaults (collisions "
       << "teleport the colliding vehicle). Each figure is the mean over seeds of a run's value (sd: between seeds); "
          "the "
          "difference is sasim − SUMO. p: Welch's two-sample t-test on the per-run values (reported, not a pass "
          "criterion). "
          "Green lengths and terminations are those of the E-W green (phase 0), a green lasting its maximum (48 s) "
          "being a "
          "max-out and any other a gap-out (SUMO's output does not tell gap-outs from omits). Throughput and fuel "
          "count "
          "finished trips. "
       << (d.noise_sigmas > 0 ? "With this few seeds a tolerance marked (noise) is " + fixed(d.noise_sigmas, 0) +
                                    " standard errors of the difference, where that exceeds the stated one. "
                              : std::string())
       << "The last column runs sasim with `MergeModel::" << (d.merge == sim::MergeModel::none ? "zipper" : "none")
       << "` instead (reported, not a pass criterion).\n\n";
    for (const DemandResult& dr : r.distribution) {
      os << "### " << dr.demand.name << " demand (" << fixed(dr.demand.probability_per_s, 4)
         << " veh/s per approach)\n\n"
         << "SUMO per run: " << fixed(dr.sumo_collisions_per_run, 1)
         << " collisions where merging streams meet on an exit "
         << "link, " << fixed(dr.sumo_teleports_per_run, 1) << " teleports (colliding vehicles and jams).\n\n"
         << "| figure | sasim | SUMO | difference | tolerance | Welch p | result | sasim, other merge model "
            "(difference) |\n"
         << "|---|---|---|---|---|---|---|---|\n";
      for (std::size_t i = 0; i < dr.checks.size(); ++i) {
        const MetricCheck& c = dr.checks[i];
        const int dg = value_digits(c);
        os << "| " << c.metric << " (" << c.unit << ") | " << sample_text(c.sasim, dg) << " | "
           << sample_text(c.sumo, dg) << " | " << difference_text(c) << " | " << tolerance_text(c) << " | "
           << fixed(c.p_value, 3) << " | " << (c.pass ? "pass" : "**fail**") << " | ";
        if (i < dr.other_checks.size()) {
          const MetricCheck& z = dr.other_checks[i];
          os << fixed(z.sasim.mean, dg) << " (" << difference_text(z) << (z.pass ? "" : ", outside") << ")";
        }
        os << " |\n";
      }
      os << '\n';
    }
  }

  if (!r.reference.empty()) {
    os << "## 3. The issue's SUMO figures\n\n"
       << "The issue quotes SUMO 1.15 at seed 42 (1 h, 600 m approaches, 13.89 m/s, 90 s cycle). The same figures from "
          "SUMO on this export of the sibling scenario, seed 42 (information, not a pass criterion; see README.md "
          "§3):\n\n"
       << "| demand | mean travel time issue / here (s) | mean E-W green issue / here (s) | gap-outs / max-outs issue "
          "| here |\n"
       << "|---|---|---|---|---|\n";
    for (const ReferenceRow& row : r.reference) {
      const int max_outs = static_cast<int>(std::lround(row.sumo.max_out_share * row.sumo.greens));
      os << "| " << row.issue.demand << " | " << fixed(row.issue.mean_travel_time_s, 1) << " / "
         << fixed(row.sumo.mean_travel_time_s, 1) << " ("
         << signed_fixed(100.0 * (row.sumo.mean_travel_time_s / row.issue.mean_travel_time_s - 1.0), 1) << " %) | "
         << fixed(row.issue.mean_green_s, 1) << " / " << fixed(row.sumo.mean_green_s, 1) << " | " << row.issue.gap_outs
         << " / " << row.issue.max_outs << " | " << row.sumo.greens - max_outs << " / " << max_outs << " |\n";
    }
    os << '\n';
  }

  if (r.timing.repeats > 0) {
    const TimingResult& t = r.timing;
    os << "## 4. Wall time\n\n"
       << t.scenario << ", measured in this run before the other checks (none of them running), median of " << t.repeats
       << ":\n\n"
       << "| | wall time (s) | ratio SUMO / sasim |\n|---|---|---|\n"
       << "| sasim (build and run the simulation, " << t.sasim_vehicle_steps << " vehicle-steps) | "
       << fixed(t.sasim_wall_s, 3) << " | 1 |\n"
       << "| SUMO, whole `sumo` process (loading, simulation, tripinfo and signal outputs) | "
       << fixed(t.sumo_wall_s, 3) << " | " << fixed(t.sumo_wall_s / std::max(t.sasim_wall_s, 1e-9), 1) << " |\n";
    if (t.sumo_loop_s >= 0)
      os << "| SUMO, its own simulation-loop duration (`--duration-log.statistics`) | " << fixed(t.sumo_loop_s, 3)
         << " | " << fixed(t.sumo_loop_s / std::max(t.sasim_wall_s, 1e-9), 1) << " |\n";
    os << '\n';
  }
  return os.str();
}

}  // namespace sasim::validation
