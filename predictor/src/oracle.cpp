#include "predictor/oracle.h"

#include <stdexcept>
#include <string>

namespace sasim::predictor {

OraclePredictor::OraclePredictor(std::vector<double> green_s_by_cycle, const std::vector<TrueCrossing>& crossings)
    : green_s_by_cycle_(std::move(green_s_by_cycle)) {
  for (const TrueCrossing& c : crossings) {
    if (!cycle_by_vehicle_.emplace(c.vehicle, c.cycle).second) {
      throw std::invalid_argument("OraclePredictor: vehicle " + std::to_string(c.vehicle) + " listed twice");
    }
  }
}

double OraclePredictor::green_s(std::int64_t cycle) const {
  if (cycle < 0 || static_cast<std::size_t>(cycle) >= green_s_by_cycle_.size()) {
    throw std::out_of_range("OraclePredictor: no green for cycle " + std::to_string(cycle));
  }
  return green_s_by_cycle_[static_cast<std::size_t>(cycle)];
}

Label OraclePredictor::label_by_arrival(std::int64_t cycle, double green_start_s, double stopline_arrival_s) const {
  return stopline_arrival_s <= green_start_s + green_s(cycle) ? Label::pass : Label::wait;
}

std::optional<Label> OraclePredictor::label(std::uint64_t vehicle, std::int64_t cycle) const {
  const auto it = cycle_by_vehicle_.find(vehicle);
  if (it == cycle_by_vehicle_.end()) return std::nullopt;
  return it->second <= cycle ? Label::pass : Label::wait;
}

std::optional<std::int64_t> OraclePredictor::crossing_cycle(std::uint64_t vehicle) const {
  const auto it = cycle_by_vehicle_.find(vehicle);
  if (it == cycle_by_vehicle_.end()) return std::nullopt;
  return it->second;
}

}  // namespace sasim::predictor
