#pragma once
// The oracle: green lengths and crossing outcomes read back from a completed run. It is the upper
// bound the real predictors are measured against.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "predictor/label.h"

namespace sasim::predictor {

/// In which cycle's green a vehicle crossed the stop line in the reference run.
struct TrueCrossing {
  std::uint64_t vehicle = 0;  ///< vehicle key
  std::int64_t cycle = 0;     ///< cycle index of that green
};

/// Exact predictor for one actuated phase.
class OraclePredictor {
 public:
  /// `green_s_by_cycle[c]` is the realised green of cycle c; `crossings` has one entry per vehicle.
  /// Throws std::invalid_argument on a vehicle listed twice.
  explicit OraclePredictor(std::vector<double> green_s_by_cycle, const std::vector<TrueCrossing>& crossings = {});

  /// True green length of `cycle`; throws std::out_of_range for an unknown cycle.
  double green_s(std::int64_t cycle) const;
  /// Number of cycles with a known green.
  std::size_t cycle_count() const { return green_s_by_cycle_.size(); }
  /// PASS iff `stopline_arrival_s` is no later than the true end of the green of `cycle`.
  Label label_by_arrival(std::int64_t cycle, double green_start_s, double stopline_arrival_s) const;
  /// PASS iff the vehicle really crossed in the green of `cycle` or earlier; none for an unknown vehicle.
  std::optional<Label> label(std::uint64_t vehicle, std::int64_t cycle) const;
  /// The cycle in which the vehicle really crossed, if known.
  std::optional<std::int64_t> crossing_cycle(std::uint64_t vehicle) const;

 private:
  std::vector<double> green_s_by_cycle_;
  std::map<std::uint64_t, std::int64_t> cycle_by_vehicle_;
};

}  // namespace sasim::predictor
