// arsurf_scene_dump: writes a built-in scene's colours, labels and depth as PPM images and prints the share of
// valid pixels per ground-truth surface — for looking at the scenes while developing them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "arsurf/scene/builtin.h"

namespace {

// P6 (binary RGB) with the header written by hand: no image library needed for a developer tool.
bool writePpm(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  std::ofstream f(path, std::ios::binary);
  f << "P6\n" << width << " " << height << "\n255\n";
  f.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  return static_cast<bool>(f);
}

// Distinct label colours: golden-ratio hues, label 0 dark grey, missing black.
void labelColor(std::uint32_t label, unsigned char* out) {
  if (label == 0) {
    out[0] = out[1] = out[2] = 60;
    return;
  }
  const double h = std::fmod(label * 0.618033988749895, 1.0) * 6.0;
  const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = 1, g = x;
      break;
    case 1:
      r = x, g = 1;
      break;
    case 2:
      g = 1, b = x;
      break;
    case 3:
      g = x, b = 1;
      break;
    case 4:
      r = x, b = 1;
      break;
    default:
      r = 1, b = x;
      break;
  }
  out[0] = static_cast<unsigned char>(40 + 200 * r);
  out[1] = static_cast<unsigned char>(40 + 200 * g);
  out[2] = static_cast<unsigned char>(40 + 200 * b);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: arsurf_scene_dump SPEC OUT_PREFIX   (e.g. room?seed=2 /tmp/room2)\nscenes:\n";
    for (const auto& s : arsurf::scene::builtinScenes()) std::cerr << "  " << s.name << ": " << s.description << "\n";
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto scene = arsurf::scene::makeBuiltin(argv[1]);
  const auto t1 = std::chrono::steady_clock::now();
  if (!scene) {
    std::cerr << "arsurf_scene_dump: error: " << scene.error().message << "\n";
    return 1;
  }
  const auto& c = scene->cloud;
  const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
  std::vector<unsigned char> color(c.size() * 3), labels(c.size() * 3), depth(c.size() * 3);
  std::vector<std::size_t> counts(scene->surfaces.size() + 1, 0);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    color[3 * i] = c.colors[i].r, color[3 * i + 1] = c.colors[i].g, color[3 * i + 2] = c.colors[i].b;
    if (!c.isValid(i)) continue;
    ++valid;
    ++counts[c.labels[i]];
    labelColor(c.labels[i], &labels[3 * i]);
    const auto g = static_cast<unsigned char>(
        std::lround(255.0 * std::clamp((5.0 - static_cast<double>(c.positions[i].z())) / 4.5, 0.0, 1.0)));
    depth[3 * i] = depth[3 * i + 1] = depth[3 * i + 2] = g;
  }
  const std::string prefix = argv[2];
  if (!writePpm(prefix + "_color.ppm", w, h, color) || !writePpm(prefix + "_labels.ppm", w, h, labels) ||
      !writePpm(prefix + "_depth.ppm", w, h, depth)) {
    std::cerr << "arsurf_scene_dump: error: cannot write " << prefix << "_*.ppm\n";
    return 1;
  }
  std::printf("%s: %dx%d, %zu valid points (%.1f %%), %.1f ms\n", argv[1], w, h, valid, 100.0 * valid / c.size(),
              std::chrono::duration<double, std::milli>(t1 - t0).count());
  std::printf("  up (camera frame): %.4f %.4f %.4f\n", static_cast<double>(c.up->x()), static_cast<double>(c.up->y()),
              static_cast<double>(c.up->z()));
  for (const auto& s : scene->surfaces) {
    std::printf("  %2u %-14s %7zu points %6.2f %%\n", s.label, s.name.c_str(), counts[s.label],
                100.0 * counts[s.label] / std::max<std::size_t>(valid, 1));
  }
  std::printf("   0 (no surface)   %7zu points %6.2f %%\n", counts[0],
              100.0 * counts[0] / std::max<std::size_t>(valid, 1));
  return 0;
}
