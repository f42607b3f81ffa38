#include <gtest/gtest.h>

#include <vector>

#include "sim/time_gap_rule.h"

namespace sasim::sim {
namespace {

// Table I: minDur 39, maxDur 48, minGap 3; T_a-i = 6 s, so T_th = 33 s.
constexpr TimeGapParams kTable1{39.0, 48.0, 3.0, GreenEndRule::last_vehicle_clears};

std::vector<Actuation> at(std::initializer_list<double> times) {
  std::vector<Actuation> v;
  for (double t : times) v.push_back({t, 6.0});
  return v;
}

TEST(TimeGapRule, NoCrossingIsAnOmitAtMinimum) {
  auto out = replay_time_gap_chain({}, kTable1);
  EXPECT_EQ(out.green_s, 39.0);
  EXPECT_EQ(out.termination, Termination::omit);
  EXPECT_EQ(out.pass_count, 0u);
}

TEST(TimeGapRule, CrossingsBeforeThresholdPassWithoutActuating) {
  auto xs = at({10.0, 20.0, 32.9});
  auto out = replay_time_gap_chain(xs, kTable1);
  EXPECT_FALSE(out.chain_started);
  EXPECT_EQ(out.pass_count, 3u);
  EXPECT_EQ(out.green_s, 39.0);
  EXPECT_EQ(out.termination, Termination::omit);
}

TEST(TimeGapRule, ChainGapsOutAndLastVehicleClears) {
  auto xs = at({33.5, 35.0, 37.2, 41.0});
  auto out = replay_time_gap_chain(xs, kTable1);
  EXPECT_TRUE(out.chain_started);
  EXPECT_EQ(out.pass_count, 3u);  // 41.0 is 3.8 s after 37.2: the chain broke
  EXPECT_DOUBLE_EQ(out.green_unrounded_s, 43.2);
  EXPECT_EQ(out.green_s, 44.0);
  EXPECT_EQ(out.termination, Termination::gap_out);
}

TEST(TimeGapRule, ChainMaxesOut) {
  auto xs = at({34.0, 36.0, 38.0, 40.0, 42.0, 44.0});
  auto out = replay_time_gap_chain(xs, kTable1);
  EXPECT_EQ(out.pass_count, 5u);  // 44.0 > maxDur - T_a-i = 42
  EXPECT_EQ(out.green_s, 48.0);
  EXPECT_EQ(out.termination, Termination::max_out);
}

TEST(TimeGapRule, ExactlyAtThresholdAndWindowEdge) {
  auto at_th = replay_time_gap_chain(at({33.0}), kTable1);
  EXPECT_TRUE(at_th.chain_started);
  EXPECT_EQ(at_th.green_s, 39.0);
  auto at_edge = replay_time_gap_chain(at({36.0}), kTable1);
  EXPECT_TRUE(at_edge.chain_started);
  EXPECT_EQ(at_edge.green_s, 42.0);
  auto beyond = replay_time_gap_chain(at({36.01}), kTable1);
  EXPECT_FALSE(beyond.chain_started);
  EXPECT_EQ(beyond.pass_count, 0u);
  EXPECT_EQ(beyond.green_s, 39.0);
  EXPECT_EQ(beyond.termination, Termination::gap_out);  // it actuated, too late to start a chain
}

TEST(TimeGapRule, GapTimerReading) {
  TimeGapParams p = kTable1;
  p.end_rule = GreenEndRule::gap_timer;
  auto out = replay_time_gap_chain(at({34.0, 36.5}), p);
  EXPECT_EQ(out.green_s, 40.0);  // 36.5 + 3 = 39.5 -> 40
}

// With one T_a-i for every approach the per-crossing verdict is exactly the prefix pass_count.
TEST(TimeGapRule, CrossingPassesMatchesPassCountForOneTai) {
  const std::vector<std::vector<Actuation>> cases = {at({10.0, 20.0, 32.9}),
                                                     at({33.5, 35.0, 37.2, 41.0}),
                                                     at({34.0, 36.0, 38.0, 40.0, 42.0, 44.0}),
                                                     at({33.0}),
                                                     at({36.0}),
                                                     at({36.01, 37.0}),
                                                     at({20.0, 34.0, 36.9, 40.0, 45.0})};
  for (const auto& xs : cases) {
    const auto out = replay_time_gap_chain(xs, kTable1);
    for (std::size_t k = 0; k < xs.size(); ++k) {
      EXPECT_EQ(crossing_passes(xs, k, out, kTable1), k < out.pass_count) << "crossing " << k;
    }
  }
}

// Approach A: T_a-i 7 s (T_th 32); approach B: T_a-i 4 s (T_th 35).
TEST(TimeGapRule, GreenCoversEveryChainMemberWhenTaiDiffers) {
  const std::vector<Actuation> xs = {{34.0, 7.0}, {35.0, 4.0}};
  const auto out = replay_time_gap_chain(xs, kTable1);
  ASSERT_TRUE(out.chain_started);
  EXPECT_EQ(out.last_in_chain, 1u);
  // The A vehicle reaches the stop line at 41, after the B vehicle (39): the green must wait for it.
  EXPECT_DOUBLE_EQ(out.green_unrounded_s, 41.0);
  EXPECT_EQ(out.green_s, 41.0);
  EXPECT_TRUE(crossing_passes(xs, 0, out, kTable1));
  EXPECT_TRUE(crossing_passes(xs, 1, out, kTable1));
}

TEST(TimeGapRule, LateCrossingOnOneApproachDoesNotBlockAnotherApproachesWindow) {
  // A at 35.5 is past its window [32, 35]; B at 36 is inside its window [35, 38].
  const std::vector<Actuation> xs = {{35.5, 7.0}, {36.0, 4.0}};
  const auto out = replay_time_gap_chain(xs, kTable1);
  ASSERT_TRUE(out.chain_started);
  EXPECT_EQ(out.first_in_chain, 1u);
  EXPECT_EQ(out.green_s, 40.0);
  EXPECT_FALSE(crossing_passes(xs, 0, out, kTable1));  // reaches the stop line at 42.5
  EXPECT_TRUE(crossing_passes(xs, 1, out, kTable1));
}

TEST(TimeGapRule, ShortApproachBelowItsThresholdPassesAfterTheChainBroke) {
  // A (T_a-i 9, T_th 30) starts at 30 and asks for 39; B (T_a-i 3, T_th 36) at 34 is 4 s later.
  const std::vector<Actuation> xs = {{30.0, 9.0}, {34.0, 3.0}};
  const auto out = replay_time_gap_chain(xs, kTable1);
  EXPECT_EQ(out.pass_count, 1u);
  EXPECT_EQ(out.green_s, 39.0);
  EXPECT_TRUE(crossing_passes(xs, 1, out, kTable1));  // stop line at 37 < 39
}

TEST(TimeGapRule, CrossingPastItsMaximumIsSkippedNotChainEnding) {
  // A limit 48 - 7 = 41, B limit 48 - 4 = 44. A at 41.5 cannot count; B at 42.5 is within minGap
  // of the last counted actuation (40) and extends the green; B at 44 takes it to the maximum.
  const std::vector<Actuation> xs = {{34.0, 7.0}, {37.0, 7.0}, {40.0, 7.0}, {41.5, 7.0}, {42.5, 4.0}, {44.0, 4.0}};
  const auto out = replay_time_gap_chain(xs, kTable1);
  EXPECT_EQ(out.last_in_chain, 5u);
  EXPECT_EQ(out.green_s, 48.0);
  EXPECT_EQ(out.termination, Termination::max_out);
  EXPECT_FALSE(crossing_passes(xs, 3, out, kTable1));  // stop line at 48.5
  EXPECT_TRUE(crossing_passes(xs, 4, out, kTable1));
  EXPECT_TRUE(crossing_passes(xs, 5, out, kTable1));
}

}  // namespace
}  // namespace sasim::sim
