// Bed export and import: the CSV files read back to the very doubles of the bed, with its intact bonds
// and its contacts' springs; the LIGGGHTS data file has the sections and counts read_data
// expects; `soilbin bed --export` writes them, and refuses a name it cannot place.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/bed_export.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/small_bed.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> csv_rows(const fs::path& file, std::string* header) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(BedExport, CsvReadsBackToTheBedsOwnNumbers) {
  const soilbin::testing::SmallBed bed = soilbin::testing::quick_small_bed(3000);
  const Data& d = bed.data;
  const fs::path dir = fs::temp_directory_path() / "soilbin_bed_export";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::string> files = export_bed((dir / "bed.csv").string(), BedFormat::csv, d,
                                                    soilbin::testing::small_bed_spec().bin, 0.1);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[1], (dir / "bed.bonds.csv").string());
  EXPECT_EQ(files[2], (dir / "bed.contacts.csv").string());

  std::string header;
  const auto particles = csv_rows(dir / "bed.csv", &header);
  EXPECT_EQ(header, "id,x,y,z,radius,vx,vy,vz,wx,wy,wz");
  ASSERT_EQ(particles.size(), d.particles.size());
  for (std::size_t k = 0; k < particles.size(); ++k) {
    ASSERT_EQ(particles[k].size(), 11u) << "row " << k;
    EXPECT_EQ(std::stoul(particles[k][0]), d.particles.id[k]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(std::strtod(particles[k][1 + c].c_str(), nullptr), d.particles.position[k][c]) << "row " << k;
      EXPECT_EQ(std::strtod(particles[k][5 + c].c_str(), nullptr), d.particles.velocity[k][c]) << "row " << k;
      EXPECT_EQ(std::strtod(particles[k][8 + c].c_str(), nullptr), d.particles.spin[k][c]) << "row " << k;
    }
    EXPECT_EQ(std::strtod(particles[k][4].c_str(), nullptr), d.particles.radius[k]);
  }

  std::size_t intact = 0;
  for (unsigned char b : d.bonds.intact) intact += b;
  ASSERT_GT(intact, 100u) << "a bonded bed";
  const auto bonds = csv_rows(dir / "bed.bonds.csv", &header);
  EXPECT_EQ(header, "id_i,id_j");
  EXPECT_EQ(bonds.size(), intact);

  const auto contacts = csv_rows(dir / "bed.contacts.csv", &header);
  EXPECT_EQ(header, "kind,id_i,other,shear_x,shear_y,shear_z,normal_force");
  std::size_t pairs = 0, walls = 0;
  double normal_sum = 0.0, expected_sum = 0.0;
  for (const auto& c : contacts) {
    ASSERT_EQ(c.size(), 7u);
    (c[0] == "pair" ? pairs : walls) += 1;
    normal_sum += std::strtod(c[6].c_str(), nullptr);
  }
  for (double f : d.pairs.normal_force) expected_sum += f;
  for (double f : d.wall_contacts.normal_force) expected_sum += f;
  EXPECT_GT(pairs, d.particles.size()) << "a settled bed touches";
  EXPECT_GT(walls, 10u) << "and rests on its floor";
  EXPECT_NEAR(normal_sum, expected_sum, 1e-9 * expected_sum);
  fs::remove_all(dir);
}

TEST(BedExport, LiggghtsDataFileHasItsSectionsAndCounts) {
  const soilbin::testing::SmallBed bed = soilbin::testing::quick_small_bed(2000);
  const Data& d = bed.data;
  const fs::path file = fs::temp_directory_path() / "soilbin_bed_export.data";
  export_bed(file.string(), BedFormat::liggghts, d, soilbin::testing::small_bed_spec().bin, 0.1);
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  const std::size_t n = d.particles.size();
  auto index_of = [&](const std::string& text) {
    for (std::size_t k = 0; k < lines.size(); ++k)
      if (lines[k] == text) return k;
    ADD_FAILURE() << "no line '" << text << "'";
    return lines.size();
  };
  index_of(std::to_string(n) + " atoms");
  index_of("2 atom types");  // type 2 for the walls and tools
  const std::size_t atoms = index_of("Atoms"), velocities = index_of("Velocities");
  ASSERT_LT(atoms + n + 2, lines.size());
  ASSERT_EQ(velocities, atoms + n + 3) << "N atom lines between the sections";
  ASSERT_EQ(lines.size(), velocities + n + 2);
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const char* names[] = {"x", "y", "z"};
    bool found = false;
    for (const std::string& l : lines)
      if (l.find(std::string(" ") + names[a] + "lo " + names[a] + "hi") != std::string::npos) {
        std::sscanf(l.c_str(), "%lf %lf", &lo[a], &hi[a]);
        found = true;
      }
    ASSERT_TRUE(found) << names[a];
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::istringstream atom(lines[atoms + 2 + k]);
    long id, type;
    double diameter, density, x[3];
    ASSERT_TRUE(atom >> id >> type >> diameter >> density >> x[0] >> x[1] >> x[2]) << lines[atoms + 2 + k];
    EXPECT_EQ(id, static_cast<long>(d.particles.id[k] + 1)) << "LIGGGHTS counts from 1";
    EXPECT_EQ(type, 1);
    EXPECT_EQ(diameter, 2.0 * d.particles.radius[k]);
    EXPECT_NEAR(density, 2760.0, 1e-9);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(x[a], d.particles.position[k][a]);
      EXPECT_TRUE(lo[a] < x[a] && x[a] < hi[a]) << "particle " << k << " outside the box";
    }
    std::istringstream v(lines[velocities + 2 + k]);
    double vx[6];
    ASSERT_TRUE(v >> id >> vx[0] >> vx[1] >> vx[2] >> vx[3] >> vx[4] >> vx[5]) << lines[velocities + 2 + k];
    EXPECT_EQ(vx[3], d.particles.spin[k].x());
  }
  std::remove(file.c_str());
}

TEST(BedExport, TheCommandWritesTheFilesAndRefusesAnUnknownExtension) {
  const fs::path root = fs::temp_directory_path() / "soilbin_bed_export_cli";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache");
  const std::string scene = (root / "tiny.toml").string(), exe = SOILBIN_EXE, log = (root / "log.txt").string();
  auto bed = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{exe, "bed", scene, "--quiet", "--out", (root / "bed").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return soilbin::testing::wait_for(soilbin::testing::spawn(args, 0, log));
  };
  EXPECT_NE(bed({"--export", (root / "bed.xyz").string()}), 0);
  EXPECT_NE(soilbin::testing::slurp(log).find("cannot tell the bed format from the extension '.xyz'"), std::string::npos)
      << soilbin::testing::slurp(log);
  EXPECT_FALSE(fs::exists(root / "cache")) << "refused before any work";
  ASSERT_EQ(bed({"--export", (root / "x" / "bed.csv").string()}), 0) << soilbin::testing::slurp(log);
  for (const char* f : {"x/bed.csv", "x/bed.bonds.csv", "x/bed.contacts.csv"}) EXPECT_TRUE(fs::exists(root / f)) << f;
  ASSERT_EQ(bed({"--export", (root / "bed.txt").string(), "--format", "liggghts"}), 0) << soilbin::testing::slurp(log);
  EXPECT_EQ(soilbin::testing::slurp(root / "bed.txt").rfind("soilbin bed: ", 0), 0u);
  fs::remove_all(root);
}

TEST(BedImport, AnExportedBedReadBackGivesTheSamePassToTheBit) {
  const fs::path root = fs::temp_directory_path() / "soilbin_bed_import";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "built.toml", root / "cache");
  const std::string exe = SOILBIN_EXE, log = (root / "log.txt").string();
  auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), exe);
    return soilbin::testing::wait_for(soilbin::testing::spawn(args, 0, log));
  };
  ASSERT_EQ(run({"bed", (root / "built.toml").string(), "--quiet", "--out", (root / "bed").string(), "--export",
                 (root / "beds" / "bed.csv").string()}), 0) << soilbin::testing::slurp(log);
  // The same scene reading the bed instead of building it (the path relative to the scene).
  std::string scene = soilbin::testing::slurp(root / "built.toml");
  scene.replace(scene.find("[bed]\n"), 6, "[bed]\nfrom = \"beds/bed.csv\"\n");
  std::ofstream(root / "read.toml") << scene;
  for (const char* name : {"built", "read"})
    ASSERT_EQ(run({"run", (root / (std::string(name) + ".toml")).string(), "--quiet", "--threads", "2", "--out",
                   (root / name).string()}), 0) << soilbin::testing::slurp(log);
  const std::string built = soilbin::testing::slurp(root / "built" / "force.csv");
  EXPECT_GT(built.size(), 1000u);
  EXPECT_EQ(soilbin::testing::slurp(root / "read" / "force.csv"), built);
  // Without its bonds and contacts files, the scene's rule bonds it again: a pass still runs.
  fs::remove(root / "beds" / "bed.bonds.csv");
  fs::remove(root / "beds" / "bed.contacts.csv");
  ASSERT_EQ(run({"bed", (root / "read.toml").string(), "--quiet", "--json", "--out", (root / "bed2").string()}), 0)
      << soilbin::testing::slurp(log);
  const std::string summary = soilbin::testing::slurp(root / "bed2" / "summary.json");
  EXPECT_NE(summary.find("\"cached\": false"), std::string::npos) << "other files, another cached bed";
  EXPECT_EQ(summary.find("\"bonds\": 0,"), std::string::npos) << summary;
  fs::remove_all(root);
}

TEST(BedImport, BadBedFilesAreRefusedNamingTheLine) {
  const fs::path root = fs::temp_directory_path() / "soilbin_bed_import_bad";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_bed_reading_scene(root, "bad.csv");
  const std::string header = "id,x,y,z,radius,vx,vy,vz,wx,wy,wz\n", ok = "0,0.1,0,0.05,0.01,0,0,0,0,0,0\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {header + ok + "1,0.15,0,0.05,0.01,0,0,0,0,0\n", "bad.csv:3: 10 columns where the header has 11"},
      {"id,x,y,z\n" + ok, "bad.csv:1: the header 'id,x,y,z' is not"},
      {header + ok + "1,nan,0,0.05,0.01,0,0,0,0,0,0\n", "bad.csv:3: column 'x' = 'nan' is not a finite number"},
      {header + "0,0.1,0,0.05,-0.01,0,0,0,0,0,0\n", "bad.csv:2: radius -0.01 is not above zero"},
      {header + ok + "1,0.105,0,0.05,0.01,0,0,0,0,0,0\n", "bad.csv:2: the sphere overlaps the one on line 3 by 15"},
      {header + ok + "1,0.5,0,0.05,0.01,0,0,0,0,0,0\n", "bad.csv:3: sphere 1 at (0.5, 0, 0.05) is outside the bin"},
      {header + ok + "0,0.2,0,0.05,0.01,0,0,0,0,0,0\n", "bad.csv:3: id 0 again (first on line 2)"},
  };
  const std::string log = (root / "log.txt").string();
  for (const auto& [text, message] : cases) {
    EXPECT_NE(soilbin::testing::bed_from_text(root, "bad.csv", text, log), 0) << message;
    EXPECT_NE(soilbin::testing::slurp(log).find(message), std::string::npos)
        << "expected '" << message << "' in: " << soilbin::testing::slurp(log);
  }
  // A bond to a sphere the bed does not have.
  std::ofstream(root / "bad.bonds.csv") << "id_i,id_j\n0,7\n";
  EXPECT_NE(soilbin::testing::bed_from_text(root, "bad.csv", header + ok + "1,0.2,0,0.05,0.01,0,0,0,0,0,0\n", log), 0);
  EXPECT_NE(soilbin::testing::slurp(log).find("bad.bonds.csv:2: bond to sphere 7, which is not in the bed"),
            std::string::npos) << soilbin::testing::slurp(log);
  bool cached = false;
  if (fs::exists(root / "cache"))
    for (const auto& e : fs::directory_iterator(root / "cache")) cached |= e.path().extension() == ".sbck";
  EXPECT_FALSE(cached) << "nothing cached from a refused file";
  fs::remove_all(root);
}
