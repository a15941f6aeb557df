#include "spacewalk/core/math.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

// Range reduction by a four-part π/2 and Taylor polynomials evaluated by Horner's rule: every
// step an IEEE operation, so glibc and musl builds agree to the bit (the constants are the
// double-rounded values of the exact ones, written as hexadecimal literals).
namespace sw::math {
namespace {

// π/2 in four parts: the first three of 33 bits, so k × part is exact for |k| < 2^20.
constexpr double kPio2_1 = 0x1.921fb544p+0;
constexpr double kPio2_2 = 0x1.0b4611a6p-34;
constexpr double kPio2_3 = 0x1.3198a2ep-69;
constexpr double kPio2_4 = 0x1.b839a252049c1p-104;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kPio4 = 0x1.921fb54442d18p-1;
constexpr double kPio2Hi = 0x1.921fb54442d18p+0, kPio2Lo = 0x1.1a62633145c07p-54;
constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
constexpr double kReduceMax = 0x1p20 * 0x1.921fb54442d18p+0;
// ln 2: a 32-bit head (e × head exact for |e| < 2^21) and the rest.
constexpr double kLn2Hi = 0x1.62e42feep-1, kLn2Lo = 0x1.a39ef35793c76p-33;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;

// atan(k/16), k = 0…16, as head + tail (the tail the rounding error of the head).
constexpr double kAtanHi[17] = {0.0,
                                0x1.ff55bb72cfdeap-5,
                                0x1.fd5ba9aac2f6ep-4,
                                0x1.7b97b4bce5b02p-3,
                                0x1.f5b75f92c80ddp-3,
                                0x1.362773707ebccp-2,
                                0x1.6f61941e4def1p-2,
                                0x1.a64eec3cc23fdp-2,
                                0x1.dac670561bb4fp-2,
                                0x1.0657e94db30d0p-1,
                                0x1.1e00babdefeb4p-1,
                                0x1.345f01cce37bbp-1,
                                0x1.4978fa3269ee1p-1,
                                0x1.5d58987169b18p-1,
                                0x1.700a7c5784634p-1,
                                0x1.819d0b7158a4dp-1,
                                0x1.921fb54442d18p-1};
constexpr double kAtanLo[17] = {0.0,
                                -0x1.c934d86d23f1dp-60,
                                -0x1.cd37686760c17p-59,
                                0x1.347b0b4f881cap-58,
                                0x1.8ab6e3cf7afbdp-57,
                                -0x1.963a544b672d8p-57,
                                -0x1.c63aae6f6e918p-56,
                                -0x1.24dec1b50b7ffp-56,
                                0x1.a2b7f222f65e2p-56,
                                -0x1.d5b495f6349e6p-56,
                                -0x1.928df287a668fp-58,
                                0x1.1021137c71102p-55,
                                0x1.2419a87f2a458p-56,
                                0x1.0028e4bc5e7cap-57,
                                -0x1.8c34d25aadef6p-56,
                                -0x1.bf76229d3b917p-56,
                                0x1.1a62633145c07p-55};

// Taylor coefficients, lowest first (sin and sinh: from x³/3!, cos: from x⁴/4!, atan: from x³/3,
// exp: from x²/2!, 2 atanh: from x³/3); each the correctly rounded 1.0 / n.
constexpr double kSin[] = {
    -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
    -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
constexpr double kCos[] = {
    1.0 / 24,        -1.0 / 720,         1.0 / 40320,          -1.0 / 3628800,
    1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000, -1.0 / 6402373705728000};
constexpr double kAtanSeries[] = {-1.0 / 3, 1.0 / 5,   -1.0 / 7, 1.0 / 9,   -1.0 / 11,
                                  1.0 / 13, -1.0 / 15, 1.0 / 17, -1.0 / 19, 1.0 / 21};
constexpr double kAtanNear[] = {-1.0 / 3, 1.0 / 5, -1.0 / 7, 1.0 / 9, -1.0 / 11, 1.0 / 13};
constexpr double kExp[] = {1.0 / 2,          1.0 / 6,        1.0 / 24,        1.0 / 120,
                           1.0 / 720,        1.0 / 5040,     1.0 / 40320,     1.0 / 362880,
                           1.0 / 3628800,    1.0 / 39916800, 1.0 / 479001600, 1.0 / 6227020800,
                           1.0 / 87178291200};
constexpr double kSinh[] = {1.0 / 6,        1.0 / 120,        1.0 / 5040,         1.0 / 362880,
                            1.0 / 39916800, 1.0 / 6227020800, 1.0 / 1307674368000};
constexpr double kLog[] = {1.0 / 3,  1.0 / 5,  1.0 / 7,  1.0 / 9,  1.0 / 11, 1.0 / 13,
                           1.0 / 15, 1.0 / 17, 1.0 / 19, 1.0 / 21, 1.0 / 23};

// c[0] + z (c[1] + z (c[2] + …)) by Horner's rule, in this order on every platform.
template <std::size_t N>
inline double horner(double z, const double (&c)[N]) {
  double p = c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) p = c[i] + z * p;
  return p;
}

// a + b = s + err exactly (Knuth's two-sum, no ordering needed).
inline void two_sum(double a, double b, double& s, double& err) {
  s = a + b;
  const double bb = s - a;
  err = (a - (s - bb)) + (b - bb);
}

// x = k π/2 + (hi + lo), |hi + lo| ≤ about π/4; the quadrant is k mod 4.
struct Reduced {
  double hi, lo;
  int quadrant;
};

Reduced reduce(double x) {
  if (std::fabs(x) <= kPio4) return {x, 0.0, 0};
  const double k = std::nearbyint(x * kTwoOverPi);
  const double a = x - k * kPio2_1;  // exact: k π/2 is within π/4 of x
  double h, l, l2;
  two_sum(a, -k * kPio2_2, h, l);
  two_sum(h, -k * kPio2_3, h, l2);
  l = (l + l2) - k * kPio2_4;
  const double hi = h + l;
  return {hi, (h - hi) + l, int(static_cast<std::int64_t>(k) & 3)};
}

// sin(hi + lo) for |hi| ≤ π/4 + ε: hi + hi³(−1/3! + hi²/5! − …) + lo cos hi.
double sin_kernel(double hi, double lo) {
  const double z = hi * hi;
  const double p = horner(z, kSin);
  return hi + (lo * (1.0 - 0.5 * z) + (hi * z) * p);
}

// cos(hi + lo) = 1 − hi²/2 + hi⁴(1/4! − …) − lo hi, the rounding of 1 − hi²/2 recovered.
double cos_kernel(double hi, double lo) {
  const double z = hi * hi;
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double q = z * z * horner(z, kCos);
  return w + (((1.0 - w) - hz) + (q - hi * lo));
}

// atan t for 0 ≤ t ≤ 1: its series below 7/64, else atan(k/16) + atan((t − k/16)/(1 + t k/16))
// with the second argument within 1/32.
double atan01(double t) {
  if (t < 7.0 / 64) {
    const double w = t * t;
    const double p = horner(w, kAtanSeries);
    return t + (t * w) * p;
  }
  const int k = int(std::nearbyint(16.0 * t));
  const double c = k / 16.0;
  const double u = (t - c) / (1.0 + t * c);
  const double w = u * u;
  const double p = horner(w, kAtanNear);
  return kAtanHi[k] + (kAtanLo[k] + (u + (u * w) * p));
}

// e^v for finite v, reduced by k ln 2.
double exp_(double v) {
  if (v > 709.782712893384) return HUGE_VAL;
  if (v < -745.1332191019412) return 0.0;
  const double k = std::nearbyint(v * kInvLn2);
  const double r = (v - k * kLn2Hi) - k * kLn2Lo;
  const double p = horner(r, kExp);
  const double e = 1.0 + (r + (r * r) * p);
  // Two steps, so a result near the subnormal range scales without an overflow on the way.
  const int ki = int(k);
  return std::ldexp(std::ldexp(e, ki / 2), ki - ki / 2);
}

// ln x for finite x > 0: x = m 2^e with m in [√½, √2), ln m = 2 atanh((m − 1)/(m + 1)).
double log_(double x) {
  int e;
  double m = std::frexp(x, &e);  // m in [½, 1)
  if (m < 0x1.6a09e667f3bcdp-1) {
    m *= 2;
    --e;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double w = s * s;
  const double p = horner(w, kLog);
  const double lm = 2.0 * s + (2.0 * s * w) * p;
  return e * kLn2Hi + (lm + e * kLn2Lo);
}

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return x - x;
  if (std::fabs(x) < 0x1p-27) return x;  // x³/6 is below half an ulp; keeps −0
  if (std::fabs(x) > kReduceMax) return std::sin(x);
  const Reduced r = reduce(x);
  switch (r.quadrant) {
    case 0:
      return sin_kernel(r.hi, r.lo);
    case 1:
      return cos_kernel(r.hi, r.lo);
    case 2:
      return -sin_kernel(r.hi, r.lo);
    default:
      return -cos_kernel(r.hi, r.lo);
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return x - x;
  if (std::fabs(x) > kReduceMax) return std::cos(x);
  const Reduced r = reduce(x);
  switch (r.quadrant) {
    case 0:
      return cos_kernel(r.hi, r.lo);
    case 1:
      return -sin_kernel(r.hi, r.lo);
    case 2:
      return -cos_kernel(r.hi, r.lo);
    default:
      return sin_kernel(r.hi, r.lo);
  }
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ax = std::fabs(x), ay = std::fabs(y);
  double a;
  if (std::isinf(ax) && std::isinf(ay)) {
    a = x > 0 ? kPio4 : 3 * kPio4;
  } else if (ay == 0 || std::isinf(ax)) {
    a = std::signbit(x) ? kPiHi : 0.0;
  } else if (ax == 0 || std::isinf(ay)) {
    a = kPio2Hi;
  } else {
    if (ay <= ax) {
      a = atan01(ay / ax);
    } else {
      a = kPio2Hi - (atan01(ax / ay) - kPio2Lo);
    }
    if (x < 0) a = kPiHi - (a - kPiLo);
  }
  return std::copysign(a, y);
}

double acos(double x) {
  if (!(std::fabs(x) <= 1.0)) return (x - x) / (x - x);  // NaN, also for ±∞
  return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

double hypot(double x, double y) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  if (std::isinf(ax) || std::isinf(ay)) return HUGE_VAL;
  if (std::isnan(ax) || std::isnan(ay)) return ax + ay;
  const double big = ax < ay ? ay : ax, small = ax < ay ? ax : ay;
  // Scaled by a power of two (exact) where a square would overflow or lose its bits.
  double scale = 1.0;
  if (big > 0x1p500) scale = 0x1p-600;
  if (big < 0x1p-500) scale = 0x1p600;
  const double b = big * scale, s = small * scale;
  return std::sqrt(b * b + s * s) / scale;
}

double exp(double x) {
  if (std::isnan(x)) return x;
  return exp_(x);
}

double sinh(double x) {
  const double ax = std::fabs(x);
  if (!(ax < 0.5)) {  // also ±∞ and NaN
    const double e = exp(ax);
    return std::copysign(ax > 710 ? e : 0.5 * (e - 1.0 / e), x);
  }
  const double w = x * x;  // x + x³/3! + …, whose terms fall by 24 at least
  return x + (x * w) * horner(w, kSinh);
}

double cosh(double x) {
  const double ax = std::fabs(x);
  if (std::isnan(x)) return x;
  const double e = exp(ax);
  return ax > 710 ? e : 0.5 * (e + 1.0 / e);
}

double pow(double x, double y) {
  if (y == 0 || x == 1) return 1.0;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  if (x < 0) {
    if (std::isinf(x) || std::isinf(y) || std::nearbyint(y) != y) {
      if (std::isinf(y)) return pow(-x, y);
      if (std::isinf(x)) {
        const bool odd = std::fmod(y, 2.0) == 1.0 || std::fmod(y, 2.0) == -1.0;
        const double m = y > 0 ? HUGE_VAL : 0.0;
        return odd ? -m : m;
      }
      return (x - x) / (x - x);  // a negative base to a fractional power
    }
    const double m = pow(-x, y);
    return std::fmod(y, 2.0) != 0 ? -m : m;
  }
  if (x == 0) {
    const bool odd = std::fmod(y, 2.0) == 1.0 || std::fmod(y, 2.0) == -1.0;
    if (y > 0) return odd ? x : 0.0;
    return odd ? std::copysign(HUGE_VAL, x) : HUGE_VAL;
  }
  if (std::isinf(y)) return (x > 1) == (y > 0) ? HUGE_VAL : 0.0;
  if (std::isinf(x)) return y > 0 ? HUGE_VAL : 0.0;
  return exp_(y * log_(x));
}

}  // namespace sw::math
