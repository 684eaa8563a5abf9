// The Navigation panel: on and off, the walkable ground shown or not, picking the spawn and the goal, the agent's
// size and the map's voxel (applied when a slider is released), and what the map and the path are now.
#include "panels.h"

namespace arsurf::app::panels {
namespace {

void mapState(const Navigation::Status& st) {
  if (st.building) {
    ImGui::TextDisabled("finding the walkable ground...");
  } else if (!st.error.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", st.error.c_str());
  } else if (st.map) {
    const nav::NavStats& n = st.map->stats;
    ImGui::TextDisabled("%zu walkable voxels of %zu (%.0f mm); up from %s", n.walkable, n.voxels,
                        1000.0 * double(st.map->params.voxelM), st.map->up.source.c_str());
  }
  if (st.hasEnds && st.map) {
    if (st.path) {
      ImGui::Text("path %.2f m (%.2f m pulled straight); %zu re-plans", st.path->lengthM,
                  st.walked ? st.walked->lengthM : st.path->lengthM, st.replans);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%zu voxels on the graph's path; D* Lite has expanded %zu nodes in all",
                          st.path->nodes.size(), st.expansions);
    } else {
      ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "NO PATH: the towers block every way to the goal");
    }
  } else if (st.map) {
    ImGui::TextDisabled("pick a spawn and a goal on the ground");
  }
}

}  // namespace

void navigationPanel(Document& doc, Ui& ui) {
  if (!ImGui::CollapsingHeader("Navigation")) return;
  bool on = doc.navigation().enabled();
  if (ImGui::Checkbox("navigation", &on)) doc.enableNavigation(on);
  ImGui::SameLine();
  bool walkable = doc.showWalkable();
  if (ImGui::Checkbox("walkable ground", &walkable)) doc.setShowWalkable(walkable);
  using Pick = Ui::NavPick;
  ImGui::BeginDisabled(!doc.hasScene());
  if (ImGui::Button(ui.navPick == Pick::Spawn ? "Click the spawn..." : "Spawn"))
    ui.navPick = ui.navPick == Pick::Spawn ? Pick::None : Pick::Spawn, doc.navigation().enable(true);
  ImGui::SameLine();
  if (ImGui::Button(ui.navPick == Pick::Goal ? "Click the goal..." : "Goal"))
    ui.navPick = ui.navPick == Pick::Goal ? Pick::None : Pick::Goal, doc.navigation().enable(true);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("towers: the AR models");
  nav::NavParams& p = ui.navParams;
  bool rebuild = false;
  ImGui::SliderFloat("agent height (m)", &p.agentHeightM, 0.05f, 2.0f, "%.2f");
  rebuild |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("agent radius (m)", &p.agentRadiusM, 0.0f, 0.5f, "%.2f");
  rebuild |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("max slope (deg)", &p.maxSlopeDeg, 0.0f, 60.0f, "%.0f");
  rebuild |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("step (m)", &p.stepHeightM, 0.0f, 0.3f, "%.2f");
  rebuild |= ImGui::IsItemDeactivatedAfterEdit();
  // On a model the map's voxel may be larger than the slider's (NavParams::adaptVoxel) until the slider is moved.
  ImGui::SliderFloat("voxel (m)", &p.voxelM, 0.02f, 0.2f, "%.3f");
  if (ImGui::IsItemDeactivatedAfterEdit()) rebuild = true, p.adaptVoxel = false;
  if (rebuild) doc.setNavParams(p);
  if (doc.navigation().enabled()) mapState(doc.navigation().status());
}

}  // namespace arsurf::app::panels
