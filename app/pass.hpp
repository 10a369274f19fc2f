#pragma once
// One pass of a scene's tool through its bed: the core of `soilbin run`, also used by
// the calibration, the study and the sweep. The loop is app/run_driver.hpp; what the pass
// records and writes on the way are its observers (force_recorder, snapshot_writer,
// vtk_frames, checkpointer), and its files at the end pass_summary.
#include <string>
#include <vector>

#include "app/checkpointer.hpp"
#include "app/force_recorder.hpp"
#include "app/output_folder.hpp"
#include "app/run_state_check.hpp"
#include "app/scene.hpp"
#include "sim/world.hpp"

namespace soilbin {

// Disturbed areas (cm^2) at the pass's first snapshot, on the front and side slices, by speed
// and by displacement (-1: none measured).
struct DisturbedAreas {
  double front_speed = -1, front_displacement = -1, side_speed = -1, side_displacement = -1;
};

struct PassResult {
  std::vector<ForceRow> rows;
  double draft_mean = 0, draft_std = 0, vertical_mean = 0, lateral_mean = 0;
  std::size_t stable_samples = 0, particles = 0, bonds_broken = 0;
  double dt = 0, wall_seconds = 0;
  DisturbedAreas disturbed;
  std::uint64_t steps = 0;
  bool bed_cached = false;
};

// Runs the pass and writes force.csv, summary.json and force.png into `out_dir`, claimed
// under `policy` (an earlier run's folder is refused unless told otherwise). While it runs it
// keeps a checkpoint there (pass.sbck, removed at the end); FolderPolicy::resume continues
// from that checkpoint, giving the same bytes as an uninterrupted run. An output that cannot
// be written stops it with a ResumableError after a fresh checkpoint where one fits.
PassResult run_pass(const Scene& scene, const std::string& out_dir, bool quiet,
                    FolderPolicy policy = FolderPolicy::refuse);

// Reads a finished pass back from `out_dir` (summary.json and force.csv); throws naming the
// file if it is missing or damaged.
PassResult read_pass(const std::string& out_dir);

}  // namespace soilbin
