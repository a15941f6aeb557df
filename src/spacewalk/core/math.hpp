#pragma once
/// \file math.hpp
/// The elementary functions the geometry layers use, computed the same to the last bit on every
/// platform: the command line (glibc) and the web page (musl under WebAssembly) build the same
/// shapes and walk the same paths, so `trace` writes the same bytes in both. Only IEEE-754
/// operations that are correctly rounded everywhere (+, −, ×, ÷, sqrt) are used, in a fixed
/// order; the build turns off floating-point contraction (no fused multiply–add).
///
/// Accuracy, checked against long double in tests/test_core_math.cpp: sin and cos within 1 ulp,
/// exp within 1 ulp, atan2, acos, hypot, sinh and cosh within 2 ulp, pow within 2 + 2|y ln x| ulp.
/// Special values (NaN, ±0, ±∞) follow C99 Annex F.

namespace sw::math {

/// \brief Sine of `x` radians.
/// \param x the angle; for |x| > 1.6e6 (2^20 π/2) the platform's std::sin answers, since the
///        reduction here keeps 152 bits of π/2 and a walk's angles never come near
/// \return sin x within 1 ulp
double sin(double x);

/// \brief Cosine of `x` radians (see sin for the range).
/// \param x the angle
/// \return cos x within 1 ulp
double cos(double x);

/// \brief The angle of the point (x, y) from the positive x axis, in [−π, π].
/// \param y the ordinate
/// \param x the abscissa
/// \return atan2(y, x) within 2 ulp
double atan2(double y, double x);

/// \brief Arc cosine.
/// \param x in [−1, 1] (NaN outside)
/// \return acos x in [0, π], within 2 ulp
double acos(double x);

/// \brief √(x² + y²) without overflow or underflow on the way.
/// \param x one leg
/// \param y the other
/// \return the hypotenuse within 2 ulp (∞ if either leg is infinite, even with a NaN)
double hypot(double x, double y);

/// \brief e raised to the power x.
/// \param x the exponent
/// \return e^x within 1 ulp (0 below −745.13, ∞ above 709.78)
double exp(double x);

/// \brief Hyperbolic sine.
/// \param x the argument
/// \return sinh x within 2 ulp
double sinh(double x);

/// \brief Hyperbolic cosine.
/// \param x the argument
/// \return cosh x within 2 ulp
double cosh(double x);

/// \brief x raised to the power y, for x > 0 (and the C99 special cases).
/// \param x the base
/// \param y the exponent
/// \return x^y within 2 + 2|y ln x| ulp
double pow(double x, double y);

}  // namespace sw::math
