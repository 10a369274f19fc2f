// `soilbin soiltest SCENE --test shear|cone`: what the two tests share (the test bed, the
// servo, the Mohr-Coulomb fit) and the command.
#include "app/soiltest.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/output_folder.hpp"
#include "core/constants.hpp"
#include "sim/bed_builder.hpp"

namespace soilbin {

namespace fs = std::filesystem;

Scene soil_test_scene(const Scene& scene, double length, double width, double height) {
  Scene t = scene;
  const BedSpec& b = scene.bed;
  double porosity = b.porosity;
  if (b.particles > 0) {
    // The mean volume of a sphere of uniform diameter in d (1 +- s): pi/6 d^3 (1 + s^2).
    const double mean_volume = kPi / 6.0 * b.diameter * b.diameter * b.diameter * (1.0 + b.diameter_spread * b.diameter_spread);
    porosity = 1.0 - static_cast<double>(b.particles) * mean_volume / (b.bin.length * b.bin.width * b.height);
  }
  t.bed.bin.length = length;
  t.bed.bin.width = width;
  t.bed.bin.wall_height = height;
  t.bed.height = height;
  t.bed.particles = 0;
  t.bed.porosity = porosity;
  t.model.walls = bin_walls(t.bed.bin);
  t.tool.present = false;
  return t;
}

MohrCoulombFit fit_mohr_coulomb(const std::vector<double>& sigma, const std::vector<double>& tau) {
  MohrCoulombFit f;
  const std::size_t n = std::min(sigma.size(), tau.size());
  if (n < 2) return f;
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sx += sigma[k];
    sy += tau[k];
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (sigma[k] - mx) * (sigma[k] - mx);
    sxy += (sigma[k] - mx) * (tau[k] - my);
    syy += (tau[k] - my) * (tau[k] - my);
  }
  if (sxx <= 0) return f;
  f.tan_phi = sxy / sxx;
  f.cohesion = my - f.tan_phi * mx;
  f.phi_deg = degrees(std::atan(f.tan_phi));
  double rss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = tau[k] - (f.cohesion + f.tan_phi * sigma[k]);
    rss += e * e;
  }
  f.r2 = syy > 0 ? 1.0 - rss / syy : 1.0;
  if (n > 2) {
    const double s2 = rss / static_cast<double>(n - 2);
    f.tan_phi_se = std::sqrt(s2 / sxx);
    f.cohesion_se = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  }
  return f;
}

void set_tool_velocity(ToolModel& tool, double time, const Vec3& velocity) {
  const Vec3 here = tool.origin_at(time);
  tool.velocity = velocity;
  tool.start = here - velocity * time;
}

double servo_speed(const Data& d, int tool, const Vec3& axis, double target, double particle_kn, double dt,
                   double max_speed, double alpha) {
  // Before the first step the tools have no state yet: no force, no contacts.
  const bool stepped = static_cast<std::size_t>(tool) < d.tools.size();
  const double force = stepped ? d.tools[static_cast<std::size_t>(tool)].force.dot(axis) : 0.0;
  const double contacts = std::max<double>(1.0, stepped ? static_cast<double>(d.tools[static_cast<std::size_t>(tool)].size()) : 0.0);
  const double v = alpha * (force - target) / (particle_kn * contacts * dt);
  return std::clamp(v, -max_speed, max_speed);
}

nlohmann::ordered_json soil_test_summary(const std::string& test, const Scene& scene, const BedReport& bed) {
  nlohmann::ordered_json j;
  j["test"] = test;
  j["scene"] = scene.file;
  j["particles"] = bed.particles;
  j["porosity"] = bed.porosity;
  j["bulk_density"] = bed.bulk_density;
  j["bonds"] = bed.bonds;
  return j;
}

int run_soiltest_command(const SoilTestOptions& o) {
  const Scene scene = load_scene(o.scene, overlay_from_settings(o.settings), "--set");
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  if (threads > 0) omp_set_num_threads(threads);
  if (o.test != "shear" && o.test != "cone")
    throw std::invalid_argument("--test " + o.test + ": the tests are shear and cone");
  const std::string out = o.out.empty() ? (fs::path("output") / (fs::path(o.scene).parent_path().filename().string() +
                                                                 "-" + fs::path(o.scene).stem().string() + "-" + o.test))
                                              .string()
                                        : o.out;
  claim_output_folder(out, o.overwrite ? FolderPolicy::overwrite : FolderPolicy::refuse);
  const std::string summary = o.test == "shear" ? run_shear_test(scene, o, out) : run_cone_test(scene, o, out);
  if (o.json) std::printf("%s", summary.c_str());
  return 0;
}

}  // namespace soilbin
