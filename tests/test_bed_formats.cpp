// Beds from other codes: a LIGGGHTS data file (with or without a Bonds section) and a LIGGGHTS
// text dump read to the very doubles of the bed they were written from, giving the same bed as
// soilbin's own CSV; malformed files refused naming the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/bed_export.hpp"
#include "app/bed_file.hpp"
#include "app/bed_cache.hpp"
#include "app/bed_import.hpp"
#include "app/pass.hpp"
#include "app/scene.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/small_bed.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A `dump custom` of the bed as LIGGGHTS writes one, its columns in an order of its own, after
// an earlier snapshot of other positions (the last one is the bed). Scaled coordinates if asked;
// wrapped, if asked, as if every sphere had crossed the box once along x (x - L, image flag 1).
std::string dump_of(const Data& d, const BinSpec& bin, bool scaled, bool wrapped = false) {
  const double lo[3] = {-0.01, -0.5 * bin.width - 0.01, -0.01}, hi[3] = {bin.length + 0.01, 0.5 * bin.width + 0.01, 0.3};
  const Particles& p = d.particles;
  std::string box = "ITEM: BOX BOUNDS ff ff ff\n";
  for (int a = 0; a < 3; ++a) box += num(lo[a]) + " " + num(hi[a]) + "\n";
  std::string out = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n" + box + "ITEM: ATOMS id x y z radius\n1 9 9 9 1\n";
  out += "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n" + std::to_string(p.size()) + "\n" + box;
  out += std::string("ITEM: ATOMS radius id type ") + (scaled ? "xs ys zs" : "x y z") +
         " vx vy vz fx fy fz omegax omegay omegaz" + (wrapped ? " ix iy iz" : "") + "\n";
  for (std::size_t k = 0; k < p.size(); ++k) {
    out += num(p.radius[k]) + " " + std::to_string(p.id[k] + 1) + " 1";
    for (int a = 0; a < 3; ++a) {
      const double shift = wrapped && a == 0 ? (scaled ? 1.0 : hi[0] - lo[0]) : 0.0;
      out += " " + num((scaled ? (p.position[k][a] - lo[a]) / (hi[a] - lo[a]) : p.position[k][a]) - shift);
    }
    for (int a = 0; a < 3; ++a) out += " " + num(p.velocity[k][a]);
    out += " 0 0 0";
    for (int a = 0; a < 3; ++a) out += " " + num(p.spin[k][a]);
    out += wrapped ? " 1 0 0\n" : "\n";
  }
  return out;
}

}  // namespace

TEST(BedFormats, LiggghtsDataFileAndDumpReadToTheBedsOwnNumbers) {
  const soilbin::testing::SmallBed bed = soilbin::testing::quick_small_bed(2000);
  const Data& d = bed.data;
  const BinSpec bin = soilbin::testing::small_bed_spec().bin;
  const fs::path dir = fs::temp_directory_path() / "soilbin_bed_formats";
  fs::remove_all(dir);
  fs::create_directories(dir);
  export_bed((dir / "bed.csv").string(), BedFormat::csv, d, bin, 0.1);
  export_bed((dir / "bed.data").string(), BedFormat::liggghts, d, bin, 0.1);
  std::ofstream(dir / "bed.dump") << dump_of(d, bin, false);
  std::ofstream(dir / "scaled.dump") << dump_of(d, bin, true);
  std::ofstream(dir / "wrapped.dump") << dump_of(d, bin, false, true);
  std::ofstream(dir / "scaled-wrapped.dump") << dump_of(d, bin, true, true);
  const Particles& p = d.particles;
  for (const char* name : {"bed.csv", "bed.data", "bed.dump", "scaled.dump", "wrapped.dump", "scaled-wrapped.dump"}) {
    const BedFile f = read_bed_file((dir / name).string());
    EXPECT_EQ(f.format, std::string(name) == "bed.csv" ? "soilbin CSV" : name == std::string("bed.data") ? "LIGGGHTS data file" : "LIGGGHTS text dump");
    EXPECT_EQ(count_bed_spheres((dir / name).string()), p.size()) << name << ": the count without reading";
    EXPECT_TRUE(f.has_motion) << name;
    ASSERT_EQ(f.spheres.size(), p.size()) << name << ": the dump's last snapshot";
    const double tolerance = std::string(name).find('-') != std::string::npos || std::string(name) == "scaled.dump" ||
                                     std::string(name) == "wrapped.dump" ? 1e-12 : 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const BedFileSphere& s = f.spheres[k];
      ASSERT_EQ(s.id, p.id[k]) << name << " row " << k;
      EXPECT_EQ(s.radius, p.radius[k]) << name;
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(s.position[a], p.position[k][a], tolerance) << name << " row " << k;
        EXPECT_EQ(s.velocity[a], p.velocity[k][a]) << name << " row " << k;
        EXPECT_EQ(s.spin[a], p.spin[k][a]) << name << " row " << k;
      }
    }
  }
  EXPECT_THROW(read_bed_file((dir / "none.data").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(BedFormats, ADataFileGivesTheBedTheCsvGivesWithItsOwnBonds) {
  const soilbin::testing::SmallBed bed = soilbin::testing::quick_small_bed(2000);
  const Data& d = bed.data;
  const BedSpec spec = soilbin::testing::small_bed_spec();
  const fs::path dir = fs::temp_directory_path() / "soilbin_bed_formats_import";
  fs::remove_all(dir);
  fs::create_directories(dir / "csv");
  fs::create_directories(dir / "data");
  // Positions only, on both sides: the bonds by the scene's rule.
  export_bed((dir / "csv" / "bed.csv").string(), BedFormat::csv, d, spec.bin, spec.height);
  fs::remove(dir / "csv" / "bed.bonds.csv");
  fs::remove(dir / "csv" / "bed.contacts.csv");
  export_bed((dir / "data" / "bed.data").string(), BedFormat::liggghts, d, spec.bin, spec.height);
  fs::remove(dir / "data" / "bed.bonds.csv");
  fs::remove(dir / "data" / "bed.contacts.csv");
  const Data from_csv = import_bed((dir / "csv" / "bed.csv").string(), spec, bed.model);
  const Data from_data = import_bed((dir / "data" / "bed.data").string(), spec, bed.model);
  ASSERT_EQ(from_data.particles.size(), from_csv.particles.size());
  ASSERT_GT(from_csv.bonds.size(), from_csv.particles.size()) << "bonded by the rule";
  EXPECT_EQ(from_data.particles.position, from_csv.particles.position);
  EXPECT_EQ(from_data.particles.inv_mass, from_csv.particles.inv_mass);
  EXPECT_EQ(from_data.bonds.i, from_csv.bonds.i);
  EXPECT_EQ(from_data.bonds.j, from_csv.bonds.j);

  // With a Bonds section: those bonds, not the rule's; here only every other intact bond.
  std::string text = soilbin::testing::slurp(dir / "data" / "bed.data");
  std::string bonds = "\nBonds\n\n";
  std::size_t count = 0;
  for (std::size_t b = 0; b < d.bonds.size(); b += 2) {
    if (!d.bonds.intact[b]) continue;
    ++count;
    bonds += std::to_string(count) + " 1 " + std::to_string(d.particles.id[d.bonds.i[b]] + 1) + " " +
             std::to_string(d.particles.id[d.bonds.j[b]] + 1) + "\n";
  }
  text.insert(text.find("2 atom types"), std::to_string(count) + " bonds\n1 bond types\n");
  std::ofstream(dir / "data" / "bed.data") << text << bonds;
  const Data with_bonds = import_bed((dir / "data" / "bed.data").string(), spec, bed.model);
  ASSERT_GT(count, 50u);
  ASSERT_EQ(with_bonds.bonds.size(), count);
  // The very pairs written (by sphere id; the storage order is the file's, the bed's own).
  auto id_pairs = [](const Data& x, bool every_other) {
    std::vector<std::pair<Index, Index>> out;
    for (std::size_t b = 0; b < x.bonds.size(); b += every_other ? 2 : 1)
      if (x.bonds.intact[b]) out.emplace_back(x.particles.id[x.bonds.i[b]], x.particles.id[x.bonds.j[b]]);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(id_pairs(with_bonds, false), id_pairs(d, true));
  // A bed trimmed lower than the file: the bonds of the spheres above it go with them.
  BedSpec lower = spec;
  lower.height = 0.6 * spec.height;
  const Data trimmed = import_bed((dir / "data" / "bed.data").string(), lower, bed.model);
  ASSERT_LT(trimmed.particles.size(), from_data.particles.size());
  std::size_t kept = 0;
  for (const auto& [a, b] : id_pairs(d, true)) {
    bool ia = false, ib = false;
    for (std::size_t k = 0; k < d.particles.size(); ++k) {
      if (d.particles.id[k] == a) ia = d.particles.position[k].z() <= lower.height;
      if (d.particles.id[k] == b) ib = d.particles.position[k].z() <= lower.height;
    }
    kept += ia && ib;
  }
  EXPECT_GT(kept, 10u);
  EXPECT_LT(kept, count);
  EXPECT_EQ(trimmed.bonds.size(), kept);
  fs::remove_all(dir);
}

// The quick study's own bed, as it is (a few spheres settled a little above the height it was
// trimmed to), exported and read back as a CSV, a LIGGGHTS data file and a dump, each with the
// state written beside it: the very pass of the built bed, force.csv to the byte.
TEST(BedFormats, TheQuickBedReadBackGivesItsPassToTheBitByEveryFormat) {
  const fs::path root = fs::temp_directory_path() / "soilbin_bed_formats_quick";
  fs::remove_all(root);
  Scene scene = load_scene(std::string(SOILBIN_SCENES) + "/quick/T2.toml");
  scene.cache_dir = (root / "cache").string();
  scene.figures.snapshots.clear();
  scene.run.vtk_every = 0.0;
  const ObtainedBed bed = obtain_bed(scene, scene.model, false, true);
  const Particles& p = bed.data.particles;
  const std::size_t above = static_cast<std::size_t>(std::count_if(
      p.position.begin(), p.position.end(), [&](const Vec3& x) { return x.z() > scene.bed.height; }));
  ASSERT_GT(above, 0u) << "the quick bed has no sphere above its height: the test no longer covers the trim";
  for (const char* folder : {"csv", "data", "dump", "bare"}) fs::create_directories(root / folder);
  export_bed((root / "csv" / "bed.csv").string(), BedFormat::csv, bed.data, scene.bed.bin, scene.bed.height);
  export_bed((root / "data" / "bed.data").string(), BedFormat::liggghts, bed.data, scene.bed.bin, scene.bed.height);
  std::ofstream(root / "dump" / "bed.dump") << dump_of(bed.data, scene.bed.bin, false);
  for (const char* state : {"bed.bonds.csv", "bed.contacts.csv"}) fs::copy_file(root / "csv" / state, root / "dump" / state);
  fs::copy_file(root / "csv" / "bed.csv", root / "bare" / "bed.csv");
  fs::copy_file(root / "csv" / "bed.bonds.csv", root / "bare" / "bed.bonds.csv");

  run_pass(scene, (root / "built").string(), true, FolderPolicy::overwrite);
  const std::string built = soilbin::testing::slurp(root / "built" / "force.csv");
  ASSERT_GT(built.size(), 10000u);
  for (const char* file : {"csv/bed.csv", "data/bed.data", "dump/bed.dump"}) {
    Scene read = scene;
    read.bed_from = (root / file).string();
    const std::string out = (root / ("read-" + fs::path(file).parent_path().string())).string();
    run_pass(read, out, true, FolderPolicy::overwrite);
    EXPECT_EQ(soilbin::testing::slurp(fs::path(out) / "force.csv"), built) << file;
  }
  // Trimmed on request, the spheres above the height go with their bonds and contact springs;
  // without its contact springs beside it a file is trimmed unless told not to be.
  const Data trimmed = import_bed((root / "csv" / "bed.csv").string(), scene.bed, scene.model, BedTrim::height);
  EXPECT_EQ(trimmed.particles.size(), p.size() - above);
  EXPECT_LT(trimmed.bonds.size(), bed.data.bonds.size());
  const std::string bare = (root / "bare" / "bed.csv").string();
  EXPECT_EQ(import_bed(bare, scene.bed, scene.model).particles.size(), p.size() - above);
  EXPECT_EQ(import_bed(bare, scene.bed, scene.model, BedTrim::none).particles.size(), p.size());
  EXPECT_EQ(import_bed((root / "csv" / "bed.csv").string(), scene.bed, scene.model).particles.size(), p.size());
  fs::remove_all(root);
}

TEST(BedFormats, BadLiggghtsFilesAreRefusedNamingTheLine) {
  const fs::path root = fs::temp_directory_path() / "soilbin_bed_formats_bad";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_bed_reading_scene(root, "bad.bed");
  const std::string head = "LIGGGHTS data file\n\n2 atoms\n1 atom types\n\n", atoms = "Atoms # granular\n\n";
  const std::string one = "1 1 0.02 2760 0.1 0 0.05\n", two = "2 1 0.02 2760 0.2 0 0.05\n";
  const std::string dump = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n0 1\n-1 1\n0 1\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {head + atoms + one + "2 1 0.02 2760 0.2 0\n", "bad.bed:9: 6 columns in Atoms"},
      {head + atoms + one, "bad.bed:3: the header says 2 atoms, Atoms lists 1"},
      {head + "Atoms # atomic\n\n" + one + two, "bad.bed:6: Atoms in style 'atomic'"},
      {head + atoms + one + "0 1 0.02 2760 0.2 0 0.05\n", "bad.bed:9: the atom id = 0: LIGGGHTS counts atoms from 1"},
      {head + atoms + one + "2 1 0.02 2760 0.5 0 0.05\n", "bad.bed:9: sphere 2 at (0.5, 0, 0.05) is outside the bin"},
      {head + atoms + one + "2 1 0.02 2760 0.2 inf 0.05\n", "bad.bed:9: y = 'inf' is not a finite number"},
      {head + atoms + one + two + "\nVelocities\n\n3 0 0 0 0 0 0\n", "bad.bed:13: a velocity of atom 3, which is not in Atoms"},
      {dump + "ITEM: ATOMS id x y z radius\n1 0.1 0 0.05 0.01\n2 0.2 0 0.05 0.01\n", "bad.bed:4: the last snapshot says 3 atoms and lists 2"},
      {dump + "ITEM: ATOMS id x y z\n1 0.1 0 0.05\n", "bad.bed:9: the dump's columns 'id x y z' lack"},
      {dump + "ITEM: ATOMS id x y z radius\n1 0.1 0 0.05\n", "bad.bed:10: 4 columns where ITEM: ATOMS names 5"},
      {dump + "ITEM: ATOMS\n", "bad.bed:9: the dump's columns '' lack id"},
      {"LIGGGHTS data file\n\n2 atoms\n0 0.5 0 xy xz yz\n", "bad.bed:4: a tilted (triclinic) box"},
      {head + atoms + one + two + "\nVelocities\n\n1 0 0 0 0 0 0\n1 0 0 0 0 0 0\n",
       "bad.bed:14: a second velocity of atom 1 (the first on line 13)"},
      {"x y z r\n0.1 0 0.05 0.01\n", "bad.bed: not a bed file soilbin reads"},
  };
  const std::string log = (root / "log.txt").string();
  for (const auto& [text, message] : cases) {
    EXPECT_NE(soilbin::testing::bed_from_text(root, "bad.bed", text, log), 0) << message;
    EXPECT_NE(soilbin::testing::slurp(log).find(message), std::string::npos)
        << "expected '" << message << "' in: " << soilbin::testing::slurp(log);
  }
  // A well-formed data file is read (its two spheres, bonded by the rule).
  EXPECT_EQ(soilbin::testing::bed_from_text(root, "bad.bed", head + atoms + one + two, log), 0)
      << soilbin::testing::slurp(log);
  fs::remove_all(root);
}

// Where LIGGGHTS is installed (bench/peer/run.sh installs it; CI does not), it reads the
// exported data file and steps it: the file is one LIGGGHTS accepts, not only one that looks right.
TEST(BedFormats, LiggghtsReadsTheExportedDataFile) {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0) {
    // (.ci/run installs it and sets SOILBIN_REQUIRE_PEERS: there a missing peer is a failure)
    if (std::getenv("SOILBIN_REQUIRE_PEERS")) FAIL() << "no liggghts on PATH, and SOILBIN_REQUIRE_PEERS is set";
    GTEST_SKIP() << "no liggghts on PATH (apt-get install liggghts)";
  }
  const soilbin::testing::SmallBed bed = soilbin::testing::quick_small_bed(2000);
  const BinSpec bin = soilbin::testing::small_bed_spec().bin;
  const fs::path dir = fs::temp_directory_path() / "soilbin_bed_formats_liggghts";
  fs::remove_all(dir);
  fs::create_directories(dir);
  export_bed((dir / "bed.data").string(), BedFormat::liggghts, bed.data, bin, 0.1);
  const std::string pair = " peratomtypepair 2 1000 1000 1000 1000\n";
  std::ofstream(dir / "in.test") << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
                                 << "communicate single vel yes\nunits si\nread_data bed.data\n"
                                 << "neighbor 0.002 bin\nneigh_modify delay 0\n"
                                 << "fix m1 all property/global kn" << pair << "fix m2 all property/global kt" << pair
                                 << "fix m3 all property/global gamman" << pair << "fix m4 all property/global gammat" << pair
                                 << "fix m5 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5\n"
                                 << "pair_style gran model hooke/stiffness tangential history\npair_coeff * *\n"
                                 << "timestep 1e-5\nfix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n"
                                 << "fix floor all wall/gran model hooke/stiffness tangential history primitive type 2 zplane 0.0\n"
                                 << "fix integrate all nve/sphere\nthermo_style custom step atoms ke\nrun 10\n";
  const int status = std::system(("cd " + dir.string() + " && liggghts -in in.test -log log.txt -screen none").c_str());
  const std::string log = soilbin::testing::slurp(dir / "log.txt");
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("  " + std::to_string(bed.data.particles.size()) + " atoms"), std::string::npos) << log;
  EXPECT_NE(log.find("Loop time of"), std::string::npos) << log;
  fs::remove_all(dir);
}
