// The Export panel: the shown scene as <name>.ply, .pcd, .json, the AR scene with its models as .glb (the document
// writes them) and the view as .png, into the folder the file dialog chose; a file that is there already is
// replaced only when the user says so (replaceQuestion).
#include "panels.h"

#include <filesystem>
#include <string>

namespace arsurf::app::panels {

void exportFile(Document& doc, Ui& ui, render::Renderer& renderer, const std::string& file, bool overwrite) {
  const core::Status st = exportFormat(file) == "png" ? doc.exportPicture(file, renderer.readPixels(), overwrite)
                                                       : doc.exportTo(file, overwrite);
  if (!st && st.error().message.rfind(Document::kExists, 0) == 0) ui.confirmReplace = file;  // ask first
  if (st && ui.chooser.active()) ui.chooser.refresh();
}

std::string nextShotName(const std::string& folder) {
  std::error_code ec;
  for (int n = 1;; ++n) {
    const std::filesystem::path p = std::filesystem::path(folder) / ("arsurf-shot-" + std::to_string(n) + ".png");
    if (!std::filesystem::exists(p, ec) || n >= 100000) return p.string();
  }
}

void exportPanel(Document& doc, Ui& ui, render::Renderer& renderer) {
  if (ui.shotWanted && doc.hasScene()) exportFile(doc, ui, renderer, nextShotName(ui.exportFolder), false);
  ui.shotWanted = false;
  if (!ImGui::CollapsingHeader("Export")) return;
  ImGui::TextDisabled("into %s", ui.exportFolder.empty() ? "the working folder" : ui.exportFolder.c_str());
  ImGui::SetNextItemWidth(-90);
  ImGui::InputText("##name", ui.exportName, sizeof ui.exportName);
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc.hasScene());
  if (ImGui::Button("Save as...")) ui.startSaving();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("choose the folder and the file (Ctrl+S)");
  const std::string stem = (std::filesystem::path(ui.exportFolder) / ui.exportName).string();
  struct Format {
    const char* extension;
    const char* button;
    const char* tooltip;
  };
  static constexpr Format kFormats[] = {
      {"ply", "PLY", "the labelled cloud (CloudCompare, PCL, Open3D)"},
      {"pcd", "PCD", "the labelled cloud with every field of the input (PCL)"},
      {"json", "JSON", "the surfaces, parameters and statistics (docs/json.md)"},
      {"glb", "GLB", "the AR scene: the cloud, its labels and the placed models, +Y up"},
      {"png", "PNG view", "the view as it is drawn"}};
  for (const Format& f : kFormats) {
    if (&f != kFormats) ImGui::SameLine();
    if (ImGui::Button(f.button)) exportFile(doc, ui, renderer, stem + "." + f.extension, false);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.tooltip);
  }
  ImGui::EndDisabled();
}

void replaceQuestion(Document& doc, Ui& ui, render::Renderer& renderer) {
  if (ui.confirmReplace.empty()) return;
  if (!ImGui::IsPopupOpen("Replace the file?")) ImGui::OpenPopup("Replace the file?");
  if (!ImGui::BeginPopupModal("Replace the file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s is there already.", ui.confirmReplace.c_str());
  ImGui::TextUnformatted("Replace it with this export?");
  const std::string file = ui.confirmReplace;
  if (ImGui::Button("Replace")) {
    ui.confirmReplace.clear();
    exportFile(doc, ui, renderer, file, true);
    ui.chooser.close();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Keep it") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    ui.confirmReplace.clear();
    doc.say("kept " + file + " as it was", false);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace arsurf::app::panels
