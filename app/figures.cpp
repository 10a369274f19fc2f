#include "app/figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace soilbin {

namespace fs = std::filesystem;

namespace {

double slab_centre(const Snapshot& s, const FigureSpec& spec, const std::string& view) {
  return view == "front" ? s.tip - spec.behind : s.tool_lateral;
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b);
  return s;
}

}  // namespace

SliceDisturbance measure_disturbance(const Snapshot& s, const FigureSpec& spec, const std::string& view,
                                     const std::string& criterion, double centre) {
  if (view != "front" && view != "side") throw std::invalid_argument("disturbance: view must be front or side");
  SliceDisturbance out;
  out.view = view;
  out.criterion = criterion;
  out.centre = std::isfinite(centre) ? centre : slab_centre(s, spec, view);
  out.thickness = spec.slab;
  const double d = s.diameter > 0 ? s.diameter : 0.02;
  const bool by_speed = criterion == "speed";
  if (!by_speed && criterion != "displacement")
    throw std::invalid_argument("disturbance: criterion must be speed or displacement");
  out.threshold = by_speed ? spec.speed_threshold * s.tool_speed : spec.displacement_threshold * d;
  const int axis = view == "side" ? 1 : 0;
  std::vector<Vec2> centres;
  double radius = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3& x = s.position[k];
    if (std::abs(x[axis] - out.centre) > 0.5 * out.thickness) continue;
    const double value = by_speed ? s.velocity[k].norm() : (x - s.start[k]).norm();
    if (value <= out.threshold) continue;
    centres.emplace_back(view == "side" ? x.x() : x.y(), x.z());
    radius = std::max(radius, s.radius[k]);
  }
  out.particles = centres.size();
  out.region = disturbed_region(centres, radius > 0 ? radius : 0.5 * d, spec.alpha * d);
  return out;
}

nlohmann::ordered_json draw_image(const Snapshot& s, const FigureSpec& spec, const ImageRequest& r,
                                  const std::string& png_path) {
  FieldRequest q;
  q.view = r.view;
  q.field = r.field;
  q.width = r.width > 0 ? r.width : spec.width;
  q.height = r.height > 0 ? r.height : spec.height;
  q.thickness = spec.slab;
  q.behind = spec.behind;
  q.azimuth = spec.azimuth;
  q.elevation = spec.elevation;
  q.zoom = spec.zoom;
  q.bonds = spec.bonds;
  q.centre = r.centre;
  nlohmann::ordered_json j;
  j["file"] = png_path;
  j["view"] = r.view;
  j["field"] = r.field;
  if (r.view != "3d") {
    const std::string criterion = r.field == "displacement" ? "displacement" : "speed";
    const SliceDisturbance m = measure_disturbance(s, spec, r.view, criterion, r.centre);
    q.centre = m.centre;
    const int axis = r.view == "side" ? 1 : 0;
    for (const auto& seg : m.region.outline) {
      Vec3 a, b;
      if (axis == 1) {
        a = Vec3(seg[0].x(), m.centre, seg[0].y());
        b = Vec3(seg[1].x(), m.centre, seg[1].y());
      } else {
        a = Vec3(m.centre, seg[0].x(), seg[0].y());
        b = Vec3(m.centre, seg[1].x(), seg[1].y());
      }
      q.outline.push_back({a, b});
    }
    q.notes.push_back(fmt("disturbed area %.1f cm2", 1e4 * m.region.area));
    q.notes.push_back(criterion == "speed"
                          ? fmt("%.0f particles faster than %.3f m/s", static_cast<double>(m.particles), m.threshold)
                          : fmt("%.0f particles moved more than %.0f mm", static_cast<double>(m.particles),
                                1000 * m.threshold));
    j["disturbed_criterion"] = criterion;
    j["disturbed_threshold"] = m.threshold;
    j["disturbed_particles"] = m.particles;
    j["disturbed_area_cm2"] = 1e4 * m.region.area;
  }
  const FieldImage info = render_field(s, q, png_path);
  j["title"] = info.title;
  j["slab_centre"] = info.centre;
  j["colour_bar_max"] = info.value_max;
  j["unit"] = info.unit;
  j["particles_drawn"] = info.particles;
  if (r.field == "force") {
    j["links_drawn"] = info.links;
    if (spec.bonds) j["broken_bonds_drawn"] = info.broken_bonds;
  }
  return j;
}

nlohmann::ordered_json write_snapshot_figures(const Snapshot& s, const FigureSpec& spec, const std::string& out_dir,
                                              const std::string& tag) {
  nlohmann::ordered_json j;
  j["tip"] = s.tip;
  j["time"] = s.time;
  for (const std::string& view : {std::string("front"), std::string("side")})
    for (const std::string& criterion : {std::string("speed"), std::string("displacement")}) {
      const SliceDisturbance m = measure_disturbance(s, spec, view, criterion);
      j["disturbed_area_cm2"][view][criterion] = 1e4 * m.region.area;
    }
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  for (const std::string& image : spec.images) {
    const auto colon = image.find(':');
    ImageRequest r;
    r.view = image.substr(0, colon);
    r.field = image.substr(colon + 1);
    const std::string name = r.field + "_" + r.view + "_" + tag + ".png";
    nlohmann::ordered_json one = draw_image(s, spec, r, (fs::path(out_dir) / name).string());
    one["file"] = name;
    images.push_back(one);
  }
  j["images"] = images;
  return j;
}

}  // namespace soilbin
