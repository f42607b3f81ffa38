#include "sim/rng.h"

#include <cmath>

namespace sasim::sim {

double round_decimal(double x, int digits) {
  const double p = std::pow(10, digits);
  const double x2 = x * p;
  return (x2 < 0 ? std::ceil(x2 - 0.5) : std::floor(x2 + 0.5)) / p;
}

}  // namespace sasim::sim
