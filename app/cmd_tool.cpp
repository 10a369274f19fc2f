// `soilbin tool SCENE`: build the scene's tool, check it, and write it as STL in bed
// coordinates (where it starts its pass).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/scene_tool.hpp"
#include "geometry/frontal_area.hpp"
#include "geometry/stl.hpp"
#include "render/tool_image.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

int run_tool_command(const ToolOptions& o) {
  const Scene scene = load_scene(o.scene, overlay_from_settings(o.settings), "--set");
  const PreparedTool tool = prepare_tool(scene);
  TriangleMesh placed = tool.mesh;
  placed.transform(Eigen::Matrix3d::Identity(), tool.model.start);
  Vec3 lo, hi;
  placed.bounds(lo, hi);
  if (!o.stl.empty()) write_stl(o.stl, placed, !o.ascii);
  if (!o.png.empty()) {
    ToolPanel panel{scene.tool.kind, tool.mesh, dimension_lines(scene.tool)};
    draw_tool_figure({panel}, scene.tool.kind + ": " + tool.description, o.png, 560, 1000);
  }

  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["kind"] = scene.tool.kind;
  j["description"] = tool.description;
  j["faces"] = placed.faces.size();
  j["vertices"] = placed.vertices.size();
  j["bounds_min"] = {lo.x(), lo.y(), lo.z()};
  j["bounds_max"] = {hi.x(), hi.y(), hi.z()};
  j["area"] = placed.area();
  j["volume"] = placed.volume();
  j["point_width"] = tool.point_width;
  j["depth"] = scene.tool.depth;
  j["mount"] = {tool.model.start.x() + tool.mount.x(), tool.model.start.y() + tool.mount.y(),
                tool.model.start.z() + tool.mount.z()};
  // What the soil ahead meets: the outline across the travel below the bed's surface (1 mm cells).
  const FrontalProfile front = frontal_profile(placed, scene.bed.height);
  j["frontal_area"] = front.area;
  j["frontal_band"] = front.band;
  j["frontal_width_by_band"] = front.width_by_band;
  j["repairs"] = tool.check.repairs;
  if (!o.stl.empty()) j["stl"] = o.stl;
  if (!o.png.empty()) j["png"] = o.png;
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s (%s): %zu triangles, closed and outward\n", scene.tool.kind.c_str(), tool.description.c_str(),
                placed.faces.size());
    std::printf("bounds in the bed: x %.4f..%.4f, y %.4f..%.4f, z %.4f..%.4f m\n", lo.x(), hi.x(), lo.y(), hi.y(),
                lo.z(), hi.z());
    std::printf("area %.4f m2, volume %.6f m3, point width %.4f m, depth %.3f m\n", placed.area(), placed.volume(),
                tool.point_width, scene.tool.depth);
    std::printf("frontal area below the surface %.1f cm2; widest across the travel, by %.0f mm band from the surface (mm):",
                front.area * 1e4, front.band * 1e3);
    for (const double w : front.width_by_band) std::printf(" %.0f", w * 1e3);
    std::printf("\n");
    for (const std::string& r : tool.check.repairs) std::printf("repaired: %s\n", r.c_str());
    if (!o.stl.empty()) std::printf("written to %s\n", o.stl.c_str());
    if (!o.png.empty()) std::printf("drawn in %s\n", o.png.c_str());
  }
  return 0;
}

}  // namespace soilbin
