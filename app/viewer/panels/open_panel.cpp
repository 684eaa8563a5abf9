// The Open panel: a path to open (or drop a file on the window), the same path as a live stream, the built-in
// scenes, and the recent files.
#include "panels.h"

#include <cstdio>

#include "arsurf/scene/builtin.h"

namespace arsurf::app::panels {
namespace {

void openInput(Document& doc, Ui& ui, const std::string& input) {
  std::snprintf(ui.openPath, sizeof ui.openPath, "%s", input.c_str());
  doc.open(input);
}

}  // namespace

void openPanel(Document& doc, Ui& ui) {
  if (!ImGui::CollapsingHeader("Open")) return;
  ImGui::SetNextItemWidth(-60);
  const bool enter = ImGui::InputText("##path", ui.openPath, sizeof ui.openPath, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) openInput(doc, ui, ui.openPath);
  ImGui::TextDisabled(".pcd .ply, a depth image, or drop a file on the window");
  if (ImGui::Button("Open live")) {
    // A live stream needs the fast supervoxels' few milliseconds a frame.
    doc.wanted().params.supervoxels.method = core::SupervoxelParams::Method::Fast;
    (void)doc.openLive({ui.openPath, {}, "", false});  // an error shows in the panel
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("play the path above as a stream: a folder of frames, builtin:NAME (its camera walk) or openni2");
  ImGui::TextUnformatted("Built-in:");
  for (const auto& b : scene::builtinScenes()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(b.name.c_str())) openInput(doc, ui, "builtin:" + b.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", b.description.c_str());
  }
  if (!doc.recent().empty()) {
    ImGui::TextUnformatted("Recent:");
    for (const auto& r : doc.recent())
      if (ImGui::Selectable(r.c_str())) openInput(doc, ui, r);
  }
}

}  // namespace arsurf::app::panels
