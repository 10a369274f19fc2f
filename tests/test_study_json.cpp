// study.json holds Tables 3 and 4 as numbers, and they are the numbers report.md prints:
// a study collected from finished cases (made up here, so that every value is known).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "app/case_folder.hpp"
#include "app/scene.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using soilbin::testing::slurp;

// A finished pass as the study reads it back: summary.json, a force.csv of a few rows and the
// case.json that ties it to its scene (the study's scene for that case, so it is not stale).
// The rows alternate draft + sd and draft - sd: their mean is `draft`, their sd `sd`, as the summary says.
void fake_pass(const fs::path& dir, double draft, double sd, double vertical, const soilbin::Scene& scene) {
  fs::create_directories(dir);
  nlohmann::ordered_json record;
  record["values_hash"] = soilbin::values_hash(scene);
  std::ofstream(dir / "case.json") << record.dump(2);
  nlohmann::json j;
  j["draft_mean"] = draft;
  j["draft_std"] = sd;
  j["vertical_mean"] = vertical;
  j["lateral_mean"] = 1.5;
  j["stable_samples"] = 4;
  j["particles"] = 9000;
  j["bonds_broken"] = 42;
  j["dt"] = 1e-4;
  j["steps"] = 1000;
  j["wall_seconds"] = 10.0;
  std::ofstream(dir / "summary.json") << j.dump(2);
  std::ofstream csv(dir / "force.csv");
  csv << "time_s,travel_m,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm\n";
  for (int k = 0; k < 4; ++k) csv << 0.1 * k << ',' << 0.2 * k << ',' << -(draft + (k % 2 ? -sd : sd)) << ",0," << vertical << ",0,0,0\n";
}

}  // namespace

const double kKn[] = {9e3, 1e4, 1.1e4, 1.2e4, 1.3e4};
const double kCal[] = {1800.0, 1950.0, 2030.0, 2110.0, 2200.0};  // 1.1e4 is nearest the measured 2021 N
const std::map<std::string, double> kDrafts = {{"T1", 4000.0}, {"T2", 3100.0}, {"T3", 2900.25}, {"T4", 2700.0}};

void run_collect(const fs::path& root, const std::string& study_file) {
  const std::string cmd = std::string(SOILBIN_EXE) + " study " + study_file + " --collect --out " + root.string() + " > " +
                          (root / "collect.log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << "\n" << slurp(root / "collect.log");
}

// The study collected from made-up finished cases into `root`, the calibration's drafts
// shifted by `calibration_shift` N, the points' passes made at `chosen`.
void collect_fake_study(const fs::path& root, const std::string& study, double calibration_shift = 0.0,
                        double chosen = 1.1e4) {
  fs::remove_all(root);
  const std::string file = std::string(SOILBIN_SCENES) + "/" + study;
  const soilbin::Study s = soilbin::load_study(file);
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "kn-%.6g", kKn[k]);
    fake_pass(root / "calibration" / name, kCal[k] + calibration_shift, 50.0 + k, -100.0, soilbin::study_scene(s, s.calibration_scene, kKn[k], -1));
  }
  for (const soilbin::StudyPoint& p : s.points)
    fake_pass(root / "points" / p.name, kDrafts.at(p.name), 80.0, -500.0, soilbin::study_scene(s, p.scene, chosen, -1));
  fs::create_directories(root);
  run_collect(root, file);
}

// The sd of force.csv's drafts (-Fx), population form as the pass takes it.
double signal_sd_of(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  double sum = 0, sum2 = 0;
  int n = 0;
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const double d = -std::stod(line.substr(b + 1));
    sum += d;
    sum2 += d * d;
    ++n;
  }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

TEST(StudyJson, HoldsTheTablesThatReportMdPrints) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_json";
  collect_fake_study(root, "paper/study-kn.toml");
  // What the tables must hold comes from the inputs: the study file's measured drafts, and the
  // made-up passes' drafts and signal sd (80 N, which their force.csv rows also give).
  const soilbin::Study study = soilbin::load_study(std::string(SOILBIN_SCENES) + "/paper/study-kn.toml");
  std::map<std::string, double> measured_in_file;
  for (const soilbin::StudyPoint& p : study.points) measured_in_file[p.name] = p.measured;
  ASSERT_EQ(measured_in_file.size(), 4u);
  EXPECT_EQ(study.measured, 2021.0);
  const double* kn = kKn;
  const double* cal = kCal;
  const auto& drafts = kDrafts;
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "study.json"));
  const std::string md = slurp(root / "report.md");
  ASSERT_EQ(j["table3"]["rows"].size(), 5u);
  EXPECT_EQ(j["table3"]["chosen"], 1.1e4);
  EXPECT_EQ(j["table3"]["measured_N"], study.measured);
  for (int k = 0; k < 5; ++k) {
    const auto& row = j["table3"]["rows"][k];
    EXPECT_EQ(row["value"], kn[k]);
    EXPECT_EQ(row["draft_N"], cal[k]);
    EXPECT_NEAR(row["relative_error"].get<double>(), std::abs(cal[k] - 2021.0) / 2021.0, 1e-12);
  }
  ASSERT_EQ(j["table4"].size(), 4u);
  for (const auto& row : j["table4"]) {
    const std::string point = row["point"];
    const double draft = row["draft_N"], re = row["relative_error"];
    const double measured = measured_in_file.at(point);
    EXPECT_EQ(row["measured_N"], measured);
    EXPECT_EQ(draft, drafts.at(point));
    EXPECT_NEAR(re, std::abs(drafts.at(point) - measured) / measured, 1e-12);
    EXPECT_NEAR(signal_sd_of(root / "points" / point / "force.csv"), 80.0, 1e-9) << "the made-up pass";
    EXPECT_EQ(row["signal_sd_N"], 80.0);
    EXPECT_EQ(row["n_seeds"], 1);
    EXPECT_TRUE(row["draft_se_N"].is_null()) << "one seed: no standard error";
    // report.md's Table 4 row: | point | draft | se | seeds | measured | RE (%) | paper | paper RE | signal sd |
    const std::regex line("\\| " + point + " \\| ([0-9]+) \\| - \\| 1 \\| ([0-9]+) \\| ([0-9.]+) \\| [0-9]+ \\| [0-9.]+ \\| ([0-9]+) \\|");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(md, m, line)) << point << "\n" << md;
    EXPECT_EQ(std::stod(m[1]), std::round(draft));
    EXPECT_EQ(std::stod(m[2]), std::round(measured));
    EXPECT_NEAR(std::stod(m[3]), 100 * std::abs(drafts.at(point) - measured) / measured, 0.005 + 1e-9);
    EXPECT_EQ(std::stod(m[4]), 80.0);
  }
}

// A procedure check's full-scale column comes from the full-scale study.json it names, each draft
// with its standard error; a missing file, or the key outside a procedure check, is refused.
TEST(StudyJson, AProcedureCheckShowsTheFullScaleStudyItNames) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_json_quick";
  collect_fake_study(root, "quick/study.toml");
  const nlohmann::json full = nlohmann::json::parse(slurp(std::string(SOILBIN_SOURCE_ROOT) + "/docs/fidelity/study-slip.json"));
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "study.json"));
  const std::string md = slurp(root / "report.md");
  ASSERT_EQ(j["table4"].size(), full["table4"].size());
  for (std::size_t k = 0; k < j["table4"].size(); ++k) {
    const nlohmann::json &row = j["table4"][k], &source = full["table4"][k];
    ASSERT_EQ(row["point"], source["point"]);
    EXPECT_EQ(row["full_scale_N"], source["draft_N"]);
    EXPECT_EQ(row["full_scale_se_N"], source["draft_se_N"]);
    EXPECT_EQ(row["full_scale_seeds"], source["n_seeds"]);
    EXPECT_TRUE(row["relative_error"].is_null()) << "a procedure check is not scored";
    char cell[96];
    std::snprintf(cell, sizeof cell, "| %.0f +- %.0f (%d seeds) |", source["draft_N"].get<double>(),
                  source["draft_se_N"].get<double>(), source["n_seeds"].get<int>());
    EXPECT_NE(md.find(cell), std::string::npos) << cell << "\n" << md;
  }
  EXPECT_EQ(j["table3"]["full_scale"]["chosen"], full["table3"]["chosen"]);
  EXPECT_EQ(j["table3"]["full_scale"]["draft_N"], full["table3"]["at_chosen"]["draft_N"]);
  // No number of the old protocol's column (Kn 1e4, 2026-12-16) is left in the table.
  EXPECT_EQ(md.find("| 2174 |"), std::string::npos);
  EXPECT_EQ(md.find("| 3155 |"), std::string::npos);

  const fs::path bad = fs::temp_directory_path() / "soilbin_study_json_bad";
  fs::remove_all(bad);
  fs::create_directories(bad);
  std::string study = slurp(std::string(SOILBIN_SCENES) + "/quick/study.toml");
  const std::string key = "full_scale_study = \"../../docs/fidelity/study-slip.json\"";
  ASSERT_NE(study.find(key), std::string::npos);
  for (const char* scene : {"calibration.toml", "T1.toml", "T2.toml", "T3.toml", "T4.toml", "bed.toml"})
    fs::copy_file(std::string(SOILBIN_SCENES) + "/quick/" + scene, bad / scene);
  std::ofstream(bad / "missing.toml") << study;  // (relative to this folder: no such file)
  EXPECT_THROW(soilbin::load_study((bad / "missing.toml").string()), soilbin::SceneError);
  try {
    soilbin::load_study((bad / "missing.toml").string());
  } catch (const soilbin::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("full_scale_study: cannot open"), std::string::npos) << e.what();
  }
  std::string scored = study;
  scored.replace(scored.find("procedure_check = true"), 22, "procedure_check = false");
  scored.replace(scored.find(key), key.size(), "full_scale_study = \"" + std::string(SOILBIN_SOURCE_ROOT) + "/docs/fidelity/study-slip.json\"");
  std::ofstream(bad / "scored.toml") << scored;
  EXPECT_THROW(soilbin::load_study((bad / "scored.toml").string()), soilbin::SceneError);
  fs::remove_all(bad);
}

// A sweep whose drafts all lie on one side of the measurement: the choice is its nearest end,
// and the report and study.json say the measurement is not met.
TEST(StudyJson, ACalibrationThatCannotMeetTheMeasurementSaysSo) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_json_unmet";
  collect_fake_study(root, "paper/study-kn.toml");
  EXPECT_EQ(nlohmann::json::parse(slurp(root / "study.json"))["table3"]["measured_in_range"], true);
  EXPECT_EQ(slurp(root / "report.md").find("does not meet the measurement"), std::string::npos);
  collect_fake_study(root, "paper/study-kn.toml", 700.0, 9e3);  // 2500..2900 N against 2021 N
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "study.json"));
  EXPECT_EQ(j["table3"]["measured_in_range"], false);
  EXPECT_EQ(j["table3"]["chosen"], 9e3) << "the end nearest the measurement";
  const std::string md = slurp(root / "report.md");
  EXPECT_NE(md.find("**The calibration does not meet the measurement:** every draft of the sweep is above the measured "
                    "2021 N, the nearest (2500 N at kn = 9e+03"),
            std::string::npos)
      << md;
  fs::remove_all(root);
}

TEST(StudyJson, AProcedureCheckIsNotScoredAgainstFullScaleMeasurements) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_check";
  collect_fake_study(root, "quick/study.toml");
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "study.json"));
  const std::string md = slurp(root / "report.md");
  EXPECT_TRUE(j["procedure_check"].get<bool>());
  EXPECT_NE(md.find("A procedure check, not a reproduction"), std::string::npos) << md.substr(0, 600);
  EXPECT_EQ(md.find("RE (%)"), std::string::npos) << "no relative error column in a procedure check";
  for (const auto& row : j["table3"]["rows"]) EXPECT_TRUE(row["relative_error"].is_null());
  for (const auto& row : j["table4"]) {
    EXPECT_TRUE(row["relative_error"].is_null());
    EXPECT_FALSE(row["full_scale_N"].is_null());
  }
  // The full-scale T1 (from the study.json the check names) stands beside the scaled one.
  const nlohmann::json full = nlohmann::json::parse(slurp(std::string(SOILBIN_SOURCE_ROOT) + "/docs/fidelity/study-slip.json"));
  char line[128];
  std::snprintf(line, sizeof line, "| T1 | 4000 | 80 | %.0f +- %.0f (3 seeds) | 4474 | 4332 |",
                full["table4"][0]["draft_N"].get<double>(), full["table4"][0]["draft_se_N"].get<double>());
  EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
  EXPECT_EQ(j["table3"]["chosen"], 1.1e4);
}

// A study of another parameter (soil-tool friction), its protocol in [set], replicated over
// two seeds: Table 3's value at the chosen friction and Table 4's drafts are the means over
// the seeds with their standard errors, computed from the cases' own summaries.
TEST(StudyJson, AReplicatedStudyReportsMeansAndStandardErrorsOverSeeds) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_replicated";
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string scenes = SOILBIN_SCENES;
  const fs::path file = root / "study.toml";
  std::ofstream(file) << "name = \"friction study\"\nseeds = [1, 2]\n"
                      << "[set]\nparticles.kn = 3.0e4\nparticles.ks = 3.0e4\n"
                      << "[calibration]\nscene = \"" << scenes << "/quick/calibration.toml\"\n"
                      << "parameter = \"tool.friction\"\nvalues = [0.1, 0.3]\nmeasured = 2021.0\n"
                      << "[points.T1]\nscene = \"" << scenes << "/quick/T1.toml\"\nmeasured = 4474.0\n"
                      << "[points.T2]\nscene = \"" << scenes << "/quick/T2.toml\"\nmeasured = 2943.0\n"
                      << "[points.T3]\nscene = \"" << scenes << "/quick/T3.toml\"\nmeasured = 3022.0\n";
  const soilbin::Study s = soilbin::load_study(file.string());
  ASSERT_EQ(s.parameter_keys, std::vector<std::string>{"tool.friction"});
  // The overlay reaches the scene: the protocol's stiffness, the friction, the seed.
  const soilbin::Scene probe = soilbin::study_scene(s, s.calibration_scene, 0.3, 2);
  EXPECT_DOUBLE_EQ(probe.bed.material.kn, 3e4);
  EXPECT_DOUBLE_EQ(probe.tool.friction, 0.3);
  EXPECT_EQ(probe.bed.seed, 2u);
  // The sweep on seed 1 (0.3 is nearer 2021 N), the chosen value on seed 2, the points on both.
  fake_pass(root / "out/calibration/tool.friction-0.1", 1700.0, 40.0, -90.0, soilbin::study_scene(s, s.calibration_scene, 0.1, 1));
  fake_pass(root / "out/calibration/tool.friction-0.3", 2000.0, 40.0, -90.0, soilbin::study_scene(s, s.calibration_scene, 0.3, 1));
  fake_pass(root / "out/calibration/tool.friction-0.3-seed-2", 2040.0, 41.0, -95.0,
            soilbin::study_scene(s, s.calibration_scene, 0.3, 2));
  const double t1[] = {4000.0, 4100.0}, t2[] = {2900.0, 2960.0};
  fake_pass(root / "out/points/T1", t1[0], 80.0, -500.0, soilbin::study_scene(s, s.points[0].scene, 0.3, 1));
  fake_pass(root / "out/points/T1-seed-2", t1[1], 81.0, -510.0, soilbin::study_scene(s, s.points[0].scene, 0.3, 2));
  fake_pass(root / "out/points/T2", t2[0], 70.0, -400.0, soilbin::study_scene(s, s.points[1].scene, 0.3, 1));
  fake_pass(root / "out/points/T2-seed-2", t2[1], 71.0, -410.0, soilbin::study_scene(s, s.points[1].scene, 0.3, 2));
  // T3 lies 10 N above T2 on average, but 50 N above on seed 1 and 30 N below on seed 2.
  fake_pass(root / "out/points/T3", 2950.0, 70.0, -400.0, soilbin::study_scene(s, s.points[2].scene, 0.3, 1));
  fake_pass(root / "out/points/T3-seed-2", 2930.0, 71.0, -410.0, soilbin::study_scene(s, s.points[2].scene, 0.3, 2));
  run_collect(root / "out", file.string());
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "out/study.json"));
  const std::string md = slurp(root / "out/report.md");
  EXPECT_EQ(j["table3"]["chosen"], 0.3);
  const auto& at = j["table3"]["at_chosen"];
  EXPECT_EQ(at["n_seeds"], 2);
  EXPECT_DOUBLE_EQ(at["draft_N"].get<double>(), 2020.0);
  EXPECT_NEAR(at["draft_se_N"].get<double>(), 20.0, 1e-9);  // sd 28.28 (n - 1), se = sd / sqrt 2
  const double* drafts[] = {t1, t2};
  for (int k = 0; k < 2; ++k) {
    const auto& row = j["table4"][k];
    const double mean = 0.5 * (drafts[k][0] + drafts[k][1]);
    const double se = std::abs(drafts[k][0] - drafts[k][1]) / 2.0;
    EXPECT_DOUBLE_EQ(row["draft_N"].get<double>(), mean);
    EXPECT_NEAR(row["draft_se_N"].get<double>(), se, 1e-9);
    EXPECT_EQ(row["n_seeds"], 2);
    const std::string name = row["point"];
    const std::regex line("\\| " + name + " \\| ([0-9]+) \\| ([0-9]+) \\| 2 \\|");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(md, m, line)) << name << "\n" << md;
    EXPECT_EQ(std::stod(m[1]), std::round(mean));
    EXPECT_EQ(std::stod(m[2]), std::round(se));
  }
  EXPECT_NE(md.find("particles.kn = 3"), std::string::npos) << "the protocol's [set] is in the report";
  // The ranking says which neighbours the seeds cannot tell apart (their paired difference),
  // and only those: T1 lies 1050 and 1170 N above T3.
  EXPECT_NE(md.find("Ranking by draft: soilbin T2 < T3 < T1;"), std::string::npos) << md;
  EXPECT_NE(md.find("The seeds do not tell T2 and T3 apart: T3 - T2 = 10.0 N, standard error 40.0 N over 2 paired seeds."),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("tell T3 and T1"), std::string::npos) << md;
  EXPECT_NE(md.find("The disturbed areas and the particle counts are those of the first seed's pass"), std::string::npos)
      << "which pass the disturbed areas come from";
  // A finished case of another scene is not taken for this one: change the protocol and the
  // collect refuses (the cases are stale), naming what is missing.
  {
    std::string text = slurp(file);
    text.replace(text.find("3.0e4\nparticles.ks"), 5, "4.0e4");
    std::ofstream(file) << text;
  }
  const std::string cmd = std::string(SOILBIN_EXE) + " study " + file.string() + " --collect --out " +
                          (root / "out").string() + " > " + (root / "stale.log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "collected cases of another scene";
  EXPECT_NE(slurp(root / "stale.log").find("not finished"), std::string::npos) << slurp(root / "stale.log");
}

// --list reads and prints; it runs no case and makes no folder (the quick study's case 0 would
// build a bed and run a pass here if it did).
TEST(StudyJson, ListingRunsNothing) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_list";
  fs::remove_all(root);
  const std::string cmd = std::string(SOILBIN_EXE) + " study " + SOILBIN_SCENES + "/quick/study.toml --list --out " +
                          root.string() + " > " + (fs::temp_directory_path() / "soilbin_study_list.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  EXPECT_FALSE(fs::exists(root)) << "--list made " << root;
  const std::string listing = slurp(fs::temp_directory_path() / "soilbin_study_list.txt");
  EXPECT_NE(listing.find("kn = 9000"), std::string::npos) << listing;
  EXPECT_NE(listing.find("[to run]"), std::string::npos) << listing;
  EXPECT_NE(listing.find("waits for the calibration"), std::string::npos) << listing;
  // --dry-run: every case with its estimate (the points at a stand-in value), nothing made.
  const fs::path dry = fs::temp_directory_path() / "soilbin_study_dry.json";
  const std::string dry_cmd = std::string(SOILBIN_EXE) + " study " + SOILBIN_SCENES + "/quick/study.toml --dry-run --json --out " +
                              root.string() + " > " + dry.string() + " 2>&1";
  const int dry_status = std::system(dry_cmd.c_str());
  ASSERT_TRUE(WIFEXITED(dry_status) && WEXITSTATUS(dry_status) == 0) << slurp(dry);
  EXPECT_FALSE(fs::exists(root)) << "--dry-run made " << root;
  const nlohmann::json e = nlohmann::json::parse(slurp(dry));
  EXPECT_EQ(e["by_case"].size(), e["cases"].get<std::size_t>()) << "every case is to run";
  EXPECT_GT(e["cases"].get<int>(), 4);
  EXPECT_GT(e["seconds"].get<double>(), 0.0);
}

// A study split into cases (as over sessions or a cluster) gives the whole run's study.json
// and report.md to the byte; a finished case is read, not run again; a point cannot run before the calibration.
TEST(StudyJson, SplitCasesGiveTheWholeRunsTables) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_split";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache");
  std::ofstream(root / "study.toml") << "name = \"split\"\nseeds = [1, 2]\n[set]\nbond.normal_strength = 1.5e4\n"
                                     << "[calibration]\nscene = \"tiny.toml\"\nparameter = \"tool.friction\"\n"
                                     << "values = [0.2, 0.5]\nmeasured = 1e-3\n"
                                     << "[points.P]\nscene = \"tiny.toml\"\nmeasured = 10.0\n";
  const std::string study = (root / "study.toml").string();
  auto run = [&](const std::string& args, const fs::path& log) {
    const std::string cmd = std::string(SOILBIN_EXE) + " study " + study + " " + args + " --threads 1 > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(run("--out " + (root / "whole").string(), root / "whole.log"), 0) << slurp(root / "whole.log");
  // A point before the calibration is refused, naming it.
  EXPECT_NE(run("--case 3 --out " + (root / "early").string(), root / "early.log"), 0);
  EXPECT_NE(slurp(root / "early.log").find("calibration is not finished"), std::string::npos) << slurp(root / "early.log");
  // Cases 0, 1 (the sweep on seed 1), 2 (the chosen value on seed 2), 3 and 4 (the point on both).
  for (int k = 0; k < 5; ++k) {
    const fs::path log = root / ("case" + std::to_string(k) + ".log");
    ASSERT_EQ(run("--case " + std::to_string(k) + " --out " + (root / "split").string(), log), 0) << slurp(log);
  }
  ASSERT_EQ(run("--case 0 --out " + (root / "split").string(), root / "again.log"), 0);
  EXPECT_NE(slurp(root / "again.log").find("finished before"), std::string::npos) << slurp(root / "again.log");
  ASSERT_EQ(run("--collect --out " + (root / "split").string(), root / "collect.log"), 0) << slurp(root / "collect.log");
  const nlohmann::json whole = nlohmann::json::parse(slurp(root / "whole/study.json"));
  const nlohmann::json split = nlohmann::json::parse(slurp(root / "split/study.json"));
  // (Cluster array tasks then --collect: the same files to the byte as one run.)
  EXPECT_TRUE(slurp(root / "whole/study.json") == slurp(root / "split/study.json"));
  EXPECT_TRUE(slurp(root / "whole/report.md") == slurp(root / "split/report.md"));
  EXPECT_EQ(whole["table3"], split["table3"]);
  EXPECT_EQ(whole["table4"], split["table4"]);
  EXPECT_EQ(whole["table4"][0]["n_seeds"], 2);
  EXPECT_EQ(whole["table3"]["at_chosen"]["n_seeds"], 2);
  // The two seeds are different beds: a standard error above zero.
  EXPECT_GT(whole["table4"][0]["draft_se_N"].get<double>(), 0.0);
}

// A study with cases missing: plain --collect refuses and writes nothing; --collect --partial
// writes report-partial.md and study-partial.json over the cases finished, naming the missing
// cases and the points left out, and the points it keeps carry the numbers of their passes.
TEST(StudyJson, APartialCollectTablesTheFinishedCasesAndNamesTheMissing) {
  const fs::path root = fs::temp_directory_path() / "soilbin_study_partial";
  fs::remove_all(root);
  const std::string file = std::string(SOILBIN_SCENES) + "/paper/study-kn.toml";
  const soilbin::Study s = soilbin::load_study(file);
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "kn-%.6g", kKn[k]);
    fake_pass(root / "calibration" / name, kCal[k], 50.0, -100.0, soilbin::study_scene(s, s.calibration_scene, kKn[k], -1));
  }
  ASSERT_GE(s.points.size(), 2u);
  const soilbin::StudyPoint& kept = s.points[0];  // the others are not run
  fake_pass(root / "points" / kept.name, kDrafts.at(kept.name), 80.0, -500.0, soilbin::study_scene(s, kept.scene, 1.1e4, -1));
  const std::string base = std::string(SOILBIN_EXE) + " study " + file + " --collect --out " + root.string();
  const int refused = std::system((base + " > " + (root / "refused.log").string() + " 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(refused) && WEXITSTATUS(refused) != 0);
  EXPECT_NE(slurp(root / "refused.log").find("--collect --partial"), std::string::npos) << slurp(root / "refused.log");
  EXPECT_FALSE(fs::exists(root / "report.md"));
  const int status = std::system((base + " --partial > " + (root / "partial.log").string() + " 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(root / "partial.log");
  EXPECT_FALSE(fs::exists(root / "report.md")) << "a partial collect writes only the partial report";
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "study-partial.json"));
  ASSERT_EQ(j["table4"].size(), 1u);
  EXPECT_EQ(j["table4"][0]["point"], kept.name);
  EXPECT_EQ(j["table4"][0]["draft_N"], kDrafts.at(kept.name));
  EXPECT_EQ(j["partial"]["points_left_out"].size(), s.points.size() - 1);
  EXPECT_EQ(j["partial"]["missing_cases"].size(), s.points.size() - 1);  // one case a point: one seed
  const std::string md = slurp(root / "report-partial.md");
  EXPECT_NE(md.find("**Partial: the study is not finished.**"), std::string::npos) << md;
  for (std::size_t k = 1; k < s.points.size(); ++k) EXPECT_NE(md.find(s.points[k].name), std::string::npos);
  fs::remove_all(root);
}
