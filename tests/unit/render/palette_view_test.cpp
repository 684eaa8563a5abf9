// Colours and view lists: stable and distinct label colours, a curvature map whose lightness falls with curvature,
// and the --view syntax.
#include <gtest/gtest.h>

#include <set>

#include "arsurf/render/palette.h"
#include "arsurf/render/view.h"

namespace arsurf::render {
namespace {

int distance2(core::Rgb a, core::Rgb b) {
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

TEST(Palette, LabelColourIsAFunctionOfTheIdAlone) {
  // "A label keeps its colour between runs": the same id gives the same colour, whatever was asked before.
  const core::Rgb first = labelColor(7);
  for (std::uint32_t id = 1; id < 50; ++id) (void)labelColor(id);
  EXPECT_EQ(labelColor(7), first);
  EXPECT_EQ(labelColor(0), kUnlabelledColor);
}

TEST(Palette, NeighbouringLabelsAreClearlyDistinctAndNoneIsGrey) {
  // Consecutive ids are usually adjacent surfaces (seeded growing numbers them in order): any two of the first 12
  // must differ by more than 40 in RGB distance, and none may be confused with the unlabelled grey.
  for (std::uint32_t a = 1; a <= 12; ++a) {
    EXPECT_GT(distance2(labelColor(a), kUnlabelledColor), 40 * 40) << a;
    for (std::uint32_t b = a + 1; b <= 12; ++b) EXPECT_GT(distance2(labelColor(a), labelColor(b)), 40 * 40) << a << " " << b;
  }
  std::set<std::tuple<int, int, int>> distinct;
  for (std::uint32_t id = 1; id <= 200; ++id) {
    const auto c = labelColor(id);
    distinct.insert({c.r, c.g, c.b});
  }
  EXPECT_GT(distinct.size(), 190u);
}

TEST(Palette, CurvatureMapIsLighterWhereFlatter) {
  // Paper Fig. 5C: lightness by curvature, lighter = flatter. Luminance must fall strictly along the map.
  float previous = 2.0f;
  for (int i = 0; i <= 32; ++i) {
    const float l = luminance(curvatureColor(static_cast<float>(i) / 32.0f));
    EXPECT_LT(l, previous) << "at t = " << i / 32.0;
    previous = l;
  }
  EXPECT_GT(luminance(curvatureColor(0.0f)), 0.7f);  // flat: light
  EXPECT_LT(luminance(curvatureColor(1.0f)), 0.05f); // most curved: dark
  EXPECT_EQ(curvatureColor(-1.0f), curvatureColor(0.0f));  // clamped
  EXPECT_EQ(curvatureColor(9.0f), curvatureColor(1.0f));
}

TEST(Views, ParsesColouringsAndLayers) {
  auto v = parseViews("curvature,outlines,normals");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->color, ColorMode::Curvature);
  EXPECT_TRUE(v->outlines);
  EXPECT_TRUE(v->normals);
  EXPECT_FALSE(v->frames);
  EXPECT_TRUE(v->legend);

  auto sv = parseViews("supervoxels");
  ASSERT_TRUE(sv.ok());
  EXPECT_TRUE(sv->supervoxelGraph) << "the supervoxel view shows the graph (paper Fig. 1b)";

  auto cloud = parseViews("cloud,nolegend");
  ASSERT_TRUE(cloud.ok());
  EXPECT_EQ(cloud->color, ColorMode::Rgb);
  EXPECT_FALSE(cloud->legend);
  EXPECT_FALSE(needsDetection(cloud.value()));
  EXPECT_TRUE(needsDetection(v.value()));
}

TEST(Views, RefusesUnknownRepeatedAndEmptyNames) {
  for (const char* bad : {"label", "labels,curvature", "labels,,outlines", "", "labels,"}) {
    auto v = parseViews(bad);
    ASSERT_FALSE(v.ok()) << bad;
    EXPECT_NE(v.error().message.find("views:"), std::string::npos) << "the message lists the valid names";
  }
}

}  // namespace
}  // namespace arsurf::render
