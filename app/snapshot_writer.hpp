#pragma once
// The pass's snapshots: at each of the scene's snapshot positions the state is saved
// (snapshot_tipNNNN.sbsn, which `soilbin render` redraws) and its figures drawn beside it.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "app/run_driver.hpp"
#include "app/scene.hpp"
#include "app/scene_tool.hpp"

namespace soilbin {

class SnapshotWriter {
 public:
  // `done`: the positions a checkpoint's run had passed already. `bonds_at_start`: the bed's
  // bonds as the pass began (the snapshots show which have broken since).
  SnapshotWriter(const Scene& scene, const PreparedTool& tool, const Data& data,
                 const std::vector<std::array<Index, 2>>& bonds_at_start, std::string out, std::size_t done);

  double next_tip() const {
    return done_ < at_.size() ? at_[done_] : std::numeric_limits<double>::infinity();
  }
  // Every position passed by now; one the pass started beyond is counted, not drawn.
  void on_travel(const RunMoment& m);
  std::size_t done() const { return done_; }
  // Whether a snapshot's figures are being drawn before its state was saved (a checkpoint
  // then could not be resumed from: it holds no contact forces to draw them from).
  bool drawing_unsaved() const;

 private:
  void write(double tip, bool reuse);

  const Scene& scene_;
  const PreparedTool& tool_;
  const Data& data_;
  const std::vector<std::array<Index, 2>>& bonds_at_start_;
  std::string out_;
  std::vector<double> at_;
  std::size_t done_;
  std::string drawing_;  // the snapshot file being written, if any
};

}  // namespace soilbin
