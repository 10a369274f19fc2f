// The SLURM scripts (scripts/slurm/): they parse (bash -n), and submit.sh submits a study's
// stages in the order its cases need, each after the one before (a stand-in `sbatch` on the
// PATH records the submissions and hands out job numbers).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using soilbin::testing::slurp;

namespace {

const fs::path kScripts = fs::path(SOILBIN_SCENES).parent_path() / "scripts" / "slurm";

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A stand-in sbatch: logs its arguments one submission a line, prints job numbers 101, 102, ...
void fake_sbatch(const fs::path& root) {
  const fs::path bin = root / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch") << "#!/bin/bash\nn=$(( $(wc -l < " << (root / "log").string() << " 2>/dev/null || echo 0) + 101 ))\n"
                                << "echo \"$*\" >> " << (root / "log").string() << "\necho $n\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
}

// A fresh folder holding the stand-in sbatch and the tiny scene.
fs::path fresh_root(const std::string& name) {
  const fs::path root = fs::path(SOILBIN_TEST_OUT) / name;
  fs::remove_all(root);
  fs::create_directories(root);
  fake_sbatch(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache");
  return root;
}

// `submit.sh <args>` with the stand-in sbatch first on the PATH; its exit code (output in `said`).
int submit(const fs::path& root, const std::string& args) {
  return shell("PATH=" + (root / "bin").string() + ":$PATH SOILBIN=" + SOILBIN_EXE + " " +
               (kScripts / "submit.sh").string() + " " + args + " > " + (root / "said").string() + " 2>&1");
}

}  // namespace

TEST(Cluster, TheScriptsParse) {
  for (const char* script : {"study.sbatch", "submit.sh"})
    EXPECT_EQ(shell("bash -n " + (kScripts / script).string()), 0) << script;
}

TEST(Cluster, AStudyIsSubmittedInTheOrderItsCasesNeed) {
  const fs::path root = fresh_root("cluster_study");
  std::ofstream(root / "study.toml") << "name = \"cluster\"\nseeds = [1, 2]\n"
                                     << "[calibration]\nscene = \"tiny.toml\"\nparameter = \"tool.friction\"\n"
                                     << "values = [0.2, 0.5]\nrefine = 2\nmeasured = 50.0\n"
                                     << "[points.P]\nscene = \"tiny.toml\"\nmeasured = 10.0\n";
  const std::string study = (root / "study.toml").string();
  ASSERT_EQ(submit(root, "study " + study + " --out " + (root / "out").string()), 0) << slurp(root / "said");
  const std::vector<std::string> jobs = lines_of(slurp(root / "log"));
  // Seven cases: the sweep 0..1, refinement 2..3, the chosen value on seed 2 (4), the point on
  // both seeds (5..6): the sweep, two refinement steps, the rest, the collection.
  ASSERT_EQ(jobs.size(), 5u) << slurp(root / "log");
  EXPECT_NE(jobs[0].find("--array=0-1 "), std::string::npos) << jobs[0];
  EXPECT_EQ(jobs[0].find("--dependency"), std::string::npos) << jobs[0];
  EXPECT_NE(jobs[1].find("--array=2 --dependency=afterok:101"), std::string::npos) << jobs[1];
  EXPECT_NE(jobs[2].find("--array=3 --dependency=afterok:102"), std::string::npos) << jobs[2];
  EXPECT_NE(jobs[3].find("--array=4-6 --dependency=afterok:103"), std::string::npos) << jobs[3];
  EXPECT_NE(jobs[4].find("--dependency=afterok:104"), std::string::npos) << jobs[4];
  EXPECT_EQ(jobs[4].find("--array"), std::string::npos) << "the collection is one task: " << jobs[4];
  for (const std::string& j : jobs) {
    EXPECT_NE(j.find("study.sbatch study " + study + " --out " + (root / "out").string()), std::string::npos) << j;
  }
  EXPECT_FALSE(fs::exists(root / "out")) << "submitting runs nothing";
}

TEST(Cluster, ASweepIsOneArrayThenTheCollection) {
  const fs::path root = fresh_root("cluster_sweep");
  std::ofstream(root / "sweep.toml") << "scenes = [\"tiny.toml\"]\nseeds = [1, 2]\n"
                                     << "[[vary]]\nkey = \"tool.friction\"\nvalues = [0.3]\nseeds = [1]\n";
  ASSERT_EQ(submit(root, "sweep " + (root / "sweep.toml").string()), 0) << slurp(root / "said");
  const std::vector<std::string> jobs = lines_of(slurp(root / "log"));
  ASSERT_EQ(jobs.size(), 2u) << slurp(root / "log");
  EXPECT_NE(jobs[0].find("--array=0-2 "), std::string::npos) << "base on two seeds, one factor: " << jobs[0];
  EXPECT_NE(jobs[1].find("--dependency=afterok:101"), std::string::npos) << jobs[1];
}
