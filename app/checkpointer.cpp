#include "app/checkpointer.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/hash.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// The blob: step, dt, next_vtk, snapshots_done; then the state check's record behind a tag
// (a checkpoint of an earlier version has none: its pass resumes with the checks afresh);
// then the force rows.
constexpr char kChecksTag[8] = {'s', 't', 'a', 't', 'e', 'v', '2', '\0'};

std::string encode(const PassProgress& p) {
  std::string out(reinterpret_cast<const char*>(&p.step), sizeof p.step);
  out.append(reinterpret_cast<const char*>(&p.dt), sizeof p.dt);
  out.append(reinterpret_cast<const char*>(&p.next_vtk), sizeof p.next_vtk);
  out.append(reinterpret_cast<const char*>(&p.snapshots_done), sizeof p.snapshots_done);
  out.append(kChecksTag, sizeof kChecksTag);
  out.append(reinterpret_cast<const char*>(&p.checks), sizeof p.checks);
  out.append(reinterpret_cast<const char*>(&p.last_step), sizeof p.last_step);
  out.append(reinterpret_cast<const char*>(p.rows.data()), p.rows.size() * sizeof(ForceRow));
  return out;
}

PassProgress decode(const std::string& blob, const std::string& path) {
  PassProgress p;
  std::size_t head = sizeof p.step + 3 * sizeof(double);
  if (blob.size() < head) throw std::runtime_error("checkpoint " + path + ": not a checkpoint of a pass");
  std::memcpy(&p.step, blob.data(), sizeof p.step);
  std::memcpy(&p.dt, blob.data() + sizeof p.step, sizeof p.dt);
  std::memcpy(&p.next_vtk, blob.data() + sizeof p.step + sizeof p.dt, sizeof p.next_vtk);
  std::memcpy(&p.snapshots_done, blob.data() + sizeof p.step + 2 * sizeof(double), sizeof p.snapshots_done);
  const std::size_t with_checks = head + sizeof kChecksTag + sizeof p.checks + sizeof p.last_step;
  if (blob.size() >= with_checks && std::memcmp(blob.data() + head, kChecksTag, sizeof kChecksTag) == 0 &&
      (blob.size() - with_checks) % sizeof(ForceRow) == 0) {
    std::memcpy(static_cast<void*>(&p.checks), blob.data() + head + sizeof kChecksTag, sizeof p.checks);
    std::memcpy(&p.last_step, blob.data() + head + sizeof kChecksTag + sizeof p.checks, sizeof p.last_step);
    p.has_checks = true;
    head = with_checks;
  }
  if ((blob.size() - head) % sizeof(ForceRow) != 0) throw std::runtime_error("checkpoint " + path + ": not a checkpoint of a pass");
  p.rows.resize((blob.size() - head) / sizeof(ForceRow));
  if (!p.rows.empty()) std::memcpy(static_cast<void*>(p.rows.data()), blob.data() + head, blob.size() - head);
  return p;
}

}  // namespace

Checkpointer::Checkpointer(const Scene& scene, const std::string& out)
    : path_((fs::path(out) / "pass.sbck").string()), out_(out),
      run_key_(fnv1a(scene.resolved) ^ 0x9e3779b97f4a7c15ULL) {}

Data Checkpointer::resume(PassProgress* progress) {
  if (!fs::exists(path_))
    throw std::runtime_error(path_ + ": no checkpoint to resume from (the run finished, or never started)");
  std::string blob;
  Data data = load_checkpoint(path_, run_key_, &blob);
  *progress = decode(blob, path_);
  on_disk_ = progress->step;
  return data;
}

bool Checkpointer::on_due(const RunMoment& m) {
  if (m.step >= m.total || m.step == on_disk_) return false;  // (not the one just resumed from)
  save(m.step);
  return true;
}

void Checkpointer::save(std::uint64_t step) {
  if (!data_ || !progress_) throw std::logic_error("Checkpointer::save before save_with");
  save_checkpoint(path_, *data_, run_key_, encode(progress_(step)));
  on_disk_ = step;
}

// The fresh checkpoint is of the state before the failed output counted as done: the resumed
// run writes it and goes on, to the same bytes. Where not even that fits, the last good one stays.
ResumableError Checkpointer::stopped_by(const std::exception& e, std::uint64_t step, std::uint64_t total,
                                        bool fresh_resumable) {
  std::string kept;
  try {
    if (!fresh_resumable) throw std::runtime_error("a fresh checkpoint could not be resumed from");
    save(step);
    kept = "a checkpoint of this step is in " + path_;
  } catch (const std::exception&) {
    kept = on_disk_ > 0 ? "no fresh checkpoint fits either; the last good one, of step " + std::to_string(on_disk_) +
                              ", is kept in " + path_
                        : "no checkpoint could be written";
  }
  const std::string head = "the pass stopped at step " + std::to_string(step) + " of " + std::to_string(total) +
                           ": " + e.what() + "; " + kept + ". ";
  if (on_disk_ == 0) return ResumableError(head + "Free space in " + out_ + " and run it again", false);
  return ResumableError(head + "Free space in " + out_ +
                            " and run the same command with --resume (a study or a sweep resumes its case by itself)",
                        true);
}

std::string Checkpointer::kept_note() const {
  return on_disk_ > 0 ? "; the last checkpoint, " + path_ + ", is kept" : "";
}

void Checkpointer::remove() const { std::remove(path_.c_str()); }

}  // namespace soilbin
