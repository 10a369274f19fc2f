// The analytic narrow-tine estimate against closed forms: Rankine's passive pressure on a
// smooth vertical wall, the lateral integral, and the least-force choice of the critical depth.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"

#include "app/narrow_tine.hpp"

namespace soilbin {
namespace {

double kp(double phi_deg) { return std::pow(std::tan((45.0 + phi_deg / 2.0) * kPi / 180.0), 2); }

TEST(NarrowTine, SmoothVerticalWallGivesRankinePassiveFactors) {
  for (double phi : {20.0, 30.0, 35.0}) {
    // Rankine's failure plane is at 45 - phi/2 from the horizontal; there the wedge's factors are
    // Kp / 2 (weight), 2 sqrt(Kp) (cohesion), and the least N_gamma over beta is at that plane.
    const WedgeFactors at = wedge_factors(90.0, 45.0 - phi / 2.0, phi, 0.0);
    ASSERT_TRUE(at.valid);
    EXPECT_NEAR(at.n_gamma, kp(phi) / 2.0, 1e-9 * kp(phi));
    EXPECT_NEAR(at.n_c, 2.0 * std::sqrt(kp(phi)), 1e-9);
    double least = INFINITY;
    for (double beta = 1.0; beta < 89.0; beta += 0.01) {
      const WedgeFactors f = wedge_factors(90.0, beta, phi, 0.0);
      if (f.valid) least = std::fmin(least, f.n_gamma);
    }
    EXPECT_NEAR(least, kp(phi) / 2.0, 1e-4 * kp(phi));
  }
}

TEST(NarrowTine, WallFrictionRaisesThePassiveForce) {
  // Coulomb: a rough wall (delta > 0) needs more horizontal force to fail the soil than a smooth
  // one, each at its own least-force failure plane.
  auto least_horizontal = [](double delta) {
    double least = INFINITY;
    for (double beta = 0.5; beta < 89.0; beta += 0.05) {
      const WedgeFactors f = wedge_factors(90.0, beta, 30.0, delta);
      if (f.valid) least = std::fmin(least, f.n_gamma * std::cos(delta * kPi / 180.0));
    }
    return least;
  };
  // Coulomb's passive force on a vertical wall under a level surface, P = Kp gamma d^2 / 2 at
  // delta to the wall's normal, Kp = cos^2 phi / (cos delta (1 - sqrt(sin(phi + delta) sin phi / cos delta))^2):
  // the wedge's least N_gamma is Kp / 2, its horizontal part Kp cos(delta) / 2.
  auto coulomb_horizontal = [](double phi_deg, double delta_deg) {
    const double phi = phi_deg * kPi / 180.0, delta = delta_deg * kPi / 180.0;
    const double root = 1.0 - std::sqrt(std::sin(phi + delta) * std::sin(phi) / std::cos(delta));
    return 0.5 * std::cos(phi) * std::cos(phi) / (std::cos(delta) * root * root) * std::cos(delta);
  };
  EXPECT_NEAR(coulomb_horizontal(30.0, 0.0), 1.5, 1e-12) << "Rankine's Kp = 3 for a smooth wall";
  for (double delta : {0.0, 5.0, 10.0, 15.0, 20.0})
    EXPECT_NEAR(least_horizontal(delta), coulomb_horizontal(30.0, delta), 1e-4 * coulomb_horizontal(30.0, delta)) << delta;
  EXPECT_GT(least_horizontal(15.0), least_horizontal(0.0));
}

TEST(NarrowTine, LateralDraftIsTheIntegralOfBromsPressure) {
  const Tine t{0.03, 0.35, 75.0, 0.0};
  const SoilStrength s{5000.0, 30.0, 17000.0, 20.0, 0.0};
  // p(z) = 9 c + 3 Kp gamma z over [0.1, 0.35] m, times the width; a midpoint sum of it.
  double sum = 0.0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const double z = 0.1 + (i + 0.5) * 0.25 / n;
    sum += (9.0 * 5000.0 + 3.0 * kp(30.0) * 17000.0 * z) * 0.03 * 0.25 / n;
  }
  EXPECT_NEAR(lateral_draft(t, s, 0.1), sum, 1e-6 * sum);
  EXPECT_DOUBLE_EQ(lateral_draft(t, s, 0.35), 0.0);
}

TEST(NarrowTine, CriticalDepthMakesTheSumLeast) {
  const Tine t{0.03, 0.35, 75.0, 0.8};
  const SoilStrength s{5860.0, 33.1, 1656.0 * 9.81, 26.57, 0.0};
  const TineEstimate e = narrow_tine_draft(t, s);
  ASSERT_GT(e.critical_depth, 0.0);
  EXPECT_NEAR(e.draft, e.crescent_draft + e.lateral_draft, 1e-9 * e.draft);
  // A narrow tine this deep (d / w = 12) fails laterally over part of its depth.
  EXPECT_LT(e.critical_depth, t.depth);
  EXPECT_LT(e.draft, crescent_draft(t, s).draft);
  // Scanned over the whole depth on a grid five times finer than the estimate's own, the sum's
  // least lies within one of the estimate's steps (d / 200) of its critical depth, and is its
  // draft within the grid's second-order error.
  double least = INFINITY, least_at = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    Tine upper = t;
    upper.depth = t.depth * i / 1000.0;
    const double sum = crescent_draft(upper, s).draft + lateral_draft(t, s, upper.depth);
    if (sum < least) { least = sum; least_at = upper.depth; }
  }
  EXPECT_NEAR(least_at, e.critical_depth, t.depth / 200.0);
  EXPECT_NEAR(least, e.draft, 1e-3 * e.draft);
  EXPECT_LE(least, e.draft * (1 + 1e-12)) << "the finer grid holds the coarser one's points";
  // Deeper draws more; a stronger soil draws more.
  Tine deeper = t;
  deeper.depth = 0.4;
  EXPECT_GT(narrow_tine_draft(deeper, s).draft, e.draft);
  SoilStrength stronger = s;
  stronger.cohesion *= 2;
  EXPECT_GT(narrow_tine_draft(t, stronger).draft, e.draft);
}

TEST(NarrowTine, RefusesImpossibleInput) {
  const SoilStrength s{5000.0, 30.0, 17000.0, 20.0, 0.0};
  EXPECT_THROW(narrow_tine_draft(Tine{0.0, 0.3, 90.0, 0.0}, s), std::invalid_argument);
  EXPECT_THROW(narrow_tine_draft(Tine{0.03, 0.3, 120.0, 0.0}, s), std::invalid_argument);
  SoilStrength slippery = s;
  slippery.tool_friction_deg = 40.0;  // above phi: the soil would shear before the tool slides
  EXPECT_THROW(narrow_tine_draft(Tine{0.03, 0.3, 90.0, 0.0}, slippery), std::invalid_argument);
}

}  // namespace
}  // namespace soilbin
