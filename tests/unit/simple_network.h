#pragma once
// The paper's simple network (networks/simple-intersection.toml) at one demand on every approach.
#include <filesystem>

#include "sim/io/scenario_file.h"

namespace sasim::testing {

inline sim::Scenario simple_network(double demand_per_s) {
  sim::Scenario sc =
      sim::io::load_scenario_file(std::filesystem::path(SASIM_SOURCE_DIR) / "networks/simple-intersection.toml");
  for (sim::FlowSpec& f : sc.flows) f.probability_per_s = demand_per_s;
  return sc;
}

}  // namespace sasim::testing
