#pragma once
// Algorithm B, the statistical baseline (Sun, Shen, Moura 2018, as used by Burov et al.): the
// green is predicted as minDur + F^-1(eta), with F the empirical CDF of past (green - minDur).
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "predictor/kinematics.h"
#include "predictor/label.h"

namespace sasim::predictor {

/// One atom of a prior: a green length and its weight (a count, or a probability).
struct WeightedGreen {
  double green_s = 0;   ///< a past or plausible green length
  double weight = 1.0;  ///< non-negative; relative to the other atoms of the prior
};

/// How Algorithm B weighs its prior and which reliability level it uses by default.
struct AlgorithmBOptions {
  double eta = 0.8;  ///< reliability level used by predict_green_s() without an argument
  /// Total number of pseudo-observations the prior counts for (its atoms rescaled to this sum);
  /// unset: the weights as given, so a list of samples counts one observation per sample.
  std::optional<double> prior_weight;
};

/// Empirical-CDF green predictor for one actuated phase; each observed green counts 1.
class AlgorithmB {
 public:
  /// Prior from past green lengths, one pseudo-observation each unless prior_weight says otherwise.
  AlgorithmB(double min_dur_s, const std::vector<double>& prior_green_s, AlgorithmBOptions options = {});
  /// Prior from a discrete distribution (weights need not sum to 1; see prior_weight).
  static AlgorithmB from_distribution(double min_dur_s, const std::vector<WeightedGreen>& prior,
                                      AlgorithmBOptions options = {});

  /// A green of `green_length_s` has ended: one more observation.
  void update(double green_length_s);
  /// minDur + inf{x : F(x) >= eta}; eta in [0, 1], eta = 0 gives the smallest atom; minDur when F is empty.
  double predict_green_s(double eta) const;
  /// predict_green_s at the configured eta.
  double predict_green_s() const { return predict_green_s(options_.eta); }
  /// F(x): weight of atoms with (green - minDur) <= excess_s over the total; 0 when empty.
  double cdf(double excess_s) const;
  /// PASS iff at full speed the vehicle reaches the stop line by green_start_s + predict_green_s(eta).
  Label label(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2, double green_start_s,
              double now_s, double eta) const;
  /// Observed greens so far (the prior excluded).
  std::size_t observation_count() const { return observations_; }
  /// Prior weight plus observations.
  double total_weight() const { return total_weight_; }
  double min_dur_s() const { return min_dur_s_; }

 private:
  AlgorithmB(double min_dur_s, const std::vector<WeightedGreen>& prior, AlgorithmBOptions options);
  void add(double green_s, double weight);

  double min_dur_s_ = 0;
  AlgorithmBOptions options_;
  std::map<double, double> weight_by_excess_s_;  // ordered atoms of F
  double total_weight_ = 0;
  std::size_t observations_ = 0;
};

}  // namespace sasim::predictor
