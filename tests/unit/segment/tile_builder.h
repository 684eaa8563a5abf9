// A test supervoxel builder: square image tiles of an organized cloud, 4-connected — exact and PCL-free, so the
// stages after supervoxels can be tested on geometry whose answer is known.
#pragma once

#include "arsurf/segment/supervoxels.h"

namespace arsurf::segment::testing {

class TileBuilder final : public SupervoxelBuilder {
 public:
  explicit TileBuilder(std::uint32_t tile, float maxJump = 0.2f) : tile_(tile), maxJump_(maxJump) {}
  std::string_view name() const override { return "tiles"; }

  core::Result<SupervoxelGraph> build(const core::Cloud& c, const core::SupervoxelParams&,
                                      const core::Progress&) const override {
    ++builds;
    const std::uint32_t tw = (c.width + tile_ - 1) / tile_, th = (c.height + tile_ - 1) / tile_;
    std::vector<std::int32_t> tileOf(c.size(), -1);
    std::vector<core::Moments> m(std::size_t{tw} * th);
    for (std::uint32_t v = 0; v < c.height; ++v)
      for (std::uint32_t u = 0; u < c.width; ++u) {
        const std::size_t i = std::size_t{v} * c.width + u;
        if (!c.isValid(i)) continue;
        tileOf[i] = static_cast<std::int32_t>((v / tile_) * tw + u / tile_);
        m[static_cast<std::size_t>(tileOf[i])].add(c.positions[i]);
      }
    // Tiles that touch in the image are adjacent unless their centres are apart in depth (an occluding edge).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    auto link = [&](std::uint32_t a, std::uint32_t b) {
      if (!m[a].empty() && !m[b].empty() && (m[a].mean() - m[b].mean()).norm() < maxJump_) edges.emplace_back(a, b);
    };
    for (std::uint32_t y = 0; y < th; ++y)
      for (std::uint32_t x = 0; x < tw; ++x) {
        if (x + 1 < tw) link(y * tw + x, y * tw + x + 1);
        if (y + 1 < th) link(y * tw + x, (y + 1) * tw + x);
      }
    return buildSupervoxelGraph(c, std::move(tileOf), edges, 3);
  }

  mutable int builds = 0;

 private:
  std::uint32_t tile_;
  float maxJump_;
};

}  // namespace arsurf::segment::testing
