#pragma once
// Data: the state of a simulation (everything that changes during a run), and the step
// that advances it. The step is a short list of named stages, each in its own file.
#include <cstdint>
#include <vector>

#include "sim/contact_list.hpp"
#include "sim/model.hpp"
#include "sim/particles.hpp"
#include "sim/scratch.hpp"

namespace soilbin {

struct Data {
  Particles particles;
  PairList pairs;
  PairList spare_pairs;  // the list before the last build: its storage is reused by the next
  WallContactList wall_contacts;
  BondList bonds;
  PairIncidence pair_incidence;
  Incidence wall_incidence;
  std::vector<Kinematics> kinematics;  // packed copy of the particles for the pair kernels
  std::vector<std::uint32_t> law_class; // per particle, into PairList::law (compute_pair_laws)

  // Verlet-list bookkeeping: where particles were, and how big, when the lists were built.
  std::vector<Vec3> position_at_build;
  std::vector<double> radius_at_build;
  std::uint64_t list_builds = 0;
  std::uint64_t partial_list_builds = 0;  // of list_builds, those that searched only near moved particles
  bool lists_stale = true;       // set after anything changes particles or walls
  std::vector<unsigned char> moved;  // scratch of a partial build: the particles whose rows it searches

  double time = 0.0;
  std::uint64_t step = 0;
  std::vector<Vec3> wall_force;  // force of the particles on each wall, this step
  std::vector<ToolState> tools;  // one per model tool: contacts and the soil's force on it
  Scratch scratch;               // the stages' working memory (sim/scratch.hpp)
};

// Wall-clock seconds spent in each stage, accumulated (for profiles and benchmarks).
struct StageTimes {
  double neighbors = 0, pack = 0, pairs = 0, walls = 0, tools = 0;
  double advance = 0;  // the sum per particle, damping and integration, in one pass
  // Inside `neighbors`, on the steps that rebuild the lists.
  double reorder = 0, candidates = 0, incidence = 0, laws = 0, wall_lists = 0;
  std::uint64_t rebuilds = 0, partial_rebuilds = 0, rows_searched = 0, rows = 0;
  double total() const { return neighbors + pack + pairs + walls + tools + advance; }
};

// One time step: neighbours, packing, pair forces (contacts and bonds), wall forces, tool
// forces, then the advance: sum per particle, damping and integration. With `times`, each stage is timed.
void step(const Model& model, Data& data, StageTimes* times = nullptr);
void run_steps(const Model& model, Data& data, std::uint64_t steps);

// Stages (sim/*.cpp). Exposed so that tests and tools can drive them one by one.
void update_neighbors(const Model& model, Data& data, StageTimes* times = nullptr);  // world.cpp
void pack_kinematics(Data& data);                                // world.cpp
// A partial list build. Every particle has a reference position (and radius): where it was
// when it was last refreshed. The list holds every pair whose references are within
// r_i + r_j + skin, so it stays valid while no particle is farther than half the skin from
// its reference. A partial build refreshes the `moved` particles (their references already
// set to where they are now), searches only the rows that may pair with them, and keeps
// `old`'s candidates in every other row.
struct PartialListBuild {
  const std::vector<unsigned char>& moved;
  const std::vector<Vec3>& reference_position;
  const std::vector<double>& reference_radius;
};

// The pair list (neighbor_grid.cpp): candidate pairs within r_i + r_j + skin, united with the
// intact bonds (sorted by (i, j)) and given the shear history of the pairs `old` had.
// Returns how many rows were searched (all of them in a full build).
std::size_t build_pair_list(const Particles& p, double skin, const BondList& bonds, const PairList& old,
                            PairList& out, PairListScratch& scratch, const PartialListBuild* partial = nullptr);
void build_pair_candidates(const Particles& p, double skin, PairList& out);  // no bonds, no history
void build_wall_candidates(const Model& model, const Particles& p, WallContactList& out);  // walls.cpp
void reorder_spatially(Data& data);                              // renumber.cpp
// Removes the flagged particles and every interaction that involves them (renumber.cpp).
void remove_particles(Data& data, const std::vector<unsigned char>& doomed);
void compute_pair_laws(const Model& model, Data& data);          // pair_force.cpp
void compute_pair_forces(const Model& model, Data& data);        // pair_force.cpp
void compute_wall_forces(const Model& model, Data& data);        // walls.cpp
void compute_tool_forces(const Model& model, Data& data);        // tool_force.cpp
// Each particle's forces summed (gather.hpp), damped and integrated, in one pass (advance.cpp).
void advance_particles(const Model& model, Data& data);

// Bonds (bonds.cpp): bond every listed pair whose gap is at most `gap_tolerance` (call
// update_neighbors first); returns the count.
std::size_t install_bonds(const Model& model, Data& data, double gap_tolerance);
void drop_broken_bonds(Data& data);
// Puts the bonds in (i, j) order, the pair list's, if they are not (after reordering, or
// bonds added to earlier ones); the pairs' bond indices follow. Physics does not depend on it.
void sort_bonds(Data& data);

}  // namespace soilbin
