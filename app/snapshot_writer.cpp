#include "app/snapshot_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/figures.hpp"
#include "core/atomic_file.hpp"
#include "sim/snapshot.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::string snapshot_file(const std::string& out, double tip) {
  char name[48];
  std::snprintf(name, sizeof name, "snapshot_tip%04ld.sbsn", std::lround(1000 * tip));
  return (fs::path(out) / name).string();
}

}  // namespace

SnapshotWriter::SnapshotWriter(const Scene& scene, const PreparedTool& tool, const Data& data,
                               const std::vector<std::array<Index, 2>>& bonds_at_start, std::string out,
                               std::size_t done)
    : scene_(scene), tool_(tool), data_(data), bonds_at_start_(bonds_at_start), out_(std::move(out)),
      at_(scene.figures.snapshots), done_(done) {
  std::sort(at_.begin(), at_.end());
}

void SnapshotWriter::on_travel(const RunMoment& m) {
  while (done_ < at_.size() && m.tip >= at_[done_]) {
    if (m.tip_before < at_[done_]) {  // (not a position the pass started beyond)
      drawing_ = snapshot_file(out_, m.tip);
      write(m.tip, m.resumed);
      drawing_.clear();
    }
    ++done_;
  }
}

bool SnapshotWriter::drawing_unsaved() const { return !drawing_.empty() && !fs::exists(drawing_); }

// When `reuse` and the snapshot of this very moment is on disk already (a pass stopped while
// drawing its figures and resumed), the figures are drawn from it: the state a checkpoint
// restores lacks the step's contact forces, which the saved snapshot holds.
void SnapshotWriter::write(double tip, bool reuse) {
  const std::string file = snapshot_file(out_, tip);
  Snapshot snap;
  bool saved = false;
  if (reuse && fs::exists(file)) {
    try {
      snap = load_snapshot(file);
      saved = snap.tip == tip && snap.time == data_.time;
    } catch (const std::exception&) {
    }
  }
  if (!saved) {
    TriangleMesh placed = tool_.mesh;
    placed.transform(Eigen::Matrix3d::Identity(), tool_.model.origin_at(data_.time));
    snap = take_snapshot(data_, placed, &bonds_at_start_);
    snap.scene = scene_.file;
    snap.time = data_.time;
    snap.tip = tip;
    snap.tool_speed = scene_.tool.speed;
    snap.tool_lateral = scene_.tool.lateral;
    snap.bin_lo = Vec3(0.0, -0.5 * scene_.bed.bin.width, 0.0);
    snap.bin_hi = Vec3(scene_.bed.bin.length, 0.5 * scene_.bed.bin.width, scene_.bed.height);
    snap.diameter = scene_.bed.diameter;
    save_snapshot(file, snap);
  }
  const std::string tag = fs::path(file).stem().string().substr(std::string("snapshot_").size());
  nlohmann::ordered_json j = write_snapshot_figures(snap, scene_.figures, out_, tag);
  j["snapshot"] = fs::path(file).filename().string();
  write_file_atomically((fs::path(out_) / ("snapshot_" + tag + ".json")).string(), j.dump(2) + "\n");
}

}  // namespace soilbin
