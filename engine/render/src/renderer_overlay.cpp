// The renderer's 2-D overlay (renderer_impl.h): the legend of the surfaces' colours and the curvature colour bar,
// built as quads in batches (solid, hatched, colour bar, text) and drawn over the scene in pixels.
#include "renderer_impl.h"  // first: it includes glad's gl.h

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"

namespace arsurf::render {

using detail::addQuad;
using detail::formatNumber;
using detail::kBatchColorbar;
using detail::kBatchHatched;
using detail::kBatchShaderMode;
using detail::kBatchSolid;
using detail::kBatchText;
using detail::Rgba;
using detail::setMatrix;

namespace detail {

void addQuad(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1, Rgba c, float u0,
             float v0, float u1, float v1) {
  const OverlayVertex a{x0, y0, u0, v0, c.r, c.g, c.b, c.a}, b{x1, y0, u1, v0, c.r, c.g, c.b, c.a},
      d{x1, y1, u1, v1, c.r, c.g, c.b, c.a}, e{x0, y1, u0, v1, c.r, c.g, c.b, c.a};
  out.insert(out.end(), {a, b, d, a, d, e});
}

std::string formatNumber(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

}  // namespace detail

void Renderer::Impl::buildOverlay(const ViewOptions& view, int h,
                                  std::array<std::vector<OverlayVertex>, kBatches>& out) const {
  if (!view.legend) return;
  const Rgba kBox{12, 14, 18, 190}, kText{236, 238, 242, 255}, kDim{170, 174, 182, 255};
  const float pad = 10.0f, lh = font.lineHeight() + 4.0f, sw = 12.0f;
  std::vector<detail::GlyphQuad> glyphs;
  auto text = [&](float x, float y, const std::string& s, Rgba c) {
    glyphs.clear();
    font.layout(x, y, s, &glyphs);
    for (const auto& q : glyphs) addQuad(out[kBatchText], q.x0, q.y0, q.x1, q.y1, c, q.u0, q.v0, q.u1, q.v1);
  };
  const core::Segmentation* seg = hasSegmentation ? scene.segmentation.get() : nullptr;
  const float x0 = 12.0f, y0 = 12.0f;

  if (view.color == ColorMode::Curvature) {
    const float maxK = view.curvatureMaxPerM > 0.0f ? view.curvatureMaxPerM : autoCurvatureMax;
    const std::string title = "curvature, 1/m  (lighter = flatter)";
    const float barW = std::max(220.0f, font.width(title)), barH = 14.0f;
    const float boxW = barW + 2 * pad, boxH = pad + lh + barH + 6.0f + lh + pad - 4.0f;
    const float bx = x0, by = static_cast<float>(h) - 12.0f - boxH;
    addQuad(out[kBatchSolid], bx, by, bx + boxW, by + boxH, kBox);
    text(bx + pad, by + pad, title, kText);
    const float barY = by + pad + lh;
    addQuad(out[kBatchColorbar], bx + pad, barY, bx + pad + barW, barY + barH, Rgba{255, 255, 255, 255}, 0, 0, 1, 1);
    const float tickY = barY + barH + 4.0f;
    // Curvatures above the top are drawn in its colour: the label says so.
    const std::string mid = formatNumber(maxK / 2), hi = formatNumber(maxK) + " and up";
    text(bx + pad, tickY, "0", kDim);
    text(bx + pad + barW / 2 - font.width(mid) / 2, tickY, mid, kDim);
    text(bx + pad + barW - font.width(hi), tickY, hi, kDim);
    return;
  }

  std::vector<std::pair<std::string, LegendEntry>> rows;  // text, swatch
  if (view.color == ColorMode::Labels) {
    if (seg)
      for (auto& e : labelLegend(*seg, 8)) rows.push_back({e.text, e});
    else
      rows.push_back({"no surfaces: detection has not run", LegendEntry{{}, false, false, {}}});
  } else if (view.color == ColorMode::Supervoxels) {
    if (hasSupervoxels) {
      const auto& g = *scene.supervoxels;
      rows.push_back({std::to_string(g.size()) + " supervoxels, " + std::to_string(g.edgeCount()) + " adjacencies",
                       LegendEntry{{}, false, false, {}}});
    } else {
      rows.push_back({"no supervoxels: detection has not run", LegendEntry{{}, false, false, {}}});
    }
  } else {
    const core::Cloud* c = scene.cloud.get();
    std::string s = std::to_string(validIndex.size()) + " points";
    if (c && c->organized()) s += " (" + std::to_string(c->width) + "x" + std::to_string(c->height) + ")";
    rows.push_back({s, LegendEntry{{}, false, false, {}}});
  }
  float textW = 0.0f;
  for (const auto& [s, e] : rows) textW = std::max(textW, font.width(s) + (e.swatch ? sw + 8.0f : 0.0f));
  const float boxW = textW + 2 * pad, boxH = 2 * pad + lh * static_cast<float>(rows.size()) - 4.0f;
  addQuad(out[kBatchSolid], x0, y0, x0 + boxW, y0 + boxH, kBox);
  float y = y0 + pad;
  for (const auto& [s, e] : rows) {
    float x = x0 + pad;
    if (e.swatch) {
      const float sy = y + (font.lineHeight() - sw) / 2.0f;
      const Rgba c{e.color.r, e.color.g, e.color.b, 255};
      addQuad(out[e.curved ? kBatchHatched : kBatchSolid], x, sy, x + sw, sy + sw, c);
      x += sw + 8.0f;
    }
    text(x, y, s, kText);
    y += lh;
  }
}

void Renderer::Impl::drawOverlay(const ViewOptions& view, int w, int h) {
  std::array<std::vector<OverlayVertex>, kBatches> batches;
  buildOverlay(view, h, batches);
  std::vector<OverlayVertex> all;
  std::array<GLsizei, kBatches + 1> offsets{};
  for (int b = 0; b < kBatches; ++b) {
    offsets[b] = static_cast<GLsizei>(all.size());
    all.insert(all.end(), batches[b].begin(), batches[b].end());
  }
  offsets[kBatches] = static_cast<GLsizei>(all.size());
  if (all.empty()) return;
  glBindVertexArray(overlayVa.vao);
  if (all != overlayVertices) {  // the legend changes with the data or the size, not every frame
    overlayVa.buffers[0].upload(GL_ARRAY_BUFFER, all.data(), all.size() * sizeof(OverlayVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, u)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(OverlayVertex),
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, r)));
    overlayVertices = std::move(all);
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  overlay.use();
  glUniform2f(overlay.uniform("uViewport"), static_cast<float>(w), static_cast<float>(h));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, fontAtlas.id);
  glUniform1i(overlay.uniform("uFont"), 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, colormap.id);
  glUniform1i(overlay.uniform("uColormap"), 1);
  for (int b = 0; b < kBatches; ++b) {
    if (offsets[b + 1] == offsets[b]) continue;
    glUniform1i(overlay.uniform("uMode"), kBatchShaderMode[b]);
    glDrawArrays(GL_TRIANGLES, offsets[b], offsets[b + 1] - offsets[b]);
  }
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

}  // namespace arsurf::render
