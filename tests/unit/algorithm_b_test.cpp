#include <gtest/gtest.h>

#include <vector>

#include "predictor/algorithm_b.h"

namespace sasim::predictor {
namespace {

constexpr double kMinDur = 39.0;

// Excess over minDur: 0 0 1 2 3 4 6 7 9 9, so F(0) = 0.2, F(4) = 0.6, F(7) = 0.8, F(9) = 1.
const std::vector<double> kSample = {39.0, 39.0, 40.0, 41.0, 42.0, 43.0, 45.0, 46.0, 48.0, 48.0};

TEST(AlgorithmB, QuantilesOfAKnownSample) {
  const AlgorithmB b(kMinDur, kSample);
  EXPECT_EQ(b.predict_green_s(0.8), 46.0);  // F(7) = 0.8 exactly: the generalised inverse stops there
  EXPECT_EQ(b.predict_green_s(0.1), 39.0);
  EXPECT_EQ(b.predict_green_s(0.2), 39.0);
  EXPECT_EQ(b.predict_green_s(0.21), 40.0);
  EXPECT_EQ(b.predict_green_s(0.81), 48.0);
  EXPECT_EQ(b.predict_green_s(1.0), 48.0);
  EXPECT_EQ(b.predict_green_s(0.0), 39.0);
  EXPECT_DOUBLE_EQ(b.cdf(4.0), 0.6);
  EXPECT_DOUBLE_EQ(b.cdf(4.5), 0.6);
  EXPECT_DOUBLE_EQ(b.cdf(-1.0), 0.0);
  EXPECT_EQ(b.predict_green_s(), 46.0);  // default eta 0.8
  EXPECT_THROW(b.predict_green_s(1.5), std::invalid_argument);
}

TEST(AlgorithmB, PriorWeightDecidesHowFastObservationsTakeOver) {
  const std::vector<double> heavy_prior(10, 48.0);
  AlgorithmB as_samples(kMinDur, heavy_prior);  // 10 pseudo-observations
  AlgorithmBOptions light;
  light.prior_weight = 1.0;
  AlgorithmB as_one(kMinDur, heavy_prior, light);
  for (int k = 0; k < 5; ++k) {
    as_samples.update(39.0);
    as_one.update(39.0);
  }
  EXPECT_DOUBLE_EQ(as_samples.cdf(0.0), 5.0 / 15.0);
  EXPECT_EQ(as_samples.predict_green_s(0.8), 48.0);
  EXPECT_DOUBLE_EQ(as_one.cdf(0.0), 5.0 / 6.0);
  EXPECT_EQ(as_one.predict_green_s(0.8), 39.0);
  EXPECT_EQ(as_one.observation_count(), 5u);
  EXPECT_DOUBLE_EQ(as_one.total_weight(), 6.0);
}

TEST(AlgorithmB, UpdateMovesTheQuantile) {
  AlgorithmB b(kMinDur, {39.0});
  EXPECT_EQ(b.predict_green_s(0.8), 39.0);
  b.update(45.0);
  b.update(45.0);
  EXPECT_DOUBLE_EQ(b.cdf(0.0), 1.0 / 3.0);
  EXPECT_EQ(b.predict_green_s(0.8), 45.0);
  EXPECT_EQ(b.predict_green_s(0.1), 39.0);
}

TEST(AlgorithmB, DistributionPriorAndEmptyPrior) {
  AlgorithmBOptions four;
  four.prior_weight = 4.0;
  AlgorithmB b = AlgorithmB::from_distribution(kMinDur, {{39.0, 0.5}, {44.0, 0.5}}, four);
  EXPECT_DOUBLE_EQ(b.total_weight(), 4.0);
  EXPECT_EQ(b.predict_green_s(0.5), 39.0);
  EXPECT_EQ(b.predict_green_s(0.51), 44.0);
  b.update(48.0);  // 1 of 5 now at 9 s
  EXPECT_DOUBLE_EQ(b.cdf(5.0), 0.8);
  EXPECT_EQ(b.predict_green_s(0.81), 48.0);

  AlgorithmB empty(kMinDur, {});
  EXPECT_EQ(empty.predict_green_s(0.8), kMinDur);
  empty.update(42.0);
  EXPECT_EQ(empty.predict_green_s(0.1), 42.0);
  EXPECT_THROW(AlgorithmB::from_distribution(kMinDur, {{40.0, -1.0}}), std::invalid_argument);
}

TEST(AlgorithmB, PassIfTheStopLineIsReachedBeforeThePredictedEnd) {
  const AlgorithmB b(kMinDur, kSample);  // eta 0.8 -> 46 s, eta 0.1 -> 39 s
  // 100 m at the limit of 12.5 m/s takes 8 s; the green started at 100.
  EXPECT_EQ(b.label(100.0, 12.5, 12.5, 2.5, 100.0, 137.0, 0.8), Label::pass);  // 145 <= 146
  EXPECT_EQ(b.label(100.0, 12.5, 12.5, 2.5, 100.0, 138.0, 0.8), Label::pass);  // exactly at the end
  EXPECT_EQ(b.label(100.0, 12.5, 12.5, 2.5, 100.0, 139.0, 0.8), Label::wait);
  EXPECT_EQ(b.label(100.0, 12.5, 12.5, 2.5, 100.0, 137.0, 0.1), Label::wait);  // 145 > 139
  // From standstill the same 100 m takes 5 s + 68.75 / 12.5 = 10.5 s.
  EXPECT_EQ(full_speed_label(100.0, 0.0, 12.5, 2.5, 100.0, 46.0, 135.5), Label::pass);
  EXPECT_EQ(full_speed_label(100.0, 0.0, 12.5, 2.5, 100.0, 46.0, 135.6), Label::wait);
}

}  // namespace
}  // namespace sasim::predictor
