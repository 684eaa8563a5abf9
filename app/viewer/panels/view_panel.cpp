// The View panel: how the points are coloured, the layers on top (outlines, normals, frames, graph, legend),
// render-only values, and the camera's two views.
#include "panels.h"

namespace arsurf::app::panels {

void viewPanel(Document& doc, Ui& ui) {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  render::ViewOptions& view = ui.view;
  int mode = static_cast<int>(view.color);
  ImGui::RadioButton("cloud", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("supervoxels", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("labels", &mode, 2);
  ImGui::SameLine();
  ImGui::RadioButton("curvature", &mode, 3);
  if (mode != static_cast<int>(view.color)) {
    view.color = static_cast<render::ColorMode>(mode);
    if (view.color == render::ColorMode::Supervoxels) view.supervoxelGraph = true;
  }
  ImGui::Checkbox("outlines", &view.outlines);
  ImGui::SameLine();
  ImGui::Checkbox("normals", &view.normals);
  ImGui::SameLine();
  ImGui::Checkbox("frames", &view.frames);
  ImGui::Checkbox("graph", &view.supervoxelGraph);
  ImGui::SameLine();
  ImGui::Checkbox("legend", &view.legend);
  ImGui::SliderFloat("point size (px)", &view.pointSizePx, kMinPointSizePx, kMaxPointSizePx, "%.1f");
  if (view.color == render::ColorMode::Curvature)
    ImGui::SliderFloat("curvature top (1/m)", &view.curvatureMaxPerM, 0.0f, 20.0f,
                       view.curvatureMaxPerM > 0 ? "%.2f" : "auto");
  if (view.normals) ImGui::SliderFloat("normal length (m)", &view.normalLengthM, 0.01f, 0.2f, "%.3f");
  float bg[3] = {view.background.r / 255.0f, view.background.g / 255.0f, view.background.b / 255.0f};
  if (ImGui::ColorEdit3("background", bg, ImGuiColorEditFlags_NoInputs))
    view.background = {static_cast<std::uint8_t>(bg[0] * 255), static_cast<std::uint8_t>(bg[1] * 255),
                       static_cast<std::uint8_t>(bg[2] * 255)};
  const core::Cloud* cloud = doc.scene().cloud.get();
  if (ImGui::Button("Fit (F)") && cloud) ui.fitCamera(*cloud);
  ImGui::SameLine();
  if (ImGui::Button("Sensor view (S)") && cloud) ui.resetCamera(*cloud);
}

}  // namespace arsurf::app::panels
