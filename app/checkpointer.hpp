#pragma once
// The pass's checkpoint (pass.sbck in its folder): the engine's state and the pass's own
// progress, saved every `[run] checkpoint_every` steps or `checkpoint_minutes`, read back to
// resume, and written once more, of the very step, when an output cannot be written.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/force_recorder.hpp"
#include "app/run_state_check.hpp"
#include "app/run_driver.hpp"
#include "app/scene.hpp"

namespace soilbin {

// A pass stopped because an output could not be written (a full disk, a file-size limit):
// `resumable` when a checkpoint is on disk to go on from once there is room. (A case folder
// that failed this way stays resumable; it is not marked failed.)
struct ResumableError : std::runtime_error {
  ResumableError(const std::string& what, bool can_resume) : std::runtime_error(what), resumable(can_resume) {}
  bool resumable;
};

// What a checkpoint keeps of the pass beyond the engine's state (in this order on disk).
struct PassProgress {
  std::uint64_t step = 0;
  double dt = 0.0, next_vtk = 0.0, snapshots_done = 0.0;
  RunStateRecord checks;       // what the state check had found
  bool has_checks = false;     // false from a checkpoint written before they were kept
  std::uint64_t last_step = 0; // the run's last step as it then stood (0: not kept)
  std::vector<ForceRow> rows;
};

class Checkpointer {
 public:
  Checkpointer(const Scene& scene, const std::string& out);

  const std::string& path() const { return path_; }
  // The state and progress saved in the pass's folder; throws naming the file when there is
  // none (the run finished, or never started) or it is not this scene's.
  Data resume(PassProgress* progress);

  // What to save with the state: the observers' progress at a step (the observers must
  // outlive every save: the pass declares them after the checkpointer but saves nothing once
  // its files are written).
  void save_with(const Data& data, std::function<PassProgress(std::uint64_t step)> progress) {
    data_ = &data;
    progress_ = std::move(progress);
  }
  // A checkpoint, unless of the last step or of the one on disk; whether one was written.
  bool on_due(const RunMoment& m);
  void save(std::uint64_t step);

  // The error to stop with when an output of step `step` failed with `e`: a fresh checkpoint
  // of the step is taken first, unless `fresh_resumable` is false (or it does not fit either),
  // and the message says which checkpoint is kept and what to do.
  ResumableError stopped_by(const std::exception& e, std::uint64_t step, std::uint64_t total, bool fresh_resumable);
  // "; the last checkpoint, <path>, is kept" when there is one (for a run that went unstable).
  std::string kept_note() const;
  void remove() const;

 private:
  std::string path_, out_;
  std::uint64_t run_key_;
  std::uint64_t on_disk_ = 0;  // the step of the checkpoint on disk (0: none)
  const Data* data_ = nullptr;
  std::function<PassProgress(std::uint64_t)> progress_;
};

}  // namespace soilbin
