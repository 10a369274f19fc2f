// The parametric tools: valid solids whose size follows their Table 1 parameters, and on
// which the contact search agrees with brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/mesh_ops.hpp"
#include "core/constants.hpp"
#include "geometry/frontal_area.hpp"
#include "geometry/subsoiler.hpp"
#include "tests/mesh_helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

const char* kKinds[] = {"T1", "T2", "T3", "T4", "arc"};
constexpr double kDeg = kPi / 180.0;

struct Box {
  Vec3 lo, hi;
};

Box bounds_of(const std::string& kind, const SubsoilerParams& p) {
  const BuiltTool t = build_subsoiler(kind, p);
  Box b;
  t.mesh.bounds(b.lo, b.hi);
  return b;
}

}  // namespace

TEST(Subsoiler, EveryToolIsAClosedOutwardSimpleSolid) {
  const SubsoilerParams p;
  for (const char* kind : kKinds) {
    BuiltTool t = build_subsoiler(kind, p);
    const MeshCheck before = check_mesh(t.mesh);
    EXPECT_TRUE(before.manifold && before.closed && before.outward) << kind;
    EXPECT_FALSE(before.self_intersecting) << kind;
    EXPECT_EQ(before.degenerate_faces, 0u) << kind;
    const MeshCheck after = validate_tool_mesh(t.mesh, kind);
    EXPECT_TRUE(after.repairs.empty()) << kind << " needed a repair";
    EXPECT_GT(after.volume, 0.0) << kind;
    // Tool frame: the front at x = 0 and the bottom at z = 0.
    EXPECT_NEAR(after.hi.x(), 0.0, 1e-12) << kind;
    EXPECT_NEAR(after.lo.z(), 0.0, 1e-12) << kind;
  }
}

TEST(Subsoiler, BoundingBoxFollowsTheParameters) {
  const SubsoilerParams p;
  // Lateral size: the wings' overall span for T1, the point width w otherwise.
  EXPECT_NEAR(bounds_of("T1", p).hi.y() - bounds_of("T1", p).lo.y(), p.D2, 1e-9);
  for (const char* kind : {"T2", "T3", "T4"}) EXPECT_NEAR(bounds_of(kind, p).hi.y() - bounds_of(kind, p).lo.y(), p.w, 1e-9);
  EXPECT_NEAR(bounds_of("arc", p).hi.y() - bounds_of("arc", p).lo.y(), p.arc_tip_width, 1e-9);
  // A longer straight shank part raises the top by the extra length times sin(gamma)...
  SubsoilerParams taller = p;
  taller.M1 += 0.1;
  taller.M2 += 0.1;
  EXPECT_NEAR(bounds_of("T2", taller).hi.z() - bounds_of("T2", p).hi.z(), 0.1 * std::sin(p.gamma * kDeg), 1e-9);
  // ...and moves it back by the extra length times cos(gamma).
  EXPECT_NEAR(bounds_of("T2", p).lo.x() - bounds_of("T2", taller).lo.x(), 0.1 * std::cos(p.gamma * kDeg), 1e-9);
  // The calibration tool's vertical shank: the straight part adds its full length.
  SubsoilerParams tall_arc = p;
  tall_arc.arc_straight += 0.2;
  EXPECT_NEAR(bounds_of("arc", tall_arc).hi.z() - bounds_of("arc", p).hi.z(), 0.2, 1e-9);
  // A wider T1 wing span widens the tool accordingly.
  SubsoilerParams wide = p;
  wide.D2 = 0.2;
  EXPECT_NEAR(bounds_of("T1", wide).hi.y() - bounds_of("T1", wide).lo.y(), 0.2, 1e-9);
  // Wings add volume: T1 is T2 plus two wing plates.
  const double wing_volume = build_subsoiler("T1", p).mesh.volume() - build_subsoiler("T2", p).mesh.volume();
  EXPECT_GT(wing_volume, 2 * 0.5 * (p.D1 - p.w) * 0.02 * p.wing_thickness);
  EXPECT_LT(wing_volume, 2 * 0.5 * (p.D2 - p.w) * 0.12 * p.wing_thickness);
}

TEST(Subsoiler, ContactSearchAgreesWithBruteForceOnEveryTool) {
  const SubsoilerParams p;
  std::uint64_t seed = 10;
  for (const char* kind : kKinds) expect_matches_brute_force(build_subsoiler(kind, p).mesh, seed++);
}

TEST(Subsoiler, UnknownKindOrImpossibleShankIsRefused) {
  SubsoilerParams p;
  EXPECT_THROW(build_subsoiler("T9", p), GeometryError);
  p.M2 = p.M1 + 0.1;
  EXPECT_THROW(build_subsoiler("T1", p), GeometryError);
}

// The blade of the rake study: a plate of the given width, thickness and rake whose leading
// edge is its lowest point and whose face rises backwards, and whose outline across the travel
// below the surface is its width times the depth at every rake.
TEST(Subsoiler, TheBladeIsAPlateAtItsRakeAndMeetsTheSameAreaAtEveryRake) {
  for (const double rake : {30.0, 60.0, 90.0}) {
    SubsoilerParams p;
    p.blade_rake = rake;
    const BuiltTool t = build_subsoiler("blade", p);
    const MeshCheck check = check_mesh(t.mesh);
    EXPECT_TRUE(check.manifold && check.closed && check.outward && !check.self_intersecting) << rake;
    Vec3 lo, hi;
    t.mesh.bounds(lo, hi);
    const double a = rake * kDeg, length = p.blade_height / std::sin(a);
    EXPECT_NEAR(hi.x() - lo.x(), p.blade_height / std::tan(a) + p.blade_thickness / std::sin(a), 1e-9) << rake;
    EXPECT_NEAR(hi.z() - lo.z(), p.blade_height, 1e-12) << rake;
    EXPECT_NEAR(hi.y() - lo.y(), p.blade_width, 1e-12);
    EXPECT_NEAR(t.mesh.volume(), length * p.blade_width * p.blade_thickness, 1e-9) << rake;
    // The leading edge (x = 0) lies on the bottom, and the face's top is behind it by
    // height / tan(rake): the face rises backwards, not forwards.
    double top_front = -1e9;
    for (const Vec3& v : t.mesh.vertices) {
      if (rake < 90.0 && std::abs(v.x()) < 1e-12) {
        EXPECT_NEAR(v.z(), 0.0, 1e-12) << rake;
      }
      if (std::abs(v.z() - p.blade_height) < 1e-12) top_front = std::max(top_front, v.x());
    }
    EXPECT_NEAR(top_front, -p.blade_height / std::tan(a), 1e-9) << rake;
    // 300 mm into a bed whose surface is at z = 0.3 m (the tool's frame, bottom at 0).
    const FrontalProfile front = frontal_profile(t.mesh, 0.3, 0.001);
    EXPECT_NEAR(front.area, p.blade_width * 0.3, 0.5 * (2 * 0.3 + p.blade_width) * 0.001) << rake;
  }
  SubsoilerParams flat;
  flat.blade_rake = 5.0;
  EXPECT_THROW(build_subsoiler("blade", flat), GeometryError);
}
