// The viewer's mouse and keys (interaction.h).
#include "interaction.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "arsurf/ar/spots.h"
#include "arsurf/render/palette.h"
#include "arsurf/render/picking.h"

namespace arsurf::app {
namespace {

// A left drag with a surface selected draws the rectangle; on release the selected surface's points inside it
// become a surface of their own.
void boxDrag(Document& doc, Ui& ui, const ImVec2& m) {
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) ui.boxStart = m, ui.boxDragging = true;
  if (!ui.boxDragging) return;
  ImGui::GetForegroundDrawList()->AddRect(ui.boxStart, m, IM_COL32(255, 220, 60, 255), 0.0f, 0, 2.0f);
  if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left)) return;
  ui.boxDragging = ui.boxMode = false;
  const core::Cloud* cloud = doc.scene().cloud.get();
  if (doc.selection().size() != 1 || !cloud) return;
  auto pts = render::pointsInRect(*cloud, ui.camera, ui.sceneW, ui.sceneH, ui.boxStart.x - float(ui.sceneX),
                                  ui.boxStart.y, m.x - float(ui.sceneX), m.y);
  (void)doc.edit({segment::Edit::Op::Split, {doc.selection()[0]}, std::move(pts), {}});  // errors show in the panel
}

// Shift + left drag slides the selected model along its fitted plane under the mouse (cheap: no refit while
// dragging); on release the plane is fitted again at the new spot, or the model goes back if that is off the
// surface.
void slideSelected(Document& doc, Ui& ui, const ImVec2& m) {
  PlacedModel& p = *doc.selectedPlaced();
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) ui.slideStart = p, ui.sliding = false;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
    const float aspect = float(ui.sceneW) / float(ui.sceneH);
    const Eigen::Matrix4f inv = (ui.camera.projection(aspect) * ui.camera.view()).inverse();
    const float x = 2.0f * (m.x - float(ui.sceneX)) / float(ui.sceneW) - 1.0f, y = 1.0f - 2.0f * m.y / float(ui.sceneH);
    const Eigen::Vector3f a = (inv * Eigen::Vector4f(x, y, -1, 1)).hnormalized();
    const Eigen::Vector3f b = (inv * Eigen::Vector4f(x, y, 1, 1)).hnormalized();
    if (const auto hit = ar::rayOnPlane(p.placement, a, b)) {
      p.placement = ar::slidTo(p.placement, *hit);
      ui.sliding = true;
      doc.placedChanged();
    }
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && ui.sliding) {
    ui.sliding = false;
    (void)doc.refitSelected(ui.slideStart, ui.camera.eye());  // going back says why
  }
}

// A click, not a drag: what it means depends on the mode.
void click(Document& doc, Ui& ui, const ImVec2& m, bool ctrl) {
  const render::Scene& scene = doc.scene();
  auto p = render::pickPoint(*scene.cloud, ui.camera, ui.sceneW, ui.sceneH, m.x - float(ui.sceneX), m.y);
  if (ui.navPick != Ui::NavPick::None) {
    const bool spawn = ui.navPick == Ui::NavPick::Spawn;
    ui.navPick = Ui::NavPick::None;
    doc.setNavigationEnd(spawn, p);
  } else if (ui.placeMode || ui.moveMode) {
    const bool move = ui.moveMode;
    ui.placeMode = ui.moveMode = false;
    doc.placeAt(p, ui.camera.eye(), move);
  } else {
    doc.select(p ? scene.segmentation->labels[*p] : 0, ctrl);
  }
}

void hoverTooltip(const core::Surface& s) {
  ImGui::BeginTooltip();
  ImGui::ColorButton("##c", toImVec(render::surfaceColor(s)), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
  ImGui::SameLine();
  ImGui::Text("#%u %s, %s", s.id, std::string(core::toString(s.type)).c_str(),
              std::string(core::toString(s.orientation)).c_str());
  ImGui::Text("%u points, %.2f m², curvature %.2f 1/m", s.pointCount, double(s.area), double(s.curvature));
  ImGui::EndTooltip();
}

}  // namespace

void handleMouse(Document& doc, Ui& ui) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inScene =
      m.x >= float(ui.sceneX) && m.x < float(ui.sceneX + ui.sceneW) && m.y >= 0 && m.y < float(ui.sceneH);
  if (ui.ignoreMouse || io.WantCaptureMouse || !inScene) {
    ui.hovered = 0;
    ui.hoverStale = true;
    return;
  }
  if (ui.boxMode) return boxDrag(doc, ui, m);  // a rectangle to split the selected surface by, instead of orbiting
  if (io.KeyShift && doc.selectedPlaced()) return slideSelected(doc, ui, m);
  const float scale = 1.0f / float(std::max(ui.sceneH, 1));
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f))
    ui.camera.orbit(-io.MouseDelta.x * scale * 3.0f, -io.MouseDelta.y * scale * 3.0f);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 2.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 2.0f))
    ui.camera.pan(-io.MouseDelta.x * scale, io.MouseDelta.y * scale);
  if (io.MouseWheel != 0.0f) {
    ui.camera.dolly(std::pow(0.85f, io.MouseWheel));
    ui.hoverStale = true;
  }

  const render::Scene& scene = doc.scene();
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) ui.pressPos = m;
  // Picking projects every point: only when the mouse, the camera or the surfaces changed, not every frame.
  if (ImGui::IsAnyMouseDown()) {
    ui.hovered = 0;
    ui.hoverStale = true;
  } else if (ui.hoverStale || io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
    ui.hoverStale = false;
    ui.hovered = 0;
    if (scene.cloud && scene.segmentation)
      if (auto p = render::pickPoint(*scene.cloud, ui.camera, ui.sceneW, ui.sceneH, m.x - float(ui.sceneX), m.y))
        ui.hovered = scene.segmentation->labels[*p];
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    const float dx = m.x - ui.pressPos.x, dy = m.y - ui.pressPos.y;
    if (dx * dx + dy * dy < 9.0f && scene.cloud && scene.segmentation) click(doc, ui, m, io.KeyCtrl);
  }
  // A double-click on a point makes it the orbit's pivot, in the middle of the view (its first click selects as
  // any click does).
  if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && scene.cloud)
    if (auto p = render::pickPoint(*scene.cloud, ui.camera, ui.sceneW, ui.sceneH, m.x - float(ui.sceneX), m.y)) {
      ui.camera.pivotAt(scene.cloud->positions[*p]);
      ui.hoverStale = true;
    }
  if (ui.hovered)
    if (const core::Surface* s = doc.surface(ui.hovered)) hoverTooltip(*s);
}

// Shortcuts from typed characters (Dear ImGui 1.86 names only navigation keys), so they work with any keyboard
// layout and in any platform layer; not while a text field has the keyboard.
void handleKeys(Document& doc, Ui& ui) {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    if (doc.worker().status().busy)
      doc.cancel();
    else if (ui.boxMode)
      ui.boxMode = ui.boxDragging = false;
    else
      doc.clearSelection();
  }
  if (io.WantTextInput) return;
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) doc.stepHistory(io.KeyShift);
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) doc.stepHistory(true);
  // Ctrl+O and Ctrl+S: Dear ImGui 1.86 names no O or S key, and a Ctrl+letter types no character; the platform
  // layers' key codes for letters are their upper-case ASCII codes (GLFW_KEY_O is 'O'), which is what is asked.
  if (io.KeyCtrl && ImGui::IsKeyPressed('O')) ui.startOpening();
  if (io.KeyCtrl && ImGui::IsKeyPressed('S') && doc.hasScene()) ui.startSaving();
  if (io.WantCaptureKeyboard) return;
  const core::Cloud* cloud = doc.scene().cloud.get();
  render::ViewOptions& view = ui.view;
  for (const ImWchar ch : io.InputQueueCharacters) {
    switch (ch) {
      case 'f': case 'F': if (cloud) ui.fitCamera(*cloud); break;
      case 's': case 'S': if (cloud) ui.resetCamera(*cloud); break;
      case '1': view.color = render::ColorMode::Rgb; break;
      case '2': view.color = render::ColorMode::Supervoxels, view.supervoxelGraph = true; break;
      case '3': view.color = render::ColorMode::Labels; break;
      case '4': view.color = render::ColorMode::Curvature; break;
      case 'o': case 'O': view.outlines = !view.outlines; break;
      case 'n': case 'N': view.normals = !view.normals; break;
      case 'g': case 'G': view.supervoxelGraph = !view.supervoxelGraph; break;
      case 'l': case 'L': view.legend = !view.legend; break;
      case 'h': case 'H': case '?': ui.showHelp = !ui.showHelp; break;
      // Point size in steps of 25 %, within the View panel's slider's range.
      case '+': case '=': view.pointSizePx = std::min(kMaxPointSizePx, view.pointSizePx * 1.25f); break;
      case '-': case '_': view.pointSizePx = std::max(kMinPointSizePx, view.pointSizePx / 1.25f); break;
      case 'p': case 'P': ui.shotWanted = true; break;
      default: break;
    }
  }
}

}  // namespace arsurf::app
