// The bed builder: a random, settled, bonded bed whose floor carries its weight.
#include <gtest/gtest.h>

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
