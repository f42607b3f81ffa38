#pragma once
// Reading SUMO inputs (a .net.xml, route and additional files, a .sumocfg) into a Scenario, so
// the same network can be run natively and compared with SUMO. Elements sasim does not model
// are listed as warnings, never silently dropped.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace sasim::sim::io {

struct SumoFiles {
  std::filesystem::path net;
  std::vector<std::filesystem::path> routes;
  std::vector<std::filesystem::path> additional;
  std::optional<std::uint64_t> seed;
  std::optional<double> end_s;
};

/// Reads the input and random-number sections of a .sumocfg (paths resolved against its folder).
SumoFiles read_sumocfg(const std::filesystem::path& cfg);

struct SumoImport {
  Scenario scenario;
  std::vector<std::string> warnings;  ///< everything read but not represented
};

/// Builds a scenario from SUMO files. Throws std::runtime_error naming file and line on
/// malformed input.
SumoImport import_sumo(const SumoFiles& files);

}  // namespace sasim::sim::io
