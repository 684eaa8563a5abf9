// The Export panel: the shown scene as <name>.ply, .pcd, .json, the AR scene with its models as .glb (the document
// writes them) and the view as .png.
#include "panels.h"

#include <string>

#include "arsurf/io/png.h"

namespace arsurf::app::panels {

void exportPanel(Document& doc, Ui& ui, render::Renderer& renderer) {
  if (!ImGui::CollapsingHeader("Export")) return;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##stem", ui.exportStem, sizeof ui.exportStem);
  ImGui::TextDisabled("written as <name>.ply / .pcd / .json / .glb / .png");
  ImGui::BeginDisabled(!doc.hasScene());
  const std::string stem = ui.exportStem;
  if (ImGui::Button("PLY")) (void)doc.exportAs(stem, "ply");  // the message says what was written or what failed
  ImGui::SameLine();
  if (ImGui::Button("PCD")) (void)doc.exportAs(stem, "pcd");
  ImGui::SameLine();
  if (ImGui::Button("JSON")) (void)doc.exportAs(stem, "json");
  ImGui::SameLine();
  if (ImGui::Button("GLB")) (void)doc.exportAs(stem, "glb");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the AR scene: the cloud, its labels and the placed models, +Y up");
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) {
    const auto st = io::writePng(stem + ".png", renderer.readPixels());
    doc.say(st ? "wrote " + stem + ".png" : st.error().message, !st);
  }
  ImGui::EndDisabled();
}

}  // namespace arsurf::app::panels
