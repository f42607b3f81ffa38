// Result files print numbers with sim::io::fixed; it must give exactly printf's %.*f digits
// (ties, tiny and large values, every precision the writers use), so that speeding it up
// cannot change a byte of any output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "sim/io/results.h"

namespace sasim::sim::io {
namespace {

std::string printf_fixed(double x, int digits) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s.size() > 63) s.resize(63);  // the old 64-byte buffer
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

TEST(FixedFormat, MatchesPrintfDigitForDigit) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-12, 12);
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng) * std::pow(10.0, e(rng));
    const int digits = i % 10;
    ASSERT_EQ(fixed(x, digits), printf_fixed(x, digits)) << x << " at " << digits;
  }
  // Exact binary ties (printf rounds them to even), and values whose decimal tie is not exact.
  for (double x :
       {0.5, 1.5, 2.5, -2.5, 0.125, 0.375, 1.0625, 2.675, 1.005, 1e-7, 123456789.125, 0.0, -0.0, -1e-9, 1e22, 1e300})
    for (int digits = 0; digits <= 9; ++digits)
      EXPECT_EQ(fixed(x, digits), printf_fixed(x, digits)) << x << " at " << digits;
  for (double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(fixed(x, 3), printf_fixed(x, 3));
}

TEST(FixedFormat, NeverPrintsNegativeZero) {
  EXPECT_EQ(fixed(-0.0, 2), "0.00");
  EXPECT_EQ(fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(fixed(-0.01, 2), "-0.01");
}

}  // namespace
}  // namespace sasim::sim::io
