// sin_cos against sinl and cosl (64-bit mantissa), in units in the last place of the double
// result: glibc documents at most 4 ulp for libmvec's functions and 1 ulp for sin and cos.
#include <gtest/gtest.h>

#include <cmath>

#include "model/sin_cos.hpp"

namespace biped9::model {
namespace {

// |x − exact| in ulp of the exact value rounded to double.
double ulp_error(double x, long double exact) {
  const double r = double(exact);
  const double ulp = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return double(std::abs((long double)x - exact) / ulp);
}

// The worst error of f over ±20 rad, every lane.
double worst_ulp(SinCos (*f)(const AngleLanes&)) {
  double worst = 0;
  for (int n = -20000; n < 20000; n += kNangles) {
    AngleLanes x;
    for (int i = 0; i < kNangles; ++i) x[i] = 1e-3 * (n + i) + 1e-7 * i;  // ±20 rad
    const SinCos sc = f(x);
    for (int i = 0; i < kNangles; ++i) {
      worst = std::max(worst, ulp_error(sc.sin[i], sinl((long double)x[i])));
      worst = std::max(worst, ulp_error(sc.cos[i], cosl((long double)x[i])));
    }
  }
  return worst;
}

TEST(SinCos, WithinFourUlp) {
  EXPECT_LE(worst_ulp(sin_cos), 4.0);
}  // 3.1 measured

TEST(SinCos, PortablePathWithinOneUlp) {
  EXPECT_LE(worst_ulp(sin_cos_scalar), 1.0);
}

}  // namespace
}  // namespace biped9::model
