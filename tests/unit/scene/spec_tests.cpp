// Tests of the built-in scene specs: keys and values accepted, and errors that name what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "arsurf/scene/builtin.h"

namespace arsurf::scene {
namespace {

// The error message for a spec that must fail; fails the test when the spec is accepted.
std::string errorOf(const std::string& spec) {
  auto r = makeBuiltin(spec);
  EXPECT_FALSE(r.ok()) << spec << " was accepted";
  return r.ok() ? std::string() : r.error().message;
}

#define EXPECT_HAS(haystack, needle) EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

TEST(BuiltinSpec, AcceptsEveryDocumentedKey) {
  // The keys of builtin.h: seed, noise, laser, width, height, walk for all; radius for the sphere and cylinder.
  for (const std::string spec :
       {"room?seed=2&noise=0&width=32&height=24&walk=7", "occluded?width=16&height=4096&noise=1",
        "sphere?radius=0.1&width=20&height=20", "cylinder?radius=0.5&seed=18446744073709551615&width=40&height=30",
        "clutter?seed=3&noise=0&width=32&height=24&walk=5", "twins?walk=60&width=40&height=30",
        "room?laser=0.003&seed=2", "clutter?laser=0.0005&width=32&height=24"}) {
    auto r = makeBuiltin(spec);
    EXPECT_TRUE(r.ok()) << spec << ": " << (r.ok() ? "" : r.error().message);
  }
  EXPECT_TRUE(isBuiltinSpec("builtin:room"));
  EXPECT_FALSE(isBuiltinSpec("room.pcd"));
}

TEST(BuiltinSpec, UnknownSceneIsNamedWithTheChoices) {
  const std::string m = errorOf("kitchen?seed=1");
  EXPECT_HAS(m, "builtin:kitchen");
  EXPECT_HAS(m, "unknown scene 'kitchen'");
  EXPECT_HAS(m, "room");
  EXPECT_HAS(errorOf(""), "no scene name");
  EXPECT_HAS(errorOf("?seed=1"), "no scene name");
}

TEST(BuiltinSpec, UnknownKeyIsNamedWithTheKeys) {
  // The brief's example message.
  EXPECT_EQ(errorOf("room?sed=3"),
            "builtin:room: unknown key 'sed' (keys: seed, noise, laser, width, height, walk)");
  EXPECT_HAS(errorOf("room?radius=0.2"), "unknown key 'radius'");  // radius is only for sphere and cylinder
  EXPECT_HAS(errorOf("clutter?radius=0.2"), "unknown key 'radius'");
  EXPECT_HAS(errorOf("sphere?depth=2"), "(keys: seed, noise, laser, width, height, walk, radius)");
}

TEST(BuiltinSpec, MalformedValuesAreNamed) {
  std::string m = errorOf("room?seed=abc");
  EXPECT_HAS(m, "builtin:room");
  EXPECT_HAS(m, "'abc'");
  EXPECT_HAS(m, "'seed'");
  EXPECT_HAS(errorOf("room?seed=-1"), "'seed'");
  EXPECT_HAS(errorOf("room?seed=1x"), "'1x'");
  EXPECT_HAS(errorOf("room?seed="), "'seed'");
  EXPECT_HAS(errorOf("room?noise=2"), "0 or 1");
  EXPECT_HAS(errorOf("room?noise=yes"), "'noise'");
  EXPECT_HAS(errorOf("room?width=15"), "16..4096");  // the documented size range
  EXPECT_HAS(errorOf("room?height=4097"), "'height'");
  EXPECT_HAS(errorOf("room?width=64.5"), "'width'");
  EXPECT_HAS(errorOf("sphere?radius=-0.2"), "'radius'");
  EXPECT_HAS(errorOf("sphere?radius=nan"), "'radius'");
  EXPECT_HAS(errorOf("cylinder?radius=5"), "'radius'");
  EXPECT_HAS(errorOf("room?laser=0.1"), "'laser'");  // 0.0005 to 0.05 m
  EXPECT_HAS(errorOf("room?laser=0"), "'laser'");
  EXPECT_HAS(errorOf("room?laser=nan"), "bad value 'nan' for 'laser'");
  EXPECT_HAS(errorOf("room?laser=-0.003"), "bad value '-0.003' for 'laser'");
  EXPECT_HAS(errorOf("room?laser=0.003x"), "bad value '0.003x' for 'laser'");
  EXPECT_HAS(errorOf("room?laser=0.003&noise=0"), "laser (a noise) and noise=0 (no noise) cannot both be given");
}

TEST(BuiltinSpec, MalformedParametersAreNamed) {
  EXPECT_HAS(errorOf("room?seed"), "malformed parameter 'seed'");
  EXPECT_HAS(errorOf("room?=3"), "malformed parameter '=3'");
  EXPECT_HAS(errorOf("room?seed=1&&noise=0"), "malformed parameter ''");
  EXPECT_HAS(errorOf("room?seed=1&seed=2"), "'seed' given twice");
}

}  // namespace
}  // namespace arsurf::scene
