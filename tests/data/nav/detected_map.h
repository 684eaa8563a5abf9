// A data file read, detected and mapped at default parameters, for the navigation data tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

#include "arsurf/io/cloud_io.h"
#include "arsurf/nav/navmap.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::nav::test {

struct DetectedMap {
  core::Cloud cloud;
  core::Segmentation seg;
  NavMap map;
};

// Fills `out`; a failure is a fatal test failure (call under ASSERT_NO_FATAL_FAILURE).
inline void detectAndMap(const std::filesystem::path& file, DetectedMap& out) {
  auto cloud = io::readCloud(file);
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  out.cloud = std::move(cloud).value();
  auto seg = segment::detectSurfaces(out.cloud, core::DetectParams{});
  ASSERT_TRUE(seg.ok()) << seg.error().message;
  out.seg = std::move(seg).value();
  auto map = buildNavMap(out.cloud, &out.seg, NavParams{});
  ASSERT_TRUE(map.ok()) << map.error().message;
  out.map = std::move(map).value();
}

}  // namespace arsurf::nav::test
