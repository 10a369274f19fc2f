// `soilbin render SNAPSHOT`: one figure of a snapshot a run wrote, in any view and field.
#include <cstdio>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/figures.hpp"

namespace soilbin {

int run_render_command(const RenderOptions& o) {
  const Snapshot snap = load_snapshot(o.snapshot);
  FigureSpec spec;
  spec.slab = o.slab > 0 ? o.slab : snap.diameter;
  if (!o.camera.empty()) {
    if (o.camera.size() != 3 || !(o.camera[2] > 0) || std::abs(o.camera[1]) >= 90)
      throw std::invalid_argument("--camera: give azimuth,elevation,zoom (degrees, degrees in -90..90, zoom > 0)");
    spec.azimuth = o.camera[0];
    spec.elevation = o.camera[1];
    spec.zoom = o.camera[2];
  }
  spec.bonds = o.bonds;
  ImageRequest r;
  r.view = o.view;
  r.field = o.field;
  r.centre = o.centre;
  if (!o.size.empty()) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 400 || h < 240 || w > 8192 || h > 8192)
      throw std::invalid_argument("--size " + o.size + ": give WIDTHxHEIGHT in pixels, 400..8192 x 240..8192");
    r.width = w;
    r.height = h;
  }
  const nlohmann::ordered_json j = draw_image(snap, spec, r, o.out);
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n", j["title"].get<std::string>().c_str());
    if (j.contains("disturbed_area_cm2"))
      std::printf("disturbed area %.1f cm2 (%s above %g)\n", j["disturbed_area_cm2"].get<double>(),
                  j["disturbed_criterion"].get<std::string>().c_str(), j["disturbed_threshold"].get<double>());
    std::printf("written to %s\n", o.out.c_str());
  }
  return 0;
}

}  // namespace soilbin
