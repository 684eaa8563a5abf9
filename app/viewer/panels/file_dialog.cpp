// The file dialog (Ctrl+O, Ctrl+S, the Export panel's "Save as..."): a folder's entries as FileChooser lists them,
// a name box, and Open or Save. Saving writes the format the name's extension names and asks before replacing.
#include "panels.h"

#include <filesystem>
#include <string>

namespace arsurf::app::panels {

void fileDialog(Document& doc, Ui& ui, render::Renderer& renderer) {
  FileChooser& c = ui.chooser;
  if (!c.active()) return;
  const bool save = c.purpose() == FileChooser::Purpose::Save;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  bool open = true;
  if (ImGui::Begin(save ? "Export to a file" : "Open a file", &open, ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::Button("Up")) c.enter("..");
    ImGui::SameLine();
    ImGui::TextUnformatted(c.folder().c_str());
    if (!c.error().empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", c.error().c_str());
    std::string into;  // a folder clicked: entered after the list is drawn, since entering lists anew
    bool chosen = false;
    ImGui::BeginChild("entries", ImVec2(0, -2.2f * ImGui::GetFrameHeightWithSpacing()), true);
    for (const FileChooser::Entry& e : c.entries()) {
      const std::string label = e.folder ? e.name + "/" : e.name;
      if (ImGui::Selectable(label.c_str(), !e.folder && e.name == ui.chooserName,
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        if (e.folder) {
          into = e.name;
        } else {
          std::snprintf(ui.chooserName, sizeof ui.chooserName, "%s", e.name.c_str());
          chosen = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
        }
      }
    }
    if (c.more()) ImGui::TextDisabled("... and %zu more (type the name)", c.more());
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-150);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();  // the name typed at once replaces the one shown
    chosen |= ImGui::InputText("##file", ui.chooserName, sizeof ui.chooserName,
                               ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    ImGui::SameLine();
    chosen |= ImGui::Button(save ? "Save" : "Open");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) open = false;
    ImGui::TextDisabled(save ? ".ply .pcd .json: the scene; .glb: the AR scene with its models; .png: the view"
                             : ".pcd .ply, a depth image (.png .tif .pgm)");
    if (!into.empty()) c.enter(into);
    if (chosen && ui.chooserName[0] != '\0') {
      const std::string file = c.path(ui.chooserName);
      if (!save) {
        std::snprintf(ui.openPath, sizeof ui.openPath, "%s", file.c_str());
        doc.open(file);
        ui.exportFolder = c.folder();
        open = false;
      } else if (exportFormat(file).empty()) {
        doc.say(file + ": name the file .ply, .pcd, .json, .glb or .png", true);
      } else {
        ui.exportFolder = std::filesystem::path(file).parent_path().string();
        std::snprintf(ui.exportName, sizeof ui.exportName, "%s", std::filesystem::path(file).stem().c_str());
        exportFile(doc, ui, renderer, file, false);
        if (ui.confirmReplace.empty()) open = false;  // written, or failed with its message; else asked
      }
    }
  }
  ImGui::End();
  if (!open) c.close();
}

}  // namespace arsurf::app::panels
