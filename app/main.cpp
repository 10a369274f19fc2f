// The soilbin command line: reads scene files and hands them to sim, geometry and render.
#include <CLI/CLI.hpp>
#include <array>
#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "app/narrow_tine.hpp"
#include "app/study.hpp"
#include "app/soiltest.hpp"
#include "app/sweep.hpp"

namespace {

// The options every command that builds or runs shares.
void add_out_threads_quiet(CLI::App* c, std::string& out, const std::string& out_help, int& threads, bool& quiet) {
  c->add_option("--out", out, out_help);
  c->add_option("--threads", threads, "OpenMP threads (results do not depend on it)")->check(CLI::Range(1, 1024));
  c->add_flag("--quiet", quiet, "no progress output");
}

// --case and --collect: a study or sweep split into cases (cluster array tasks, sessions).
void add_case_options(CLI::App* c, int& case_index, bool& collect) {
  c->add_option("--case", case_index, "run this case alone (0-based; for cluster array tasks)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--collect", collect, "run nothing: read the finished cases and write the tables and figures");
}

CLI::App* add_bed_command(CLI::App& app, soilbin::BedOptions& bed) {
  CLI::App* bed_cmd = app.add_subcommand("bed", "build (or reuse from the cache) the settled, bonded bed of a scene");
  bed_cmd->add_option("scene", bed.scene, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  bed_cmd->add_option("--out", bed.out, "output folder for summary.json");
  bed_cmd->add_option("--threads", bed.threads, "OpenMP threads (results do not depend on it)")->check(CLI::Range(1, 1024));
  bed_cmd->add_flag("--json", bed.json, "print the summary as JSON on stdout");
  bed_cmd->add_flag("--rebuild", bed.rebuild, "build the bed even if a cached one exists");
  bed_cmd->add_flag("--quiet", bed.quiet, "no progress output");
  bed_cmd->add_option("--set", bed.settings, "KEY=VALUE: set a scene key for this bed (repeatable), e.g. bed.seed=3");
  bed_cmd->add_flag("--dry-run", bed.dry_run, "print what the bed would need (particles, memory, disk, time) and stop");
  bed_cmd->add_option("--export", bed.export_file,
                      "write the settled bed to this file: CSV (.csv, with .bonds.csv and .contacts.csv beside it) or a "
                      "LIGGGHTS data file (.data, .lmp, .liggghts)");
  bed_cmd->add_option("--format", bed.format, "the export's format when its extension does not say")
      ->check(CLI::IsMember({"csv", "liggghts"}));
  return bed_cmd;
}

CLI::App* add_tool_command(CLI::App& app, soilbin::ToolOptions& tool) {
  CLI::App* tool_cmd = app.add_subcommand("tool", "build the scene's tool, check it, and write it as STL");
  tool_cmd->add_option("scene", tool.scene, "scene file (TOML) with a [tool] table")->required()->check(CLI::ExistingFile);
  tool_cmd->add_option("--stl", tool.stl, "write the mounted tool (bed coordinates) to this STL file");
  tool_cmd->add_flag("--ascii", tool.ascii, "ASCII STL instead of binary");
  tool_cmd->add_option("--png", tool.png, "draw the tool (side view and a close-up of its point) into this PNG");
  tool_cmd->add_flag("--json", tool.json, "print the description as JSON on stdout");
  tool_cmd->add_option("--set", tool.settings, "KEY=VALUE: set a scene key (repeatable), e.g. tool.shape.N=0.12")
      ->allow_extra_args(false);
  return tool_cmd;
}

CLI::App* add_run_command(CLI::App& app, soilbin::RunOptions& run) {
  CLI::App* run_cmd = app.add_subcommand("run", "one pass of the scene's tool through its bed: force.csv, summary.json");
  run_cmd->add_option("scene", run.scene, "scene file (TOML) with a [tool] table")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out, "output folder");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (results do not depend on it)")->check(CLI::Range(1, 1024));
  run_cmd->add_option("--set", run.settings, "KEY=VALUE: set a scene key for this run (repeatable), e.g. tool.friction=0.3")
      ->allow_extra_args(false);
  run_cmd->add_flag("--json", run.json, "print the summary as JSON on stdout");
  run_cmd->add_flag("--quiet", run.quiet, "no progress output");
  run_cmd->add_flag("--dry-run", run.dry_run, "print what the pass would need (particles, memory, disk, time) and stop");
  CLI::Option* resume_flag =
      run_cmd->add_flag("--resume", run.resume, "continue a killed run from its folder's checkpoint (pass.sbck)");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace the results of an earlier run in the output folder")
      ->excludes(resume_flag);
  return run_cmd;
}

CLI::App* add_render_command(CLI::App& app, soilbin::RenderOptions& render) {
  CLI::App* render_cmd = app.add_subcommand("render", "draw a figure of a snapshot written by a run (snapshot_*.sbsn)");
  render_cmd->add_option("snapshot", render.snapshot, "snapshot file")->required()->check(CLI::ExistingFile);
  render_cmd->add_option("--view", render.view, "side, front or 3d")
      ->check(CLI::IsMember({"side", "front", "3d"}));
  render_cmd->add_option("--field", render.field, "speed, displacement or force")
      ->check(CLI::IsMember({"speed", "displacement", "force"}));
  render_cmd->add_option("--size", render.size, "WIDTHxHEIGHT in pixels (default 1600x900)");
  render_cmd->add_option("--out", render.out, "PNG file to write")->required();
  render_cmd->add_option("--centre", render.centre,
                         "slab middle, m: y for side (default the tool's mid-plane), x for front (default 50 mm "
                         "behind the tip); for 3d the cut-away plane y");
  render_cmd->add_option("--slab", render.slab, "slab thickness, m (default one particle diameter)")
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--camera", render.camera, "3d camera: azimuth,elevation,zoom (degrees, degrees, factor)")
      ->delimiter(',')
      ->expected(3);
  render_cmd->add_flag("--bonds", render.bonds, "force field: draw intact bonds beneath the network");
  render_cmd->add_flag("--json", render.json, "print what was drawn and measured as JSON");
  return render_cmd;
}

std::array<CLI::App*, 2> add_study_commands(CLI::App& app, soilbin::StudyOptions& study) {
  CLI::App* cal_cmd = app.add_subcommand("calibrate", "sweep the study's parameter on its calibration tool");
  CLI::App* study_cmd = app.add_subcommand("study", "calibrate, then predict every point; report.md and figures");
  for (CLI::App* c : {cal_cmd, study_cmd}) {
    c->add_option("study", study.file, "study file (TOML)")->required()->check(CLI::ExistingFile);
    add_out_threads_quiet(c, study.out, "output folder (default output/<folder>-<study>)", study.threads, study.quiet);
    add_case_options(c, study.case_index, study.collect);
    c->add_flag("--list", study.list, "print the cases, their folders and states; run nothing");
    c->add_flag("--dry-run", study.dry_run, "print what the cases not finished would need (memory, disk, time) and stop");
    c->add_flag("--json", study.json, "with --dry-run: the estimate as JSON");
    c->add_flag("--overwrite", study.overwrite, "run finished cases again (the folder's earlier results are replaced)");
  }
  study_cmd->add_flag("--partial", study.partial,
                      "with --collect: while cases are missing, the tables of the finished ones (report-partial.md, "
                      "study-partial.json; each draft over the seeds finished)");
  return {cal_cmd, study_cmd};
}

CLI::App* add_sweep_command(CLI::App& app, soilbin::SweepOptions& sweep) {
  CLI::App* sweep_cmd =
      app.add_subcommand("sweep", "vary scene keys over base scenes and bed seeds: sweep.csv with standard errors");
  sweep_cmd->add_option("sweep", sweep.file, "sweep file (TOML)")->required()->check(CLI::ExistingFile);
  add_out_threads_quiet(sweep_cmd, sweep.out, "output folder (default output/<folder>-<sweep>)", sweep.threads, sweep.quiet);
  add_case_options(sweep_cmd, sweep.case_index, sweep.collect);
  sweep_cmd->add_flag("--list", sweep.list, "print the cases, their folders and states; run nothing");
  sweep_cmd->add_flag("--dry-run", sweep.dry_run, "print what the cases not finished would need (memory, disk, time) and stop");
  sweep_cmd->add_flag("--json", sweep.json, "with --dry-run: the estimate as JSON");
  sweep_cmd->add_flag("--overwrite", sweep.overwrite, "run finished (or stale) cases again");
  return sweep_cmd;
}

CLI::App* add_soiltest_command(CLI::App& app, soilbin::SoilTestOptions& soil) {
  CLI::App* soil_cmd = app.add_subcommand("soiltest", "virtual soil tests on the scene's soil: direct shear or cone penetration");
  soil_cmd->add_option("scene", soil.scene, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  soil_cmd->add_option("--test", soil.test, "shear (Mohr-Coulomb c and phi) or cone (cone index against depth)")
      ->required()
      ->check(CLI::IsMember({"shear", "cone"}));
  add_out_threads_quiet(soil_cmd, soil.out, "output folder (default output/<folder>-<scene>-<test>)", soil.threads,
                        soil.quiet);
  soil_cmd->add_option("--speed", soil.speed, "m/s: the upper box's (default 0.01) or the cone's (default 0.1)")
      ->check(CLI::PositiveNumber);
  soil_cmd->add_option("--stresses", soil.normal_stresses, "shear: normal stresses in kPa (default 5,10,15,20)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  soil_cmd->add_option("--box", soil.box, "shear: the box's side; cone: the bin's side, m (defaults 20 diameters; 6 cone diameters)")
      ->check(CLI::PositiveNumber);
  soil_cmd->add_option("--depth", soil.depth, "cone: the deepest depth of the cone's base, m (default 0.45)")
      ->check(CLI::PositiveNumber);
  soil_cmd->add_option("--base-diameters", soil.base_diameters, "cone: base diameter in particle diameters (default 5)")
      ->check(CLI::Range(1.0, 100.0));
  soil_cmd->add_option("--set", soil.settings, "KEY=VALUE: set a scene key for this test (repeatable), e.g. particles.kn=3e4")
      ->allow_extra_args(false);
  soil_cmd->add_flag("--json", soil.json, "print the summary as JSON on stdout");
  soil_cmd->add_flag("--overwrite", soil.overwrite, "replace the results of an earlier test in the output folder");
  return soil_cmd;
}

CLI::App* add_scene_command(CLI::App& app, soilbin::SceneOptions& scene) {
  CLI::App* scene_cmd =
      app.add_subcommand("scene", "print the resolved scene (includes and --set applied), each value with its file and line");
  scene_cmd->add_option("scene", scene.scene, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  scene_cmd->add_option("--set", scene.settings, "KEY=VALUE: set a scene key (repeatable)")->allow_extra_args(false);
  scene_cmd->add_flag("--json", scene.json, "print {key: {value, origin}} as JSON");
  return scene_cmd;
}

CLI::App* add_keys_command(CLI::App& app, soilbin::KeysOptions& keys) {
  CLI::App* keys_cmd = app.add_subcommand("keys", "every scene key with its default, range, unit and meaning (Markdown)");
  keys_cmd->add_option("--update", keys.update, "write the section of scene keys of this Markdown file afresh (docs/scenes.md)")
      ->check(CLI::ExistingFile);
  return keys_cmd;
}

CLI::App* add_estimate_command(CLI::App& app, soilbin::EstimateOptions& est) {
  CLI::App* est_cmd = app.add_subcommand(
      "estimate", "analytic draft of a narrow tine from c and phi (wedge and crescents, lateral flow below the critical depth)");
  est_cmd->add_option("--width", est.tine.width, "tine width, m")->required()->check(CLI::PositiveNumber);
  est_cmd->add_option("--depth", est.tine.depth, "working depth, m")->required()->check(CLI::PositiveNumber);
  est_cmd->add_option("--rake", est.tine.rake_deg, "rake angle from the horizontal, deg (default 90: vertical)")
      ->check(CLI::Range(0.1, 90.0));
  est_cmd->add_option("--speed", est.tine.speed, "m/s, for the inertia term (default 0)")->check(CLI::NonNegativeNumber);
  est_cmd->add_option("--c", est.cohesion_kpa, "soil cohesion, kPa")->required()->check(CLI::NonNegativeNumber);
  est_cmd->add_option("--phi", est.soil.friction_deg, "soil internal friction angle, deg")->required()->check(CLI::Range(0.0, 59.9));
  est_cmd->add_option("--density", est.density, "soil bulk density, kg/m3 (default 1656)")->check(CLI::PositiveNumber);
  est_cmd->add_option("--tool-friction", est.tool_friction, "soil-tool friction coefficient (default 0.5)")
      ->check(CLI::NonNegativeNumber);
  est_cmd->add_flag("--json", est.json, "print the estimate as JSON");
  return est_cmd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"soilbin: a DEM virtual soil bin for tillage tools"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "soilbin 0.1.0");

  soilbin::BedOptions bed;
  soilbin::ToolOptions tool;
  soilbin::RunOptions run;
  soilbin::RenderOptions render;
  soilbin::StudyOptions study;
  soilbin::SweepOptions sweep;
  soilbin::SoilTestOptions soil;
  soilbin::SceneOptions scene;
  soilbin::KeysOptions keys;
  soilbin::EstimateOptions est;
  CLI::App* bed_cmd = add_bed_command(app, bed);
  CLI::App* tool_cmd = add_tool_command(app, tool);
  CLI::App* run_cmd = add_run_command(app, run);
  CLI::App* render_cmd = add_render_command(app, render);
  const auto [cal_cmd, study_cmd] = add_study_commands(app, study);
  CLI::App* sweep_cmd = add_sweep_command(app, sweep);
  CLI::App* soil_cmd = add_soiltest_command(app, soil);
  CLI::App* scene_cmd = add_scene_command(app, scene);
  CLI::App* keys_cmd = add_keys_command(app, keys);
  CLI::App* est_cmd = add_estimate_command(app, est);

  CLI11_PARSE(app, argc, argv);
  try {
    if (bed_cmd->parsed()) return soilbin::run_bed_command(bed);
    if (tool_cmd->parsed()) return soilbin::run_tool_command(tool);
    if (run_cmd->parsed()) return soilbin::run_run_command(run);
    if (render_cmd->parsed()) return soilbin::run_render_command(render);
    if (cal_cmd->parsed()) return soilbin::run_calibrate_command(study);
    if (study_cmd->parsed()) return soilbin::run_study_command(study);
    if (sweep_cmd->parsed()) return soilbin::run_sweep_command(sweep);
    if (soil_cmd->parsed()) return soilbin::run_soiltest_command(soil);
    if (scene_cmd->parsed()) return soilbin::run_scene_command(scene);
    if (keys_cmd->parsed()) return soilbin::run_keys_command(keys);
    if (est_cmd->parsed()) return soilbin::run_estimate_command(est);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "soilbin: %s\n", e.what());
    return 1;
  }
  return 0;
}
