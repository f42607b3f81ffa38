#pragma once
// Bit-exact mode check: a scenario run by SUMO 1.15 (exported) and by sasim in --rng sumo mode
// with MergeModel::none must agree on every vehicle's position and speed at every step, every
// signal switch, every loop crossing and every vehicle's fuel.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace sasim::validation {

struct ExactCase {
  std::string scenario_label;      ///< e.g. "corridor-3-actuated"
  std::filesystem::path scenario;  ///< the TOML file
  std::string demand = "medium";   ///< label of `demand_scale`
  double demand_scale = 1.0;       ///< multiplies the rate of every probability flow
  std::uint64_t seed = 42;
  double duration_s = 900.0;
  bool straight_only = false;  ///< turning fractions replaced by the largest one at 1
  /// Each flow with turning fractions split into one flow per route (rate times share), so that
  /// both sides draw routes alike and only the merges can tell them apart.
  bool flow_per_route = false;
  /// "<label> <demand> seed <seed>".
  std::string name() const;
};

struct ExactTolerance {
  double pos_m = 1e-6;
  double speed_mps = 1e-6;
  double fuel_rel = 1e-6;
  double loop_time_s = 1e-6;
};

struct ExactResult {
  ExactCase c;
  std::string error;  ///< a tool failed; the case did not run
  long sumo_rows = 0, sasim_rows = 0, compared_rows = 0;
  long missing_rows = 0;  ///< in SUMO's fcd but not in sasim's
  double max_pos_err_m = 0.0, max_speed_err_mps = 0.0;
  long lane_mismatches = 0;
  int sumo_trips = 0, sasim_trips = 0;  ///< finished trips
  int trip_mismatches = 0;              ///< finished in one only, or depart/arrival/waiting differ
  double max_fuel_rel = 0.0;
  int sumo_switches = 0, sasim_switches = 0, switch_mismatches = 0;
  int sumo_crossings = 0, sasim_crossings = 0, crossing_mismatches = 0;
  double max_crossing_err_s = 0.0;
  int collisions = 0;                ///< SUMO collision warnings (none expected on corridors)
  std::string first_difference;      ///< the earliest disagreement found, for the report
  double first_difference_s = -1.0;  ///< its time; < 0: none
  double first_collision_s = -1.0;   ///< SUMO's first collision; < 0: none
  double sumo_wall_s = 0.0, sasim_wall_s = 0.0;
  bool passed(const ExactTolerance& tol) const;
};

/// The cases: corridors with one and three signals (fixed-time and SUMO-actuated) and the
/// simple intersection without turns, each at a third of, at and at twice the file's arrival
/// rates; `reduced` uses two seeds instead of three.
std::vector<ExactCase> exact_cases(const std::filesystem::path& scenario_dir, bool reduced);

/// Turning traffic on the simple network (flows split per route), where SUMO's merging streams
/// collide: exact until the first collision, compared to measure where agreement ends.
std::vector<ExactCase> merge_residual_cases(const std::filesystem::path& scenario_dir);

/// Loads and adjusts the case's scenario (rates, straight-on fractions, flows per route).
sim::Scenario exact_scenario(const ExactCase& c);

/// Runs `sc` in SUMO (exported into `work_dir`, where the files stay) and in sasim with
/// --rng sumo and MergeModel::none, both at `seed`, and compares them.
ExactResult compare_exact(const sim::Scenario& sc, std::uint64_t seed, const std::filesystem::path& work_dir,
                          const ExactTolerance& tol = {});

/// Runs one case in `work_dir` (SUMO's files stay there) and compares.
ExactResult run_exact_case(const ExactCase& c, const std::filesystem::path& work_dir, const ExactTolerance& tol = {});

}  // namespace sasim::validation
