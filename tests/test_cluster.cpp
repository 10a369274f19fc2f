// The SLURM scripts (scripts/slurm/): study.sbatch, run as an array task runs that task's case
// and nothing else, and run without an index collects the tables; submit.sh submits a study's
// stages in the order its cases need, each after the one before (a stand-in `sbatch` on the
// PATH records the submissions and hands out job numbers).
#include <gtest/gtest.h>

#include <algorithm>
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

// study.sbatch as SLURM runs it: an array task with SLURM_ARRAY_TASK_ID, the collection without.
int sbatch_task(const fs::path& root, const std::string& task, const std::string& args) {
  const std::string env = task.empty() ? "env -u SLURM_ARRAY_TASK_ID" : "env SLURM_ARRAY_TASK_ID=" + task;
  return shell(env + " SLURM_CPUS_PER_TASK=1 SOILBIN=" + SOILBIN_EXE + " " + (kScripts / "study.sbatch").string() + " " +
               args + " > " + (root / "said").string() + " 2>&1");
}

// The folders of a study's cases that hold a finished pass (summary.json), relative to `out`.
std::vector<std::string> finished_cases(const fs::path& out) {
  std::vector<std::string> found;
  if (!fs::exists(out)) return found;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().filename() == "summary.json") found.push_back(fs::relative(e.path().parent_path(), out).string());
  std::sort(found.begin(), found.end());
  return found;
}

TEST(Cluster, AnArrayTaskRunsItsCaseAndTheCollectionWritesTheTables) {
  const fs::path root = fresh_root("cluster_task");
  // Three cases: the sweep's two values of the calibration (0, 1) and the point (2).
  std::ofstream(root / "study.toml") << "name = \"cluster task\"\n"
                                     << "[calibration]\nscene = \"tiny.toml\"\nparameter = \"tool.friction\"\n"
                                     << "values = [0.2, 0.5]\nmeasured = 50.0\n"
                                     << "[points.P]\nscene = \"tiny.toml\"\nmeasured = 10.0\n";
  const std::string args = "study " + (root / "study.toml").string() + " --out " + (root / "out").string();
  EXPECT_NE(sbatch_task(root, "", "bogus " + args), 0) << "a command the script does not know";
  ASSERT_EQ(sbatch_task(root, "1", args), 0) << slurp(root / "said");
  const std::vector<std::string> after_one = finished_cases(root / "out");
  ASSERT_EQ(after_one.size(), 1u) << "task 1 ran one case";
  EXPECT_NE(after_one[0].find("0.5"), std::string::npos) << "case 1 is the sweep's second value: " << after_one[0];
  EXPECT_FALSE(fs::exists(root / "out" / "report.md"));
  // The collection before every case is done says which are missing and writes no tables.
  EXPECT_NE(sbatch_task(root, "", args), 0);
  EXPECT_NE(slurp(root / "said").find("0"), std::string::npos) << slurp(root / "said");
  EXPECT_FALSE(fs::exists(root / "out" / "report.md"));
  for (const char* task : {"0", "2"}) ASSERT_EQ(sbatch_task(root, task, args), 0) << task << ": " << slurp(root / "said");
  EXPECT_EQ(finished_cases(root / "out").size(), 3u);
  ASSERT_EQ(sbatch_task(root, "", args), 0) << slurp(root / "said");
  EXPECT_TRUE(fs::exists(root / "out" / "report.md"));
  EXPECT_TRUE(fs::exists(root / "out" / "study.json"));
  EXPECT_EQ(finished_cases(root / "out").size(), 3u) << "the collection runs nothing";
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
