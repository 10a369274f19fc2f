// One pass of the scene's tool through its bed: the engine stepped, the force on the tool
// recorded, snapshots, VTK frames and checkpoints written on the way (pass_files.cpp writes
// what the pass measured).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/pass.hpp"

#include "app/bed_cache.hpp"
#include "app/figures.hpp"
#include "app/pass_files.hpp"
#include "app/progress.hpp"
#include "app/scene_tool.hpp"
#include "app/vtk.hpp"
#include "app/vtk_xml.hpp"
#include "core/atomic_file.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"
#include "sim/snapshot.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

void check_run_state(const Scene& scene, const Data& d, std::uint64_t step) {
  const Particles& p = d.particles;
  const double half = 0.5 * scene.bed.bin.width, length = scene.bed.bin.length;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position[k];
    std::ostringstream msg;
    if (!x.allFinite() || !p.velocity[k].allFinite()) {
      msg << "step " << step << ": particle " << p.id[k]
          << " has a non-finite position or velocity; the time step is probably too large for the stiffness "
             "(lower [run] dt_factor) or a tool is too stiff for it";
      throw std::runtime_error(msg.str());
    }
    const double r = p.radius[k];
    if (x.z() < -r || x.x() < -r || x.x() > length + r || std::abs(x.y()) > half + r) {
      msg << "step " << step << ": particle " << p.id[k] << " left the bin at (" << x.x() << ", " << x.y() << ", "
          << x.z() << ") m through a wall or the floor; the step is probably unstable (lower [run] dt_factor)";
      throw std::runtime_error(msg.str());
    }
  }
}

namespace {

// What a checkpoint keeps of the pass beyond the engine's state.
struct PassProgress {
  std::uint64_t step = 0;
  double dt = 0.0, next_vtk = 0.0, snapshots_done = 0.0;
  std::vector<ForceRow> rows;
};

std::string encode(const PassProgress& p) {
  std::string out(reinterpret_cast<const char*>(&p.step), sizeof p.step);
  out.append(reinterpret_cast<const char*>(&p.dt), sizeof p.dt);
  out.append(reinterpret_cast<const char*>(&p.next_vtk), sizeof p.next_vtk);
  out.append(reinterpret_cast<const char*>(&p.snapshots_done), sizeof p.snapshots_done);
  out.append(reinterpret_cast<const char*>(p.rows.data()), p.rows.size() * sizeof(ForceRow));
  return out;
}

PassProgress decode(const std::string& blob, const std::string& path) {
  PassProgress p;
  const std::size_t head = sizeof p.step + 3 * sizeof(double);
  if (blob.size() < head || (blob.size() - head) % sizeof(ForceRow) != 0)
    throw std::runtime_error("checkpoint " + path + ": not a checkpoint of a pass");
  std::memcpy(&p.step, blob.data(), sizeof p.step);
  std::memcpy(&p.dt, blob.data() + sizeof p.step, sizeof p.dt);
  std::memcpy(&p.next_vtk, blob.data() + sizeof p.step + sizeof p.dt, sizeof p.next_vtk);
  std::memcpy(&p.snapshots_done, blob.data() + sizeof p.step + 2 * sizeof(double), sizeof p.snapshots_done);
  p.rows.resize((blob.size() - head) / sizeof(ForceRow));
  if (!p.rows.empty()) std::memcpy(static_cast<void*>(p.rows.data()), blob.data() + head, blob.size() - head);
  return p;
}

std::string snapshot_file(const std::string& out, double tip) {
  char name[48];
  std::snprintf(name, sizeof name, "snapshot_tip%04ld.sbsn", std::lround(1000 * tip));
  return (fs::path(out) / name).string();
}

// A snapshot of the pass now, saved beside its figures (`soilbin render` redraws it). When
// `reuse` and the snapshot of this very moment is on disk already (a pass stopped while
// drawing its figures and resumed), the figures are drawn from it: the state a checkpoint
// restores lacks the step's contact forces, which the saved snapshot holds.
void write_snapshot(const Scene& scene, const Data& d, const TriangleMesh& tool_now, double tip,
                    const std::vector<std::array<Index, 2>>& bonds_at_start, const std::string& out, bool reuse) {
  const std::string file = snapshot_file(out, tip);
  Snapshot snap;
  bool saved = false;
  if (reuse && fs::exists(file)) {
    try {
      snap = load_snapshot(file);
      saved = snap.tip == tip && snap.time == d.time;
    } catch (const std::exception&) {
    }
  }
  if (!saved) {
    snap = take_snapshot(d, tool_now, &bonds_at_start);
    snap.scene = scene.file;
    snap.time = d.time;
    snap.tip = tip;
    snap.tool_speed = scene.tool.speed;
    snap.tool_lateral = scene.tool.lateral;
    snap.bin_lo = Vec3(0.0, -0.5 * scene.bed.bin.width, 0.0);
    snap.bin_hi = Vec3(scene.bed.bin.length, 0.5 * scene.bed.bin.width, scene.bed.height);
    snap.diameter = scene.bed.diameter;
    save_snapshot(file, snap);
  }
  const std::string tag = fs::path(file).stem().string().substr(std::string("snapshot_").size());
  nlohmann::ordered_json j = write_snapshot_figures(snap, scene.figures, out, tag);
  j["snapshot"] = fs::path(file).filename().string();
  write_file_atomically((fs::path(out) / ("snapshot_" + tag + ".json")).string(), j.dump(2) + "\n");
}

}  // namespace

PassResult run_pass(const Scene& scene, const std::string& out, bool quiet, FolderPolicy policy) {
  const bool resume = policy == FolderPolicy::resume;
  const auto t0 = std::chrono::steady_clock::now();
  check_requested_time_step(scene);
  const PreparedTool tool = prepare_tool(scene);

  Model model = scene.model;
  claim_output_folder(out, policy);
  const std::string csv_path = (fs::path(out) / "force.csv").string();
  const std::string checkpoint_path = (fs::path(out) / "pass.sbck").string();
  const std::uint64_t run_key = fnv1a(scene.resolved) ^ 0x9e3779b97f4a7c15ULL;
  model.tools.push_back(tool.model);
  ObtainedBed bed;
  PassProgress resumed;
  if (resume) {
    if (!fs::exists(checkpoint_path))
      throw std::runtime_error(checkpoint_path + ": no checkpoint to resume from (the run finished, or never started)");
    std::string blob;
    bed.data = load_checkpoint(checkpoint_path, run_key, &blob);
    bed.cached = true;
    resumed = decode(blob, checkpoint_path);
    model.dt = resumed.dt;
  } else {
    bed = obtain_bed(scene, model, false, quiet);
    choose_time_step(model, bed.data, scene.run.dt_factor, scene.dt_requested);
    bed.data.time = 0.0;
    bed.data.step = 0;
    bed.data.particles.start = bed.data.particles.position;
  }
  Data& d = bed.data;
  // The bonds as the pass began (the bed's), to show the broken ones in the snapshots.
  const std::vector<std::array<Index, 2>> bonds_at_start =
      resume ? bond_ids(obtain_bed(scene, model, false, true).data) : bond_ids(d);

  const double speed = scene.tool.speed;
  const double tip0 = tool.model.start.x();
  const double end_at = scene.run.end_at;
  const auto total_steps = static_cast<std::uint64_t>(std::ceil((end_at - tip0) / speed / model.dt));
  std::vector<ForceRow> rows = resumed.rows;
  std::vector<double> snapshot_at = scene.figures.snapshots;
  std::sort(snapshot_at.begin(), snapshot_at.end());
  auto snapshots_done = static_cast<std::size_t>(resumed.snapshots_done);
  Progress progress(quiet);
  // VTK frames every vtk_every metres of travel, named by the tip's position in mm.
  double next_vtk = resume ? resumed.next_vtk : scene.run.vtk_every > 0 ? tip0 : 1e300;
  // As XML, each frame joins particles.pvd and tool.pvd, the time series ParaView opens; a
  // resumed pass keeps the frames listed up to its checkpoint and rewrites the later ones.
  std::vector<SeriesFrame> particle_frames, tool_frames;
  auto frames_so_far = [&](const char* series) {  // (a resumed pass's, up to its checkpoint)
    std::vector<SeriesFrame> frames = read_pvd((fs::path(out) / series).string());
    frames.erase(std::remove_if(frames.begin(), frames.end(), [&](const SeriesFrame& f) { return f.time > d.time; }),
                 frames.end());
    return frames;
  };
  if (resume && !scene.run.vtk_legacy) {
    particle_frames = frames_so_far("particles.pvd");
    tool_frames = frames_so_far("tool.pvd");
  }
  auto write_vtk = [&](double tip) {
    char name[64];
    std::snprintf(name, sizeof name, "%s%05ld", tip < 0 ? "m" : "", std::lround(std::abs(tip) * 1000));
    TriangleMesh placed = tool.mesh;
    placed.transform(Eigen::Matrix3d::Identity(), tool.model.origin_at(d.time));
    const std::string particles = std::string("particles_tip") + name, tool_file = std::string("tool_tip") + name;
    if (scene.run.vtk_legacy) {
      write_particles_vtk((fs::path(out) / (particles + ".vtk")).string(), d);
      write_mesh_vtk((fs::path(out) / (tool_file + ".vtk")).string(), placed);
      return;
    }
    write_particles_vtp((fs::path(out) / (particles + ".vtp")).string(), d, bonds_at_start);
    write_mesh_vtp((fs::path(out) / (tool_file + ".vtp")).string(), placed, d.time);
    auto add_frame = [&](std::vector<SeriesFrame>& frames, const std::string& file, const char* series) {
      // (a frame written again after a failed write replaces its entry)
      frames.erase(std::remove_if(frames.begin(), frames.end(), [&](const SeriesFrame& f) { return f.file == file; }),
                   frames.end());
      frames.push_back({d.time, file});
      write_pvd((fs::path(out) / series).string(), frames);
    };
    add_frame(particle_frames, particles + ".vtp", "particles.pvd");
    add_frame(tool_frames, tool_file + ".vtp", "tool.pvd");
  };
  auto last_save = std::chrono::steady_clock::now();
  auto last_checkpoint = last_save;
  std::uint64_t checkpoint_step = resumed.step;  // the step of the checkpoint on disk (0: none)
  auto checkpoint = [&](std::uint64_t s) {
    save_checkpoint(checkpoint_path, d, run_key, encode({s, model.dt, next_vtk, static_cast<double>(snapshots_done), rows}));
    checkpoint_step = s;
  };
  // An output that cannot be written (a full disk, most often) stops the pass after a fresh
  // checkpoint of this very step, taken before the failed output counted as done: the resumed
  // run writes it and goes on, to the same bytes. Where not even that fits, the last good one stays.
  std::string drawing_snapshot;  // the snapshot whose files are being written, if any
  auto output_failure = [&](std::uint64_t s, const std::exception& e) {
    std::string kept;
    try {
      // (A checkpoint holds no contact forces: without the snapshot saved, its figures could
      // not be drawn on resuming, so the last good checkpoint is kept instead.)
      if (!drawing_snapshot.empty() && !fs::exists(drawing_snapshot)) throw std::runtime_error("snapshot not saved");
      checkpoint(s);
      kept = "a checkpoint of this step is in " + checkpoint_path;
    } catch (const std::exception&) {
      kept = checkpoint_step > 0 ? "no fresh checkpoint fits either; the last good one, of step " +
                                       std::to_string(checkpoint_step) + ", is kept in " + checkpoint_path
                                 : "no checkpoint could be written";
    }
    const std::string head = "the pass stopped at step " + std::to_string(s) + " of " + std::to_string(total_steps) +
                             ": " + e.what() + "; " + kept + ". ";
    if (checkpoint_step == 0) return ResumableError(head + "Free space in " + out + " and run it again", false);
    return ResumableError(head + "Free space in " + out + " and run the same command with --resume (a study or a "
                          "sweep resumes its case by itself)", true);
  };
  // The files of step `s`: snapshots and VTK frames due, force.csv now and then, checkpoints.
  auto write_outputs = [&](std::uint64_t s) {
    const double tip_now = tool.model.origin_at(d.time).x();
    const double tip_before = tool.model.origin_at(d.time - model.dt).x();
    while (snapshots_done < snapshot_at.size() && tip_now >= snapshot_at[snapshots_done]) {
      if (tip_before < snapshot_at[snapshots_done]) {  // (not a position the pass started beyond)
        TriangleMesh placed = tool.mesh;
        placed.transform(Eigen::Matrix3d::Identity(), tool.model.origin_at(d.time));
        drawing_snapshot = snapshot_file(out, tip_now);
        write_snapshot(scene, d, placed, tip_now, bonds_at_start, out, resume && s == resumed.step);
        drawing_snapshot.clear();
      }
      ++snapshots_done;
    }
    if (tip_now >= next_vtk) {
      write_vtk(tip_now);
      next_vtk += scene.run.vtk_every;
    }
    // Keep what has been measured on disk as the run goes (a consistent file, written atomically).
    const auto now = std::chrono::steady_clock::now();
    if (now - last_save > std::chrono::seconds(30)) {
      write_file_atomically(csv_path, force_csv(rows));
      last_save = now;
    }
    const bool by_steps = scene.run.checkpoint_every > 0 && s % static_cast<std::uint64_t>(scene.run.checkpoint_every) == 0;
    const bool by_clock = scene.run.checkpoint_minutes > 0 &&
                          now - last_checkpoint > std::chrono::duration<double>(60.0 * scene.run.checkpoint_minutes);
    if ((by_steps || by_clock) && s < total_steps && s != checkpoint_step) {  // (not the one just resumed from)
      checkpoint(s);
      last_checkpoint = now;
    }
  };
  // Where the pass's time goes (this process's share, if resumed): the engine's stages and
  // the files written on the way. Reported in summary.json.
  StageTimes stage_times;
  double output_seconds = 0.0;
  if (resume) {  // what the checkpoint's step had still to write (nothing, unless a write failed)
    try {
      write_outputs(resumed.step);
    } catch (const std::exception& e) {
      throw output_failure(resumed.step, e);
    }
  }
  for (std::uint64_t s = resumed.step + 1; s <= total_steps; ++s) {
    step(model, d, &stage_times);
    const double output_from = omp_get_wtime();
    if (s % static_cast<std::uint64_t>(scene.run.record_every) == 0 || s == total_steps) {
      const ToolState& ts = d.tools[0];
      const double tip = tool.model.origin_at(d.time).x();
      rows.push_back({d.time, tip, ts.force.x(), ts.force.y(), ts.force.z(), ts.torque.x(), ts.torque.y(),
                      ts.torque.z()});
      char extra[64];
      std::snprintf(extra, sizeof extra, "tip %.3f m, draft %.0f N", tip, -ts.force.x());
      progress.update("pass", s, total_steps, extra, false, s == total_steps);
    }
    if (s % 100 == 0) {
      try {
        check_run_state(scene, d, d.step);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) + (checkpoint_step > 0
                                                              ? "; the last checkpoint, " + checkpoint_path + ", is kept"
                                                              : ""));
      }
    }
    try {
      write_outputs(s);
    } catch (const std::exception& e) {
      throw output_failure(s, e);
    }
    output_seconds += omp_get_wtime() - output_from;
  }
  progress.done();
  // The pass's files; the checkpoint goes only once they are all written.
  PassResult result;
  try {
    result = finish_pass(scene, out, d, rows, {model.dt, total_steps, bed.cached, stage_times, output_seconds, t0});
  } catch (const std::exception& e) {
    throw output_failure(total_steps, e);
  }
  std::remove(checkpoint_path.c_str());
  return result;
}


}  // namespace soilbin
