#pragma once
// Reading SUMO inputs (a .net.xml, route and additional files, a .sumocfg, jtrrouter flows and
// turn ratios, per-intersection actuation settings) into a Scenario, so the same network can be
// run natively and compared with SUMO. Elements sasim does not model are listed as warnings,
// never silently dropped.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/scenario_writer.h"
#include "sim/scenario.h"

namespace sasim::sim::io {

struct SumoFiles {
  std::filesystem::path net;
  std::vector<std::filesystem::path> routes;
  std::vector<std::filesystem::path> additional;
  /// jtrrouter flow definitions (<flow from=... number=...> without routes); routed by `turns`.
  std::optional<std::filesystem::path> flows;
  /// jtrrouter turn ratios in the old format (<turns><interval><fromEdge><toEdge probability>).
  std::optional<std::filesystem::path> turns;
  /// Actuation settings per intersection (the Montgomery County actuated_signals_cfg.xml format).
  /// With it every signal of the network becomes a time_gap signal (see docs/montgomery.md).
  std::optional<std::filesystem::path> signals;
  std::optional<std::uint64_t> seed;
  std::optional<double> end_s;
  /// <processing><time-to-impatience> (RunOptions::time_to_impatience_s); unset: SUMO's default.
  std::optional<double> time_to_impatience_s;
};

/// Reads the input and random-number sections of a .sumocfg (paths resolved against its folder).
SumoFiles read_sumocfg(const std::filesystem::path& cfg);

/// Where the paper's detectors go on the approaches of each signal's phase 0 (ALGORITHMS.md §2).
/// Distances are measured back from the stop line along the approach and, where the approach is
/// too short, along its unique upstream continuation (a link whose every movement leads onto it).
struct PaperDetectorPlacement {
  double actuator_m = 80.0;       ///< preferred distance of the actuator from the stop line
  double actuator_min_m = 40.0;   ///< the paper's range for the actuator ...
  double actuator_max_m = 100.0;  ///< ... 40 to 100 m before the stop line
  double counter_gap_m = 50.0;    ///< least distance of the counter upstream of the actuator
  double counter_max_m = 400.0;   ///< counters no farther than this from the stop line
  double stop_bar_m = 2.0;        ///< stop-bar loop, this far before the stop line
  double link_start_m = 10.0;     ///< loops keep this distance from a link's start (vehicles enter at 5.1 m)
  double side_loop_m = 9.0;       ///< loops actuating the side phases of signals without settings
};

/// How signals without actuation settings are made actuated: min green = share x programmed
/// duration (rounded, at least `min_green_s`), max green = the programmed duration.
struct DerivedActuation {
  double main_min_share = 0.7;  ///< phase 0 (the median min/max of phase 0 over the configured signals)
  double side_min_share = 0.5;  ///< other green phases (their median)
  double min_green_s = 5.0;
  double min_gap_s = 3.0;
};

struct SumoImportOptions {
  /// For runs without lane changing (run.lane_changing = false): a lane whose movement cannot
  /// reach, on the link it enters, a lane towards some following link is also connected to the
  /// nearest lane that can, as if vehicles changed lanes just after the junction. Routes needing
  /// lane changes can then be followed lane by lane. Not needed with lane changing.
  bool junction_lane_changes = false;
  /// departLane for flows and vehicles that give none (jtrrouter writes its --departlane into the
  /// routes it makes, not into the flows it reads); absent: sasim's own lane choice.
  std::optional<DepartLane> depart_lane;
  /// Each movement's internal lanes (SUMO's `via`) become its via: their summed length and their
  /// lowest speed limit. False drops them (junctions without length, as SUMO with
  /// --no-internal-links). A network built without internal lanes has none either way.
  bool junction_vias = true;
  /// Signals (tlLogic ids, or "all") made time_gap signals without a settings file: min and max
  /// green derived from the programme (DerivedActuation), the paper's detectors placed on the
  /// approaches of phase 0 (PaperDetectorPlacement), side phases actuated by stop-line loops.
  /// Such a signal is served by the speed advisory, so a study can run on the network.
  std::vector<std::string> time_gap_signals;
  PaperDetectorPlacement placement;
  DerivedActuation derived;
  double jtr_turn_defaults_pct[3] = {30.0, 50.0, 20.0};  ///< jtrrouter's --turn-defaults
};

struct SumoImport {
  Scenario scenario;
  std::vector<std::string> warnings;                ///< everything read but not represented
  std::vector<std::string> notes;                   ///< choices the importer made, one line each
  std::map<std::string, std::string> signal_notes;  ///< per signal: how its program was built
};

/// Builds a scenario from SUMO files. Throws std::runtime_error naming file and line on
/// malformed input.
SumoImport import_sumo(const SumoFiles& files, const SumoImportOptions& options = {});

/// How an imported scenario is written: `header` (free text, e.g. provenance and licence), then
/// the inputs by file name, the importer's notes and warnings; each signal's note above it. The
/// text names files without their folders, so it does not depend on where they were read from.
ScenarioWriteOptions import_write_options(const SumoFiles& files, const SumoImport& imported,
                                          const std::string& header);

}  // namespace sasim::sim::io
