// `soilbin sweep`: the plan (settings, cases, overlays, refusals), and a whole sweep on a tiny
// bed whose sweep.csv is checked against the cases' own summaries; split into --case runs
// and --collect, it gives the same tables.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/scene.hpp"
#include "app/sweep.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace soilbin;

namespace {

int run(const std::string& args) { return soilbin::testing::run_soilbin(args); }
using soilbin::testing::slurp;

// A bed of a few hundred spheres and a short pass: seconds per case.
fs::path tiny_scene(const fs::path& root) {
  fs::create_directories(root);
  const fs::path scene = root / "tiny.toml";
  soilbin::testing::write_tiny_scene(scene, root / "cache");
  return scene;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// sweep.csv rows by "scene/setting": the columns by name.
std::map<std::string, std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cell;
    bool quoted = false;
    for (char c : l) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) { out.push_back(cell); cell.clear(); }
      else cell += c;
    }
    out.push_back(cell);
    return out;
  };
  const std::vector<std::string> head = split(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < head.size() && k < cells.size(); ++k) row[head[k]] = cells[k];
    rows[row["scene"] + "/" + row["setting"]] = row;
  }
  return rows;
}

// A folder with the tiny scene and a sweep file of this text beside it; the sweep's plan.
SweepSpec plan(const std::string& folder, const std::string& sweep_text) {
  const fs::path root = fs::temp_directory_path() / folder;
  fs::remove_all(root);
  tiny_scene(root);
  return load_sweep(write(root / "sweep.toml", sweep_text).string());
}

}  // namespace

TEST(Sweep, ReplicateStatisticsByHand) {
  const Replicates r = replicate_stats({1.0, 2.0, 6.0});
  EXPECT_EQ(r.n, 3u);
  EXPECT_DOUBLE_EQ(r.mean, 3.0);
  EXPECT_NEAR(r.sd, std::sqrt((4.0 + 1.0 + 9.0) / 2.0), 1e-12);
  EXPECT_NEAR(r.se, r.sd / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(replicate_stats({5.0}).se, 0.0);
}

TEST(Sweep, OneAtATimePlanLeavesOutTheBaseValueAndLaysTheOverlay) {
  const SweepSpec spec =
      plan("soilbin_sweep_plan", "scenes = [\"tiny.toml\"]\nseeds = [3, 4]\n[set]\nrun.record_every = 5\n"
                                 "[[vary]]\nkey = \"tool.friction\"\nvalues = [0.0, 0.5, 0.3]\n"
                                 "[[vary]]\nkeys = [\"particles.kn\", \"particles.ks\"]\nlabel = \"Kn\"\n"
                                 "values = [9e3]\nseeds = [4]\n");
  const auto settings = sweep_settings(spec);
  ASSERT_EQ(settings.size(), 5u);  // base, three frictions, one Kn
  const auto cases = sweep_cases(spec, settings, "out");
  // friction 0.5 is the scene's own: only base, 0.0 and 0.3 over two seeds, and Kn on its own seed.
  ASSERT_EQ(cases.size(), 7u);
  for (const SweepCase& c : cases) EXPECT_NE(settings[c.setting].label, "tool.friction=0.5");
  EXPECT_DOUBLE_EQ(spec.base_values[0][0], 0.5);
  const SweepCase& kn = cases.back();
  EXPECT_EQ(settings[kn.setting].label, "Kn=9000.0");
  EXPECT_EQ(kn.seed, 4);
  const Scene s = load_scene(spec.scenes[0], kn.overlay, "case");
  EXPECT_EQ(s.bed.material.kn, 9e3);
  EXPECT_EQ(s.bed.material.ks, 9e3);
  EXPECT_EQ(s.bed.seed, 4u);
  EXPECT_EQ(s.run.record_every, 5);
  EXPECT_EQ(s.tool.friction, 0.5);  // not this case's factor
  EXPECT_NE(s.text.find("particles"), std::string::npos) << "the overlay is part of the scene's text (checkpoints)";
}

TEST(Sweep, AFactorMayKeepToSomeScenes) {
  const fs::path root = fs::temp_directory_path() / "soilbin_sweep_scenes";
  fs::remove_all(root);
  const fs::path scene = tiny_scene(root);
  fs::copy_file(scene, root / "other.toml");
  const fs::path file = write(root / "s.toml",
                              "scenes = [\"tiny.toml\", \"other.toml\"]\n"
                              "[[vary]]\nkey = \"tool.shape.w\"\nvalues = [0.04]\nscenes = [\"other\"]\n");
  const SweepSpec spec = load_sweep(file.string());
  const auto cases = sweep_cases(spec, sweep_settings(spec), "out");
  ASSERT_EQ(cases.size(), 3u);  // both bases, and the factor on "other" alone
  EXPECT_EQ(cases[2].scene, 1);
  write(root / "bad.toml", "scenes = [\"tiny.toml\"]\n[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04]\nscenes = [\"T9\"]\n");
  EXPECT_THROW(load_sweep((root / "bad.toml").string()), SceneError);
}

TEST(Sweep, GridIsEveryCombination) {
  const SweepSpec spec = plan("soilbin_sweep_grid", "scenes = [\"tiny.toml\"]\nmode = \"grid\"\n"
                                                    "[[vary]]\nkey = \"tool.friction\"\nvalues = [0.0, 0.5]\n"
                                                    "[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04, 0.05, 0.06]\n");
  const auto settings = sweep_settings(spec);
  ASSERT_EQ(settings.size(), 6u);
  EXPECT_EQ(settings[5].label, "tool.friction=0.5,tool.depth=0.06");
  EXPECT_EQ(sweep_cases(spec, settings, "out").size(), 6u);  // a grid leaves nothing out
}

TEST(Sweep, MistakesAreRefusedWithTheirPlace) {
  const fs::path root = fs::temp_directory_path() / "soilbin_sweep_bad";
  fs::remove_all(root);
  tiny_scene(root);
  auto message = [&](const std::string& text) {
    const fs::path file = write(root / "bad.toml", text);
    try {
      const SweepSpec spec = load_sweep(file.string());
      const auto settings = sweep_settings(spec);
      for (const SweepCase& c : sweep_cases(spec, settings, "out")) load_scene(spec.scenes[c.scene], c.overlay, "case");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("scenes = [\"tiny.toml\"]\nsedes = [1]\n").find("unknown key 'sedes'"), std::string::npos);
  EXPECT_NE(message("scenes = [\"nothere.toml\"]\n").find("does not exist"), std::string::npos);
  EXPECT_NE(message("scenes = [\"tiny.toml\"]\n[set]\ntool.shape.w = 0.1\n[[vary]]\nkey = \"tool.shape\"\nvalues = [0.2]\n")
                .find("is a table in [set]"),
            std::string::npos);
  EXPECT_NE(message("scenes = [\"tiny.toml\"]\nseeds = [1]\n[[vary]]\nkey = \"bed.seed\"\nvalues = [2]\n").find("bed.seed"),
            std::string::npos);
  // A misspelt scene key is caught by the scene's own check, naming the case.
  const std::string typo = message("scenes = [\"tiny.toml\"]\n[[vary]]\nkey = \"tool.frction\"\nvalues = [0.2]\n");
  EXPECT_NE(typo.find("unknown key 'tool.frction'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("case"), std::string::npos) << typo;
}

TEST(Sweep, TablesMatchTheCasesAndSplitRunsCollectTheSame) {
  const fs::path root = fs::temp_directory_path() / "soilbin_sweep_run";
  fs::remove_all(root);
  tiny_scene(root);
  const fs::path file = write(root / "sweep.toml",
                              "name = \"tiny\"\nscenes = [\"tiny.toml\"]\nseeds = [1, 2]\n"
                              "[[vary]]\nkey = \"tool.friction\"\nvalues = [0.0, 0.3]\n");
  const fs::path whole = root / "whole";
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + whole.string()), 0);
  const auto rows = read_csv(whole / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::map<std::string, std::map<std::int64_t, double>> drafts;  // setting -> seed -> draft
  for (const std::string setting : {"base", "tool.friction=0.0", "tool.friction=0.3"}) {
    std::vector<double> d;
    for (int seed : {1, 2}) {
      const fs::path dir = whole / "tiny" / setting / ("seed-" + std::to_string(seed));
      const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
      const nlohmann::json c = nlohmann::json::parse(slurp(dir / "case.json"));
      EXPECT_EQ(c["seed"], seed);
      d.push_back(summary["draft_mean"]);
      drafts[setting][seed] = d.back();
    }
    const auto& row = rows.at("tiny/" + setting);
    const double mean = 0.5 * (d[0] + d[1]);
    const double se = std::abs(d[0] - d[1]) / 2.0;  // sd of two values is |a - b| / sqrt(2); se = sd / sqrt(2)
    EXPECT_EQ(row.at("n_seeds"), "2");
    EXPECT_NEAR(std::stod(row.at("draft_mean_N")), mean, 1e-6 * std::abs(mean));
    EXPECT_NEAR(std::stod(row.at("draft_se_N")), se, 1e-6 * std::abs(mean));
    if (setting != "base") {
      const double effect = 0.5 * ((drafts[setting][1] - drafts["base"][1]) + (drafts[setting][2] - drafts["base"][2]));
      EXPECT_NEAR(std::stod(row.at("effect_vs_base_N")), effect, 1e-6 * std::abs(mean));
    }
  }
  EXPECT_NE(drafts["base"][1], drafts["base"][2]) << "the seeds made different beds";
  EXPECT_LT(std::stod(rows.at("tiny/tool.friction=0.0").at("draft_mean_N")),
            std::stod(rows.at("tiny/base").at("draft_mean_N")))
      << "a frictionless tool needs less draft";
  EXPECT_TRUE(fs::exists(whole / "sweep_tool.friction.png"));

  // The same sweep as six --case runs and a --collect: the same tables, to the byte.
  const fs::path split = root / "split";
  for (int k = 0; k < 6; ++k)
    ASSERT_EQ(run("sweep " + file.string() + " --quiet --case " + std::to_string(k) + " --out " + split.string()), 0);
  EXPECT_FALSE(fs::exists(split / "sweep.csv")) << "a single case writes no tables";
  ASSERT_EQ(run("sweep " + file.string() + " --collect --out " + split.string()), 0);
  auto without_folders = [](std::string csv) {  // cases.csv ends with each case's wall time and folder
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      line = line.substr(0, line.rfind(','));
      out += line.substr(0, line.rfind(',')) + "\n";
    }
    return out;
  };
  EXPECT_EQ(slurp(split / "sweep.csv"), slurp(whole / "sweep.csv"));
  EXPECT_EQ(without_folders(slurp(split / "cases.csv")), without_folders(slurp(whole / "cases.csv")));

  // A finished sweep run again runs nothing; a changed base scene makes its cases stale.
  const fs::path one = whole / "tiny" / "base" / "seed-1" / "summary.json";
  const auto written = fs::last_write_time(one);
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + whole.string()), 0);
  EXPECT_EQ(fs::last_write_time(one), written) << "a finished case was run again";
  std::ofstream(root / "tiny.toml", std::ios::app) << "[damping]\nlocal = 0.6\n";
  EXPECT_NE(run("sweep " + file.string() + " --quiet --out " + whole.string()), 0);
}

TEST(Sweep, AFailingCaseIsRecordedAndTheOthersRun) {
  const fs::path root = fs::temp_directory_path() / "soilbin_sweep_fail";
  fs::remove_all(root);
  tiny_scene(root);
  // A time step above the stability limit is refused by the pass: that case fails.
  const fs::path file = write(root / "sweep.toml",
                              "scenes = [\"tiny.toml\"]\n[[vary]]\nkey = \"run.dt_factor\"\nvalues = [0.95]\n");
  const fs::path out = root / "out";
  EXPECT_NE(run("sweep " + file.string() + " --quiet --out " + out.string()), 0);
  const fs::path failed = out / "tiny" / "run.dt_factor=0.95" / "own-seed" / "failed.txt";
  ASSERT_TRUE(fs::exists(failed));
  EXPECT_NE(slurp(failed).find("stability"), std::string::npos) << slurp(failed);
  EXPECT_TRUE(fs::exists(out / "tiny" / "base" / "own-seed" / "summary.json"));
  const auto rows = read_csv(out / "sweep.csv");
  EXPECT_EQ(rows.at("tiny/base").at("n_seeds"), "1");
  EXPECT_EQ(rows.at("tiny/run.dt_factor=0.95").at("n_seeds"), "0");
}

TEST(Sweep, ClashingKeysAndSharedFoldersAreRefused) {
  const fs::path root = fs::temp_directory_path() / "soilbin_sweep_clash";
  fs::remove_all(root);
  tiny_scene(root);
  auto refused = [&](const std::string& text, const std::string& says) {
    const fs::path file = write(root / "bad.toml", text);
    try {
      const SweepSpec spec = load_sweep(file.string());
      sweep_cases(spec, sweep_settings(spec), "out");
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << text;
  };
  refused("scenes = [\"tiny.toml\"]\nmode = \"grid\"\n[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04]\n"
          "[[vary]]\nkey = \"tool.depth\"\nvalues = [0.05]\n",
          "varied by two factors");
  refused("scenes = [\"tiny.toml\"]\n[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04, 0.04]\n", "would share");
  refused("scenes = [\"tiny.toml\"]\nseeds = [1, 2]\n[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04]\nseeds = [3]\n",
          "not one of the sweep's seeds");
  // A [set] table beside a varied key in it is fine.
  const fs::path ok = write(root / "ok.toml", "scenes = [\"tiny.toml\"]\n[set]\ntool.speed = 1.0\n"
                                              "[[vary]]\nkey = \"tool.depth\"\nvalues = [0.04]\n");
  EXPECT_NO_THROW(load_sweep(ok.string()));
  // A factor may move a value [set] gives: [set]'s value is the base, the factor's replaces it.
  const fs::path moved = write(root / "moved.toml", "scenes = [\"tiny.toml\"]\n[set]\ntool.depth = 0.03\n"
                                                    "[[vary]]\nkey = \"tool.depth\"\nvalues = [0.03, 0.04]\n");
  const SweepSpec spec = load_sweep(moved.string());
  const std::vector<SweepCase> cases = sweep_cases(spec, sweep_settings(spec), "out");
  ASSERT_EQ(cases.size(), 2u) << "0.03 is the base itself, not run twice";
  int at_004 = 0;
  for (const SweepCase& c : cases) {
    const double depth = load_scene(spec.scenes[c.scene], c.overlay, "case").tool.depth;
    EXPECT_TRUE(depth == 0.03 || depth == 0.04) << depth;
    at_004 += depth == 0.04;
  }
  EXPECT_EQ(at_004, 1);
}
