#pragma once
// A small bed (a few hundred particles) made by the real bed builder.
#include "sim/bed_builder.hpp"
#include "tests/helpers.hpp"

namespace soilbin::testing {

inline BedSpec small_bed_spec() {
  BedSpec s;
  s.bin.length = 0.16;
  s.bin.width = 0.12;
  s.height = 0.10;
  s.particles = 0;
  s.porosity = 0.40;
  s.diameter = 0.02;
  s.diameter_spread = 0.1;
  s.seed = 3;
  s.expand_steps = 1500;
  s.settle_ratio = 1e-3;
  s.max_settle_steps = 30000;
  return s;
}

inline Model bed_model(const BedSpec& s) {
  Model m;  // the paper's damping and bonds
  m.neighbor_skin = 0.1 * s.diameter;
  m.walls = bin_walls(s.bin);
  return m;
}

// The small bed made quickly (a short expansion, settling capped), for tests that need a
// packed, bonded bed rather than a well-settled one.
struct SmallBed {
  Model model;
  Data data;
};

inline SmallBed quick_small_bed(std::uint64_t max_settle_steps) {
  BedSpec spec = small_bed_spec();
  spec.expand_steps = 800;
  spec.max_settle_steps = max_settle_steps;
  SmallBed b;
  b.model = bed_model(spec);
  build_bed(spec, b.model, b.data);
  return b;
}

}  // namespace soilbin::testing
