// The AR models panel: which model to place (built-in or a .glb path), Place / Move / Remove, the placed models,
// and the selected one's size, turn and fit.
#include "panels.h"

#include <cstdio>
#include <string>

#include "arsurf/core/parse.h"
#include "arsurf/scene/models.h"

namespace arsurf::app::panels {

void arPanel(Document& doc, Ui& ui) {
  if (!ImGui::CollapsingHeader("AR models")) return;
  if (ImGui::BeginCombo("model", doc.placeWhat().c_str())) {
    for (const std::string& n : scene::builtinModelNames())
      if (ImGui::Selectable(("builtin:" + n).c_str(), doc.placeWhat() == "builtin:" + n))
        doc.choosePlaceWhat("builtin:" + n);
    ImGui::EndCombo();
  }
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("##model", ui.modelPath, sizeof ui.modelPath);
  ImGui::SameLine();
  if (ImGui::Button("Use") && ui.modelPath[0]) doc.choosePlaceWhat(ui.modelPath);
  ImGui::BeginDisabled(!doc.hasScene());
  if (ImGui::Button(ui.placeMode ? "Click a surface..." : "Place")) ui.placeMode = !ui.placeMode, ui.moveMode = false;
  ImGui::EndDisabled();
  const bool sel = doc.selectedPlaced() != nullptr;
  ImGui::SameLine();
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button(ui.moveMode ? "Click the new spot..." : "Move")) ui.moveMode = !ui.moveMode, ui.placeMode = false;
  ImGui::SameLine();
  if (ImGui::Button("Remove")) doc.removePlaced(static_cast<std::size_t>(doc.placedSelected()));
  ImGui::EndDisabled();
  const auto& placed = doc.placed();
  for (std::size_t k = 0; k < placed.size(); ++k) {
    char label[96];
    std::snprintf(label, sizeof label, "%zu  %s on #%u", k + 1, placed[k].model->name.c_str(), placed[k].surface);
    if (ImGui::Selectable(label, doc.placedSelected() == static_cast<int>(k))) doc.selectPlaced(static_cast<int>(k));
  }
  if (PlacedModel* p = sel ? doc.selectedPlaced() : nullptr) {
    bool changed = ImGui::SliderFloat("height (m)", &p->heightM, 0.0f, 2.0f, p->heightM > 0 ? "%.2f" : "own size");
    changed |= ImGui::SliderFloat("turn (deg)", &p->yawDeg, -180.0f, 180.0f, "%.0f");
    if (changed) doc.placedChanged();  // a pose change: nothing is uploaded again
    const ar::Placement& f = p->placement;
    ImGui::TextDisabled("at %s m, normal %s", core::formatVector(f.position).c_str(),
                        core::formatVector(f.normal).c_str());
    ImGui::TextDisabled("RANSAC: %.1f %% inliers of %zu points, RMS %.2f mm%s", 100.0 * double(f.inlierRatio),
                        f.pointsFitted, 1000.0 * double(f.rmsM), f.local ? ", local fit" : "");
  }
}

}  // namespace arsurf::app::panels
