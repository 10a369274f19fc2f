// The bed builder: a random, settled, bonded bed whose floor carries its weight.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/small_bed.hpp"

using namespace soilbin;
using namespace soilbin::testing;

TEST(Bed, FloorCarriesTheWeight) {
  BedSpec spec = small_bed_spec();
  spec.settle_ratio = 1e-4;
  spec.bin.wall_material.friction = 0.5;
  Model model = bed_model(spec);
  // Frictionless side walls: otherwise they hold up part of the weight (Janssen), which
  // is physics but not what this test is about. The floor keeps its friction.
  for (std::size_t w = 1; w < model.walls.size(); ++w) model.walls[w].friction = 0.0;
  Data d;
  const BedReport r = build_bed(spec, model, d);
  ASSERT_TRUE(r.converged) << "ratio " << r.final_ratio;
  run_steps(model, d, 200);
  const double weight = total_mass(d) * 9.81;
  EXPECT_NEAR(d.wall_force[0].z(), -weight, 0.005 * weight);  // the floor is pushed down
  for (std::size_t w = 1; w < model.walls.size(); ++w) EXPECT_NEAR(d.wall_force[w].z(), 0.0, 1e-9 * weight);
}

TEST(Bed, RandomNotLatticeAndBonded) {
  BedSpec spec = small_bed_spec();
  Model model = bed_model(spec);
  Data d;
  const BedReport r = build_bed(spec, model, d);
  EXPECT_GT(r.coordination, 4.0);
  EXPECT_LT(r.coordination, 7.5);
  EXPECT_GT(r.bonds, r.particles);  // about coordination / 2 bonds per particle
  // Porosity is measured, not copied from the request: recompute it from the spheres.
  double solid = 0.0;
  for (double rad : d.particles.radius) solid += 4.0 / 3.0 * kPi * rad * rad * rad;
  EXPECT_NEAR(r.porosity, 1.0 - solid / (spec.bin.length * spec.bin.width * spec.height), 1e-12);
  // This tiny bin (8 x 6 x 5 diameters) jams below the requested 0.6 solid fraction, so some
  // of the fill rises above the bed height when the lid comes off and is trimmed.
  EXPECT_LT(r.trimmed, r.particles / 10);
  EXPECT_NEAR(r.porosity, 0.40, 0.06);
  EXPECT_LE(r.top, spec.height + 0.5 * spec.diameter * 1.1 + 1e-3);
  EXPECT_GT(r.dt, 0.0);
}

TEST(Bed, EverySphereOfAMixedBedKeepsTheMassOfItsOwnRadius) {
  // Diameters spread by 10 %: the builder reorders the spheres while it grows them, and each
  // must end with the radius its mass was made for (density 2760 kg/m3).
  const SmallBed bed = quick_small_bed(1000);
  const Particles& p = bed.data.particles;
  const double density = small_bed_spec().material.density;
  double smallest = 1.0, largest = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(p.mass(static_cast<Index>(k)), sphere_mass(p.radius[k], density), 1e-9 * sphere_mass(p.radius[k], density))
        << "sphere " << k << " (id " << p.id[k] << ")";
    smallest = std::min(smallest, p.radius[k]);
    largest = std::max(largest, p.radius[k]);
  }
  EXPECT_GT(largest / smallest, 1.15) << "a bed of mixed sizes";
}

namespace {

// A small bed by deposition, checked: every sphere inside the bin and below the bed height, the
// bed reaching that height.
BedReport deposit(double friction, double margin, double porosity = 0.40) {
  BedSpec spec = small_bed_spec();
  spec.porosity = porosity;
  spec.method = BedMethod::deposition;
  spec.deposition_friction = friction;
  spec.deposition_margin = margin;
  Model model = bed_model(spec);
  Data d;
  const BedReport r = build_bed(spec, model, d);
  for (std::size_t k = 0; k < d.particles.size(); ++k) {
    const Vec3& x = d.particles.position[k];
    EXPECT_LE(x.z(), spec.height);
    EXPECT_GE(x.z(), 0.0);
    EXPECT_LE(std::abs(x.y()), 0.5 * spec.bin.width);
    EXPECT_GE(x.x(), 0.0);
    EXPECT_LE(x.x(), spec.bin.length);
  }
  EXPECT_GT(r.trimmed, 0u);
  EXPECT_GT(r.top, spec.height - 2.0 * spec.diameter);  // (the top sphere's centre, a radius or so below)
  return r;
}

}  // namespace

// Deposition: the particles at their size dropped from a loose column. The friction they fall
// with sets the packing (frictionless spheres pour densest). (Two beds: left out of the
// sanitized run, which builds a deposited bed in the next test.)
TEST(Bed, DepositionPacksDenserWithLessFrictionAndFillsTheBin) {
  const BedReport smooth = deposit(0.0, 0.10), rough = deposit(0.5, 0.30);
  EXPECT_LT(smooth.porosity + 0.03, rough.porosity) << smooth.porosity << " " << rough.porosity;
  std::printf("deposited in the small bin: porosity %.4f frictionless, %.4f at friction 0.5\n", smooth.porosity,
              rough.porosity);
  EXPECT_GT(smooth.porosity, 0.30);  // (no sphere packing is denser than 0.26; random ones stop near 0.36)
  EXPECT_GT(smooth.bonds, smooth.particles);
}

// A count that frictionless spheres pack into less than the bed's height (porosity 0.5 asked,
// 0.41 poured) with no margin is refused rather than giving a short bed.
TEST(Bed, ADepositedBedShortOfItsHeightIsRefused) {
  try {
    deposit(0.0, 0.0, 0.50);
    ADD_FAILURE() << "a bed short of its height was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("deposition_margin"), std::string::npos) << e.what();
  }
}

TEST(Bed, TheWayABedIsMadeIsPartOfItsCacheKey) {
  BedSpec spec = small_bed_spec();
  const Model model = bed_model(spec);
  const std::string expansion = bed_cache_text(spec, model);
  spec.method = BedMethod::deposition;
  const std::string deposition = bed_cache_text(spec, model);
  EXPECT_NE(expansion, deposition);
  spec.deposition_friction = 0.1;
  EXPECT_NE(bed_cache_text(spec, model), deposition);
  spec.method = BedMethod::expansion;  // (the deposition keys mean nothing to an expansion bed)
  EXPECT_EQ(bed_cache_text(spec, model), expansion);
}
