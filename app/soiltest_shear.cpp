// The direct shear box: the scene's soil in a square box split at mid-height, a platen on
// top held at a normal stress by a servo, the upper half pushed sideways at a constant speed.
// The peak shear stress at three or four normal stresses gives the Mohr-Coulomb cohesion
// and friction angle. The box and platen are frictionless (as DEM shear boxes usually are),
// so what the upper half needs is what the soil's shear plane resists.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/bed_cache.hpp"
#include "app/pass.hpp"
#include "app/progress.hpp"
#include "app/soiltest.hpp"
#include "core/atomic_file.hpp"
#include "geometry/shapes.hpp"
#include "render/plot.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

constexpr double kShearTo = 0.20;  // shear displacement at the end, a fraction of the box side (peaks came at 8-12 %)

ToolModel part(const std::string& name, const std::vector<TriangleMesh>& slabs) {
  ToolModel t;
  t.name = name;
  t.geometry = std::make_shared<ToolGeometry>(joined(slabs));
  t.kn = 1e9;
  // Frictionless, and with no shear spring: no shear dashpot either, whatever the damping's
  // conventions (PFC's full-shear dashpot acts on sliding contacts too).
  t.ks = 0.0;
  t.friction = 0.0;
  return t;
}

// The box in bed coordinates: x in [0, L], y in [-L/2, L/2], the split at z = h; slabs of
// thickness t outside those faces. The lower box (floor and walls to the split), the upper
// ring (walls from just above the split), the platen (inside the ring, on the soil).
std::vector<ToolModel> shear_box(double L, double h, double top, double t, double gap) {
  const double w = 0.5 * L;
  auto walls = [&](double z0, double z1) {
    return std::vector<TriangleMesh>{box_mesh(Vec3(-t, -w - t, z0), Vec3(0.0, w + t, z1)),
                                     box_mesh(Vec3(L, -w - t, z0), Vec3(L + t, w + t, z1)),
                                     box_mesh(Vec3(0.0, -w - t, z0), Vec3(L, -w, z1)),
                                     box_mesh(Vec3(0.0, w, z0), Vec3(L, w + t, z1))};
  };
  std::vector<TriangleMesh> lower = walls(-t, h);
  // The lower box's far wall is a shelf as long as the shear: the upper half slides over it.
  lower[1] = box_mesh(Vec3(L, -w - t, -t), Vec3(L * (1.0 + kShearTo) + 2 * t, w + t, h));
  lower.push_back(box_mesh(Vec3(0.0, -w, -t), Vec3(L, w, 0.0)));  // the floor, between the walls
  std::vector<ToolModel> out;
  out.push_back(part("lower box", lower));
  out.push_back(part("upper ring", walls(h + gap, top + 4 * t)));
  // The platen just inside the ring (a gap all round), its underside at `top`.
  out.push_back(part("platen", {box_mesh(Vec3(gap, -w + gap, top), Vec3(L - gap, w - gap, top + t))}));
  return out;
}

struct Curve {
  double sigma_kpa = 0;   // the platen's
  double plane_kpa = 0;   // on the shear plane: the platen's and the upper half's weight
  std::vector<double> displacement, tau_kpa, sigma_measured_kpa, dilation;
  double peak_kpa = 0, peak_at = 0, residual_kpa = 0;
};

// What every normal stress of one test shares: the box, the bed, the step.
struct ShearBench {
  Scene test, bounds;   // the test bed's scene; the same with room for the upper half's travel
  ObtainedBed bed;
  Model model;          // the bed's, with its time step
  double L = 0, split = 0, speed = 0, dt = 0, kn = 0;
};

// Consolidation: the platen servoed to the normal load until it holds it and the bed is at rest.
void consolidate(const ShearBench& b, Model& model, Data& data, double sigma, int platen, Progress& progress) {
  const double area0 = b.L * b.L, target = sigma * 1000.0 * area0;
  const std::uint64_t settle_min = 2000, settle_max = 40000;
  const std::string phase = "consolidate " + std::to_string(std::lround(sigma)) + " kPa";
  std::uint64_t s = 0;
  for (; s < settle_max; ++s) {
    const double v = servo_speed(data, platen, Vec3::UnitZ(), target, b.kn, b.dt, 0.05);
    set_tool_velocity(model.tools[platen], data.time, Vec3(0.0, 0.0, v));
    step(model, data);
    if (s % 100 == 0) check_run_state(b.test, data, s);
    const double f = data.tools[platen].force.z();
    if (s >= settle_min && s % 100 == 0 && std::abs(f - target) < 0.02 * target && solve_ratio(data) < 1e-3) break;
    if (s % 200 == 0) {
      char extra[96];
      std::snprintf(extra, sizeof extra, "platen %.1f of %.1f kPa, ratio %.1e", f / area0 / 1000.0, sigma,
                    solve_ratio(data));
      progress.update(phase, s, settle_max, extra, true);
    }
  }
  progress.update(phase, s, settle_max, "", true, true);
}

// Peak: the largest running mean over 1 mm of shear (the signal is noisy); residual: the mean
// over the last fifth.
void find_peak(Curve& c) {
  const std::size_t n = c.tau_kpa.size();
  if (n == 0) return;
  const double spacing = n > 1 ? (c.displacement.back() - c.displacement.front()) / static_cast<double>(n - 1) : 1.0;
  const std::size_t window = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(0.001 / spacing)), 1, n);
  double best = -1e300;
  for (std::size_t k = 0; k + window <= n; ++k) {
    double sum = 0;
    for (std::size_t m = k; m < k + window; ++m) sum += c.tau_kpa[m];
    if (sum / window > best) {
      best = sum / window;
      c.peak_at = c.displacement[k + window / 2];
    }
  }
  c.peak_kpa = best;
  double tail = 0;
  std::size_t tail_n = 0;
  for (std::size_t k = n - std::max<std::size_t>(1, n / 5); k < n; ++k, ++tail_n) tail += c.tau_kpa[k];
  c.residual_kpa = tail_n ? tail / tail_n : 0.0;
}

// One normal stress: consolidate, then shear: the ring and the platen move together at the
// test's speed. The platen keeps its force, sigma L^2: the upper half's footprint stays L^2, the
// part of it past the lower box resting on the frictionless shelf, so the shear plane (L (L -
// delta)) carries sigma while only it resists the shear.
Curve shear_at(const ShearBench& b, double sigma, Progress& progress, std::ostringstream& csv) {
  Data data = b.bed.data;
  data.time = 0.0;
  data.step = 0;
  Model model = b.model;
  for (Wall& wall : model.walls) wall.enabled = false;  // the box's meshes take over from the bin's planes
  for (ToolModel& t : shear_box(b.L, b.split, top_of_bed(data), 0.02, 0.002)) model.tools.push_back(t);
  const int ring = 1, platen = 2;
  const double L = b.L, area0 = L * L, speed = b.speed, dt = b.dt;
  Curve c;
  c.sigma_kpa = sigma;
  consolidate(b, model, data, sigma, platen, progress);
  const double platen_z0 = model.tools[platen].origin_at(data.time).z();
  const double start = data.time;
  // The shear plane carries the platen's stress and the weight of the soil above it.
  double upper_mass = 0.0;
  for (std::size_t k = 0; k < data.particles.size(); ++k)
    if (data.particles.position[k].z() > b.split && data.particles.inv_mass[k] > 0)
      upper_mass += 1.0 / data.particles.inv_mass[k];
  c.plane_kpa = sigma + upper_mass * std::abs(model.gravity.z()) / area0 / 1000.0;
  const auto steps = static_cast<std::uint64_t>(std::ceil(kShearTo * L / speed / dt));
  const auto record_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(2e-4 / speed / dt)));
  const std::string phase = "shear at " + std::to_string(std::lround(sigma)) + " kPa";
  set_tool_velocity(model.tools[ring], data.time, Vec3(speed, 0.0, 0.0));
  for (std::uint64_t k = 1; k <= steps; ++k) {
    const double v = servo_speed(data, platen, Vec3::UnitZ(), sigma * 1000.0 * area0, b.kn, dt, 0.05);
    set_tool_velocity(model.tools[platen], data.time, Vec3(speed, 0.0, v));
    step(model, data);
    if (k % 100 == 0) check_run_state(b.bounds, data, k);
    if (k % record_every != 0) continue;
    const double delta = speed * (data.time - start), now_area = L * (L - delta);
    const double tau = -(data.tools[ring].force.x() + data.tools[platen].force.x()) / now_area / 1000.0;
    const double normal = data.tools[platen].force.z() / area0 / 1000.0;
    const double rise = model.tools[platen].origin_at(data.time).z() - platen_z0;
    c.displacement.push_back(delta);
    c.tau_kpa.push_back(tau);
    c.sigma_measured_kpa.push_back(normal);
    c.dilation.push_back(rise);
    csv << sigma << ',' << delta << ',' << tau << ',' << normal << ',' << rise << '\n';
    char extra[80];
    std::snprintf(extra, sizeof extra, "shear %.1f mm, tau %.2f kPa", 1000 * delta, tau);
    progress.update(phase, k, steps, extra, false, k == steps);
  }
  find_peak(c);
  return c;
}

// The bench: the test's bin (a box L x L x L/2, split at mid-height), its bed and step.
ShearBench make_bench(const Scene& scene, const SoilTestOptions& o) {
  const double d = scene.bed.diameter;
  ShearBench b;
  b.L = o.box > 0 ? o.box : 20.0 * d;
  if (b.L < 15.0 * d - 1e-12)
    throw std::invalid_argument("--box " + std::to_string(b.L) + " m: a shear box needs at least 15 particle diameters (" +
                                std::to_string(15 * d) + " m)");
  const double L = b.L, H = 0.5 * L;
  b.split = 0.5 * H;
  b.speed = o.speed > 0 ? o.speed : 0.01;
  if (0.5 * d * (1.0 - scene.bed.diameter_spread) <= 0.002)
    throw std::invalid_argument(scene.file + ": the shear box's 2 mm gaps would let particles this small through");
  b.test = soil_test_scene(scene, L, L, H);
  // The run-state check's bounds: the upper half travels with the ring beyond x = L.
  b.bounds = b.test;
  b.bounds.bed.bin.length = L * (1.0 + kShearTo) + 0.02;
  b.model = b.test.model;
  b.bed = obtain_bed(b.test, b.model, false, o.quiet);
  choose_time_step(b.model, b.bed.data, scene.run.dt_factor, scene.dt_requested);
  b.dt = b.model.dt;
  b.kn = scene.bed.material.kn;
  return b;
}

void draw_shear_plots(const std::vector<Curve>& curves, const std::vector<double>& sig, const std::vector<double>& peak,
                      const std::vector<double>& residual, const MohrCoulombFit& fit, const std::string& out) {
  Plot curves_plot;
  curves_plot.title = "Direct shear: shear stress against shear displacement";
  curves_plot.x_label = "shear displacement (m)";
  curves_plot.y_label = "shear stress (kPa)";
  for (const Curve& c : curves)
    curves_plot.series.push_back({std::to_string(std::lround(c.sigma_kpa)) + " kPa", c.displacement, c.tau_kpa, false, {}});
  draw_plot(curves_plot, (fs::path(out) / "shear_curves.png").string());
  Plot envelope;
  char title[160];
  std::snprintf(title, sizeof title, "Mohr-Coulomb envelope: c = %.2f kPa, phi = %.1f deg (peak)", fit.cohesion, fit.phi_deg);
  envelope.title = title;
  envelope.x_label = "normal stress on the shear plane (kPa): the platen's and the upper half's weight";
  envelope.y_label = "shear stress (kPa)";
  PlotSeries points{"peak", sig, peak, true, {}}, line{"fit", {0.0, sig.back()}, {fit.cohesion, fit.cohesion + fit.tan_phi * sig.back()}, false, {}};
  PlotSeries res{"residual", sig, residual, true, {}};
  envelope.series = {points, line, res};
  draw_plot(envelope, (fs::path(out) / "shear_envelope.png").string());
}

}  // namespace

std::string run_shear_test(const Scene& scene, const SoilTestOptions& o, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> stresses = o.normal_stresses.empty() ? std::vector<double>{5, 10, 15, 20} : o.normal_stresses;
  std::sort(stresses.begin(), stresses.end());
  ShearBench b = make_bench(scene, o);
  const double L = b.L, H = 0.5 * L;

  std::vector<Curve> curves;
  std::ostringstream csv;
  csv.precision(9);
  csv << "normal_stress_kPa,shear_displacement_m,shear_stress_kPa,normal_stress_measured_kPa,platen_rise_m\n";
  Progress progress(o.quiet);
  for (double sigma : stresses) curves.push_back(shear_at(b, sigma, progress, csv));
  progress.done();
  write_file_atomically((fs::path(out) / "shear.csv").string(), csv.str());

  std::vector<double> sig, peak, residual;
  for (const Curve& c : curves) {
    sig.push_back(c.plane_kpa);
    peak.push_back(c.peak_kpa);
    residual.push_back(c.residual_kpa);
  }
  const MohrCoulombFit fit = fit_mohr_coulomb(sig, peak), fit_res = fit_mohr_coulomb(sig, residual);
  draw_shear_plots(curves, sig, peak, residual, fit, out);

  nlohmann::ordered_json j = soil_test_summary("shear", scene, b.bed.report);
  j["box_m"] = {L, L, H};
  j["speed_m_per_s"] = b.speed;
  j["dt"] = b.dt;
  j["sheared_to_m"] = kShearTo * L;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const Curve& c : curves)
    rows.push_back({{"normal_stress_kPa", c.sigma_kpa}, {"normal_stress_on_plane_kPa", c.plane_kpa},
                    {"peak_shear_kPa", c.peak_kpa}, {"peak_at_m", c.peak_at},
                    {"residual_shear_kPa", c.residual_kpa}});
  j["tests"] = rows;
  j["cohesion_kPa"] = fit.cohesion;
  j["cohesion_se_kPa"] = fit.cohesion_se;
  j["friction_angle_deg"] = fit.phi_deg;
  j["tan_phi"] = fit.tan_phi;
  j["tan_phi_se"] = fit.tan_phi_se;
  j["r2"] = fit.r2;
  j["residual_cohesion_kPa"] = fit_res.cohesion;
  j["residual_friction_angle_deg"] = fit_res.phi_deg;
  j["threads"] = omp_get_max_threads();
  j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string text = j.dump(2) + "\n";
  write_file_atomically((fs::path(out) / "summary.json").string(), text);
  if (!o.quiet)
    std::fprintf(stderr, "shear: %zu particles; c = %.2f +- %.2f kPa, phi = %.1f deg (peak); %s/shear_envelope.png\n",
                 b.bed.report.particles, fit.cohesion, fit.cohesion_se, fit.phi_deg, out.c_str());
  return text;
}

}  // namespace soilbin
