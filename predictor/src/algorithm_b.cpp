#include "predictor/algorithm_b.h"

#include <cmath>
#include <stdexcept>

namespace sasim::predictor {

AlgorithmB::AlgorithmB(double min_dur_s, const std::vector<double>& prior_green_s, AlgorithmBOptions options)
    : AlgorithmB(
          min_dur_s,
          [&] {
            std::vector<WeightedGreen> atoms;
            atoms.reserve(prior_green_s.size());
            for (double g : prior_green_s) atoms.push_back({g, 1.0});
            return atoms;
          }(),
          options) {}

AlgorithmB AlgorithmB::from_distribution(double min_dur_s, const std::vector<WeightedGreen>& prior,
                                         AlgorithmBOptions options) {
  return AlgorithmB(min_dur_s, prior, options);
}

AlgorithmB::AlgorithmB(double min_dur_s, const std::vector<WeightedGreen>& prior, AlgorithmBOptions options)
    : min_dur_s_(min_dur_s), options_(options) {
  if (!(options.eta >= 0.0 && options.eta <= 1.0)) throw std::invalid_argument("AlgorithmB: eta must be in [0, 1]");
  double prior_sum = 0.0;
  for (const WeightedGreen& w : prior) {
    if (!(w.weight >= 0.0) || !std::isfinite(w.green_s)) {
      throw std::invalid_argument("AlgorithmB: prior weights must be >= 0 and green lengths finite");
    }
    prior_sum += w.weight;
  }
  double scale = 1.0;
  if (options.prior_weight) {
    if (!(*options.prior_weight >= 0.0)) throw std::invalid_argument("AlgorithmB: prior_weight must be >= 0");
    scale = prior_sum > 0.0 ? *options.prior_weight / prior_sum : 0.0;
  }
  for (const WeightedGreen& w : prior) add(w.green_s, w.weight * scale);
}

void AlgorithmB::add(double green_s, double weight) {
  if (weight <= 0.0) return;  // a weightless atom would still be a candidate quantile
  weight_by_excess_s_[green_s - min_dur_s_] += weight;
  total_weight_ += weight;
}

void AlgorithmB::update(double green_length_s) {
  if (!std::isfinite(green_length_s)) throw std::invalid_argument("AlgorithmB::update: green length must be finite");
  add(green_length_s, 1.0);
  ++observations_;
}

double AlgorithmB::predict_green_s(double eta) const {
  if (!(eta >= 0.0 && eta <= 1.0)) throw std::invalid_argument("AlgorithmB: eta must be in [0, 1]");
  if (weight_by_excess_s_.empty()) return min_dur_s_;
  // Compare cumulative weight with eta * total, allowing for the rounding of that product, so
  // that with 10 equal atoms eta = 0.8 lands exactly on the 8th.
  const double target = eta * total_weight_ - 1e-12 * total_weight_;
  double cumulative = 0.0;
  for (const auto& [excess_s, weight] : weight_by_excess_s_) {
    cumulative += weight;
    if (cumulative >= target) return min_dur_s_ + excess_s;
  }
  return min_dur_s_ + weight_by_excess_s_.rbegin()->first;
}

double AlgorithmB::cdf(double excess_s) const {
  if (total_weight_ <= 0.0) return 0.0;
  double cumulative = 0.0;
  for (const auto& [x_s, weight] : weight_by_excess_s_) {
    if (x_s > excess_s) break;
    cumulative += weight;
  }
  return cumulative / total_weight_;
}

Label AlgorithmB::label(double distance_m, double speed_mps, double speed_limit_mps, double max_accel_mps2,
                        double green_start_s, double now_s, double eta) const {
  return full_speed_label(distance_m, speed_mps, speed_limit_mps, max_accel_mps2, green_start_s, predict_green_s(eta),
                          now_s);
}

}  // namespace sasim::predictor
