#include <gtest/gtest.h>

#include <vector>

#include "predictor/algorithm_a.h"
#include "predictor/oracle.h"
#include "sim/time_gap_rule.h"

namespace sasim::predictor {
namespace {

TEST(Oracle, ReturnsTheTrueGreens) {
  const OraclePredictor o({39.0, 44.0, 48.0});
  EXPECT_EQ(o.cycle_count(), 3u);
  EXPECT_EQ(o.green_s(1), 44.0);
  EXPECT_THROW(o.green_s(3), std::out_of_range);
  EXPECT_THROW(o.green_s(-1), std::out_of_range);
}

TEST(Oracle, LabelsByArrivalAgainstTheTrueEnd) {
  const OraclePredictor o({39.0, 44.0, 48.0});
  // Cycle 1 started at 190 and ended at 234.
  EXPECT_EQ(o.label_by_arrival(1, 190.0, 234.0), Label::pass);
  EXPECT_EQ(o.label_by_arrival(1, 190.0, 234.01), Label::wait);
  EXPECT_EQ(o.label_by_arrival(2, 280.0, 234.01), Label::pass);
}

TEST(Oracle, LabelsByTheTrueCrossingCycle) {
  const OraclePredictor o({39.0, 44.0, 48.0}, {{7, 2}, {8, 1}});
  EXPECT_EQ(o.label(7, 1), Label::wait);
  EXPECT_EQ(o.label(7, 2), Label::pass);
  EXPECT_EQ(o.label(8, 1), Label::pass);
  EXPECT_FALSE(o.label(9, 1).has_value());
  EXPECT_EQ(o.crossing_cycle(8), 1);
  EXPECT_THROW(OraclePredictor({39.0}, {{7, 0}, {7, 1}}), std::invalid_argument);
}

// When Algorithm A's estimates are exact, it reproduces the controller's green and the oracle's
// labels: the same rule decides both.
TEST(Oracle, AlgorithmAWithExactEstimatesAgreesWithTheOracle) {
  ActuatedPhase spec;
  spec.gap = sim::TimeGapParams{39.0, 48.0, 3.0, sim::GreenEndRule::last_vehicle_clears};
  spec.approaches = {{0, 125.0, 75.0, 12.5}, {1, 125.0, 50.0, 12.5}};  // T_a-i 6 s and 4 s
  const double tai_s[] = {6.0, 4.0};
  struct Arrival {
    std::uint64_t vehicle;
    int approach;
    double actuator_s;  // true actuator time since green start
  };
  const std::vector<std::vector<Arrival>> cycles = {
      {{1, 0, 12.0}, {2, 1, 30.0}, {3, 0, 32.5}},                                  // below thresholds
      {{4, 0, 33.5}, {5, 1, 35.5}, {6, 0, 37.0}, {7, 1, 41.0}, {8, 0, 45.0}},      // gap-out
      {{9, 0, 34.0}, {10, 0, 36.5}, {11, 1, 39.0}, {12, 0, 41.5}, {13, 1, 44.5}},  // max-out
      {{14, 0, 36.5}, {15, 1, 37.0}},  // 14 misses its window [33, 36]; 15 is inside [35, 38]
  };
  const double cycle_s = spec.cycle_s;
  std::vector<double> true_green_s;
  for (const auto& arrivals : cycles) {
    std::vector<sim::Actuation> xs;
    for (const Arrival& a : arrivals) xs.push_back({a.actuator_s, tai_s[a.approach]});
    true_green_s.push_back(sim::replay_time_gap_chain(xs, spec.gap).green_s);
  }
  EXPECT_EQ(true_green_s, (std::vector<double>{39.0, 43.0, 48.0, 41.0}));
  const OraclePredictor oracle(true_green_s);

  AlgorithmA a(spec);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const double start_s = 1000.0 + cycle_s * static_cast<double>(c);
    a.on_green_start(start_s);
    for (const Arrival& arr : cycles[c]) {
      a.on_counter({arr.vehicle, arr.approach, start_s + arr.actuator_s - 10.0, 12.5, 2.5});  // 10 s at SL
    }
    EXPECT_EQ(a.green_estimate_s(), oracle.green_s(a.cycle())) << "cycle " << c;
    for (const Arrival& arr : cycles[c]) {
      const double stopline_s = start_s + arr.actuator_s + tai_s[arr.approach];
      EXPECT_EQ(a.label(arr.vehicle), oracle.label_by_arrival(a.cycle(), start_s, stopline_s))
          << "vehicle " << arr.vehicle;
    }
    a.on_green_end(start_s + oracle.green_s(a.cycle()));
  }
}

}  // namespace
}  // namespace sasim::predictor
