#pragma once
/// \file suggest.hpp
/// "Did you mean" for a mistyped name: the closest of the known names by edit distance,
/// ignoring case.
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace sw {

/// Edit distance (insertions, deletions, substitutions, adjacent swaps) between a and b,
/// ignoring ASCII case.
/// \param a  one word
/// \param b  the other word
/// \return the number of edits that turn a into b (0 when they differ in case only)
inline int edit_distance(const std::string& a, const std::string& b) {
  auto lower = [](unsigned char c) { return std::tolower(c); };
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = int(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = int(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

/// The known name closest to `word` when it is close enough to be a typo (at most a third
/// of its letters wrong, at least one allowed); "" when none is.
/// \param word   the word a user typed (longer than 64 characters: never a typo)
/// \param known  the names that word could have meant
/// \return the nearest of `known` (the first one at a tie), or "" when none is close enough
inline std::string closest_name(const std::string& word, const std::vector<std::string>& known) {
  if (word.size() > 64) return "";
  const int allowed = std::max<int>(1, int(word.size()) / 3);
  std::string best;
  int best_d = allowed + 1;
  for (const auto& k : known) {
    const int dist = edit_distance(word, k);
    if (dist < best_d) best_d = dist, best = k;
  }
  return best;
}

}  // namespace sw
