// sw::math against long double (x87 extended precision on this build, 11 more bits than a
// double): the error of each function in units in the last place of the exact value, over
// random and hard arguments, and the special values of C99 Annex F.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "spacewalk/core/math.hpp"

namespace {

// |got − exact| in ulps of the exact value (rounded to double).
double ulps(double got, long double exact) {
  const double e = double(exact);
  if (e == 0) return got == 0 ? 0.0 : 1e300;
  int exp;
  std::frexp(e, &exp);
  const long double ulp = std::ldexp(1.0L, std::max(exp - 53, -1074));
  return double(std::fabs((long double)got - exact) / ulp);
}

template <class F, class G>
double worst_1d(F ours, G exact, double lo, double hi, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng);
    worst = std::max(worst, ulps(ours(x), exact((long double)x)));
  }
  return worst;
}

static_assert(LDBL_MANT_DIG >= 64, "the oracle needs extended precision");

TEST(CoreMath, SineAndCosineWithinOneUlp) {
  for (const auto& [lo, hi] : {std::pair{-0.8, 0.8}, {-7.0, 7.0}, {-1e3, 1e3}, {-1e6, 1e6}}) {
    EXPECT_LE(worst_1d(
                  sw::math::sin, [](long double x) { return sinl(x); }, lo, hi, 200000, 1),
              1.0)
        << lo << " " << hi;
    EXPECT_LE(worst_1d(
                  sw::math::cos, [](long double x) { return cosl(x); }, lo, hi, 200000, 2),
              1.0)
        << lo << " " << hi;
  }
  // Tiny and subnormal angles, and the doubles nearest multiples of π/2 (hardest to reduce).
  for (double x : {1e-300, 4.9e-324, -3e-20, 1e-8}) {
    EXPECT_EQ(sw::math::sin(x), x);
    EXPECT_EQ(sw::math::cos(x), 1.0);
  }
  for (int k = 1; k < 2000; ++k) {
    const double x = k * (long double)M_PI / 2;
    EXPECT_LE(ulps(sw::math::sin(x), sinl((long double)x)), 1.0) << x;
    EXPECT_LE(ulps(sw::math::cos(x), cosl((long double)x)), 1.0) << x;
  }
  // Doubles next to 3π/2 and 1000π/2: cos is tiny there, its bits all from the reduction.
  for (double near : {std::nextafter(3 * 0x1.921fb54442d18p+0, 0.0), 1000 * 0x1.921fb54442d18p+0})
    EXPECT_LE(ulps(sw::math::cos(near), cosl((long double)near)), 1.0) << near;
}

TEST(CoreMath, SineAndCosineSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(sw::math::sin(inf)));
  EXPECT_TRUE(std::isnan(sw::math::cos(-inf)));
  EXPECT_TRUE(std::isnan(sw::math::sin(NAN)));
  EXPECT_TRUE(std::signbit(sw::math::sin(-0.0)));
  EXPECT_EQ(sw::math::cos(-0.0), 1.0);
  // Beyond the reduced range the platform answers (still a sine).
  EXPECT_EQ(sw::math::sin(1e22), std::sin(1e22));
}

TEST(CoreMath, Atan2WithinTwoUlpInEveryOctant) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-40, 40);
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    const double y = std::ldexp(u(rng), e(rng)), x = std::ldexp(u(rng), e(rng));
    worst = std::max(worst, ulps(sw::math::atan2(y, x), atan2l(y, x)));
  }
  EXPECT_LE(worst, 2.0);
  // Ratios near the table's breakpoints k/16 and the series' end 7/64.
  for (int k = 1; k <= 16; ++k)
    for (double d : {-1e-3, -1e-9, 0.0, 1e-9, 1e-3}) {
      const double t = k / 16.0 + d;
      if (t > 1) continue;
      EXPECT_LE(ulps(sw::math::atan2(t, 1.0), atan2l(t, 1.0L)), 2.0) << t;
      EXPECT_LE(ulps(sw::math::atan2(1.0, t), atan2l(1.0L, t)), 2.0) << t;
    }
  for (double t : {7.0 / 64, std::nextafter(7.0 / 64, 0.0), 1e-5, 1e-300})
    EXPECT_LE(ulps(sw::math::atan2(t, 1.0), atan2l(t, 1.0L)), 2.0) << t;
}

TEST(CoreMath, Atan2SpecialValuesFollowAnnexF) {
  const double inf = std::numeric_limits<double>::infinity(), pi = M_PI;
  EXPECT_EQ(sw::math::atan2(0.0, 1.0), 0.0);
  EXPECT_TRUE(std::signbit(sw::math::atan2(-0.0, 1.0)));
  EXPECT_EQ(sw::math::atan2(0.0, -0.0), pi);
  EXPECT_EQ(sw::math::atan2(-0.0, -1.0), -pi);
  EXPECT_EQ(sw::math::atan2(0.0, 0.0), 0.0);
  EXPECT_EQ(sw::math::atan2(2.0, 0.0), pi / 2);
  EXPECT_EQ(sw::math::atan2(-2.0, -0.0), -pi / 2);
  EXPECT_EQ(sw::math::atan2(inf, inf), pi / 4);
  EXPECT_EQ(sw::math::atan2(-inf, -inf), -3 * pi / 4);
  EXPECT_EQ(sw::math::atan2(inf, 5.0), pi / 2);
  EXPECT_EQ(sw::math::atan2(5.0, -inf), pi);
  EXPECT_EQ(sw::math::atan2(-5.0, inf), -0.0);
  EXPECT_TRUE(std::isnan(sw::math::atan2(NAN, 1.0)));
  EXPECT_TRUE(std::isnan(sw::math::atan2(1.0, NAN)));
  // Exact quadrant angles come out as the nearest doubles.
  EXPECT_EQ(sw::math::atan2(1.0, 1.0), pi / 4);
  EXPECT_EQ(sw::math::atan2(1.0, -1.0), 3 * pi / 4);
}

TEST(CoreMath, AcosWithinTwoUlp) {
  EXPECT_LE(worst_1d(
                sw::math::acos, [](long double x) { return acosl(x); }, -1, 1, 300000, 4),
            2.0);
  for (double x : {1.0, std::nextafter(1.0, 0.0), 0.5, 0.0, -0.5, std::nextafter(-1.0, 0.0)})
    EXPECT_LE(ulps(sw::math::acos(x), acosl((long double)x)), 2.0) << x;
  EXPECT_EQ(sw::math::acos(1.0), 0.0);
  EXPECT_EQ(sw::math::acos(-1.0), M_PI);
  EXPECT_EQ(sw::math::acos(0.0), M_PI / 2);
  EXPECT_TRUE(std::isnan(sw::math::acos(1.0000000000000002)));
  EXPECT_TRUE(std::isnan(sw::math::acos(NAN)));
}

TEST(CoreMath, HypotWithinTwoUlpWithoutOverflow) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> e(-1070, 1020);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const int ex = e(rng);
    const double x = std::ldexp(u(rng), ex), y = std::ldexp(u(rng), ex + (i % 7) - 3);
    worst = std::max(worst, ulps(sw::math::hypot(x, y), hypotl(x, y)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(sw::math::hypot(3.0, 4.0), 5.0);
  EXPECT_EQ(sw::math::hypot(1e300, 1e300), double(hypotl(1e300, 1e300)));
  EXPECT_EQ(sw::math::hypot(-0.0, 0.0), 0.0);
  EXPECT_EQ(sw::math::hypot(INFINITY, NAN), INFINITY);
  EXPECT_TRUE(std::isnan(sw::math::hypot(NAN, 1.0)));
}

TEST(CoreMath, PowWithinItsBound) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> base(1e-3, 1e3), expo(-3, 3);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = base(rng), y = expo(rng);
    const double bound = 2 + 2 * std::fabs(y * std::log(x));
    worst = std::max(worst, ulps(sw::math::pow(x, y), powl(x, y)) / bound);
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_LE(ulps(sw::math::pow(2.0, 10.0), 1024.0L), 2 + 20 * std::log(2.0));
  EXPECT_LE(ulps(-sw::math::pow(-2.0, 3.0), 8.0L), 2 + 6 * std::log(2.0));
  EXPECT_GT(sw::math::pow(-2.0, 2.0), 0.0);
  EXPECT_TRUE(std::isnan(sw::math::pow(-2.0, 0.5)));
  EXPECT_EQ(sw::math::pow(NAN, 0.0), 1.0);
  EXPECT_EQ(sw::math::pow(0.0, -1.0), INFINITY);
  EXPECT_EQ(sw::math::pow(-0.0, -1.0), -INFINITY);
  EXPECT_EQ(sw::math::pow(0.5, INFINITY), 0.0);
  EXPECT_EQ(sw::math::pow(-1.0, INFINITY), 1.0);
  EXPECT_EQ(sw::math::pow(1e300, 2.0), INFINITY);
  EXPECT_EQ(sw::math::pow(1e-300, 2.0), 0.0);
}

}  // namespace
