// Figures of snapshots: spheres and force segments land where the camera puts them, in the
// colour of their value; slabs exclude; the tool is drawn; a blank figure is caught.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/figures.hpp"
#include "geometry/shapes.hpp"
#include "render/field_image.hpp"
#include "render/tool_image.hpp"
#include "tests/picture.hpp"
#include "tests/snapshot_helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "soilbin_render_tests";
  fs::create_directories(dir);
  return dir / name;
}

// Three spheres in a 1 x 1 x 0.5 m bin: slow, fast, and one off the side slab.
Snapshot three_spheres() {
  Snapshot s;
  s.tip = 0.6;
  s.tool_speed = 0.8;
  s.bin_lo = Vec3(0.0, -0.5, 0.0);
  s.bin_hi = Vec3(1.0, 0.5, 0.5);
  s.diameter = 0.08;
  for (const Vec3& x : {Vec3(0.25, 0.0, 0.25), Vec3(0.75, 0.0, 0.25), Vec3(0.5, 0.2, 0.25)}) {
    s.position.push_back(x);
    s.start.push_back(x);
    s.radius.push_back(0.04);
  }
  s.velocity = {Vec3(0.1, 0, 0), Vec3(0, 0, 0.7), Vec3(0.4, 0, 0)};
  return s;
}

Rgb pixel_at(const Picture& pic, const Vec2& p) {
  return pic.at(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

}  // namespace

TEST(Render, SpheresLandWhereTheCameraPutsThemInTheirColour) {
  const Snapshot s = three_spheres();
  for (const std::string view : {"side", "3d"}) {
    FieldRequest q;
    q.view = view;
    q.thickness = 0.1;
    q.cutaway = false;
    const std::string path = scratch("three_" + view + ".png").string();
    const FieldImage info = render_field(s, q, path);
    const Picture pic = load_png(path);
    ASSERT_FALSE(pic.empty());
    EXPECT_EQ(pic.width, 1600);
    EXPECT_EQ(pic.height, 900);
    // Slightly up-left of the centre: the lit side, well inside the disc.
    auto probe = [&](const Vec3& x) { return pixel_at(pic, info.figure_pixel(x + Vec3(-0.01, 0.0, 0.01))); };
    EXPECT_TRUE(looks_like(probe(s.position[0]), 0.1 / 0.8)) << view;
    EXPECT_TRUE(looks_like(probe(s.position[1]), 0.7 / 0.8)) << view;
    EXPECT_FALSE(looks_like(probe(s.position[0]), 0.7 / 0.8)) << view << ": the map does not separate the two";
    // Halfway between the two spheres: background.
    EXPECT_TRUE(is_white(pixel_at(pic, info.figure_pixel(Vec3(0.5, 0.0, 0.25))))) << view;
    if (view == "side") {
      // The third sphere is off the slab (y = 0.2, the slab is 0.1 m thick around y = 0).
      EXPECT_TRUE(is_white(pixel_at(pic, info.figure_pixel(Vec3(0.5, 0.0, 0.25)))));
      EXPECT_EQ(info.particles, 2u);
    } else {
      EXPECT_EQ(info.particles, 3u);
    }
    EXPECT_EQ(blank_figure_reason(pic), "") << view;
  }
}

TEST(Render, FrontSliceLooksAlongTravel) {
  Snapshot s = three_spheres();
  FieldRequest q;
  q.view = "front";
  q.centre = 0.75;  // only the fast sphere
  q.thickness = 0.1;
  const std::string path = scratch("three_front.png").string();
  const FieldImage info = render_field(s, q, path);
  const Picture pic = load_png(path);
  EXPECT_EQ(info.particles, 1u);
  EXPECT_TRUE(looks_like(pixel_at(pic, info.figure_pixel(Vec3(0.75, -0.01, 0.26))), 0.7 / 0.8));
  // y grows to the right on the front view.
  EXPECT_LT(info.figure_pixel(Vec3(0.75, -0.2, 0.25)).x(), info.figure_pixel(Vec3(0.75, 0.2, 0.25)).x());
}

TEST(Render, ForceSegmentsJoinCentresInTheColourOfTheirForce) {
  Snapshot s = three_spheres();
  s.position[1] = Vec3(0.55, 0.0, 0.25);  // 0.3 m from the first
  s.link = {{0, 1}};
  s.link_force = {5.0f};
  s.link_bonded = {0};
  s.tool = box_mesh(Vec3(0.8, -0.05, 0.2), Vec3(0.9, 0.05, 0.45));
  s.tool_particle = {1};
  s.tool_point = {Vec3(0.8, 0.0, 0.25)};
  s.tool_force = {10.0f};
  FieldRequest q;
  q.field = "force";
  q.thickness = 0.1;
  q.value_max = 10.0;
  const std::string path = scratch("force_side.png").string();
  const FieldImage info = render_field(s, q, path);
  const Picture pic = load_png(path);
  EXPECT_EQ(info.links, 1u);
  EXPECT_TRUE(looks_like(pixel_at(pic, info.figure_pixel(Vec3(0.4, 0.0, 0.25))), 0.5)) << "link midpoint";
  // The tool's contact, from the particle to the contact point, in the contact colour.
  const Rgb contact = pixel_at(pic, info.figure_pixel(Vec3(0.70, 0.0, 0.25)));
  EXPECT_GT(contact.r, 150);
  EXPECT_LT(contact.g, 80);
  EXPECT_GT(contact.b, 100);
  // The tool, shaded grey, in the side view.
  const Rgb tool = pixel_at(pic, info.figure_pixel(Vec3(0.85, 0.0, 0.40)));
  EXPECT_FALSE(is_white(tool));
  EXPECT_LT(std::abs(tool.r - tool.b), 40);
  // On a front slice through it, the tool is drawn too; in front of the slab it is cut away
  // (so that it cannot hide the slab).
  q.view = "front";
  q.centre = 0.85;
  const FieldImage through = render_field(s, q, path);
  EXPECT_FALSE(is_white(pixel_at(load_png(path), through.figure_pixel(Vec3(0.85, 0.0, 0.40)))));
  q.centre = 0.70;  // slab 0.65..0.75: the tool (0.8..0.9) lies between it and the viewer
  const FieldImage behind = render_field(s, q, path);
  EXPECT_TRUE(is_white(pixel_at(load_png(path), behind.figure_pixel(Vec3(0.85, 0.0, 0.40)))));
}

TEST(Render, UnknownViewFieldOrSizeIsRefused) {
  const Snapshot s = three_spheres();
  FieldRequest q;
  q.view = "top";
  EXPECT_THROW(render_field(s, q, scratch("x.png").string()), std::invalid_argument);
  q.view = "side";
  q.field = "temperature";
  EXPECT_THROW(render_field(s, q, scratch("x.png").string()), std::invalid_argument);
  q.field = "speed";
  q.width = 100;
  EXPECT_THROW(render_field(s, q, scratch("x.png").string()), std::invalid_argument);
  q.width = 800;
  EXPECT_THROW(render_field(s, q, "/nonexistent/folder/x.png"), std::runtime_error);
}

TEST(Render, BlankFiguresAreCaught) {
  Picture uniform;
  uniform.width = 800;
  uniform.height = 450;
  uniform.px.assign(800 * 450, 0xffffffffu);
  EXPECT_NE(blank_figure_reason(uniform), "");
  // A real figure with its colour bar painted over is caught too.
  const std::string path = scratch("lattice_speed.png").string();
  FieldRequest q;
  q.width = 800;
  q.height = 450;
  render_field(lattice_snapshot(), q, path);
  Picture pic = load_png(path);
  EXPECT_EQ(blank_figure_reason(pic), "");
  for (int y = 0; y < pic.height; ++y)
    for (int x = pic.width - 190; x < pic.width; ++x) pic.px[static_cast<std::size_t>(y) * pic.width + x] = 0xffffffffu;
  EXPECT_NE(blank_figure_reason(pic), "");
  // And one with nothing drawn inside the frame.
  Snapshot empty = lattice_snapshot();
  empty.position.clear();
  empty.start.clear();
  empty.velocity.clear();
  empty.radius.clear();
  empty.link.clear();
  empty.link_force.clear();
  empty.link_bonded.clear();
  empty.tool = TriangleMesh{};
  empty.tool_particle.clear();
  empty.tool_point.clear();
  empty.tool_force.clear();
  render_field(empty, q, path);
  EXPECT_NE(blank_figure_reason(load_png(path)), "");
}

TEST(Render, ToolFigureDrawsEveryPanel) {
  ToolPanel a{"box", box_mesh(Vec3(-0.1, -0.02, 0.0), Vec3(0.0, 0.02, 0.6)), {"L = 100 mm", "w = 40 mm"}};
  ToolPanel b{"flat", box_mesh(Vec3(-0.3, -0.05, 0.0), Vec3(0.0, 0.05, 0.05)), {"L = 300 mm"}};
  const std::string path = scratch("tools.png").string();
  draw_tool_figure({a, b}, "two tools", path, 400, 800);
  const Picture pic = load_png(path);
  ASSERT_EQ(pic.width, 800);
  ASSERT_EQ(pic.height, 800);
  EXPECT_EQ(blank_figure_reason(pic, false, 0), "");
  // Something is drawn in each panel's side view (the upper half of each panel).
  for (int panel = 0; panel < 2; ++panel) {
    std::size_t drawn = 0;
    for (int y = 80; y < 400; ++y)
      for (int x = panel * 400 + 20; x < panel * 400 + 380; ++x) {
        const Rgb c = pic.at(x, y);
        if (!is_white(c) && std::abs(c.r - c.b) < 60 && c.r < 200) ++drawn;
      }
    EXPECT_GT(drawn, 500u) << "panel " << panel;
  }
  EXPECT_THROW(draw_tool_figure({}, "none", path), std::runtime_error);
}

TEST(Snapshot, RoundTripAndDamageRefused) {
  const Snapshot s = lattice_snapshot();
  const std::string path = scratch("lattice.sbsn").string();
  save_snapshot(path, s);
  const Snapshot r = load_snapshot(path);
  EXPECT_EQ(r.scene, s.scene);
  EXPECT_EQ(r.tip, s.tip);
  ASSERT_EQ(r.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(r.position[k], s.position[k]);
    EXPECT_EQ(r.velocity[k], s.velocity[k]);
    EXPECT_EQ(r.start[k], s.start[k]);
  }
  EXPECT_EQ(r.link, s.link);
  EXPECT_EQ(r.link_force, s.link_force);
  EXPECT_EQ(r.tool.faces.size(), s.tool.faces.size());
  EXPECT_EQ(r.tool_particle, s.tool_particle);
  // One flipped byte, a cut, and a foreign file: each refused with the file's name.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto refused = [&](const std::string& content, const std::string& why) {
    const std::string bad = scratch("bad.sbsn").string();
    std::ofstream(bad, std::ios::binary) << content;
    try {
      load_snapshot(bad);
      ADD_FAILURE() << why << ": accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  refused(flipped, "corrupt");
  refused(bytes.substr(0, bytes.size() - 100), "truncated");
  refused("solid nothing\nendsolid\n", "foreign");
}

TEST(Snapshot, DisturbanceTakesTheSlabAndTheThreshold) {
  const Snapshot s = lattice_snapshot();
  FigureSpec spec;
  spec.slab = 0.03;  // front: the plane x = 0.15 alone; side: the planes y = -0.01 and 0.01
  spec.behind = s.tip - 0.15;  // the front slab is the lattice plane x = 0.15, alone
  for (const std::string criterion : {"speed", "displacement"}) {
    for (const std::string view : {"front", "side"}) {
      const SliceDisturbance m = measure_disturbance(s, spec, view, criterion);
      // The same selection by hand.
      std::vector<Vec2> centres;
      for (std::size_t k = 0; k < s.size(); ++k) {
        const Vec3& x = s.position[k];
        const bool on = view == "front" ? std::abs(x.x() - 0.15) < 1e-9 : std::abs(x.y() - 0.01) < 1e-9 || std::abs(x.y() + 0.01) < 1e-9;
        const double value = criterion == "speed" ? s.velocity[k].norm() : (x - s.start[k]).norm();
        const double threshold = criterion == "speed" ? 0.05 * 0.8 : 0.5 * 0.02;
        if (on && value > threshold) centres.emplace_back(view == "front" ? x.y() : x.x(), x.z());
      }
      ASSERT_GT(centres.size(), 10u) << criterion << " " << view;
      EXPECT_EQ(m.particles, centres.size()) << criterion << " " << view;
      const DisturbedRegion expected = disturbed_region(centres, 0.01, 1.5 * 0.02);
      EXPECT_DOUBLE_EQ(m.region.area, expected.area) << criterion << " " << view;
      EXPECT_GT(m.region.area, 0.0);
    }
  }
}
