// Image regression: every view and field of a small deterministic snapshot against the
// PNGs in tests/golden/. llvmpipe and font rasterisation may round differently from one
// build to the next, so an image passes when at most 0.5 % of its pixels differ by more
// than 8/255 in some channel. A failing image leaves its difference (red where off) beside
// the rendered one in the build folder. To accept new images after a deliberate change:
//   SOILBIN_UPDATE_GOLDEN=1 ./build/tests/soilbin_tests --gtest_filter='*Golden*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/figures.hpp"
#include "tests/picture.hpp"
#include "tests/snapshot_helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;
namespace fs = std::filesystem;

namespace {

constexpr double kMaxFractionOff = 0.005;
constexpr int kTolerance = 8;

FigureSpec golden_spec() {
  FigureSpec spec;
  spec.width = 640;
  spec.height = 400;
  spec.slab = 0.03;
  spec.bonds = true;
  return spec;
}

std::string render_to(const Snapshot& s, const std::string& view, const std::string& field, const std::string& tag) {
  const fs::path dir = fs::path(SOILBIN_TEST_OUT) / "golden";
  fs::create_directories(dir);
  const std::string path = (dir / (field + "_" + view + tag + ".png")).string();
  ImageRequest r;
  r.view = view;
  r.field = field;
  draw_image(s, golden_spec(), r, path);
  return path;
}

struct Case {
  std::string view, field;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.field << " " << c.view; }

class Golden : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Golden, MatchesTheStoredImage) {
  const Case c = GetParam();
  const std::string name = c.field + "_" + c.view + ".png";
  const std::string rendered = render_to(lattice_snapshot(), c.view, c.field, "");
  const Picture now = load_png(rendered);
  ASSERT_EQ(blank_figure_reason(now), "") << rendered;
  const fs::path golden = fs::path(SOILBIN_GOLDEN) / name;
  if (std::getenv("SOILBIN_UPDATE_GOLDEN")) {
    fs::copy_file(rendered, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden image written: " << golden;
  }
  const Picture stored = load_png(golden.string());
  ASSERT_FALSE(stored.empty()) << golden << " is missing; regenerate with SOILBIN_UPDATE_GOLDEN=1";
  const std::string diff = rendered.substr(0, rendered.size() - 4) + "_diff.png";
  const double off = fraction_off(now, stored, kTolerance, diff);
  EXPECT_LE(off, kMaxFractionOff) << 100 * off << " % of the pixels of " << rendered << " differ from " << golden
                                  << " by more than " << kTolerance << "/255; difference in " << diff;
}

INSTANTIATE_TEST_SUITE_P(EveryViewAndField, Golden,
                         ::testing::Values(Case{"side", "speed"}, Case{"front", "speed"}, Case{"3d", "speed"},
                                           Case{"side", "displacement"}, Case{"front", "displacement"},
                                           Case{"3d", "displacement"}, Case{"side", "force"}, Case{"front", "force"},
                                           Case{"3d", "force"}),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.field + "_" + i.param.view; });

// The comparison can fail: the same scene with its particles one diameter further on, or a
// different colour-bar range, is told apart from the stored image.
TEST(GoldenComparison, TellsAChangedImageApart) {
  if (std::getenv("SOILBIN_UPDATE_GOLDEN")) GTEST_SKIP();
  const Picture stored = load_png((fs::path(SOILBIN_GOLDEN) / "speed_side.png").string());
  ASSERT_FALSE(stored.empty());
  Snapshot moved = lattice_snapshot();
  for (Vec3& x : moved.position) x.x() += 0.02;
  EXPECT_GT(fraction_off(load_png(render_to(moved, "side", "speed", "_moved")), stored, kTolerance, ""), kMaxFractionOff);
  Snapshot slower = lattice_snapshot();
  for (Vec3& v : slower.velocity) v *= 0.7;
  EXPECT_GT(fraction_off(load_png(render_to(slower, "side", "speed", "_slower")), stored, kTolerance, ""), kMaxFractionOff);
}
