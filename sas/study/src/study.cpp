#include "study/study.h"

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <toml++/toml.h>

#include "sim/io/scenario_file.h"

namespace sasim::study {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const toml::node* n, const std::string& field, const std::string& msg) {
  sim::ScenarioIssue i;
  i.where.file = file;
  i.where.line = n ? static_cast<int>(n->source().begin.line) : 1;  // no node: the file as a whole
  i.field = field;
  i.message = msg;
  throw sim::io::ScenarioError({i});
}

std::vector<double> numbers(const std::string& file, const toml::table& t, const char* key, const std::string& path) {
  std::vector<double> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(file, n, path + "." + key, "expected an array of numbers");
  for (const toml::node& e : *a) {
    auto v = e.value<double>();
    if (!v) fail(file, &e, path + "." + key, "expected a number");
    out.push_back(*v);
  }
  return out;
}

std::vector<std::vector<double>> matrix_of(const std::string& file, const toml::node* n, const std::string& field) {
  std::vector<std::vector<double>> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(file, n, field, "expected an array of rows");
  for (const toml::node& row : *a) {
    const toml::array* r = row.as_array();
    if (!r) fail(file, &row, field, "expected a row (array of numbers)");
    std::vector<double> v;
    for (const toml::node& e : *r) {
      auto x = e.value<double>();
      if (!x) fail(file, &e, field, "expected a number");
      v.push_back(*x);
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<double>> matrix(const std::string& file, const toml::table& t, const char* key) {
  return matrix_of(file, t.get(key), std::string("paper.") + key);
}

std::vector<std::string> strings(const std::string& file, const toml::table& t, const char* key,
                                 const std::string& path) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(file, n, path + "." + key, "expected an array of strings");
  for (const toml::node& e : *a) {
    auto v = e.value<std::string>();
    if (!v) fail(file, &e, path + "." + key, "expected a string");
    out.push_back(*v);
  }
  return out;
}

AccelScenario accel_scenario(const std::string& file, const toml::node* at, const std::string& v) {
  if (v == "fixed") return AccelScenario::fixed;
  if (v == "random_known") return AccelScenario::random_known;
  if (v == "random_unknown") return AccelScenario::random_unknown;
  fail(file, at, "acceleration", "must be fixed, random_known or random_unknown; got '" + v + "'");
}

void only(const std::string& file, const toml::table& t, const std::string& path,
          std::initializer_list<const char*> known) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const char* name : known) ok = ok || k.str() == name;
    if (!ok) fail(file, &v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), "unknown field");
  }
}

double t975(std::size_t dof) {
  // Student-t 97.5 % quantiles; beyond 30 degrees of freedom the normal value is close enough.
  static const double q[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                             2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return dof <= 30 ? q[dof] : 1.96;
}

}  // namespace

MeanCi mean_ci(const std::vector<double>& xs) {
  MeanCi r;
  std::vector<double> v;
  for (double x : xs)
    if (std::isfinite(x)) v.push_back(x);
  r.n = v.size();
  if (v.empty()) {
    r.mean = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const Eigen::Map<const Eigen::ArrayXd> a(v.data(), static_cast<Eigen::Index>(v.size()));
  r.mean = a.mean();
  if (v.size() > 1) {
    const double var = (a - r.mean).square().sum() / static_cast<double>(v.size() - 1);
    r.half_width = t975(v.size() - 1) * std::sqrt(var / static_cast<double>(v.size()));
  }
  return r;
}

StudySpec load_study(const fs::path& file) {
  const std::string f = file.string();
  toml::table root;
  try {
    root = toml::parse_file(f);
  } catch (const toml::parse_error& e) {
    sim::ScenarioIssue i;
    i.where = {f, static_cast<int>(e.source().begin.line)};
    i.field = "syntax";
    i.message = std::string(e.description());
    throw sim::io::ScenarioError({i});
  }
  only(f, root, "", {"study", "grid", "accel", "prior", "sas", "paper"});
  StudySpec s;
  s.file = file;
  const toml::table* st = root["study"].as_table();
  if (!st) fail(f, nullptr, "study", "a [study] table is required");
  only(f, *st, "study", {"name", "network", "replications", "seed", "duration_s", "description", "detail_replication"});
  s.name = st->get("name") ? st->get("name")->value_or(std::string()) : file.stem().string();
  const toml::node* net = st->get("network");
  if (!net || !net->is_string()) fail(f, st, "study.network", "the network scenario file is required");
  s.network = file.parent_path() / *net->value<std::string>();
  if (!fs::exists(s.network)) fail(f, net, "study.network", "no such file: " + s.network.string());
  // Without a served signal there is nothing to advise on or predict: refuse before simulating.
  if (served_signals(sim::io::load_scenario_file(s.network)).empty())
    fail(f, net, "study.network",
         s.network.string() +
             " serves no signal. A served signal is a time_gap signal with an actuated phase whose actuators "
             "(detectors of role \"actuator\", signal = its id) have counters (role \"counter\") upstream on their "
             "approaches; "
             "`sasim import-sumo --time-gap ID` makes such a signal from a SUMO tlLogic");
  if (const toml::node* n = st->get("replications")) {
    // Only integers: toml++ would convert a float such as 1e20 with undefined behaviour.
    auto v = n->is_integer() ? n->value<std::int64_t>() : std::nullopt;
    if (!v || *v < 1 || *v > 1'000'000)
      fail(f, n, "study.replications", "expected a positive integer (at most 1000000)");
    s.replications = static_cast<std::size_t>(*v);
  }
  if (const toml::node* n = st->get("seed")) {
    // Only integers: toml++ would convert a float such as 1e20 with undefined behaviour.
    auto v = n->is_integer() ? n->value<std::int64_t>() : std::nullopt;
    if (!v || *v < 0) fail(f, n, "study.seed", "expected a non-negative integer");
    s.seed = static_cast<std::uint64_t>(*v);
  }
  if (const toml::node* n = st->get("detail_replication")) {
    auto v = n->value<std::int64_t>();
    if (!v || *v < 0 || static_cast<std::size_t>(*v) >= s.replications)
      fail(f, n, "study.detail_replication", "expected a replication index from 0 to replications - 1");
    s.detail_replication = static_cast<std::size_t>(*v);
  }
  if (const toml::node* n = st->get("duration_s")) {
    auto v = n->value<double>();
    if (!v || !(*v > 0 && *v <= sim::kMaxTime_s))
      fail(f, n, "study.duration_s", "expected a positive number of seconds, at most 1e7");
    s.duration_s = *v;
  }
  if (const toml::table* g = root["grid"].as_table()) {
    only(f, *g, "grid", {"demand_per_s", "penetration", "acceleration", "predictor"});
    s.demand_per_s = numbers(f, *g, "demand_per_s", "grid");
    for (double d : s.demand_per_s)
      if (!(d >= 0 && d <= 1))
        fail(f, g->get("demand_per_s"), "grid.demand_per_s", "probabilities per second must lie in [0, 1]");
    if (g->contains("penetration")) s.penetration = numbers(f, *g, "penetration", "grid");
    for (double p : s.penetration)
      if (!(p >= 0 && p <= 1)) fail(f, g->get("penetration"), "grid.penetration", "shares must lie in [0, 1]");
    if (const toml::node* n = g->get("acceleration")) {
      s.acceleration.clear();
      const toml::array* a = n->as_array();
      if (!a) fail(f, n, "grid.acceleration", "expected an array of names");
      for (const toml::node& e : *a) {
        const std::string v = e.value_or(std::string());
        if (v == "fixed")
          s.acceleration.push_back(AccelScenario::fixed);
        else if (v == "random_known")
          s.acceleration.push_back(AccelScenario::random_known);
        else if (v == "random_unknown")
          s.acceleration.push_back(AccelScenario::random_unknown);
        else
          fail(f, &e, "grid.acceleration", "must be fixed, random_known or random_unknown; got '" + v + "'");
      }
    }
    if (const toml::node* n = g->get("predictor")) {
      const toml::array* a = n->as_array();
      if (!a) fail(f, n, "grid.predictor", "expected an array of names");
      for (const toml::node& e : *a) {
        const std::string v = e.value_or(std::string());
        sas::PredictorChoice c;
        if (v == "A") {
          c.kind = sas::PredictorKind::algorithm_a;
        } else if (v == "Aq" || v == "Ac" || v == "Aqc") {
          // Algorithm A extended beyond the paper: q, the first-in-first-out queue model; c,
          // travel times calibrated on what the actuators measure.
          c.kind = sas::PredictorKind::algorithm_a;
          if (v.find('q') != std::string::npos) c.a_options.queue_model = predictor::QueueModel::fifo;
          if (v.find('c') != std::string::npos) c.a_options.calibrate_travel = true;
        } else if (v == "oracle") {
          c.kind = sas::PredictorKind::oracle;
        } else if (v.size() > 1 && v[0] == 'B') {
          c.kind = sas::PredictorKind::algorithm_b;
          try {
            c.eta = std::stod(v.substr(1));
          } catch (const std::exception&) {
            fail(f, &e, "grid.predictor", "Algorithm B is written B<eta>, e.g. B0.8");
          }
          if (!(c.eta >= 0 && c.eta <= 1)) fail(f, &e, "grid.predictor", "eta must lie in [0, 1]");
        } else {
          fail(f, &e, "grid.predictor", "must be A, Aq, Ac, Aqc, B<eta> or oracle; got '" + v + "'");
        }
        s.predictors.push_back(c);
        s.predictor_names.push_back(v);
      }
    }
  }
  if (s.predictors.empty()) {
    s.predictors.push_back({});
    s.predictor_names.push_back("A");
  }
  if (const toml::table* a = root["accel"].as_table()) {
    only(f, *a, "accel", {"fixed_mps2", "random_min_mps2", "random_max_mps2", "assumed_mps2"});
    s.accel.fixed_mps2 = a->get("fixed_mps2") ? a->get("fixed_mps2")->value_or(2.5) : 2.5;
    s.accel.random_min_mps2 = a->get("random_min_mps2") ? a->get("random_min_mps2")->value_or(2.0) : 2.0;
    s.accel.random_max_mps2 = a->get("random_max_mps2") ? a->get("random_max_mps2")->value_or(3.5) : 3.5;
    s.accel.assumed_mps2 = a->get("assumed_mps2") ? a->get("assumed_mps2")->value_or(2.75) : 2.75;
    const auto ok = [](double x) { return x > 0 && x <= 1000; };  // false for NaN
    if (!ok(s.accel.fixed_mps2) || !ok(s.accel.random_min_mps2) || !ok(s.accel.random_max_mps2) ||
        s.accel.random_max_mps2 < s.accel.random_min_mps2 || !ok(s.accel.assumed_mps2))
      fail(f, a, "accel", "accelerations must be positive and the range ordered");
  }
  if (const toml::table* p = root["prior"].as_table()) {
    only(f, *p, "prior", {"demand_per_s", "greens_s"});
    if (const toml::node* n = p->get("demand_per_s")) {
      s.prior_demand_per_s = n->value_or(0.1);
      if (!(s.prior_demand_per_s >= 0 && s.prior_demand_per_s <= 1))
        fail(f, n, "prior.demand_per_s", "probabilities per second must lie in [0, 1]");
    }
    s.prior_green_s = numbers(f, *p, "greens_s", "prior");
  }
  if (const toml::table* p = root["sas"].as_table()) {
    only(f, *p, "sas", {"glide_decel_mps2", "arrival_margin_s", "min_cruise_speed_mps", "shape_choice", "greens"});
    if (const toml::node* n = p->get("greens")) {
      const std::string v = n->value_or(std::string());
      if (v == "approach")
        s.advisory.approach_greens = true;
      else if (v == "actuated")
        s.advisory.approach_greens = false;
      else
        fail(f, n, "sas.greens", "must be approach or actuated");
    }
    if (const toml::node* n = p->get("shape_choice")) {
      const std::string v = n->value_or(std::string());
      if (v == "paper_order")
        s.sas.shape_choice = sas::ShapeChoice::paper_order;
      else if (v == "least_fuel")
        s.sas.shape_choice = sas::ShapeChoice::least_fuel;
      else
        fail(f, n, "sas.shape_choice", "must be paper_order or least_fuel");
    }
    if (const toml::node* n = p->get("glide_decel_mps2")) s.sas.glide_decel_mps2 = n->value_or(0.15);
    if (const toml::node* n = p->get("arrival_margin_s")) s.sas.arrival_margin_s = n->value_or(0.0);
    if (const toml::node* n = p->get("min_cruise_speed_mps")) s.sas.min_cruise_speed_mps = n->value_or(1.0);
    for (const double x : {s.sas.glide_decel_mps2, s.sas.arrival_margin_s, s.sas.min_cruise_speed_mps})
      if (!std::isfinite(x)) fail(f, p, "sas", "every number must be finite");
    const auto problems = s.sas.validate();
    if (!problems.empty()) fail(f, p, "sas", problems.front());
  }
  if (const toml::table* p = root["paper"].as_table()) {
    only(f, *p, "paper",
         {"demand_per_s", "penetration", "cars", "mismatches", "accuracy_pct", "note", "intersections", "demand_level",
          "table3_penetration", "table3_acceleration", "table3_pct"});
    s.paper.demand_per_s = numbers(f, *p, "demand_per_s", "paper");
    s.paper.penetration = numbers(f, *p, "penetration", "paper");
    s.paper.cars = matrix(f, *p, "cars");
    s.paper.mismatches = matrix(f, *p, "mismatches");
    s.paper.accuracy_pct = matrix(f, *p, "accuracy_pct");
    if (const toml::node* n = p->get("note")) s.paper.note = n->value_or(std::string());
    s.paper.intersections = strings(f, *p, "intersections", "paper");
    s.paper.demand_level = strings(f, *p, "demand_level", "paper");
    for (const std::string& d : s.paper.demand_level)
      if (d != "low" && d != "medium" && d != "high")
        fail(f, p->get("demand_level"), "paper.demand_level", "must be low, medium or high; got '" + d + "'");
    if (!s.paper.demand_level.empty() && s.paper.demand_level.size() != s.paper.intersections.size())
      fail(f, p->get("demand_level"), "paper.demand_level", "needs one level per intersection");
    s.paper.table3_penetration = numbers(f, *p, "table3_penetration", "paper");
    for (const std::string& a : strings(f, *p, "table3_acceleration", "paper"))
      s.paper.table3_acceleration.push_back(accel_scenario(f, p->get("table3_acceleration"), a));
    if (const toml::node* n = p->get("table3_pct")) {
      const toml::array* a = n->as_array();
      if (!a) fail(f, n, "paper.table3_pct", "expected one array of rows per intersection");
      for (const toml::node& m : *a) s.paper.table3_pct.push_back(matrix_of(f, &m, "paper.table3_pct"));
      if (s.paper.table3_pct.size() != s.paper.intersections.size())
        fail(f, n, "paper.table3_pct",
             "needs one block per intersection (" + std::to_string(s.paper.intersections.size()) + ")");
      for (const auto& block : s.paper.table3_pct) {
        if (block.size() != s.paper.table3_acceleration.size())
          fail(f, n, "paper.table3_pct", "needs one row per table3_acceleration");
        for (const auto& row : block)
          if (row.size() != s.paper.table3_penetration.size())
            fail(f, n, "paper.table3_pct", "needs one value per table3_penetration");
      }
    }
  }
  return s;
}

namespace {

sim::Scenario with_demand(const sim::Scenario& base, double demand) {
  sim::Scenario sc = base;
  for (sim::FlowSpec& fl : sc.flows) {
    fl.mode = sim::FlowMode::probability;
    fl.probability_per_s = demand;
  }
  return sc;
}

/// Greens of a no-SAS run at the prior's demand, per served signal: Algorithm B's starting
/// distributions. An explicit prior in the study file is used for every signal.
std::vector<std::vector<double>> prior_greens(const StudySpec& spec, const sim::Scenario& base, const RunOnce& run,
                                              std::size_t served) {
  if (!spec.prior_green_s.empty()) return std::vector<std::vector<double>>(served, spec.prior_green_s);
  const sim::Scenario sc = spec.demand_per_s.empty() ? base : with_demand(base, spec.prior_demand_per_s);
  TwinConfig cfg;
  cfg.seed = spec.seed ^ 0x9e3779b97f4a7c15ULL;  // a stream of its own, not one of the replications
  cfg.duration_s = spec.duration_s;
  const RunRecord r = run(sc, cfg, false, {});
  std::vector<std::vector<double>> g(served);
  for (std::size_t k = 0; k < r.greens.size(); ++k)
    if (r.greens_signal[k] < served) g[r.greens_signal[k]].push_back(r.greens[k].end_s - r.greens[k].start_s);
  return g;
}

}  // namespace

std::vector<Cell> grid_cells(const StudySpec& spec) {
  std::vector<Cell> cells;
  const std::size_t demands = std::max<std::size_t>(1, spec.demand_per_s.size());
  for (std::size_t d = 0; d < demands; ++d)
    for (std::size_t p = 0; p < spec.penetration.size(); ++p)
      for (std::size_t a = 0; a < spec.acceleration.size(); ++a)
        for (std::size_t k = 0; k < spec.predictors.size(); ++k) cells.push_back({d, p, a, k});
  return cells;
}

std::vector<WorkItem> work_items(const StudySpec& spec) {
  std::vector<WorkItem> items;
  const std::size_t demands = std::max<std::size_t>(1, spec.demand_per_s.size());
  for (std::size_t d = 0; d < demands; ++d)
    for (std::size_t a = 0; a < spec.acceleration.size(); ++a)
      for (std::size_t r = 0; r < spec.replications; ++r) items.push_back({d, a, r});
  return items;
}

StudyResult run_study(const StudySpec& spec, unsigned jobs, const Progress& progress, const ShardSlice& shard) {
  return run_study(spec, jobs, progress, run_once, shard);
}

StudyResult run_study(const StudySpec& spec, unsigned jobs, const Progress& progress, const RunOnce& run,
                      const ShardSlice& shard) {
  const auto t0 = std::chrono::steady_clock::now();
  StudyResult res;
  res.spec = spec;
  res.network = sim::io::load_scenario_file(spec.network);
  res.signals = served_signals(res.network);
  res.jobs = std::max(1u, jobs);
  res.shard = shard;
  const std::vector<double> demands = spec.demand_per_s.empty() ? std::vector<double>{-1.0} : spec.demand_per_s;
  res.cells = grid_cells(spec);
  res.measures.assign(res.cells.size(), std::vector<TwinMeasures>(spec.replications));
  res.crossing_fuel_g.assign(res.cells.size(), std::vector<std::vector<std::array<double, 2>>>(spec.replications));
  res.detail_spat.assign(res.cells.size(), {});
  res.detail_events.assign(res.cells.size(), {});
  // Served-signal index of each scenario signal (-1: not served), for the crossing records.
  std::vector<int> served_of(res.network.signals.size(), -1);
  for (std::size_t i = 0; i < res.network.signals.size(); ++i)
    for (std::size_t k = 0; k < res.signals.size(); ++k)
      if (res.network.signals[i].id == res.signals[k]) served_of[i] = static_cast<int>(k);
  auto crossing_fuel = [&](const RunRecord& on, const RunRecord& off) {
    std::vector<std::array<double, 2>> out(res.signals.size(), {0.0, 0.0});
    std::unordered_map<std::uint64_t, const sim::TripRecord*> off_trip;
    for (const sim::TripRecord& t : off.trips) off_trip[t.key] = &t;
    for (const sim::TripRecord& t : on.trips) {
      if (!t.equipped || t.arrival_s < 0) continue;
      auto it = off_trip.find(t.key);
      if (it == off_trip.end() || it->second->arrival_s < 0) continue;
      std::vector<bool> seen(res.signals.size(), false);
      for (const sim::SignalCrossing& x : t.crossings) {
        const int k = x.signal >= 0 && static_cast<std::size_t>(x.signal) < served_of.size()
                          ? served_of[static_cast<std::size_t>(x.signal)]
                          : -1;
        if (k < 0 || seen[static_cast<std::size_t>(k)]) continue;
        seen[static_cast<std::size_t>(k)] = true;
        out[static_cast<std::size_t>(k)][0] += t.fuel_mg / 1000.0;
        out[static_cast<std::size_t>(k)][1] += it->second->fuel_mg / 1000.0;
      }
    }
    return out;
  };
  const std::vector<std::vector<double>> prior = prior_greens(spec, res.network, run, res.signals.size());

  // A work item's no-SAS twin is shared by every penetration and predictor, since without advice
  // the equipped flag changes nothing. Items start largest first (runs times demand, the
  // vehicle-steps they will take) so that no thread starts a long item when the others are done.
  const std::vector<WorkItem> items = work_items(spec);
  for (std::size_t i = 0; i < items.size(); ++i)
    if (shard.holds(i)) res.items.push_back(i);
  std::vector<double> cost(items.size(), 0.0);
  for (std::size_t i : res.items) {
    double runs = 1.0;
    for (const Cell& cell : res.cells)
      if (cell.demand == items[i].demand && cell.accel == items[i].accel && spec.penetration[cell.penetration] > 0)
        runs += 1.0;
    cost[i] = runs * (demands[items[i].demand] < 0 ? 1.0 : demands[items[i].demand]);
  }
  std::vector<std::size_t> order = res.items;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<sim::Scenario> scenarios;
  for (double d : demands) scenarios.push_back(d < 0 ? res.network : with_demand(res.network, d));

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<std::int64_t> steps{0};
  std::mutex report_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    while (true) {
      const std::size_t i = next++;
      if (i >= order.size()) return;
      try {
        const WorkItem& it = items[order[i]];
        TwinConfig cfg;
        cfg.seed = spec.seed;
        cfg.replication = it.rep;
        cfg.accel = spec.acceleration[it.accel];
        cfg.accel_settings = spec.accel;
        cfg.sas = spec.sas;
        cfg.advisory = spec.advisory;
        cfg.prior_green_by_signal_s = prior;
        cfg.duration_s = spec.duration_s;
        const bool detail = it.rep == spec.detail_replication;
        cfg.record_spat = detail;
        cfg.record_events = detail;
        const sim::Scenario& sc = scenarios[it.demand];
        const RunRecord off = run(sc, cfg, false, {});
        steps += off.vehicle_steps;
        // The oracle reads the true greens of the no-SAS twin, one series per served signal.
        const std::vector<double> oracle = pack_greens(off, res.signals.size());
        for (std::size_t c = 0; c < res.cells.size(); ++c) {
          const Cell& cell = res.cells[c];
          if (cell.demand != it.demand || cell.accel != it.accel) continue;
          TwinConfig on_cfg = cfg;
          on_cfg.penetration = spec.penetration[cell.penetration];
          on_cfg.predictor = spec.predictors[cell.predictor];
          // Without equipped vehicles the advised twin is the no-SAS twin itself.
          auto keep = [&](const RunRecord& on) {
            res.measures[c][it.rep] = compare(sc, on, off, res.signals, detail);
            res.crossing_fuel_g[c][it.rep] = crossing_fuel(on, off);
            if (!detail) return;
            res.detail_spat[c] = on.spat;
            res.detail_events[c] = {on.events, off.events};
          };
          if (on_cfg.penetration == 0) {
            keep(off);
          } else {
            const RunRecord on = run(sc, on_cfg, true, oracle);
            steps += on.vehicle_steps;
            keep(on);
          }
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(report_mutex);
        if (!error) error = std::current_exception();
        next = order.size();
      }
      const std::size_t n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(report_mutex);
        progress(n, order.size());
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < res.jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  res.vehicle_steps = steps;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace sasim::study
