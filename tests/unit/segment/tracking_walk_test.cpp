// Tracking over the built-in camera walk, scored against the scene's ground truth: every surface of the room keeps
// one key throughout (the floor and the walls found in every frame), as the live stream shows them.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"
#include "arsurf/segment/tracking.h"

namespace arsurf::segment {
namespace {

// The detected surface holding most of ground-truth surface `name`'s points in `scene`, and the share it holds;
// {0, 0} when the frame does not show that surface.
std::pair<std::uint32_t, double> bestMatch(const scene::BuiltinScene& scene, const core::Segmentation& seg,
                                           const std::string& name) {
  std::uint32_t truth = 0;
  for (const auto& s : scene.surfaces)
    if (s.name == name) truth = s.label;
  if (truth == 0) return {0, 0.0};
  std::map<std::uint32_t, std::size_t> count;
  std::size_t total = 0;
  for (std::size_t i = 0; i < seg.labels.size(); ++i) {
    if (scene.cloud.labels[i] != truth) continue;
    ++total;
    if (seg.labels[i] != 0) ++count[seg.labels[i]];
  }
  std::pair<std::uint32_t, std::size_t> best{0, 0};
  for (const auto& [label, n] : count)
    if (n > best.second) best = {label, n};
  return {best.first, total ? double(best.second) / double(total) : 0.0};
}

// The ground-truth label most of detected surface `label`'s points carry.
std::uint32_t majorityTruth(const scene::BuiltinScene& scene, const core::Segmentation& seg, std::uint32_t label) {
  std::map<std::uint32_t, std::size_t> count;
  for (std::size_t i = 0; i < seg.labels.size(); ++i)
    if (seg.labels[i] == label) ++count[scene.cloud.labels[i]];
  std::pair<std::uint32_t, std::size_t> best{0, 0};
  for (const auto& [truth, n] : count)
    if (n > best.second) best = {truth, n};
  return best.first;
}

TEST(TrackingWalk, EverySurfaceKeepsItsKeyOverTheWholeWalk) {
  // All 120 frames of the walk (one period: 0.4 m to each side and back, turning 8°), fast supervoxels as
  // `arsurf live` uses them. The detected surfaces' ids change along the walk (they are numbered by size, and the
  // sizes change as the view does: in this walk every surface but the floor and the walls changes id); the keys
  // must not. A frame where detection merges a surface into a neighbour (the box's top with its side, once) gives
  // the merged surface one key, its larger part's: that frame does not count against the smaller one, whose key
  // must come back the next frame.
  core::DetectParams params;
  params.supervoxels.method = core::SupervoxelParams::Method::Fast;
  Pipeline pipeline;
  pipeline.setParams(params);
  SurfaceTracker tracker;
  const std::vector<std::string> names = {"floor",    "wall-left", "wall-right",   "table-top", "box-top",
                                          "box-front", "box-side", "cylinder", "cylinder-top", "sphere"};
  std::map<std::string, std::uint32_t> keyOf;
  std::map<std::string, int> merged;
  for (int k = 0; k < 120; ++k) {
    auto scene = scene::makeBuiltin("room?walk=" + std::to_string(k));
    ASSERT_TRUE(scene) << scene.error().message;
    auto cloud = std::make_shared<const core::Cloud>(scene->cloud);
    pipeline.setCloud(cloud);
    ASSERT_TRUE(pipeline.update());
    core::Segmentation seg = pipeline.takeResult();
    ASSERT_TRUE(tracker.track(*cloud, seg));
    for (const std::string& name : names) {
      const auto [label, share] = bestMatch(*scene, seg, name);
      ASSERT_NE(label, 0u) << name << " not found in frame " << k;
      const bool large = name == "floor" || name.rfind("wall", 0) == 0;
      if (large) {
        ASSERT_GT(share, 0.5) << name << " in frame " << k;  // found, mostly in one surface
      }
      std::uint32_t truth = 0;
      for (const auto& s : scene->surfaces)
        if (s.name == name) truth = s.label;
      if (majorityTruth(*scene, seg, label) != truth) {  // merged into a neighbour's surface in this frame
        ++merged[name];
        continue;
      }
      const std::uint32_t key = seg.surfaces[label - 1].key;
      const auto [it, first] = keyOf.emplace(name, key);
      EXPECT_EQ(it->second, key) << name << " changed its key in frame " << k;
    }
  }
  for (const auto& [name, n] : merged) std::printf("%s merged into a neighbour in %d of 120 frames\n", name.c_str(), n);
  // One key per surface, none shared.
  std::set<std::uint32_t> keys;
  for (const auto& [name, key] : keyOf) keys.insert(key);
  EXPECT_EQ(keys.size(), names.size());
}

}  // namespace
}  // namespace arsurf::segment
