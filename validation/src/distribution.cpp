#include "validation/distribution.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "sim/io/scenario_file.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

/// Continued fraction of the incomplete beta function (modified Lentz), for x < (a+1)/(a+b+2).
double beta_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, eps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 10000; ++m) {
    // even term d_{2m}, then odd term d_{2m+1}
    for (int odd = 0; odd < 2; ++odd) {
      const double num = odd == 0 ? m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m))
                                  : -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
      d = 1.0 + num * d;
      if (std::abs(d) < tiny) d = tiny;
      c = 1.0 + num / c;
      if (std::abs(c) < tiny) c = tiny;
      d = 1.0 / d;
      const double delta = c * d;
      f *= delta;
      if (odd == 1 && std::abs(delta - 1.0) < eps) return f;
    }
  }
  return f;
}

}  // namespace

Sample sample_of(const std::vector<double>& x) {
  Sample s;
  s.n = x.size();
  if (x.empty()) return s;
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  return s;
}

double incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;
}

double welch_p_value(const std::vector<double>& a, const std::vector<double>& b) {
  const Sample sa = sample_of(a), sb = sample_of(b);
  if (sa.n < 2 || sb.n < 2) return 1.0;
  const double va = sa.sd * sa.sd / static_cast<double>(sa.n), vb = sb.sd * sb.sd / static_cast<double>(sb.n);
  if (va + vb == 0.0) return sa.mean == sb.mean ? 1.0 : 0.0;
  const double t = (sa.mean - sb.mean) / std::sqrt(va + vb);
  const double df =
      (va + vb) * (va + vb) / (va * va / static_cast<double>(sa.n - 1) + vb * vb / static_cast<double>(sb.n - 1));
  return incomplete_beta(df / (df + t * t), 0.5 * df, 0.5);
}

std::vector<MetricSpec> default_metrics() {
  return {
      {"mean travel time", "s", ToleranceKind::relative, 0.03,
       [](const RunMetrics& m) { return m.mean_travel_time_s; }},
      {"mean waiting time", "s", ToleranceKind::relative, 0.03,
       [](const RunMetrics& m) { return m.mean_waiting_time_s; }},
      {"mean E-W green", "s", ToleranceKind::absolute, 0.5, [](const RunMetrics& m) { return m.mean_green_s; }},
      {"gap-out share", "%", ToleranceKind::points, 3.0, [](const RunMetrics& m) { return 100.0 * m.gap_out_share; }},
      {"max-out share", "%", ToleranceKind::points, 3.0, [](const RunMetrics& m) { return 100.0 * m.max_out_share; }},
      {"throughput", "veh", ToleranceKind::relative, 0.03, [](const RunMetrics& m) { return m.throughput; }},
      {"total fuel", "kg", ToleranceKind::relative, 0.03, [](const RunMetrics& m) { return m.total_fuel_kg; }},
  };
}

std::vector<MetricCheck> compare_runs(const std::vector<RunMetrics>& sasim, const std::vector<RunMetrics>& sumo,
                                      const std::vector<MetricSpec>& metrics, double noise_sigmas) {
  std::vector<MetricCheck> out;
  for (const MetricSpec& m : metrics) {
    std::vector<double> a, b;
    for (const RunMetrics& r : sasim) a.push_back(m.value(r));
    for (const RunMetrics& r : sumo) b.push_back(m.value(r));
    MetricCheck c;
    c.metric = m.name;
    c.unit = m.unit;
    c.kind = m.kind;
    c.sasim = sample_of(a);
    c.sumo = sample_of(b);
    c.tolerance = m.tolerance;
    const double diff = c.sasim.mean - c.sumo.mean;
    c.difference = m.kind == ToleranceKind::relative
                       ? (c.sumo.mean != 0.0 ? diff / c.sumo.mean : (diff == 0.0 ? 0.0 : INFINITY))
                       : diff;
    c.p_value = welch_p_value(a, b);
    if (noise_sigmas > 0 && c.sasim.n > 1 && c.sumo.n > 1) {
      double se = std::sqrt(c.sasim.sd * c.sasim.sd / static_cast<double>(c.sasim.n) +
                            c.sumo.sd * c.sumo.sd / static_cast<double>(c.sumo.n));
      if (m.kind == ToleranceKind::relative) se = c.sumo.mean != 0.0 ? se / std::abs(c.sumo.mean) : 0.0;
      if (noise_sigmas * se > c.tolerance) {
        c.tolerance = noise_sigmas * se;
        c.noise_limited = true;
      }
    }
    c.pass = std::abs(c.difference) <= c.tolerance + 1e-12;
    out.push_back(c);
  }
  return out;
}

sim::Scenario at_demand(const sim::Scenario& sc, const Demand& d) {
  sim::Scenario out = sc;
  for (sim::FlowSpec& f : out.flows) {
    f.mode = sim::FlowMode::probability;
    f.probability_per_s = d.probability_per_s;
  }
  return out;
}

sim::io::SumoExportOptions distribution_export_options(std::uint64_t seed) {
  sim::io::SumoExportOptions eo;
  eo.base = "run";
  eo.seed = seed;
  eo.tripinfo = true;
  eo.tls_outputs = true;
  eo.loop_period_s = 3600.0;
  return eo;
}

void run_parallel(std::vector<std::function<void()>> tasks, unsigned jobs) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex m;
  auto worker = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size()) return;
      try {
        tasks[i]();
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 1; j < std::max(1u, jobs); ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<DemandResult> run_distribution_check(const DistributionOptions& o) {
  const sim::Scenario base = sim::io::load_scenario_file(o.scenario);
  const sim::MergeModel other = o.merge == sim::MergeModel::none ? sim::MergeModel::zipper : sim::MergeModel::none;
  std::vector<DemandResult> out(o.demands.size());
  std::vector<sim::Scenario> scenarios;
  for (const Demand& d : o.demands) {
    scenarios.push_back(at_demand(base, d));
    scenarios.back().run.duration_s = o.duration_s;
  }
  std::vector<std::vector<int>> collisions(o.demands.size()), teleports(o.demands.size());
  std::mutex progress_mutex;
  std::size_t done = 0, total = 0;
  std::vector<std::function<void()>> tasks;
  for (std::size_t di = 0; di < o.demands.size(); ++di) {
    DemandResult& r = out[di];
    r.demand = o.demands[di];
    r.sumo.resize(static_cast<std::size_t>(o.seeds));
    r.sasim.resize(static_cast<std::size_t>(o.seeds));
    if (o.compare_other_merge) r.sasim_other.resize(static_cast<std::size_t>(o.seeds));
    collisions[di].assign(static_cast<std::size_t>(o.seeds), 0);
    teleports[di].assign(static_cast<std::size_t>(o.seeds), 0);
    for (int k = 0; k < o.seeds; ++k) {
      const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(k);
      const std::size_t ki = static_cast<std::size_t>(k);
      auto note = [&, di, seed](const char* side) {
        if (!o.progress) return;
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++done;
        o.progress("distribution " + o.demands[di].name + " seed " + std::to_string(seed) + " " + side + " (" +
                   std::to_string(done) + "/" + std::to_string(total) + ")");
      };
      tasks.push_back([&, di, ki, seed, note] {
        const fs::path dir = o.work_dir / (o.demands[di].name + "-sumo-" + std::to_string(seed));
        const SumoRun s = run_in_sumo(scenarios[di], distribution_export_options(seed), dir);
        out[di].sumo[ki] = metrics_of(s, scenarios[di], o.signal);
        collisions[di][ki] = s.collisions;
        teleports[di][ki] = s.teleports;
        std::error_code ec;
        fs::remove_all(dir, ec);
        note("SUMO");
      });
      auto sasim_task = [&, di, ki, seed, note](sim::MergeModel merge, std::vector<RunMetrics>* into) {
        sim::RunOptions ro;
        ro.seed = seed;
        ro.rng = sim::RngMode::keyed;
        ro.merge = merge;
        const NativeRun n = run_in_sasim(scenarios[di], ro);
        (*into)[ki] = metrics_of(n, scenarios[di], o.signal);
        note("sasim");
      };
      tasks.push_back([sasim_task, &r, merge = o.merge] { sasim_task(merge, &r.sasim); });
      if (o.compare_other_merge) tasks.push_back([sasim_task, &r, other] { sasim_task(other, &r.sasim_other); });
    }
  }
  total = tasks.size();
  run_parallel(std::move(tasks), o.jobs);
  const std::vector<MetricSpec> metrics = default_metrics();
  for (std::size_t di = 0; di < out.size(); ++di) {
    DemandResult& r = out[di];
    r.checks = compare_runs(r.sasim, r.sumo, metrics, o.noise_sigmas);
    if (o.compare_other_merge) r.other_checks = compare_runs(r.sasim_other, r.sumo, metrics, o.noise_sigmas);
    double c = 0.0, t = 0.0;
    for (int v : collisions[di]) c += v;
    for (int v : teleports[di]) t += v;
    r.sumo_collisions_per_run = o.seeds > 0 ? c / o.seeds : 0.0;
    r.sumo_teleports_per_run = o.seeds > 0 ? t / o.seeds : 0.0;
  }
  return out;
}

}  // namespace sasim::validation
