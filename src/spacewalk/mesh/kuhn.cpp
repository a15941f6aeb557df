#include <spacewalk/mesh/kuhn.hpp>

namespace sw {

void kuhn_tetrahedra(const Index c[8], std::vector<Index>& out) {
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  static constexpr bool kOdd[6] = {false, true, true, false, false, true};
  for (int i = 0; i < 6; ++i) {
    const auto& p = kPerm[i];
    const int b1 = 1 << p[0], b2 = b1 | (1 << p[1]);
    // The Kuhn simplex of permutation π has orientation sign(π): swap two vertices of the odd
    // ones so all six share the orientation of the axes.
    if (kOdd[i])
      out.insert(out.end(), {c[0], c[b2], c[b1], c[7]});
    else
      out.insert(out.end(), {c[0], c[b1], c[b2], c[7]});
  }
}

}  // namespace sw
