// Sharded studies: the slices partition the work items, the merged shards write the same files
// as the unsharded run, and bad shard sets (missing, overlapping, of another study) are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "study/shard.h"
#include "sim/io/scenario_file.h"
#include "study/study.h"

namespace sasim::study {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ShardedStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fs::temp_directory_path() / ("sasim_shard_" + std::to_string(::getpid()));
    fs::create_directories(tmp_);
    spec_ = load_study(fs::path(SASIM_TEST_DATA_DIR) / "studies/tiny.toml");
    spec_.duration_s = 300;  // short runs: the test is about bookkeeping, not traffic
  }
  void TearDown() override { fs::remove_all(tmp_); }

  /// Runs slice k of n into tmp_/name and returns the folder.
  fs::path shard(std::size_t k, std::size_t n, const std::string& name, const StudySpec& spec) {
    const StudyResult r = run_study(spec, 1, {}, ShardSlice{k, n});
    write_shard(r, tmp_ / name);
    return tmp_ / name;
  }
  fs::path shard(std::size_t k, std::size_t n) {
    return shard(k, n, std::to_string(k) + "of" + std::to_string(n), spec_);
  }

  fs::path tmp_;
  StudySpec spec_;
};

TEST(ShardSlice, ParsesKOverNAndRejectsTheRest) {
  const ShardSlice s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"5/5", "6/5", "1/0", "3", "a/4", "-1/4", "1/4x", "/4", "1/"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(ShardSlice, SlicesPartitionTheItems) {
  for (std::size_t n : {1u, 2u, 3u, 7u}) {
    for (std::size_t i = 0; i < 20; ++i) {
      int owners = 0;
      for (std::size_t k = 0; k < n; ++k) owners += ShardSlice{k, n}.holds(i);
      EXPECT_EQ(owners, 1) << "item " << i << " of " << n << " slices";
    }
  }
}

TEST_F(ShardedStudy, MergedShardsWriteTheUnshardedFiles) {
  const StudyResult whole = run_study(spec_, 2, {});
  write_study(whole, tmp_ / "whole", {});
  // Three slices of the four items: one slice holds two, in any folder order.
  const StudyResult merged = merge_shards({shard(2, 3), shard(0, 3), shard(1, 3)});
  EXPECT_EQ(merged.vehicle_steps, whole.vehicle_steps);
  EXPECT_EQ(merged.items.size(), work_items(spec_).size());
  write_study(merged, tmp_ / "merged", {});
  for (const char* f : {"cells.csv", "replications.csv", "green_errors.csv", "pog.csv", "summary.json", "report.md"}) {
    const std::string a = slurp(tmp_ / "whole" / f), b = slurp(tmp_ / "merged" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between the unsharded and the merged study";
  }
}

TEST_F(ShardedStudy, RefusesMissingOverlappingAndForeignShards) {
  const fs::path a = shard(0, 2), b = shard(1, 2);
  auto message = [](const std::vector<fs::path>& dirs) -> std::string {
    try {
      merge_shards(dirs);
    } catch (const sim::io::ScenarioError& e) {
      return e.what();
    }
    return "merged";
  };
  EXPECT_NE(message({a}).find("shard.count: missing slice(s) 1/2"), std::string::npos) << message({a});
  EXPECT_NE(message({a, b, b}).find("shard.index: slice 1/2 is also in"), std::string::npos);
  EXPECT_NE(message({a, shard(1, 3)}).find("shard.count"), std::string::npos);
  StudySpec other_seed = spec_;
  other_seed.seed = 4;
  EXPECT_NE(message({a, shard(1, 2, "seed4", other_seed)}).find("shard.seed: the seed differs"), std::string::npos);
  StudySpec fewer = spec_;
  fewer.replications = 1;
  EXPECT_NE(message({a, shard(1, 2, "r1", fewer)}).find("shard.replications"), std::string::npos);
  EXPECT_NE(message({a, tmp_}).find("not a shard folder"), std::string::npos);
  // A shard whose data lost its tail is refused, not read as zeros.
  const fs::path cut = tmp_ / "cut";
  fs::copy(b, cut);
  fs::resize_file(cut / kShardData, fs::file_size(cut / kShardData) - 8);
  EXPECT_THROW(merge_shards({a, cut}), std::runtime_error);
  EXPECT_EQ(message({a, b}), "merged");
}

}  // namespace
}  // namespace sasim::study
