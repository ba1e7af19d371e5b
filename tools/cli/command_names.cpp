#include "cli/command_names.hpp"

#include <algorithm>

namespace formsim::cli {

int editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance of a[0..i) to b[0..j).
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string nearestName(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  int best_d = 0;
  for (const std::string& k : known) {
    const int dist = editDistance(name, k);
    const int shorter = static_cast<int>(std::min(name.size(), k.size()));
    if (dist > 2 || dist >= shorter) continue;
    if (best.empty() || dist < best_d) {
      best = k;
      best_d = dist;
    }
  }
  return best;
}

}  // namespace formsim::cli
