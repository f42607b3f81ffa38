#pragma once
// Writing a scenario as SUMO 1.15 input, the reverse of sumo_import.h: netconvert's plain XML
// (nodes, edges, connections, traffic-light programs with sasim's link indices), vehicle types
// with the same Krauss parameters, the demand as flows or routes, detectors as induction loops
// at the same positions, a .sumocfg, and the netconvert configuration that builds the .net.xml
// without internal links (so every lane keeps the length the corridor model gives it), or with
// them when the scenario's movements have vias (each internal lane then has the via's length
// and speed limit).
//
// File names depend only on the base name, and file contents only on the scenario and the
// options, so an export can be compared with an earlier one byte for byte.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace sasim::sim::io {

/// How flows that draw their routes (turning fractions or weighted routes) reach SUMO.
enum class SumoRouteChoice : std::uint8_t {
  /// One SUMO flow per scenario flow whose route is a routeDistribution: the arrival process
  /// and the vehicle ids (`<flow>.<n>`) stay those of the scenario.
  route_distribution,
  /// One SUMO flow per route (`<flow>_<k>`), its rate the flow's rate times the route's share.
  /// Probability flows then become independent Bernoulli streams (more than one vehicle of a
  /// flow can appear in one second), so this is close to, not the same as, the scenario.
  flow_per_route,
};

/// How scenario detectors are written.
enum class SumoLoopKind : std::uint8_t {
  aggregated,  ///< <inductionLoop> (e1) with an aggregated output file
  instant,     ///< <instantInductionLoop>: one output line per vehicle entering or leaving
};

struct SumoExportOptions {
  std::string base;                   ///< file name prefix; empty: the scenario name
  std::optional<std::uint64_t> seed;  ///< default: the scenario's run.seed
  std::optional<double> duration_s;   ///< default: the scenario's run.duration_s
  SumoRouteChoice route_choice = SumoRouteChoice::route_distribution;
  SumoLoopKind loops = SumoLoopKind::aggregated;
  double loop_period_s = 60.0;  ///< aggregation period of e1 outputs
  /// Also place instant loops where sasim puts the automatic loops of sumo_actuated signals,
  /// named as sasim names them (`<signal>_auto_<lane>`), so their events can be compared.
  bool mirror_actuated_loops = false;
  bool fcd = false;             ///< fcd-output (pos, speed, lane)
  bool tripinfo = true;         ///< tripinfo-output with emissions (fuel_abs in mg)
  bool tls_outputs = true;      ///< SaveTLSSwitchTimes and SaveTLSSwitchStates per signal
  int precision = 6;            ///< SUMO's --precision for the outputs
  /// netconvert with internal junction lanes also for movements without a via (their lanes then
  /// have netconvert's lengths, not the corridor model's); always on for a scenario with vias.
  bool internal_links = false;
  /// SUMO's jam teleport (--time-to-teleport): sasim never teleports; < 0 disables it in SUMO.
  std::optional<double> time_to_teleport_s;
  std::string collision_action;  ///< SUMO's --collision.action; empty: SUMO's default (teleport)
};

/// One exported file: its name inside the export folder and its content.
struct SumoExportFile {
  std::string name;
  std::string content;
};

/// A scenario as SUMO input, not yet written.
struct SumoExport {
  std::string base;
  std::vector<SumoExportFile> files;  ///< in writing order; the .net.xml is not among them
  std::string netconvert_config;      ///< name of the .netccfg among `files`
  std::string net_file;               ///< name of the .net.xml netconvert writes
  std::string sumo_config;            ///< name of the .sumocfg among `files`
  std::string tripinfo_file, fcd_file, tls_switches_file, tls_states_file, loops_file;  ///< output names ("" when off)
  /// The netconvert call, relative to the export folder (run it there).
  std::vector<std::string> netconvert_args;
  /// The sumo call, relative to the export folder.
  std::vector<std::string> sumo_args;
  /// Everything that could not be represented exactly, one line each.
  std::vector<std::string> warnings;
};

/// Builds the SUMO input for a scenario that passed validate(). Throws std::invalid_argument
/// for scenarios SUMO cannot express at all (a node with movements of two signals, coinciding
/// node coordinates on a link, an uncontrolled movement at a signalised node).
SumoExport export_sumo(const Scenario& s, const SumoExportOptions& options = {});

/// Writes the export into `dir` (created if needed). With `build_net`, netconvert runs first in
/// a private staging folder and its .net.xml (date header removed) joins the files. All files
/// appear together or not at all: on any failure nothing is left in `dir` and the error
/// (netconvert's log included) is thrown as std::runtime_error.
void write_sumo_export(const SumoExport& e, const std::filesystem::path& dir, bool build_net);

/// Result of running an external program.
struct ProgramRun {
  int exit_code = -1;  ///< the program's exit status; 127 when it could not be started
  std::string output;  ///< standard output and error, interleaved
};

/// Runs `argv` (argv[0] looked up on PATH) and waits for it. SUMO_HOME is set for the child to
/// /usr/share/sumo when unset and that folder exists, so SUMO finds its XML schemas.
ProgramRun run_program(const std::vector<std::string>& argv);

/// True when `name` is an executable file in one of PATH's folders.
bool program_on_path(const std::string& name);

}  // namespace sasim::sim::io
