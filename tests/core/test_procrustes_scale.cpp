// procrustes_scale (core/procrustes.hpp, ProcrustesFit::scale) is a size ratio also for mirror
// images (issue 25 item 6): the similarity fit allowing a reflection keeps a mirrored copy's
// size, where the proper fit alone shrank it (about 0.2 for the mirrored V of the challenge).
#include <gtest/gtest.h>

#include <vector>

#include "core/metrics.hpp"
#include "core/procrustes.hpp"

namespace formsim {
namespace {

/// A scalene, asymmetric shape: no rotation maps it onto its mirror image.
const std::vector<Vec2> kShape{Vec2(0, 0), Vec2(4, 0), Vec2(4, 1), Vec2(1, 3), Vec2(-0.5, 1.5)};

std::vector<Vec2> placed(const std::vector<Vec2>& o, double k, bool mirror, double angle, const Vec2& shift) {
  std::vector<Vec2> h;
  for (const Vec2& p : o) h.push_back(k * rotate(Vec2(p.x(), mirror ? -p.y() : p.y()), angle) + shift);
  return h;
}

/// A V of 7 places (arms of 3 at ±30° from the tip, 1.5 m apart), like the challenge's graph_v.
std::vector<Vec2> vShape() {
  std::vector<Vec2> v{Vec2(0, 0)};
  for (int k = 1; k <= 3; ++k) {
    v.push_back(rotate(Vec2(-1.5 * k, 0), 0.5236));
    v.push_back(rotate(Vec2(-1.5 * k, 0), -0.5236 + 0.3));  // not symmetric: the mirror differs
  }
  return v;
}

TEST(ProcrustesScale, MirroredCopyOfTheRightSizeIsOne) {
  for (const auto& shape : {kShape, vShape()})
    for (double angle : {0.0, 0.9, -2.5}) {
      const ProcrustesFit fit = procrustesFit(placed(shape, 1.0, true, angle, Vec2(-7, 12)), shape);
      EXPECT_NEAR(fit.scale, 1.0, 1e-12) << angle;
      EXPECT_TRUE(fit.mirrored);
      EXPECT_GT(fit.error, 0.1);  // the proper fit still sees the reflection
    }
}

TEST(ProcrustesScale, TwiceTheSizeIsTwoMirroredOrNot) {
  for (bool mirror : {false, true}) {
    const ProcrustesFit fit = procrustesFit(placed(kShape, 2.0, mirror, 0.4, Vec2(3, 3)), kShape);
    EXPECT_NEAR(fit.scale, 2.0, 1e-12) << mirror;
  }
  // Half the size, mirrored: 0.5.
  EXPECT_NEAR(procrustesFit(placed(kShape, 0.5, true, -1.0, Vec2(0, 0)), kShape).scale, 0.5, 1e-12);
}

TEST(ProcrustesScale, ProperCopyIsUnchanged) {
  // A rotated, moved copy: the proper fit is exact and wins; 1 as before the change.
  const ProcrustesFit fit = procrustesFit(placed(kShape, 1.0, false, 2.0, Vec2(1, -1)), kShape);
  EXPECT_NEAR(fit.scale, 1.0, 1e-12);
  EXPECT_FALSE(fit.mirrored);
}

}  // namespace
}  // namespace formsim
