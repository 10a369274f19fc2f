// Output folders: an earlier run's results are never replaced without being asked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/output_folder.hpp"

namespace fs = std::filesystem;
using soilbin::claim_output_folder;
using soilbin::FolderPolicy;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct OutputFolder : ::testing::Test {
  // One folder per test process: ctest -j runs this fixture's tests side by side, and a shared
  // folder removed by one test's SetUp under another's feet made them fail now and then.
  fs::path root = fs::temp_directory_path() / ("soilbin_output_folder_" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
};

}  // namespace

TEST_F(OutputFolder, NewAndEmptyFoldersAreClaimedAndMarked) {
  claim_output_folder((root / "a" / "b").string(), FolderPolicy::refuse);
  EXPECT_TRUE(fs::exists(root / "a" / "b" / ".soilbin-output"));
  // Claiming again an empty (marked) folder is fine.
  EXPECT_NO_THROW(claim_output_folder((root / "a" / "b").string(), FolderPolicy::refuse));
}

TEST_F(OutputFolder, AnEarlierRunIsRefusedAndLeftAsItWas) {
  const fs::path dir = root / "run";
  claim_output_folder(dir.string(), FolderPolicy::refuse);
  std::ofstream(dir / "summary.json") << "{\"draft_mean\": 1}";
  try {
    claim_output_folder(dir.string(), FolderPolicy::refuse);
    FAIL() << "an earlier run's folder was accepted";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir.string()), std::string::npos) << m;
    EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
    EXPECT_NE(m.find("summary.json"), std::string::npos) << m;
  }
  EXPECT_EQ(slurp(dir / "summary.json"), "{\"draft_mean\": 1}");
  // Resuming keeps what is there.
  claim_output_folder(dir.string(), FolderPolicy::resume);
  EXPECT_EQ(slurp(dir / "summary.json"), "{\"draft_mean\": 1}");
}

TEST_F(OutputFolder, OverwriteEmptiesOnlyFoldersSoilbinMade) {
  const fs::path ours = root / "ours";
  claim_output_folder(ours.string(), FolderPolicy::refuse);
  std::ofstream(ours / "force.csv") << "old";
  fs::create_directories(ours / "calibration" / "kn-1");
  claim_output_folder(ours.string(), FolderPolicy::overwrite);
  EXPECT_FALSE(fs::exists(ours / "force.csv"));
  EXPECT_FALSE(fs::exists(ours / "calibration"));
  EXPECT_TRUE(fs::exists(ours / ".soilbin-output"));

  const fs::path theirs = root / "theirs";
  fs::create_directories(theirs);
  std::ofstream(theirs / "thesis.tex") << "precious";
  EXPECT_THROW(claim_output_folder(theirs.string(), FolderPolicy::overwrite), std::runtime_error);
  EXPECT_EQ(slurp(theirs / "thesis.tex"), "precious");
}

TEST_F(OutputFolder, AFileInTheWayIsAnError) {
  std::ofstream(root / "file") << "x";
  EXPECT_THROW(claim_output_folder((root / "file").string(), FolderPolicy::overwrite), std::runtime_error);
  EXPECT_EQ(slurp(root / "file"), "x");
}
