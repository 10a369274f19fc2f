// One pass of the scene's tool through its bed: the bed (or a checkpoint) made ready, the run
// and its observers put together, the pass's files written at the end.
#include "app/pass.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

#include "app/bed_cache.hpp"
#include "app/pass_summary.hpp"
#include "app/run_driver.hpp"
#include "app/scene_tool.hpp"
#include "app/snapshot_writer.hpp"
#include "app/vtk_frames.hpp"
#include "sim/snapshot.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// Where a pass starts: the bed with its time step chosen, or the state and progress of the
// checkpoint it resumes from; and the bed's bonds, which the snapshots show broken.
struct PassStart {
  ObtainedBed bed;
  PassProgress progress;
  std::vector<std::array<Index, 2>> bonds_at_start;
};

PassStart start_pass(const Scene& scene, Model& model, Checkpointer& checkpointer, bool resume, bool quiet) {
  PassStart start;
  if (resume) {
    start.bed.data = checkpointer.resume(&start.progress);
    start.bed.cached = true;
    model.dt = start.progress.dt;
    start.bonds_at_start = bond_ids(obtain_bed(scene, model, false, true).data);
    return start;
  }
  start.bed = obtain_bed(scene, model, false, quiet);
  Data& d = start.bed.data;
  choose_time_step(model, d, scene.run.dt_factor, scene.dt_requested);
  d.time = 0.0;
  d.step = 0;
  d.particles.start = d.particles.position;
  start.bonds_at_start = bond_ids(d);
  start.progress.next_vtk = VtkFrames::first_tip(scene, model.tools.at(0).start.x());
  return start;
}

}  // namespace

PassResult run_pass(const Scene& scene, const std::string& out, bool quiet, FolderPolicy policy) {
  const bool resume = policy == FolderPolicy::resume;
  const auto started = std::chrono::steady_clock::now();
  check_requested_time_step(scene);
  const PreparedTool tool = prepare_tool(scene);
  Model model = scene.model;
  claim_output_folder(out, policy);
  model.tools.push_back(tool.model);
  Checkpointer checkpointer(scene, out);
  PassStart start = start_pass(scene, model, checkpointer, resume, quiet);
  Data& d = start.bed.data;
  // (a resumed run takes its last step from the checkpoint: a lowered step moved it)
  const std::uint64_t total_steps =
      start.progress.last_step > 0
          ? start.progress.last_step
          : static_cast<std::uint64_t>(std::ceil((scene.run.end_at - tool.model.start.x()) / scene.tool.speed / model.dt));

  // The observers, each told where a resumed pass had got to.
  RunStateCheck check(scene);
  if (start.progress.has_checks) check.restore(start.progress.checks);
  ForceRecorder forces(d, (fs::path(out) / "force.csv").string(), start.progress.rows, scene.run.stable_from,
                       scene.run.stable_to, quiet);
  SnapshotWriter snapshots(scene, tool, d, start.bonds_at_start, out,
                           static_cast<std::size_t>(start.progress.snapshots_done));
  VtkFrames frames(scene, tool, d, start.bonds_at_start, out, start.progress.next_vtk, resume);
  std::function<std::uint64_t()> run_last_step = [&] { return total_steps; };
  checkpointer.save_with(d, [&](std::uint64_t s) {
    return PassProgress{s, model.dt, frames.next_tip(), static_cast<double>(snapshots.done()), check.record(), true,
                        run_last_step(), forces.rows()};
  });

  // Within a step the events come in this order, so a checkpoint holds the step's row and
  // outputs: an output that fails is written again by the resumed run, to the same bytes.
  RunDriver run(model, d, check, start.progress.step, total_steps);
  run_last_step = [&] { return run.last_step(); };
  // The margin's watch (RunStateCheck): the step lowered as it asks, first of a step's events,
  // and the run's end moved so that the tool still reaches [run] end_at.
  run.every_steps(check.limit_every(), [&](const RunMoment& m) {
    if (!(check.wanted_step() > 0.0 && check.wanted_step() < model.dt)) return;
    const double before = model.dt;
    model.dt = check.wanted_step();
    check.step_lowered(before, m.step);
    run.set_last_step(m.step + static_cast<std::uint64_t>(std::ceil((scene.run.end_at - m.tip) / scene.tool.speed / model.dt)));
  });
  run.every_steps_and_last(static_cast<std::uint64_t>(scene.run.record_every),
                           [&](const RunMoment& m) { forces.record(m); });
  run.at_travel([&] { return snapshots.next_tip(); }, [&](const RunMoment& m) { snapshots.on_travel(m); });
  run.at_travel([&] { return frames.next_tip(); }, [&](const RunMoment& m) { frames.on_travel(m); });
  run.every_seconds(30.0, [&](const RunMoment&) { forces.save(); });  // what is measured kept on disk
  RunDriver::Clock checkpoint_clock{};
  const auto checkpoint_due = [&](const RunMoment& m) {
    if (checkpointer.on_due(m)) run.restart(checkpoint_clock);  // (any checkpoint restarts the clock's count)
  };
  run.every_steps(static_cast<std::uint64_t>(std::max(0, scene.run.checkpoint_every)), checkpoint_due);
  checkpoint_clock = run.every_seconds(60.0 * scene.run.checkpoint_minutes, checkpoint_due);
  run.when_an_event_fails([&](const RunMoment& m, const std::exception& e) {
    throw checkpointer.stopped_by(e, m.step, m.total, !snapshots.drawing_unsaved());
  });

  StageTimes stage_times;
  try {
    run.go(&stage_times);
  } catch (const UnstableRun& e) {
    throw UnstableRun(e.what() + checkpointer.kept_note());
  }
  forces.done();
  // The pass's files; the checkpoint goes only once they are all written.
  PassResult result;
  try {
    result = finish_pass(scene, out, d, forces.rows(),
                         {model.dt, run.last_step(), start.bed.cached, stage_times, run.seconds_in_events(), &check, started});
  } catch (const std::exception& e) {
    throw checkpointer.stopped_by(e, run.last_step(), run.last_step(), true);
  }
  checkpointer.remove();
  return result;
}

}  // namespace soilbin
