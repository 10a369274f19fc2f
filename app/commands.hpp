#pragma once
// The soilbin subcommands; each returns the process exit code.
#include <limits>
#include <string>
#include <vector>

namespace soilbin {

struct BedOptions {
  std::string scene;
  std::string out;       // folder for summary.json (default output/<scene name>)
  int threads = 0;       // 0: scene or OpenMP default
  bool json = false;     // print summary.json on stdout
  bool rebuild = false;  // ignore the cache
  bool quiet = false;
  bool dry_run = false;  // print what it would need (particles, memory, disk, time) and stop
  std::string export_file;  // write the settled bed here (app/bed_export.hpp)
  std::string format;       // its format: "csv", "liggghts", or empty (from the extension)
  std::vector<std::string> settings;  // --set KEY=VALUE
};

int run_bed_command(const BedOptions& options);

struct ToolOptions {
  std::string scene;
  std::string stl;     // write the mounted tool here
  std::string png;     // draw the tool here
  bool ascii = false;  // ASCII STL instead of binary
  bool json = false;
  std::vector<std::string> settings;  // --set KEY=VALUE
};

int run_tool_command(const ToolOptions& options);

struct RunOptions {
  std::string scene;
  std::string out;   // default output/<folder>-<scene>
  int threads = 0;
  bool json = false;
  bool quiet = false;
  bool resume = false;     // continue from the output folder's checkpoint
  bool overwrite = false;  // replace an earlier run's folder
  bool dry_run = false;    // print what it would need (particles, memory, disk, time) and stop
  std::vector<std::string> settings;  // --set KEY=VALUE over the scene
};

int run_run_command(const RunOptions& options);

struct SceneOptions {
  std::string scene;
  std::vector<std::string> settings;  // --set KEY=VALUE over the scene
  bool json = false;
};

int run_scene_command(const SceneOptions& options);

struct KeysOptions {
  std::string update;  // a Markdown file whose section of scene keys is written afresh (empty: print)
};

int run_keys_command(const KeysOptions& options);

struct RenderOptions {
  std::string snapshot;
  std::string view = "side", field = "speed";
  std::string size;            // WxH
  std::string out;             // PNG file
  double centre = std::numeric_limits<double>::quiet_NaN();
  double slab = 0.0;           // 0: one diameter
  std::vector<double> camera;  // azimuth, elevation, zoom
  bool bonds = false;
  bool json = false;
};

int run_render_command(const RenderOptions& options);

}  // namespace soilbin
