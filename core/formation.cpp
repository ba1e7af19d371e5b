#include "core/formation.hpp"

#include <stdexcept>
#include <string>

#include "core/metrics.hpp"

namespace formsim {

std::size_t Formation::size() const { return offsets.size(); }

void validateFormation(const Formation& f) {
  const std::size_t n = f.offsets.size();
  if (!f.neighbors.empty() && f.neighbors.size() != n)
    throw std::invalid_argument("formation: " + std::to_string(f.neighbors.size()) + " neighbour lists for " +
                                std::to_string(n) + " robots (need one per robot, or none)");
  for (std::size_t i = 0; i < f.neighbors.size(); ++i) {
    const auto& J = f.neighbors[i];
    for (std::size_t k = 0; k < J.size(); ++k) {
      const int j = J[k];
      if (j < 0 || static_cast<std::size_t>(j) >= n)
        throw std::invalid_argument("formation: robot " + std::to_string(i) + " lists neighbour " + std::to_string(j) +
                                    ", out of range [0, " + std::to_string(n) + ")");
      if (static_cast<std::size_t>(j) == i)
        throw std::invalid_argument("formation: robot " + std::to_string(i) + " lists itself as a neighbour");
      for (std::size_t l = 0; l < k; ++l)
        if (J[l] == j)
          throw std::invalid_argument("formation: robot " + std::to_string(i) + " lists neighbour " +
                                      std::to_string(j) + " twice");
    }
  }
}

bool isConnected(const std::vector<std::vector<int>>& neighbors) {
  const std::size_t n = neighbors.size();
  if (n <= 1) return true;
  // Undirected adjacency (either direction counts), then a depth-first search from 0.
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j : neighbors[i]) {
      if (j < 0 || static_cast<std::size_t>(j) >= n) continue;
      adj[i].push_back(j);
      adj[static_cast<std::size_t>(j)].push_back(static_cast<int>(i));
    }
  std::vector<char> seen(n, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    for (int j : adj[static_cast<std::size_t>(k)])
      if (!seen[static_cast<std::size_t>(j)]) {
        seen[static_cast<std::size_t>(j)] = 1;
        ++count;
        stack.push_back(j);
      }
  }
  return count == n;
}

std::vector<Vec2> rotatedOffsets(const Formation& f, double angle) {
  std::vector<Vec2> out;
  out.reserve(f.offsets.size());
  for (const Vec2& o : f.offsets) out.push_back(rotate(o, angle));
  return out;
}

}  // namespace formsim
