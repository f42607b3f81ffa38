#include "validation/exact.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "sim/io/scenario_file.h"
#include "sim/io/sumo_export.h"
#include "validation/runs.h"

namespace sasim::validation {
namespace {

namespace fs = std::filesystem;

std::string short_num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string at_step(long step, const std::string& what) { return "t=" + std::to_string(step) + " " + what; }

/// Keeps the earliest difference (by time) for the report.
struct FirstDifference {
  double time_s = std::numeric_limits<double>::infinity();
  std::string text;
  void note(double t, std::string s) {
    if (t < time_s) {
      time_s = t;
      text = std::move(s);
    }
  }
};

void compare_fcd(const SumoRun& sumo, const NativeRun& ours, const ExactTolerance& tol, ExactResult& r,
                 FirstDifference& first) {
  std::map<std::pair<long, std::string>, const FcdRow*> mine;
  for (const FcdRow& row : ours.fcd) mine[{row.step, row.vehicle}] = &row;
  r.sumo_rows = static_cast<long>(sumo.fcd.size());
  r.sasim_rows = static_cast<long>(ours.fcd.size());
  for (const FcdRow& s : sumo.fcd) {
    auto it = mine.find({s.step, s.vehicle});
    if (it == mine.end()) {
      ++r.missing_rows;
      first.note(static_cast<double>(s.step), at_step(s.step, s.vehicle + " is in SUMO's fcd but not in sasim's"));
      continue;
    }
    ++r.compared_rows;
    const FcdRow& o = *it->second;
    const double dp = std::abs(o.pos_m - s.pos_m), dv = std::abs(o.speed_mps - s.speed_mps);
    r.max_pos_err_m = std::max(r.max_pos_err_m, dp);
    r.max_speed_err_mps = std::max(r.max_speed_err_mps, dv);
    if (o.lane != s.lane) ++r.lane_mismatches;
    if (dp > tol.pos_m || dv > tol.speed_mps || o.lane != s.lane)
      first.note(static_cast<double>(s.step),
                 at_step(s.step, s.vehicle + ": SUMO " + s.lane + " pos " + short_num(s.pos_m) + " speed " +
                                     short_num(s.speed_mps) + ", sasim " + o.lane + " pos " + short_num(o.pos_m) +
                                     " speed " + short_num(o.speed_mps)));
  }
  if (r.sasim_rows > r.compared_rows) {
    std::set<std::pair<long, std::string>> theirs;
    for (const FcdRow& s : sumo.fcd) theirs.insert({s.step, s.vehicle});
    for (const FcdRow& o : ours.fcd)
      if (!theirs.count({o.step, o.vehicle}))
        first.note(static_cast<double>(o.step), at_step(o.step, o.vehicle + " is in sasim's fcd (" + o.lane + " pos " +
                                                                    short_num(o.pos_m) + ") but not in SUMO's"));
  }
}

void compare_trips(const SumoRun& sumo, const NativeRun& ours, const ExactTolerance& tol, ExactResult& r,
                   FirstDifference& first) {
  std::map<std::string, const sim::TripRecord*> mine;
  for (const sim::TripRecord& t : ours.trips) mine[t.id] = &t;
  r.sasim_trips = static_cast<int>(ours.trips.size());
  int matched = 0;
  for (const SumoTrip& s : sumo.trips) {
    if (s.arrival_s < 0) continue;
    ++r.sumo_trips;
    auto it = mine.find(s.id);
    if (it == mine.end()) {
      ++r.trip_mismatches;
      first.note(s.arrival_s, "t=" + short_num(s.arrival_s) + " " + s.id + " arrives in SUMO but not in sasim");
      continue;
    }
    ++matched;
    const sim::TripRecord& t = *it->second;
    const double rel = std::abs(t.fuel_mg - s.fuel_mg) / std::max(std::abs(s.fuel_mg), 1e-9);
    // fuel_abs is printed with 6 decimals: below that the difference is print rounding.
    const double fuel_rel = std::abs(t.fuel_mg - s.fuel_mg) <= 6e-7 ? 0.0 : rel;
    r.max_fuel_rel = std::max(r.max_fuel_rel, fuel_rel);
    const bool same = t.depart_s == s.depart_s && t.arrival_s == s.arrival_s &&
                      std::abs(t.waiting_time_s - s.waiting_time_s) < 1e-6 && t.waiting_count == s.waiting_count;
    if (!same || fuel_rel > tol.fuel_rel) {
      ++r.trip_mismatches;
      first.note(s.arrival_s, s.id + ": SUMO depart " + short_num(s.depart_s) + " arrival " + short_num(s.arrival_s) +
                                  " fuel " + short_num(s.fuel_mg) + " mg, sasim depart " + short_num(t.depart_s) +
                                  " arrival " + short_num(t.arrival_s) + " fuel " + short_num(t.fuel_mg) + " mg");
    }
  }
  r.trip_mismatches += r.sasim_trips - matched;
}

void compare_switches(const SumoRun& sumo, const NativeRun& ours, ExactResult& r, FirstDifference& first) {
  std::map<std::string, std::vector<const TlsStateChange*>> a, b;
  for (const TlsStateChange& c : sumo.tls_states) a[c.signal].push_back(&c);
  for (const TlsStateChange& c : ours.tls_states) b[c.signal].push_back(&c);
  r.sumo_switches = static_cast<int>(sumo.tls_states.size());
  r.sasim_switches = static_cast<int>(ours.tls_states.size());
  std::set<std::string> ids;
  for (const auto& [id, v] : a) ids.insert(id);
  for (const auto& [id, v] : b) ids.insert(id);
  for (const std::string& id : ids) {
    const auto& x = a[id];
    const auto& y = b[id];
    const std::size_t n = std::max(x.size(), y.size());
    for (std::size_t i = 0; i < n; ++i) {
      const TlsStateChange* s = i < x.size() ? x[i] : nullptr;
      const TlsStateChange* o = i < y.size() ? y[i] : nullptr;
      if (s && o && std::abs(s->time_s - o->time_s) < 1e-9 && s->state == o->state && s->phase == o->phase) continue;
      ++r.switch_mismatches;
      const double t = s ? s->time_s : o->time_s;
      first.note(t, "signal " + id + " switch " + std::to_string(i) + ": SUMO " +
                        (s ? "t=" + short_num(s->time_s) + " phase " + std::to_string(s->phase) + " " + s->state
                           : std::string("none")) +
                        ", sasim " +
                        (o ? "t=" + short_num(o->time_s) + " phase " + std::to_string(o->phase) + " " + o->state
                           : std::string("none")));
    }
  }
}

void compare_crossings(const SumoRun& sumo, const NativeRun& ours, const ExactTolerance& tol, ExactResult& r,
                       FirstDifference& first) {
  using Key = std::tuple<std::string, std::string, bool>;
  std::map<Key, std::vector<double>> a, b;
  for (const LoopCrossing& c : sumo.loop_crossings)
    a[{c.detector, c.vehicle, c.entered}].push_back(c.time_s + kInstantLoopOffset_s);
  for (const LoopCrossing& c : ours.loop_crossings) b[{c.detector, c.vehicle, c.entered}].push_back(c.time_s);
  r.sumo_crossings = static_cast<int>(sumo.loop_crossings.size());
  r.sasim_crossings = static_cast<int>(ours.loop_crossings.size());
  std::set<Key> keys;
  for (const auto& [k, v] : a) keys.insert(k);
  for (const auto& [k, v] : b) keys.insert(k);
  for (const Key& k : keys) {
    auto& x = a[k];
    auto& y = b[k];
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    const std::size_t n = std::max(x.size(), y.size());
    for (std::size_t i = 0; i < n; ++i) {
      const std::string what = std::get<1>(k) + (std::get<2>(k) ? " enters " : " leaves ") + std::get<0>(k);
      if (i >= x.size() || i >= y.size()) {
        ++r.crossing_mismatches;
        first.note(i < x.size() ? x[i] : y[i], what + (i < x.size() ? " in SUMO only" : " in sasim only"));
        continue;
      }
      const double e = std::abs(x[i] - y[i]);
      r.max_crossing_err_s = std::max(r.max_crossing_err_s, e);
      if (e > tol.loop_time_s) {
        ++r.crossing_mismatches;
        first.note(x[i], what + ": SUMO t=" + short_num(x[i]) + ", sasim t=" + short_num(y[i]));
      }
    }
  }
}

}  // namespace

std::string ExactCase::name() const { return scenario_label + " " + demand + " seed " + std::to_string(seed); }

bool ExactResult::passed(const ExactTolerance& tol) const {
  return error.empty() && compared_rows > 0 && missing_rows == 0 && sasim_rows == compared_rows &&
         lane_mismatches == 0 && max_pos_err_m <= tol.pos_m && max_speed_err_mps <= tol.speed_mps &&
         trip_mismatches == 0 && max_fuel_rel <= tol.fuel_rel && switch_mismatches == 0 && crossing_mismatches == 0 &&
         max_crossing_err_s <= tol.loop_time_s;
}

std::vector<ExactCase> exact_cases(const fs::path& dir, bool reduced) {
  struct File {
    const char* label;
    const char* file;
    bool straight;
  };
  const File files[] = {
      {"corridor-1-fixed", "corridor-1-fixed.toml", false},
      {"corridor-1-actuated", "corridor-1-actuated.toml", false},
      {"corridor-3-fixed", "corridor-3-fixed.toml", false},
      {"corridor-3-actuated", "corridor-3-actuated.toml", false},
      {"intersection-straight", "simple-intersection-sumo-actuated.toml", true},
  };
  const std::vector<std::uint64_t> seeds =
      reduced ? std::vector<std::uint64_t>{42, 7} : std::vector<std::uint64_t>{42, 7, 2024};
  std::vector<ExactCase> out;
  for (const File& f : files)
    for (const auto& [demand, scale] : {std::pair{"low", 1.0 / 3.0}, std::pair{"medium", 1.0}, std::pair{"high", 2.0}})
      for (std::uint64_t seed : seeds) {
        ExactCase c;
        c.scenario_label = f.label;
        c.scenario = dir / f.file;
        c.demand = demand;
        c.demand_scale = scale;
        c.seed = seed;
        c.straight_only = f.straight;
        out.push_back(c);
      }
  return out;
}

std::vector<ExactCase> merge_residual_cases(const fs::path& dir) {
  std::vector<ExactCase> out;
  for (const auto& [demand, scale] : {std::pair{"low", 0.25}, std::pair{"medium", 1.0}, std::pair{"high", 10.0 / 3.0}})
    for (std::uint64_t seed : {42, 7}) {
      ExactCase c;
      c.scenario_label = "intersection-turning";
      c.scenario = dir / "simple-intersection-sumo-actuated.toml";
      c.demand = demand;
      c.demand_scale = scale;
      c.seed = seed;
      c.duration_s = 3600.0;
      c.flow_per_route = true;
      out.push_back(c);
    }
  return out;
}

sim::Scenario exact_scenario(const ExactCase& c) {
  sim::Scenario sc = sim::io::load_scenario_file(c.scenario);
  sc.run.seed = c.seed;
  sc.run.duration_s = c.duration_s;
  for (sim::FlowSpec& f : sc.flows)
    if (f.mode == sim::FlowMode::probability) f.probability_per_s *= c.demand_scale;
  if (c.flow_per_route) {
    std::vector<sim::FlowSpec> flows;
    for (const sim::FlowSpec& f : sc.flows) {
      const auto t = std::find_if(sc.turns.begin(), sc.turns.end(),
                                  [&](const sim::TurnSpec& x) { return x.at_link == f.from_link; });
      if (!f.routes.empty() || t == sc.turns.end()) {
        flows.push_back(f);
        continue;
      }
      for (const auto& [to, fraction] : t->to) {
        sim::RouteSpec r;
        r.id = f.id + "_" + to;
        r.links = {f.from_link, to};
        sc.routes.push_back(r);
        sim::FlowSpec g = f;
        g.id = r.id;
        g.probability_per_s = f.probability_per_s * fraction;
        g.routes = {{r.id, 1.0}};
        flows.push_back(g);
      }
    }
    sc.flows = flows;
  }
  if (c.straight_only) {
    for (sim::TurnSpec& t : sc.turns) {
      auto best =
          std::max_element(t.to.begin(), t.to.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      for (auto& [link, fraction] : t.to) fraction = &link == &best->first ? 1.0 : 0.0;
    }
  }
  return sc;
}

ExactResult compare_exact(const sim::Scenario& sc, std::uint64_t seed, const fs::path& work_dir,
                          const ExactTolerance& tol) {
  ExactResult r;
  try {
    sim::io::SumoExportOptions eo;
    eo.base = "case";
    eo.seed = seed;
    eo.loops = sim::io::SumoLoopKind::instant;
    eo.mirror_actuated_loops = true;
    eo.fcd = true;
    const SumoRun sumo = run_in_sumo(sc, eo, work_dir);
    sim::RunOptions ro;
    ro.seed = seed;
    ro.rng = sim::RngMode::sumo;
    ro.merge = sim::MergeModel::none;
    ro.record_trajectories = true;
    const NativeRun ours = run_in_sasim(sc, ro);
    r.sumo_wall_s = sumo.wall_s;
    r.sasim_wall_s = ours.wall_s;
    r.collisions = sumo.collisions;
    r.first_collision_s = sumo.first_collision_s;
    FirstDifference first;
    compare_fcd(sumo, ours, tol, r, first);
    compare_trips(sumo, ours, tol, r, first);
    compare_switches(sumo, ours, r, first);
    compare_crossings(sumo, ours, tol, r, first);
    r.first_difference = first.text;
    if (!first.text.empty()) r.first_difference_s = first.time_s;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

ExactResult run_exact_case(const ExactCase& c, const fs::path& work_dir, const ExactTolerance& tol) {
  ExactResult r;
  try {
    r = compare_exact(exact_scenario(c), c.seed, work_dir, tol);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.c = c;
  return r;
}

}  // namespace sasim::validation
