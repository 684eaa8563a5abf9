// The Help window: the mouse and the keys (interaction.cpp), opened with H, ? or the Help header.
#include "panels.h"

namespace arsurf::app::panels {

void helpWindow(Ui& ui) {
  if (!ui.showHelp) return;
  ImGui::SetNextWindowPos(ImVec2(float(ui.sceneX) + 20, 60), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Help", &ui.showHelp, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(
        "left drag      orbit\n"
        "right drag     pan (middle drag too)\n"
        "wheel          dolly\n"
        "double-click   orbit about the point clicked\n"
        "click          select a surface (Ctrl+click: more; Esc clears)\n"
        "Shift+drag     slide the selected AR model along its surface\n"
        "Ctrl+Z Ctrl+Y  undo, redo (edits and parameters)\n"
        "F              fit the cloud\n"
        "S              the sensor's view\n"
        "1 2 3 4        cloud, supervoxels, labels, curvature\n"
        "O N G L        outlines, normals, graph, legend\n"
        "+ -            bigger, smaller points\n"
        "P              the view as arsurf-shot-N.png\n"
        "Ctrl+O         open a file\n"
        "Ctrl+S         export to a file (asks before replacing one)\n"
        "Esc            cancel detection\n"
        "H or ?         this help");
  }
  ImGui::End();
}

}  // namespace arsurf::app::panels
