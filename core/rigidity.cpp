#include "core/rigidity.hpp"

#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace formsim {

RigidityReport checkRigidity(const std::vector<Vec2>& positions, const std::vector<Edge>& edges) {
  const int n = static_cast<int>(positions.size());
  RigidityReport r;
  r.required = n >= 2 ? 2 * n - 3 : 0;
  for (const Edge& e : edges)
    if (e.i < 0 || e.i >= n || e.j < 0 || e.j >= n)
      throw std::invalid_argument("checkRigidity: edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                  ") out of range for " + std::to_string(n) + " robots");
  if (n > kMaxRigidityCheckRobots) {
    r.checked = false;
    return r;
  }
  if (n >= 2 && !edges.empty()) {
    // Rigidity matrix: the Jacobian of the squared edge lengths / 2 w.r.t. all positions.
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(edges.size()), 2 * n);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const Edge& e = edges[k];
      const Vec2 d = positions[static_cast<std::size_t>(e.i)] - positions[static_cast<std::size_t>(e.j)];
      const auto row = static_cast<Eigen::Index>(k);
      R.block<1, 2>(row, 2 * e.i) += d.transpose();
      R.block<1, 2>(row, 2 * e.j) -= d.transpose();  // a self-loop cancels to a zero row
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
    const auto& sv = svd.singularValues();
    const double tol = sv.size() > 0 ? 1e-9 * sv(0) : 0.0;
    for (Eigen::Index k = 0; k < sv.size(); ++k)
      if (sv(k) > tol) ++r.rank;
  }
  r.missing = r.required > r.rank ? r.required - r.rank : 0;
  r.rigid = r.missing == 0;
  return r;
}

}  // namespace formsim
