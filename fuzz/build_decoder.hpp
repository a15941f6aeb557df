#pragma once
/// \file build_decoder.hpp
/// Input layout of the fuzz_build target (also used by the replay test): arbitrary bytes
/// become raw MeshData that goes straight to SimplicialComplex::build.
#include <cstdint>
#include <cstring>
#include <limits>
#include <spacewalk/mesh/complex.hpp>

namespace sw::fuzz {

/// Bytes -> MeshData. byte 0: K = 1 + b%3; byte 1: N = K + b%6 (N = K allowed: build must
/// refuse or handle it); byte 2: number of vertices 1 + b%48; byte 3: coordinate mode
/// (even: one byte per coordinate on a half-integer grid, so coincident and collinear points
/// are common, with a few special values; odd: raw 8-byte doubles). The rest: simplex
/// indices, one byte each, b % (V+2) - 1 (so -1 and V, both out of range, occur).
inline MeshData decode_mesh(const uint8_t* p, size_t n) {
  MeshData m;
  if (n < 4) return m;
  m.K = 1 + p[0] % 3;
  m.N = m.K + p[1] % 6;
  const int nv = 1 + p[2] % 48;
  const bool raw = p[3] & 1;
  size_t i = 4;
  for (int c = 0; c < nv * m.N; ++c) {
    double x = 0;
    if (raw) {
      if (i + 8 > n) break;
      std::memcpy(&x, p + i, 8);
      i += 8;
    } else {
      if (i >= n) break;
      const uint8_t b = p[i++];
      switch (b) {
        case 0xFF:
          x = std::numeric_limits<double>::quiet_NaN();
          break;
        case 0xFE:
          x = std::numeric_limits<double>::infinity();
          break;
        case 0xFD:
          x = 1e300;
          break;
        case 0xFC:
          x = 1e-300;
          break;
        case 0xFB:
          x = -0.0;
          break;
        default:
          x = (int(b % 16) - 8) * 0.5;
      }
    }
    m.positions.push_back(x);
  }
  m.positions.resize(size_t(m.positions.size() / m.N) * m.N);
  const int v = m.num_vertices();
  for (; i + m.K + 1 <= n; i += m.K + 1)
    for (int k = 0; k <= m.K; ++k) m.simplices.push_back(int(p[i + k] % (v + 2)) - 1);
  return m;
}

}  // namespace sw::fuzz
