// The virtual soil tests: the Mohr-Coulomb fit against a known line, the penetrometer's mesh,
// the cone test (no force in air, resistance rising with depth) and the shear test
// (a cohesionless bed's friction angle near its particles' friction and saturating below it
// for rougher ones, a bonded bed's cohesion above the same bed's without bonds).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/soiltest.hpp"
#include "core/constants.hpp"
#include "geometry/mesh_ops.hpp"
#include "geometry/shapes.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace soilbin;

namespace {

int run(const std::string& args) { return soilbin::testing::run_soilbin(args); }
using soilbin::testing::slurp;

// A soil scene of the paper's particles (no tool), bonded or not, of particle friction `mu`.
fs::path soil_scene(const fs::path& root, const std::string& name, bool bonds, double mu = 0.5) {
  fs::create_directories(root);
  const fs::path scene = root / (name + ".toml");
  std::ofstream(scene) << "[bed]\nporosity = 0.37\nbonds = " << (bonds ? "true" : "false") << "\n"
                       << "[particles]\nfriction = " << mu << "\n"
                       << "[bed.making]\nsettle_ratio = 1e-3\n"
                       << "[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
  return scene;
}

}  // namespace

TEST(SoilTest, MohrCoulombFitRecoversALine) {
  const std::vector<double> sigma = {5, 10, 15, 20};
  std::vector<double> tau;
  for (double s : sigma) tau.push_back(3.0 + s * std::tan(30.0 * kPi / 180.0));
  const MohrCoulombFit f = fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(f.cohesion, 3.0, 1e-12);
  EXPECT_NEAR(f.phi_deg, 30.0, 1e-10);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_NEAR(f.cohesion_se, 0.0, 1e-9);
  tau[1] += 1.0;  // a scattered point: the standard errors are no longer zero
  const MohrCoulombFit g = fit_mohr_coulomb(sigma, tau);
  EXPECT_GT(g.cohesion_se, 0.1);
  EXPECT_GT(g.tan_phi_se, 0.01);
}

TEST(SoilTest, PenetrometerIsAClosedSolidOfTheRightVolume) {
  const double R = 0.05, r = 0.04, top = 0.5;
  const TriangleMesh m = penetrometer_mesh(R, 15.0, r, top, 96);
  const MeshCheck check = check_mesh(m);
  EXPECT_TRUE(check.closed && check.manifold && check.outward && !check.self_intersecting);
  const double h = R / std::tan(15.0 * kPi / 180.0);
  const double expected = kPi * R * R * h / 3.0 + kPi * r * r * (top - h);
  EXPECT_NEAR(m.volume(), expected, 0.01 * expected);  // 96 facets: within 1 %
  Vec3 lo, hi;
  m.bounds(lo, hi);
  EXPECT_NEAR(lo.z(), 0.0, 1e-15);  // the apex
  EXPECT_NEAR(hi.x(), R, 1e-12);
}

TEST(SoilTestRun, ConeFeelsNothingInAirAndMoreWithDepth) {
  const fs::path root = fs::temp_directory_path() / "soilbin_soiltest_cone";
  fs::remove_all(root);
  const fs::path scene = soil_scene(root, "soil", false);
  const fs::path out = root / "cone";
  ASSERT_EQ(run("soiltest " + scene.string() + " --test cone --base-diameters 3 --depth 0.10 --speed 0.2 --quiet --out " +
                out.string()),
            0);
  std::istringstream csv(slurp(out / "cone.csv"));
  std::string line;
  std::getline(csv, line);
  int in_air = 0;
  double shallow = 0, deep = 0;
  int n_shallow = 0, n_deep = 0;
  while (std::getline(csv, line)) {
    double t, tip, base, force, ci, total;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &t, &tip, &base, &force, &ci, &total), 6);
    if (tip < -0.001) {  // the tip above the soil (the surface's grains reach r above the bed height)
      EXPECT_EQ(force, 0.0) << "a force in air at tip depth " << tip;
      ++in_air;
    } else if (base > 0.01 && base < 0.04) {
      shallow += ci;
      ++n_shallow;
    } else if (base > 0.07) {
      deep += ci;
      ++n_deep;
    }
  }
  EXPECT_GT(in_air, 0);
  ASSERT_GT(n_shallow, 5);
  ASSERT_GT(n_deep, 5);
  EXPECT_GT(shallow / n_shallow, 0.0);
  EXPECT_GT(deep / n_deep, 1.5 * shallow / n_shallow) << "the cone index rises with depth";
}

TEST(SoilTestRun, ShearFrictionNearTheParticlesAndBondsGiveCohesion) {
  const fs::path root = fs::temp_directory_path() / "soilbin_soiltest_shear";
  fs::remove_all(root);
  auto shear = [&](const std::string& name, bool bonds, double mu = 0.5) {
    const fs::path scene = soil_scene(root, name, bonds, mu);
    const fs::path out = root / (name + "-shear");
    EXPECT_EQ(run("soiltest " + scene.string() + " --test shear --box 0.30 --stresses 5,20 --speed 0.05 --quiet --out " +
                  out.string()),
              0);
    return nlohmann::json::parse(slurp(out / "summary.json"));
  };
  const nlohmann::json loose = shear("cohesionless", false), bonded = shear("bonded", true);
  // Particle friction 0.5 (26.6 deg): dense sphere packings with free rotation shear at
  // about 20-30 deg (docs/fidelity.md, "Soil tests").
  const double phi = loose["friction_angle_deg"];
  EXPECT_GT(phi, 15.0);
  EXPECT_LT(phi, 35.0);
  EXPECT_EQ(bonded["porosity"], loose["porosity"]) << "the same packing, bonded or not";
  EXPECT_GT(bonded["bonds"].get<double>(), 1000.0);
  EXPECT_GT(bonded["cohesion_kPa"].get<double>(), loose["cohesion_kPa"].get<double>() + 1.0)
      << "the bonds add cohesion";
  // The known shape of a sphere packing's friction against its particles' (free rotation; e.g.
  // Thornton 2000, Geotechnique 50(1), and docs/fidelity.md): above the particles' own angle at
  // moderate friction, then saturating well below it. From mu = 0.5 (26.6 deg) to 1.0 (45 deg)
  // the particles' angle rises 18.4 deg; the packing's rises, by less than 60 % of that, and
  // stays 4 deg or more below 45 (measured 2026-12-22: 28.9 and 36.4 deg). A test reporting the
  // particles' friction itself would fail both.
  const double rough = shear("rough", false, 1.0)["friction_angle_deg"];
  EXPECT_GT(rough, phi + 2.0) << "rougher particles, a stronger soil";
  EXPECT_LT(rough - phi, 0.6 * (45.0 - std::atan(0.5) * 180.0 / kPi)) << "the packing's angle saturates";
  EXPECT_LT(rough, 41.0) << "below the particles' own 45 deg";
}
