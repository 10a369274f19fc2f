#pragma once
// Bed generation (docs/physics.md): random sequential fill at reduced radius,
// frictionless radius expansion under a lid, settling under gravity with the real
// friction, trimming to the bed height, settling again, and bond installation. Or, by
// deposition: the particles at their size filled loosely into a tall column and dropped
// under gravity, then trimmed, settled and bonded the same way.
#include <cstdint>
#include <functional>
#include <string>

#include "sim/model.hpp"
#include "sim/world.hpp"

namespace soilbin {

struct BinSpec {
  double length = 1.5;       // x, m
  double width = 1.2;        // y, m (centred on y = 0)
  double wall_height = 0.8;  // m; only recorded, walls are infinite planes
  Wall wall_material;        // stiffness and friction of the bin's walls and floor
};

enum class BedMethod { expansion, deposition };

struct BedSpec {
  BinSpec bin;
  double height = 0.5;             // bed height after trimming, m
  double diameter = 0.02;          // mean particle diameter, m
  double diameter_spread = 0.0;    // uniform in [d (1 - s), d (1 + s)]
  std::size_t particles = 136612;  // target count (0: use porosity)
  double porosity = 0.0;           // target porosity when particles == 0
  Material material;
  std::uint64_t seed = 1;
  double bond_gap = 0.0;           // bond pairs with gap <= this, m
  bool bonds = true;

  // How the bed is made (cheap settings; none of these reach the physics of a run).
  double start_fraction = 0.20;    // solid fraction of the random fill before expansion
  std::uint64_t expand_steps = 3000;
  double expand_ratio = 1.0;       // relax under the lid until the solve ratio is below this (1: no relaxing)
  double settle_ratio = 1e-4;      // settle under gravity until the solve ratio is below this
  std::uint64_t max_settle_steps = 40000;
  std::uint64_t check_every = 100;
  double dt_factor = 0.2;
  BedMethod method = BedMethod::expansion;
  // Deposition only: the particles' friction while they fall (< 0: the material's; less packs
  // denser), and the share of particles drawn beyond the count, trimmed off the top so that the
  // bed reaches its height whatever the packing.
  double deposition_friction = -1.0;
  double deposition_margin = 0.08;
};

struct BedReport {
  std::size_t particles = 0, bonds = 0, trimmed = 0;
  double porosity = 0, bulk_density = 0, coordination = 0, top = 0;
  double final_ratio = 0;
  bool converged = false;
  std::uint64_t steps = 0;         // all steps spent building
  double dt = 0;                   // step used while building
};

// Called every check: phase name, step within the phase, the phase's step budget, solve ratio.
// `finished` is true on the last call of a phase (converged or out of budget).
using BedProgress = std::function<void(const std::string& phase, std::uint64_t step, std::uint64_t budget,
                                       double ratio, bool finished)>;

// The bin's five walls (floor and four sides) for this spec.
std::vector<Wall> bin_walls(const BinSpec& bin);

// Text that names every input of the bed; its hash keys the cache.
std::string bed_cache_text(const BedSpec& spec, const Model& model);

// Builds the bed into `data`; `model` must hold damping, bond parameters and the walls.
// On return model.dt is the step used to settle.
BedReport build_bed(const BedSpec& spec, Model& model, Data& data, const BedProgress& progress = {});

// Describes an existing bed (used when it comes from the cache).
BedReport describe_bed(const BedSpec& spec, const Model& model, const Data& data);

}  // namespace soilbin
