#pragma once
// The settled bed of a scene, from the cache when it is there (keyed by a hash of all
// that made it), else built and cached.
#include <string>

#include "app/scene.hpp"
#include "sim/bed_builder.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

struct ObtainedBed {
  Data data;
  BedReport report;
  bool cached = false;
  std::string cache_file;
};

// Where the scene's bed is (or will be) cached.
std::string bed_cache_file(const Scene& scene);

// The time-step limits of the scene's smallest particle alone, at the six-contact floor: what
// is known of the step before a bed is built.
TimeStepLimits smallest_particle_limits(const Scene& scene);

// Refuses a requested [solver] dt above the loosest stability bound before any work.
void check_requested_time_step(const Scene& scene);

// `model` must be the scene's model (walls, damping, bonds); tools do not enter the key.
ObtainedBed obtain_bed(const Scene& scene, const Model& model, bool rebuild, bool quiet);

}  // namespace soilbin
