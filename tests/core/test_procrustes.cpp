// The Procrustes shape measures (core/procrustes.hpp) on shapes whose answer is known by
// construction, and against a brute-force search over rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/metrics.hpp"
#include "core/procrustes.hpp"
#include "core/rng.hpp"

namespace formsim {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> transformed(const std::vector<Vec2>& o, double angle, const Vec2& shift, double scale = 1.0) {
  std::vector<Vec2> h;
  for (const Vec2& p : o) h.push_back(scale * rotate(p, angle) + shift);
  return h;
}

/// A scalene, asymmetric shape: no rotation maps it onto its mirror image.
const std::vector<Vec2> kShape{Vec2(0, 0), Vec2(4, 0), Vec2(4, 1), Vec2(1, 3), Vec2(-0.5, 1.5)};

/// RMS of the centred residual after rotating the centred offsets by φ.
double residualAt(const std::vector<Vec2>& h, const std::vector<Vec2>& o, double phi) {
  Vec2 hc = Vec2::Zero(), oc = Vec2::Zero();
  for (std::size_t i = 0; i < h.size(); ++i) {
    hc += h[i];
    oc += o[i];
  }
  hc /= static_cast<double>(h.size());
  oc /= static_cast<double>(h.size());
  double sum = 0;
  for (std::size_t i = 0; i < h.size(); ++i) sum += ((h[i] - hc) - rotate(o[i] - oc, phi)).squaredNorm();
  return std::sqrt(sum / static_cast<double>(h.size()));
}

/// The smallest residual over rotations: a 3600-point grid, then golden-section refinement
/// around the best grid point (the residual is smooth and has one minimum per basin).
double bruteForceMin(const std::vector<Vec2>& h, const std::vector<Vec2>& o) {
  const int n = 3600;
  double best_phi = 0, best = residualAt(h, o, 0);
  for (int k = 1; k < n; ++k) {
    const double phi = -kPi + 2 * kPi * k / n;
    const double r = residualAt(h, o, phi);
    if (r < best) {
      best = r;
      best_phi = phi;
    }
  }
  double a = best_phi - 2 * kPi / n, b = best_phi + 2 * kPi / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (residualAt(h, o, x1) < residualAt(h, o, x2)) {
      b = x2;
    } else {
      a = x1;
    }
  }
  return std::min(best, residualAt(h, o, (a + b) / 2));
}

std::vector<Vec2> mirroredY(const std::vector<Vec2>& o) {
  std::vector<Vec2> m;
  for (const Vec2& p : o) m.push_back(Vec2(p.x(), -p.y()));
  return m;
}

TEST(Procrustes, RotatedAndTranslatedPerfectShapeHasZeroError) {
  for (double angle : {0.0, 0.3, -1.2, 2.5, kPi, -kPi / 2}) {
    for (const Vec2& shift : {Vec2(0, 0), Vec2(-7.5, 12.25), Vec2(1e4, -3e3)}) {
      const auto h = transformed(kShape, angle, shift);
      const ProcrustesFit fit = procrustesFit(h, kShape);
      // Rounding of coordinates near |shift|: a few ulps of 1e4.
      EXPECT_NEAR(fit.error, 0.0, 1e-11) << angle;
      EXPECT_NEAR(fit.error_mirrored, 0.0, 1e-11) << angle;
      EXPECT_FALSE(fit.mirrored);
      EXPECT_NEAR(fit.scale, 1.0, 1e-12);
      EXPECT_NEAR(std::remainder(fit.rotation - angle, 2 * kPi), 0.0, 1e-12) << angle;
      // The translation-only shape error does see the rotation.
      if (std::abs(angle) > 0.1) {
        EXPECT_GT(shapeError(h, kShape), 0.5);
      }
    }
  }
}

TEST(Procrustes, KnownPerturbationGivesItsRms) {
  // A 2 m square; corners 0 and 2 pushed out radially by ε, 1 and 3 pulled in by ε. The
  // perturbation has no mean (no translation to absorb it) and no moment Σ o × δ (no
  // rotation to absorb it), so the best fit is the identity and the residual is δ itself:
  // RMS ε. Then rotated and moved, which must not change that.
  const std::vector<Vec2> o{Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)};
  const double eps = 0.125;
  std::vector<Vec2> h;
  for (std::size_t i = 0; i < o.size(); ++i) h.push_back(o[i] + (i % 2 == 0 ? eps : -eps) * o[i].normalized());
  const ProcrustesFit fit = procrustesFit(transformed(h, 0.7, Vec2(3, -2)), o);
  EXPECT_NEAR(fit.error, eps, 1e-13);
  EXPECT_NEAR(fit.error_mirrored, eps, 1e-13);  // the square is its own mirror image
  EXPECT_NEAR(fit.rotation, 0.7, 1e-13);
  EXPECT_NEAR(fit.scale, 1.0, 1e-13);  // Σ o · δ = 0: no change of size either
}

TEST(Procrustes, MirroredShapeIsZeroOnlyInTheMirroredFit) {
  for (double angle : {0.0, 1.0, -2.0}) {
    const auto h = transformed(mirroredY(kShape), angle, Vec2(5, 5));
    const ProcrustesFit fit = procrustesFit(h, kShape);
    EXPECT_NEAR(fit.error_mirrored, 0.0, 1e-12);
    EXPECT_TRUE(fit.mirrored);
    // The proper fit cannot undo a reflection: its error is the brute-force minimum, > 0.
    EXPECT_GT(fit.error, 0.3);
    EXPECT_NEAR(fit.error, bruteForceMin(h, kShape), 1e-9);
    // A reflection across any other line is the same mirror up to rotation.
    std::vector<Vec2> across_x;
    for (const Vec2& p : kShape) across_x.push_back(Vec2(-p.x(), p.y()) + Vec2(0, 1));
    EXPECT_NEAR(procrustesFit(across_x, kShape).error_mirrored, 0.0, 1e-12);
  }
}

TEST(Procrustes, ScaledShapeGivesItsScaleRatio) {
  Vec2 oc = Vec2::Zero();
  for (const Vec2& p : kShape) oc += p;
  oc /= static_cast<double>(kShape.size());
  double o_sq = 0;
  for (const Vec2& p : kShape) o_sq += (p - oc).squaredNorm();
  const double o_rms = std::sqrt(o_sq / static_cast<double>(kShape.size()));
  for (double k : {0.25, 0.5, 1.0, 1.5, 3.0}) {
    const ProcrustesFit fit = procrustesFit(transformed(kShape, -0.4, Vec2(2, 9), k), kShape);
    EXPECT_NEAR(fit.scale, k, 1e-12) << k;
    // Without scaling, the residual of k R o' against R o' is (k − 1) o': RMS |k − 1| rms(o').
    EXPECT_NEAR(fit.error, std::abs(k - 1) * o_rms, 1e-12) << k;
    EXPECT_NEAR(fit.rotation, -0.4, 1e-12) << k;
  }
  // All robots on one point: no size at all, and the error is the offsets' own spread.
  const std::vector<Vec2> heap(kShape.size(), Vec2(3, 3));
  const ProcrustesFit fit = procrustesFit(heap, kShape);
  EXPECT_EQ(fit.scale, 0.0);
  EXPECT_NEAR(fit.error, o_rms, 1e-12);
}

TEST(Procrustes, AgreesWithBruteForceRotationSearch) {
  Rng rng(20261215);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 9;
    std::vector<Vec2> o, h;
    for (int i = 0; i < n; ++i) {
      o.push_back(Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)));
      h.push_back(Vec2(rng.uniform(-20, 20), rng.uniform(-20, 20)));
    }
    const ProcrustesFit fit = procrustesFit(h, o);
    const double proper = bruteForceMin(h, o), mirror = bruteForceMin(h, mirroredY(o));
    EXPECT_NEAR(fit.error, proper, 1e-9) << trial;
    EXPECT_NEAR(fit.error_mirrored, std::min(proper, mirror), 1e-9) << trial;
    if (mirror < proper - 1e-9) {
      EXPECT_TRUE(fit.mirrored) << trial;
    }
    if (mirror > proper + 1e-9) {
      EXPECT_FALSE(fit.mirrored) << trial;
    }
    EXPECT_LE(fit.error_mirrored, fit.error);
    EXPECT_NEAR(residualAt(h, o, fit.rotation), fit.error, 1e-12) << trial;
    // The placement orientation of the graph controller's metrics is the same rotation.
    EXPECT_NEAR(std::remainder(fitPlacement(h, o).orientation - fit.rotation, 2 * kPi), 0.0, 1e-12);
    // The scale minimises the residual of the similarity fit allowing a reflection (the better
    // of the proper and the mirrored copy, each at its best rotation): another scale is worse.
    auto similarity = [&](double s) {
      std::vector<Vec2> so, som;
      for (const Vec2& p : o) so.push_back(s * p);
      for (const Vec2& p : mirroredY(o)) som.push_back(s * p);
      return std::min(bruteForceMin(h, so), bruteForceMin(h, som));
    };
    EXPECT_LE(similarity(fit.scale), similarity(fit.scale * 1.01) + 1e-9);
    EXPECT_LE(similarity(fit.scale), similarity(fit.scale * 0.99) + 1e-9);
  }
}

TEST(Procrustes, DegenerateInputs) {
  EXPECT_EQ(procrustesFit({}, {}).error, 0.0);
  EXPECT_EQ(procrustesFit({}, {}).scale, 1.0);
  const std::vector<Vec2> one{Vec2(4, 4)}, origin{Vec2(0, 0)};
  const ProcrustesFit single = procrustesFit(one, origin);
  EXPECT_EQ(single.error, 0.0);
  EXPECT_EQ(single.scale, 1.0);  // offsets with no extent: nothing to scale
  EXPECT_THROW(procrustesFit(one, kShape), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
