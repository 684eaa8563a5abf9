// The limits on what one input may ask of arsurf, in one place: each is checked before the allocation or the loop
// it bounds, refused with a message that names it, and listed in the README (Reliability). A file from anywhere
// must not make arsurf allocate, recurse or wait without bound; these numbers are where "a large real input" ends
// and "a hostile or broken one" begins, with room to spare for the real ones.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "arsurf/core/result.h"

namespace arsurf::core::limits {

// Points in one cloud (PCD, PLY, a range grid, the samples `place --cloud-out` adds): 2^25 = 33,554,432. The
// largest real inputs here are room models of 4–10 M points (about 110 bytes a point while detecting).
inline constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 25;

// Pixels of a depth or colour image: 2^23 = 8,388,608, so a 3840 × 2160 frame fits. Depth cameras give at most
// 1–4 M; a larger image compresses to a few hundred kB when it is mostly one value, so its file size bounds
// nothing.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 23;

// A model's texture: 4096 × 4096 pixels (2^24; 64 MB as RGBA). Larger textures are refused before they are decoded.
inline constexpr std::uint64_t kMaxTexturePixels = std::uint64_t{1} << 24;
// All the textures of one model together: 2^26 pixels (four at the limit above; 256 MB as RGBA).
inline constexpr std::uint64_t kMaxModelTexturePixels = std::uint64_t{1} << 26;

// A picture arsurf draws (render, screenshots): each side 1..16384 pixels (OSMesa's largest), and 2^25 pixels in
// all (8192 × 4096), about 0.5 GB with its depth buffer and read-back.
inline constexpr int kMaxPictureSide = 16384;
inline constexpr std::uint64_t kMaxPicturePixels = std::uint64_t{1} << 25;

// Nesting of a JSON document (a glTF model, an intrinsics file): 64 levels; glTF itself needs about 6.
inline constexpr int kMaxJsonDepth = 64;
// Values in a model's JSON (objects, arrays, numbers, strings): 2^20 = 1,048,576. Parsed, each costs about 200
// bytes and 2 µs (measured here: a million nodes, 13 MB of JSON, took 4.5 s and 870 MB), so 13 MB of JSON could ask
// for seconds and gigabytes; a large real model has tens of thousands of values.
inline constexpr std::uint64_t kMaxJsonValues = std::uint64_t{1} << 20;

// A file arsurf reads whole into memory (a glTF model or buffer, an intrinsics or association file): 1 GiB.
inline constexpr std::uint64_t kMaxWholeFileBytes = std::uint64_t{1} << 30;

// Playing a recording in real time, a gap between two frames longer than this (a paused recording) is played as
// this long: seconds.
inline constexpr double kMaxFrameGapSeconds = 1.0;

// Cells per axis of a voxel grid (supervoxels, navigation): the cloud's extent over the voxel size. PCL's octree
// keys are 32-bit per axis; 2^21 keeps every grid arsurf builds far inside them (31 km at 1.5 cm).
inline constexpr double kMaxGridCells = double(std::uint64_t{1} << 21);

}  // namespace arsurf::core::limits

namespace arsurf::core {

// a * b, or nothing when the product does not fit in 64 bits (sizes computed from a file's header).
inline std::optional<std::uint64_t> checkedMul(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
  return r;
}
inline std::optional<std::uint64_t> checkedAdd(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}

// The bytes this process can still allocate: the machine's available memory (MemAvailable in /proc/meminfo) and
// what the process's address-space limit (ulimit -v) leaves, the smaller. Unknown parts count as unlimited.
std::uint64_t allocatableBytes();

// Ok when `bytes` more can be allocated (allocatableBytes()); else an error "`what` needs N MB, more than the M MB
// this machine can give", for a check before an allocation whose size comes from an input.
Status checkAllocation(std::uint64_t bytes, const std::string& what);

// "N MB" / "N.N GB" for messages.
std::string formatBytes(std::uint64_t bytes);

}  // namespace arsurf::core
