#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "predictor/algorithm_a.h"
#include "predictor/kinematics.h"
#include "table1_phase.h"

namespace sasim::predictor {
namespace {

using namespace table1;

// A vehicle at the limit whose actuator estimate is `t_est_s` after green start.
CounterEvent at_limit(std::uint64_t vehicle, double t_est_s, int approach = 0) {
  return {vehicle, approach, kGreenStart + t_est_s - kTravelAtSl, kSl, 2.5};
}

AlgorithmA started(AlgorithmAOptions options = {}) {
  AlgorithmA a(table1_phase(), options);
  a.on_green_start(kGreenStart);
  return a;
}

TEST(AlgorithmA, NoActuationLabelsAllPassAtMinimumGreen) {
  AlgorithmA a = started();
  EXPECT_EQ(a.green_estimate_s(), 39.0);
  const std::vector<double> estimates = {15.0, 22.0, 30.0, 32.9};
  for (std::size_t k = 0; k < estimates.size(); ++k) a.on_counter(at_limit(k + 1, estimates[k]));
  for (std::uint64_t v = 1; v <= 4; ++v) EXPECT_EQ(a.label(v), Label::pass) << "vehicle " << v;
  EXPECT_EQ(a.green_estimate_s(), 39.0);
  EXPECT_EQ(a.predicted_termination(), sim::Termination::omit);
}

TEST(AlgorithmA, ChainGapsOut) {
  AlgorithmA a = started();
  a.on_counter(at_limit(1, 20.0));
  a.on_counter(at_limit(2, 33.5));
  EXPECT_EQ(a.green_estimate_s(), 40.0);  // 33.5 + 6 = 39.5, rounded up
  a.on_counter(at_limit(3, 35.0));
  a.on_counter(at_limit(4, 37.2));
  a.on_counter(at_limit(5, 41.0));  // 3.8 s after 37.2: the chain has broken
  for (std::uint64_t v = 1; v <= 4; ++v) EXPECT_EQ(a.label(v), Label::pass) << "vehicle " << v;
  EXPECT_EQ(a.label(5), Label::wait);
  EXPECT_EQ(a.green_estimate_s(), 44.0);  // 37.2 + 6 = 43.2
  EXPECT_EQ(a.predicted_termination(), sim::Termination::gap_out);
}

TEST(AlgorithmA, ChainMaxesOut) {
  AlgorithmA a = started();
  const std::vector<double> estimates = {34.0, 36.0, 38.0, 40.0, 42.0, 44.0};
  for (std::size_t k = 0; k < estimates.size(); ++k) a.on_counter(at_limit(k + 1, estimates[k]));
  for (std::uint64_t v = 1; v <= 5; ++v) EXPECT_EQ(a.label(v), Label::pass) << "vehicle " << v;
  EXPECT_EQ(a.label(6), Label::wait);  // 44 > maxDur - T_a-i = 42
  EXPECT_EQ(a.green_estimate_s(), 48.0);
  EXPECT_EQ(a.predicted_termination(), sim::Termination::max_out);
}

TEST(AlgorithmA, VehicleExactlyAtThresholdStartsTheChain) {
  AlgorithmA a = started();
  a.on_counter(at_limit(1, 33.0));
  EXPECT_EQ(a.label(1), Label::pass);
  EXPECT_EQ(a.green_estimate_s(), 39.0);  // 33 + 6 = minDur
  EXPECT_EQ(a.predicted_termination(), sim::Termination::gap_out);
  a.on_counter(at_limit(2, 36.0));  // exactly minGap after the first actuation
  EXPECT_EQ(a.label(2), Label::pass);
  EXPECT_EQ(a.green_estimate_s(), 42.0);
}

TEST(AlgorithmA, VehicleAtThresholdPlusMinGap) {
  AlgorithmA edge = started();
  edge.on_counter(at_limit(1, 36.0));
  EXPECT_EQ(edge.label(1), Label::pass);
  EXPECT_EQ(edge.green_estimate_s(), 42.0);

  AlgorithmA beyond = started();
  beyond.on_counter(at_limit(1, 36.01));
  EXPECT_EQ(beyond.label(1), Label::wait);
  EXPECT_EQ(beyond.green_estimate_s(), 39.0);
}

TEST(AlgorithmA, LaterCounterEventExtendsChainAndRelabels) {
  AlgorithmA a = started();
  // Vehicle 1 crosses at 124.5 from standstill: 5 s to reach 12.5 m/s over 31.25 m, then 7.5 s
  // for the remaining 93.75 m, so T_est = 24.5 + 12.5 = 37 > 36: WAIT.
  a.on_counter({1, 0, 124.5, 0.0, 2.5});
  ASSERT_EQ(a.t_est_s(1), 37.0);
  EXPECT_EQ(a.label(1), Label::wait);
  EXPECT_EQ(a.green_estimate_s(), 39.0);
  // Vehicle 2 on the other approach, at the limit: T_est = 35 starts the chain, 37 joins it.
  a.on_counter({2, 1, 125.0, kSl, 2.5});
  EXPECT_EQ(a.label(2), Label::pass);
  EXPECT_EQ(a.label(1), Label::pass);
  EXPECT_EQ(a.green_estimate_s(), 43.0);
  const auto& h = a.history();
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0].vehicle, 1u);
  EXPECT_EQ(h[0].label, Label::wait);
  EXPECT_EQ(h[0].green_estimate_s, 39.0);
  EXPECT_EQ(h[0].issued_at_s, 124.5);
  EXPECT_EQ(h[1].vehicle, 2u);  // records of one event follow the estimates' time order
  EXPECT_EQ(h[1].label, Label::pass);
  EXPECT_EQ(h[1].approach, 1);
  EXPECT_EQ(h[2].vehicle, 1u);
  EXPECT_EQ(h[2].label, Label::pass);
  EXPECT_EQ(h[2].green_estimate_s, 43.0);
  EXPECT_EQ(h[2].issued_at_s, 125.0);
  EXPECT_EQ(h[2].t_est_s, 37.0);
  EXPECT_EQ(h[2].cycle, 0);
}

TEST(AlgorithmA, LabelOnceKeepsTheFirstVerdict) {
  AlgorithmAOptions once;
  once.relabel_stored = false;
  AlgorithmA a = started(once);
  a.on_counter({1, 0, 124.5, 0.0, 2.5});
  a.on_counter({2, 1, 125.0, kSl, 2.5});
  EXPECT_EQ(a.label(1), Label::wait);
  EXPECT_EQ(a.label(2), Label::pass);
  EXPECT_EQ(a.green_estimate_s(), 43.0);  // the estimate still follows the whole chain
  EXPECT_EQ(a.history().size(), 2u);
}

TEST(AlgorithmA, GreenEstimateChangeIsRecordedForEveryStoredVehicle) {
  AlgorithmA a = started();
  a.on_counter(at_limit(1, 20.0));
  a.on_counter(at_limit(2, 34.0));  // same label for vehicle 1, but T_green 39 -> 40
  const auto& h = a.history();
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[1].vehicle, 1u);
  EXPECT_EQ(h[1].label, Label::pass);
  EXPECT_EQ(h[1].green_estimate_s, 40.0);
  EXPECT_EQ(h[2].vehicle, 2u);
  a.on_counter(at_limit(3, 10.0));  // changes nothing for 1 and 2: only the new record
  EXPECT_EQ(a.history().size(), 4u);
  EXPECT_EQ(a.history().back().vehicle, 3u);
}

TEST(AlgorithmA, SortScopeGivesDifferentAnswers) {
  // Approach 0 at 34 and 38 (4 s apart), approach 1 at 36.5 in between.
  const auto feed = [](AlgorithmA& a) {
    a.on_counter(at_limit(1, 34.0, 0));
    a.on_counter(at_limit(2, 36.5, 1));
    a.on_counter(at_limit(3, 38.0, 0));
  };
  AlgorithmA phase = started();
  feed(phase);
  EXPECT_EQ(phase.label(1), Label::pass);
  EXPECT_EQ(phase.label(2), Label::pass);
  EXPECT_EQ(phase.label(3), Label::pass);
  EXPECT_EQ(phase.green_estimate_s(), 44.0);

  AlgorithmAOptions per_approach;
  per_approach.sort_scope = SortScope::approach;
  AlgorithmA approach = started(per_approach);
  feed(approach);
  EXPECT_EQ(approach.label(1), Label::pass);
  EXPECT_EQ(approach.label(2), Label::wait);  // alone on its approach, 36.5 is past the window
  EXPECT_EQ(approach.label(3), Label::wait);  // 4 s after 34 on its own approach
  EXPECT_EQ(approach.green_estimate_s(), 40.0);
  EXPECT_EQ(approach.predicted_termination(), sim::Termination::gap_out);
}

TEST(AlgorithmA, ApproachesWithDifferentTaiShareOneChain) {
  ActuatedPhase spec = table1_phase();
  spec.approaches = {{0, 125.0, 87.5, kSl}, {1, 125.0, 50.0, kSl}};  // T_a-i 7 s and 4 s
  AlgorithmA a(spec);
  a.on_green_start(kGreenStart);
  a.on_counter(at_limit(1, 34.0, 0));
  a.on_counter(at_limit(2, 35.0, 1));
  EXPECT_EQ(a.label(1), Label::pass);
  EXPECT_EQ(a.label(2), Label::pass);
  EXPECT_EQ(a.green_estimate_s(), 41.0);  // vehicle 1 reaches the stop line at 34 + 7
}

TEST(AlgorithmA, OutsideTheGreenNoLabelAndKnownResidual) {
  AlgorithmA a = started();
  a.on_counter(at_limit(1, 34.0));
  a.on_green_end(140.0);
  EXPECT_FALSE(a.in_green());
  a.on_counter({2, 0, 150.0, kSl, 2.5});
  EXPECT_FALSE(a.label(2).has_value());
  EXPECT_EQ(a.label(1), Label::pass);  // labels of this cycle stay readable until the next green
  EXPECT_EQ(a.next_green_start_s(), 190.0);
  EXPECT_EQ(a.residual_to_next_green_s(150.0), 40.0);  // cycLen - T_count = 90 - 50
  EXPECT_EQ(a.history().size(), 1u);
}

TEST(AlgorithmA, GreenStartClearsRecordsAndAdvancesCycle) {
  AlgorithmA a(table1_phase());
  EXPECT_EQ(a.cycle(), -1);
  a.on_green_start(kGreenStart);
  EXPECT_EQ(a.cycle(), 0);
  a.on_counter(at_limit(1, 40.0));
  a.on_green_end(139.0);
  a.on_green_start(190.0);
  EXPECT_EQ(a.cycle(), 1);
  EXPECT_TRUE(a.in_green());
  EXPECT_FALSE(a.label(1).has_value());
  EXPECT_EQ(a.green_estimate_s(), 39.0);
  a.on_counter({2, 1, 190.0 + 24.0, kSl, 2.5});
  EXPECT_EQ(a.t_est_s(2), 34.0);
  EXPECT_EQ(a.history().back().cycle, 1);
  a.on_green_start(280.0, 7);
  EXPECT_EQ(a.cycle(), 7);
  a.on_green_start(370.0);
  EXPECT_EQ(a.cycle(), 8);
}

TEST(AlgorithmA, RejectsBadInput) {
  AlgorithmA a = started();
  EXPECT_THROW(a.on_counter({1, 5, 120.0, kSl, 2.5}), std::out_of_range);
  ActuatedPhase dup = table1_phase();
  dup.approaches[1].approach = 0;
  EXPECT_THROW(AlgorithmA{dup}, std::invalid_argument);
  ActuatedPhase bad = table1_phase();
  bad.gap.max_dur_s = 30.0;
  EXPECT_FALSE(validate(bad).empty());
  EXPECT_TRUE(validate(table1_phase()).empty());
}

TEST(AlgorithmA, ActuatorToStoplineIsWholeSeconds) {
  EXPECT_EQ(actuator_to_stopline_s({0, 0.0, 75.0, 12.5}), 6.0);  // exact quotient stays 6
  EXPECT_EQ(actuator_to_stopline_s({0, 0.0, 84.0, 12.5}), 7.0);
  EXPECT_EQ(actuator_to_stopline_s({0, 0.0, 83.0, 13.89}), 6.0);
  EXPECT_EQ(actuator_to_stopline_s({0, 0.0, 40.0, 13.89}), 3.0);
}

TEST(AlgorithmATravelTime, AccelerateThenCruise) {
  // 3 s from 5 to 12.5 m/s over 26.25 m, then 98.75 m at 12.5 m/s = 7.9 s.
  EXPECT_NEAR(travel_time_s(125.0, 5.0, 12.5, 2.5), 10.9, 1e-12);
  EXPECT_EQ(travel_time_s(125.0, 0.0, 12.5, 2.5), 12.5);
}

TEST(AlgorithmATravelTime, PureAccelerationWhenTheDistanceIsShort) {
  EXPECT_NEAR(travel_time_s(10.0, 0.0, 12.5, 2.5), std::sqrt(8.0), 1e-12);                 // 10 = 1.25 t^2
  EXPECT_NEAR(travel_time_s(10.0, 5.0, 12.5, 2.5), (std::sqrt(75.0) - 5.0) / 2.5, 1e-12);  // 10 = 5t + 1.25 t^2
  // The paper's formula alone would give (7.5 / 2.5) + (10 - 26.25) / 12.5 = 1.7 s, too early.
  EXPECT_GT(travel_time_s(10.0, 5.0, 12.5, 2.5), 1.4);
  EXPECT_LT(travel_time_s(10.0, 5.0, 12.5, 2.5), 1.5);
}

TEST(AlgorithmATravelTime, ContinuousAtTheBoundaryAndMonotone) {
  const double boundary_m = (12.5 * 12.5 - 5.0 * 5.0) / (2.0 * 2.5);  // 26.25 m
  EXPECT_NEAR(travel_time_s(boundary_m, 5.0, 12.5, 2.5), 3.0, 1e-12);
  EXPECT_NEAR(travel_time_s(boundary_m - 1e-9, 5.0, 12.5, 2.5), 3.0, 1e-9);
  EXPECT_NEAR(travel_time_s(boundary_m + 1e-9, 5.0, 12.5, 2.5), 3.0, 1e-9);
  for (double v : {0.0, 3.0, 9.0, 12.0}) {
    double previous = 0.0;
    for (double d = 0.0; d <= 200.0; d += 0.25) {
      const double t = travel_time_s(d, v, 12.5, 2.5);
      EXPECT_GE(t, previous) << "v " << v << " d " << d;
      EXPECT_GE(t, d / 12.5 - 1e-12) << "never faster than the limit";
      previous = t;
    }
  }
}

TEST(AlgorithmATravelTime, AtOrAboveTheLimit) {
  EXPECT_EQ(travel_time_s(125.0, 12.5, 12.5, 2.5), 10.0);
  EXPECT_EQ(travel_time_s(150.0, 15.0, 12.5, 2.5), 10.0);  // keeps its own speed
  EXPECT_EQ(travel_time_s(150.0, 15.0, 12.5, 2.5, OverspeedTravel::speed_limit), 12.0);
  EXPECT_EQ(travel_time_s(0.0, 5.0, 12.5, 2.5), 0.0);
  EXPECT_THROW(travel_time_s(10.0, 5.0, 12.5, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sasim::predictor
