#pragma once
// Studies on the SUMO host: the grid of study::run_study with every run made in SUMO, and the
// host's own record of what SUMO did (wall time, collisions, states, red crossings).
#include <filesystem>

#include "study/study.h"
#include "sumo_host.h"

namespace sasim::validation {

/// A study run on one host, with the host's diagnostics.
struct HostStudy {
  std::string host;  ///< "sumo" or "native"
  study::StudyResult result;
  SumoRunStats totals;    ///< summed over every SUMO run (empty for the native host)
  std::int64_t runs = 0;  ///< simulation runs made, the prior's included
  unsigned workers = 1;   ///< processes (SUMO) or threads (native) that ran them
};

/// Runs the study grid in SUMO, one simulation after another (libsumo holds one per process).
HostStudy run_study_sumo(const study::StudySpec& spec, const study::Progress& progress,
                         const SumoHostOptions& options = {});

/// Runs the same grid on sasim's own simulator on `jobs` threads.
HostStudy run_study_native(const study::StudySpec& spec, unsigned jobs, const study::Progress& progress);

/// Writes the study's tables and report (study::write_study) and host.json: the host, its wall
/// time and workers, and for SUMO the diagnostics summed over all runs.
void write_host_study(const HostStudy& s, const std::filesystem::path& dir, const std::filesystem::path& plot_script);

}  // namespace sasim::validation
