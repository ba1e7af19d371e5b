#include "core/formation_graph.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace formsim {

std::vector<Edge> edgesFromFormation(const Formation& f) {
  validateFormation(f);
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < f.neighbors.size(); ++i)
    for (int j : f.neighbors[i]) {
      const double d = (f.offsets[i] - f.offsets[static_cast<std::size_t>(j)]).norm();
      if (!(d > 0.0))
        throw std::invalid_argument("formation: robots " + std::to_string(i) + " and " + std::to_string(j) +
                                    " are neighbours with coincident offsets (desired distance 0)");
      edges.push_back(Edge{static_cast<int>(i), j, d});
    }
  return edges;
}

FormationGraph makeFormationGraph(int n, const std::vector<Edge>& edges) {
  if (n < 0) throw std::invalid_argument("formation graph: negative robot count");
  std::vector<std::vector<const Edge*>> out(static_cast<std::size_t>(n));
  std::set<std::pair<int, int>> seen;
  for (const Edge& e : edges) {
    if (e.i < 0 || e.i >= n || e.j < 0 || e.j >= n)
      throw std::invalid_argument("formation graph: edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                  ") out of range for " + std::to_string(n) + " robots");
    if (e.i == e.j) throw std::invalid_argument("formation graph: self-loop at robot " + std::to_string(e.i));
    if (!(e.distance > 0.0) || !std::isfinite(e.distance))
      throw std::invalid_argument("formation graph: edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                  ") needs a finite distance > 0, got " + std::to_string(e.distance));
    if (!seen.insert({e.i, e.j}).second)
      throw std::invalid_argument("formation graph: edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                  ") given twice");
    out[static_cast<std::size_t>(e.i)].push_back(&e);
  }
  FormationGraph g;
  g.n = n;
  for (const auto& l : out) g.degree = std::max(g.degree, static_cast<int>(l.size()));
  // v_∞ padding: −1 in C, the placeholder b = NaN in D (ch. 4).
  g.C = Eigen::MatrixXi::Constant(g.degree, n, -1);
  g.D = Eigen::MatrixXd::Constant(g.degree, n, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k < out[static_cast<std::size_t>(i)].size(); ++k) {
      g.C(static_cast<int>(k), i) = out[static_cast<std::size_t>(i)][k]->j;
      g.D(static_cast<int>(k), i) = out[static_cast<std::size_t>(i)][k]->distance;
    }
  return g;
}

std::vector<Edge> edgesOf(const FormationGraph& g, int i) {
  if (i < 0 || i >= g.n) throw std::invalid_argument("edgesOf: robot " + std::to_string(i) + " out of range");
  std::vector<Edge> edges;
  for (int k = 0; k < g.degree; ++k)
    if (g.C(k, i) >= 0) edges.push_back(Edge{i, g.C(k, i), g.D(k, i)});
  return edges;
}

}  // namespace formsim
