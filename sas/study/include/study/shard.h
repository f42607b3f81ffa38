#pragma once
// Studies split over several processes or machines: `sasim study --shard K/N` runs the K-th of
// N deterministic slices of a study's work items and writes their raw measures to a shard
// folder; `sasim study merge` reads every shard folder of a study back into one StudyResult,
// from which write_study produces the same bytes as the unsharded run.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/study.h"

namespace sasim::study {

/// Parses `K/N` (0 <= K < N); throws std::invalid_argument naming the problem.
ShardSlice parse_shard(const std::string& text);

/// Files of a shard folder: the manifest (TOML) and the measures of its items (binary).
inline constexpr const char* kShardManifest = "shard.toml";
inline constexpr const char* kShardData = "items.bin";

/// Writes the manifest and the measures of the items `r` ran into `dir`, as one set.
void write_shard(const StudyResult& r, const std::filesystem::path& dir);

/// Reads shard folders written by write_shard into the result the unsharded run would have
/// produced (wall_s: the sum of the shards'). The folders must hold every slice 0..N-1 of one
/// study (same study and network files, replications and seed) exactly once; otherwise throws
/// sim::io::ScenarioError naming the manifest, line and field. `study_file` replaces the study
/// path recorded in the manifests (a merge on another machine); its content must be the same.
StudyResult merge_shards(const std::vector<std::filesystem::path>& dirs,
                         const std::optional<std::filesystem::path>& study_file = std::nullopt);

}  // namespace sasim::study
