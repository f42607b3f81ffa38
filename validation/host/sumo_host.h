#pragma once
// The SUMO host: sasim's signal controllers, predictors and speed advisory driving SUMO 1.15
// step by step through libsumo. Everything algorithmic is the code the native host runs
// (sim::make_controller, sas::CorridorAdvisory, study::compare); this host only translates
// SUMO's detector data, vehicles and trips into sasim's records and sasim's decisions into
// SUMO commands. libsumo holds one simulation per process, so runs are sequential within it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "study/twin.h"

namespace sasim::validation {

/// How the SUMO host runs SUMO.
struct SumoHostOptions {
  /// Folder for the generated inputs and SUMO's tripinfo; empty: a fresh temporary folder,
  /// removed after the run.
  std::filesystem::path work_dir;
  /// What SUMO does when two vehicles overlap. Without internal links SUMO does not make
  /// streams that merge on green yield to each other (sasim's zipper rule does), and its
  /// default, teleporting the collider to its destination, would end such trips early.
  std::string collision_action = "warn";
  /// SUMO's own inputs as published, run instead of sasim's export of the scenario: the network
  /// with its internal lanes and SUMO's lane changing. The scenario must be the import of
  /// `net_file` (its lane ids and signal link indices SUMO's), and the routes' vehicle ids
  /// "<flow id>.<index>" of the scenario's flows; the scenario's detectors become induction loops
  /// at the same places. Empty `net_file`: the export.
  struct Published {
    std::filesystem::path net_file;
    std::vector<std::filesystem::path> route_files;
    double time_to_teleport_s = 300.0;  ///< as the published configuration
    std::vector<std::string>
        extra_args;  ///< further SUMO options of a variant, e.g. {"--ignore-junction-blocker", "10"}
  };
  Published published;
};

/// What one SUMO run did, beyond the record the measures use.
struct SumoRunStats {
  std::int64_t steps = 0;
  std::int64_t inserted = 0;
  std::int64_t arrived = 0;
  std::int64_t state_mismatches = 0;  ///< steps where SUMO showed another state than the controller set
  std::int64_t crossings = 0;         ///< signalised stop-line crossings
  std::int64_t red_crossings = 0;     ///< of them on red
  std::int64_t counter_events = 0;    ///< counter entries passed to the advisory
  std::int64_t commands = 0;          ///< setSpeed commands (vehicle-steps under advice)
  std::int64_t commanded_vehicles = 0;
  std::int64_t releases = 0;  ///< setSpeed(-1) handing a vehicle back to car following
  std::int64_t collisions = 0;
  std::int64_t teleports = 0;
  std::int64_t emergency_stops = 0;
  double wall_s = 0.0;
};

/// What the SUMO host wires its controllers and advisory routing from: the scenario's network
/// description (the native simulator's own) and the served signals discovered on it.
struct HostWiring {
  sim::Network network;
  std::vector<study::Served> served;
};
HostWiring host_wiring(const sim::Scenario& sc);

/// A published network (SumoHostOptions::Published::net_file) must have every signal of the
/// scenario and every lane a detector of the scenario sits on: throws std::runtime_error naming
/// the first one missing, with the scenario's file and line, before anything runs or is written.
void check_published_network(const sim::Scenario& sc, const std::filesystem::path& net_file);

/// SUMO's seed for a (seed, replication) pair: both twins of a pair share it.
std::uint32_t sumo_seed(std::uint64_t seed, std::uint64_t replication);

/// One run of `sc` in SUMO, with the advisory layer observing (and, if `advise`, advising):
/// the SUMO counterpart of study::run_once, returning the same record.
study::RunRecord run_once_sumo(const sim::Scenario& sc, const study::TwinConfig& cfg, bool advise,
                               const std::vector<double>& oracle_green_s, const SumoHostOptions& options = {},
                               SumoRunStats* stats = nullptr);

/// Both twins in SUMO (no-SAS first; its greens feed the oracle), compared by study::compare.
study::TwinMeasures run_twin_sumo(const sim::Scenario& sc, const study::TwinConfig& cfg,
                                  const SumoHostOptions& options = {}, study::RunRecord* sas_on = nullptr,
                                  study::RunRecord* sas_off = nullptr, SumoRunStats* stats_on = nullptr,
                                  SumoRunStats* stats_off = nullptr);

}  // namespace sasim::validation
