// The analytic narrow-tine estimate (narrow_tine.hpp): wedge factors, crescent, lateral flow.
#include "app/narrow_tine.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/constants.hpp"

namespace soilbin {

namespace {

constexpr double kGravity = 9.81;

double cot(double x) { return std::cos(x) / std::sin(x); }

void check(const Tine& t, const SoilStrength& s) {
  if (!(t.width > 0.0) || !(t.depth > 0.0)) throw std::invalid_argument("narrow tine: width and depth must be > 0");
  if (!(t.rake_deg > 0.0 && t.rake_deg <= 90.0)) throw std::invalid_argument("narrow tine: rake must be in (0, 90] deg");
  if (!(s.friction_deg >= 0.0 && s.friction_deg < 60.0))
    throw std::invalid_argument("narrow tine: the soil's friction angle must be in [0, 60) deg");
  if (!(s.tool_friction_deg >= 0.0 && s.tool_friction_deg <= s.friction_deg + 1e-12))
    throw std::invalid_argument("narrow tine: the soil-tool friction angle must be in [0, phi]");
  if (!(s.cohesion >= 0.0) || !(s.unit_weight > 0.0) || !(s.surcharge >= 0.0))
    throw std::invalid_argument("narrow tine: c and q must be >= 0, gamma > 0");
}

}  // namespace

WedgeFactors wedge_factors(double alpha_deg, double beta_deg, double phi_deg, double delta_deg) {
  const double a = radians(alpha_deg), b = radians(beta_deg), p = radians(phi_deg), d = radians(delta_deg);
  WedgeFactors f;
  if (beta_deg <= 0.0 || beta_deg + phi_deg >= 180.0) return f;
  // Equilibrium of the wedge: the blade's force at delta from its normal, the failure plane's
  // reaction at phi from its normal, cohesion along the plane, the weight and the surcharge.
  const double den = std::cos(a + d) + std::sin(a + d) * cot(b + p);
  if (!(den > 1e-9)) return f;
  f.rupture_ratio = cot(a) + cot(b);
  f.n_gamma = f.rupture_ratio / (2.0 * den);
  f.n_c = (1.0 + cot(b) * cot(b + p)) / den;
  f.n_q = f.rupture_ratio / den;
  f.n_a = (std::tan(b) + cot(b + p)) / (den * (1.0 + std::tan(b) * cot(a)));
  f.valid = f.n_gamma > 0.0 && f.n_c > 0.0;
  return f;
}

TineEstimate crescent_draft(const Tine& tine, const SoilStrength& soil) {
  check(tine, soil);
  TineEstimate best;
  double least = INFINITY;
  // The failure angle of least force, on a 0.05-degree grid (the force is smooth in beta).
  for (int i = 1; i < 1800; ++i) {
    const double beta = 0.05 * i;
    const WedgeFactors f = wedge_factors(tine.rake_deg, beta, soil.friction_deg, soil.tool_friction_deg);
    if (!f.valid) continue;
    const double m = f.rupture_ratio, d = tine.depth;
    const double width = tine.width + d * (m - (m - 1.0) / 3.0);  // the tine plus its side crescents
    const double inertia_width = tine.width + 0.6 * d;
    const double static_part = soil.unit_weight * d * d * f.n_gamma + soil.cohesion * d * f.n_c + soil.surcharge * d * f.n_q;
    const double inertia = soil.unit_weight * tine.speed * tine.speed / kGravity * d * f.n_a;
    const double h = (static_part * width + inertia * inertia_width) * std::sin(radians(tine.rake_deg + soil.tool_friction_deg));
    if (h < least) {
      least = h;
      best.rupture_angle_deg = beta;
      best.rupture_distance = m * d;
    }
  }
  if (!std::isfinite(least)) throw std::invalid_argument("narrow tine: no failure wedge carries load at this rake");
  best.draft = best.crescent_draft = least;
  best.critical_depth = tine.depth;
  return best;
}

double lateral_draft(const Tine& tine, const SoilStrength& soil, double from) {
  check(tine, soil);
  const double kp = std::pow(std::tan(radians(45.0 + soil.friction_deg / 2.0)), 2);
  const double d = tine.depth, z0 = std::fmax(0.0, std::fmin(from, d));
  return tine.width * (9.0 * soil.cohesion * (d - z0) + 1.5 * kp * soil.unit_weight * (d * d - z0 * z0));
}

TineEstimate narrow_tine_draft(const Tine& tine, const SoilStrength& soil) {
  check(tine, soil);
  TineEstimate best;
  best.draft = INFINITY;
  const int steps = 200;
  for (int i = 1; i <= steps; ++i) {
    Tine upper = tine;
    upper.depth = tine.depth * i / steps;
    const TineEstimate crescent = crescent_draft(upper, soil);
    const double lateral = lateral_draft(tine, soil, upper.depth);
    if (crescent.draft + lateral < best.draft) {
      best = crescent;
      best.crescent_draft = crescent.draft;
      best.lateral_draft = lateral;
      best.draft = crescent.draft + lateral;
      best.critical_depth = upper.depth;
    }
  }
  return best;
}

int run_estimate_command(const EstimateOptions& o) {
  SoilStrength soil = o.soil;
  soil.cohesion = o.cohesion_kpa * 1e3;
  soil.unit_weight = o.density * kGravity;
  if (!(o.tool_friction >= 0.0)) throw std::invalid_argument("--tool-friction must be >= 0");
  soil.tool_friction_deg = degrees(std::atan(o.tool_friction));
  if (soil.tool_friction_deg > soil.friction_deg) soil.tool_friction_deg = soil.friction_deg;  // slides in the soil
  const TineEstimate e = narrow_tine_draft(o.tine, soil);
  const TineEstimate full = crescent_draft(o.tine, soil);
  if (o.json) {
    nlohmann::json j = {{"width_m", o.tine.width},           {"depth_m", o.tine.depth},
                        {"rake_deg", o.tine.rake_deg},       {"speed_m_per_s", o.tine.speed},
                        {"cohesion_pa", soil.cohesion},      {"friction_deg", soil.friction_deg},
                        {"tool_friction_deg", soil.tool_friction_deg}, {"unit_weight_n_per_m3", soil.unit_weight},
                        {"draft_n", e.draft},                {"crescent_draft_n", e.crescent_draft},
                        {"lateral_draft_n", e.lateral_draft}, {"critical_depth_m", e.critical_depth},
                        {"rupture_angle_deg", e.rupture_angle_deg}, {"crescent_to_full_depth_n", full.draft}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("narrow tine %.3f m wide, %.3f m deep, rake %.1f deg, %.2f m/s; c %.2f kPa, phi %.1f deg, "
                "delta %.1f deg, gamma %.0f N/m3\n",
                o.tine.width, o.tine.depth, o.tine.rake_deg, o.tine.speed, soil.cohesion / 1e3, soil.friction_deg,
                soil.tool_friction_deg, soil.unit_weight);
    std::printf("draft %.0f N: crescent %.0f N above the critical depth %.3f m (rupture at %.1f deg, %.3f m ahead), "
                "lateral flow %.0f N below; the crescent alone to full depth would be %.0f N\n",
                e.draft, e.crescent_draft, e.critical_depth, e.rupture_angle_deg, e.rupture_distance, e.lateral_draft,
                full.draft);
  }
  return 0;
}

}  // namespace soilbin
