#pragma once
// Writing a Scenario as a TOML scenario file (docs/scenario-format.md) that load_scenario_text
// reads back into the same scenario. The text depends only on the scenario and the options, so
// a generated file can be compared byte for byte with a committed one.
#include <filesystem>
#include <map>
#include <string>

#include "sim/scenario.h"

namespace sasim::sim::io {

struct ScenarioWriteOptions {
  std::string header;       ///< comment block written first, one "# " line per line of text
  std::string description;  ///< [scenario] description (free text)
  std::string origin;       ///< [scenario] origin (free text)
  std::string licence;      ///< [scenario] licence (free text)
  /// Comment lines written above a signal's table, by signal id.
  std::map<std::string, std::string> signal_comments;
};

/// The scenario as TOML text. Lists are written in scenario order, one inline table per item;
/// numbers in the shortest form that reads back to the same double.
std::string write_scenario_text(const Scenario& s, const ScenarioWriteOptions& options = {});

/// Writes write_scenario_text to `path` (through a temporary file, renamed when complete).
void write_scenario_file(const Scenario& s, const std::filesystem::path& path,
                         const ScenarioWriteOptions& options = {});

/// Name of a movement as scenario files refer to it: "<from link>_<lane>><to link>_<lane>".
std::string movement_name(const ConnectionSpec& c);

}  // namespace sasim::sim::io
