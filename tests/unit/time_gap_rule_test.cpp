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

}  // namespace
}  // namespace sasim::sim
