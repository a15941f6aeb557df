// Maps of RP² (see projective.hpp).
#include <spacewalk/shapes/projective.hpp>

#include <spacewalk/core/math.hpp>

#include <cmath>
#include <complex>

namespace sw::shapes {

Vec4 projective_plane_point(const Vec3& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  return {y * z, x * z, x * y, x * x - y * y};
}

Vec projective_plane_projection(const Vec& p4, double alpha) {
  Vec out(3);
  out << p4[0], p4[2], sw::math::cos(alpha) * p4[1] + sw::math::sin(alpha) * p4[3];
  return out;
}

Vec3 boy_point(const Vec3& p_in) {
  using C = std::complex<double>;
  const Vec3 p = p_in.z() < 0 ? Vec3(-p_in) : p_in;
  const C w = C(p.x() / (1.0 + p.z()), p.y() / (1.0 + p.z()));
  const C w3 = w * w * w, w4 = w3 * w, w6 = w3 * w3;
  const C D = w6 + std::sqrt(5.0) * w3 - 1.0;
  // a / D by the textbook formula: the C++ libraries divide complex numbers each their own way,
  // and the web page builds this surface too (core/math.hpp).
  const double dd = D.real() * D.real() + D.imag() * D.imag();
  const auto over_d = [&](C a) {
    return C(a.real() * D.real() + a.imag() * D.imag(), a.imag() * D.real() - a.real() * D.imag()) /
           dd;
  };
  const double g1 = -1.5 * over_d(w * (1.0 - w4)).imag();
  const double g2 = -1.5 * over_d(w * (1.0 + w4)).real();
  const double g3 = over_d(1.0 + w6).imag() - 0.5;
  const double g = g1 * g1 + g2 * g2 + g3 * g3;
  return {g1 / g, g2 / g, g3 / g};
}

}  // namespace sw::shapes
