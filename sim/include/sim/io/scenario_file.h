#pragma once
// Scenario files (TOML, see docs/scenario-format.md). Parsing and validation errors are
// reported as `file:line: field: what is wrong`, all of them at once.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace sasim::sim::io {

/// Thrown when a scenario cannot be loaded; what() lists every issue, one per line.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<ScenarioIssue> issues);
  const std::vector<ScenarioIssue>& issues() const { return issues_; }

 private:
  std::vector<ScenarioIssue> issues_;
};

/// Reads and validates a scenario file.
Scenario load_scenario_file(const std::filesystem::path& path);

/// Reads and validates scenario text; `name` stands for the file in messages.
Scenario load_scenario_text(const std::string& text, const std::string& name);

}  // namespace sasim::sim::io
