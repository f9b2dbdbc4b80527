// trace.csv numbers: io::appendNumber writes exactly what printf("%.10g") does
// (std::to_chars with precision 10), from the faster shortest round-trip digits.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "io/results_io.h"

namespace {

std::string slow(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  return std::string(buf, r.ptr);
}

std::string fast(double v) {
  std::string s;
  cl::io::appendNumber(s, v);
  return s;
}

}  // namespace

TEST(NumberFormat, EqualsTenSignificantDigitsOnEdgeCases) {
  for (double v : {0.0, -0.0, 1.0, -1.0, 100.0, 1e10, 9999999999.0, 99999999995.0, 1e-4, 1e-5, 0.00012345,
                   1.5e-5, 123456.7890123, 9.9999999995, 9.99999999949, 0.30000000000000004, 1e100, 1e-300, 5e-324,
                   1.7976931348623157e308, 1.0000000005, 1.00000000050001, 2.0000000015, 0.037000000000000005,
                   101.34200000000001, 62.0, -0.0311126983722, HUGE_VAL, -HUGE_VAL, std::nan("")})
    EXPECT_EQ(fast(v), slow(v)) << v;
}

TEST(NumberFormat, EqualsTenSignificantDigitsOnAMillionValues) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> ex(-12, 14);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 1000000; ++i) {
    double v;
    switch (i % 4) {
      case 0: v = mant(rng) * std::pow(10.0, ex(rng)); break;
      case 1: v = static_cast<double>(i) * 1e-3; break;  // sample times
      case 2: {  // 11-digit decimal ties and their neighbours
        const double t = (std::floor(std::fabs(mant(rng)) * 1e9) + 0.5) * 1e-9;
        v = std::nextafter(t, (i & 8) ? HUGE_VAL : -HUGE_VAL);
        if (i & 16) v = t;
        break;
      }
      default: {
        const std::uint64_t b = bits(rng);
        std::memcpy(&v, &b, sizeof v);
        if (!std::isfinite(v)) v = 1.0;
      }
    }
    ASSERT_EQ(fast(v), slow(v)) << std::hexfloat << v;
  }
}
