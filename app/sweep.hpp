#pragma once
// Sweeps: any scene keys varied over one or more base scenes, each setting replicated over
// bed seeds, every case one pass; the drafts with their seed-to-seed standard errors.
#include <cstdint>
#include <string>
#include <vector>

namespace soilbin {

// One varied factor: one or more dotted scene keys set together (e.g. particles.kn and
// particles.ks), with the values they take.
struct SweepFactor {
  std::string label;                             // e.g. "tool.friction" (default: the first key)
  std::vector<std::string> keys;                 // dotted scene keys
  std::vector<std::vector<std::string>> values;  // per value, one TOML literal per key
  std::vector<double> numbers;                   // the plotted value (the first key's), NaN if not a number
  std::vector<std::int64_t> seeds;               // one-at-a-time: its own replicate seeds (empty: the sweep's)
  std::vector<int> scenes;                       // one-at-a-time: the base scenes it applies to (empty: all)
};

struct SweepSpec {
  std::string file, name;
  std::vector<std::string> scenes;   // base scenes, relative to the sweep file resolved
  std::vector<std::int64_t> seeds;   // bed.seed of the replicates (empty: each scene's own seed)
  bool grid = false;                 // all combinations; else one factor at a time about the base
  std::string set;                   // TOML overlay applied to every case ([set])
  std::vector<SweepFactor> factors;
  std::vector<std::vector<double>> base_values;  // [scene][factor]: the base's own value of the first key (NaN: not a number or not in the file)
};

// One setting of the factors (the base has none) and its label, e.g. "tool.friction=0.3".
struct SweepSetting {
  std::string label;
  std::vector<std::string> keys, literals;
  int factor = -1;        // one-at-a-time: the factor it varies (-1: the base or a grid)
  double number = 0.0;    // that factor's plotted value
};

struct SweepCase {
  int index = 0;
  int scene = 0, setting = 0;
  std::int64_t seed = -1;  // -1: the scene's own
  std::string dir;         // its output folder
  std::string overlay;     // TOML merged over the scene
};

SweepSpec load_sweep(const std::string& path);

// Short names of the base scenes: the file's stem (with its folder where two share a stem).
std::vector<std::string> sweep_scene_labels(const std::vector<std::string>& scenes);

// A folder name from a setting's label: characters a shell or a file system dislikes become '_'.
std::string sweep_folder_name(const std::string& label);

// The settings in order: one-at-a-time, the base first and then each factor's values (a
// value the base scene already has is left out: it is the base); grid, every combination.
std::vector<SweepSetting> sweep_settings(const SweepSpec& spec);

// Every case, setting by setting, scene by scene, seed by seed; `root` is the sweep's folder.
std::vector<SweepCase> sweep_cases(const SweepSpec& spec, const std::vector<SweepSetting>& settings,
                                   const std::string& root);

// Mean and standard error over replicates (sd with n - 1; se = sd / sqrt(n); 0 for n < 2).
struct Replicates {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0, se = 0.0;
};
Replicates replicate_stats(const std::vector<double>& values);
// b - a seed by seed over the seeds both were run on (the beds are shared, so their noise
// partly cancels), in b's order, with its statistics; values[k] belongs to seeds[k].
Replicates paired_difference(const std::vector<std::int64_t>& seeds_a, const std::vector<double>& a,
                             const std::vector<std::int64_t>& seeds_b, const std::vector<double>& b);

struct SweepOptions {
  std::string file;
  std::string out;        // default output/<folder>-<sweep>
  int threads = 0;
  int case_index = -1;    // run this case alone; -1: every case not finished yet
  bool collect = false;   // run nothing: read the finished cases and write the tables
  bool list = false;      // print the cases and their state, run nothing
  bool dry_run = false;   // print what the cases not finished would need, run nothing
  bool json = false;      // the dry run as JSON
  bool quiet = false;
  bool overwrite = false; // run finished cases again
};

int run_sweep_command(const SweepOptions& options);

}  // namespace soilbin
