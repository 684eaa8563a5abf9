// The Surfaces panel: the counts, the edit tools on the selection (merge, delete, split by box, kind, undo and
// redo) and the table of surfaces (click a row to select it, Ctrl+click for more).
#include "panels.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "arsurf/core/parse.h"
#include "arsurf/render/palette.h"

namespace arsurf::app::panels {
namespace {

// Undo (or Redo, `forward`): disabled when there is nothing to step to; its tooltip names what it would step over.
void historyButton(Document& doc, bool forward) {
  const History& h = doc.history();
  const bool can = forward ? h.canRedo() : h.canUndo();
  ImGui::BeginDisabled(!can);
  if (ImGui::Button(forward ? "Redo" : "Undo")) doc.stepHistory(forward);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && (forward ? h.canRedo() : h.canUndo()))
    ImGui::SetTooltip("%s %s (%s)", forward ? "redo" : "undo", (forward ? h.redoLabel() : h.undoLabel()).c_str(),
                      forward ? "Ctrl+Y" : "Ctrl+Z");
  ImGui::EndDisabled();
}

void editTools(Document& doc, Ui& ui) {
  using Op = segment::Edit::Op;
  if (doc.live()) {
    ImGui::TextDisabled("editing works on a still cloud: a live stream is detected afresh every frame");
    return;
  }
  const auto& selection = doc.selection();
  if (selection.empty()) {
    ImGui::TextDisabled("click a surface to select it, Ctrl+click for more");
  } else {
    std::string sel = "selected:";
    for (std::uint32_t id : selection) sel += " #" + std::to_string(id);
    ImGui::TextUnformatted(sel.c_str());
  }
  const bool one = selection.size() == 1, some = !selection.empty();
  // Refused edits show their message in the panel.
  ImGui::BeginDisabled(selection.size() < 2);
  if (ImGui::Button("Merge")) (void)doc.edit({Op::Merge, selection, {}, {}});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!some);
  if (ImGui::Button("Delete")) (void)doc.edit({Op::Delete, selection, {}, {}});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!one);
  if (ImGui::Button(ui.boxMode ? "Drag a box..." : "Split by box")) ui.boxMode = !ui.boxMode;
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("drag a rectangle in the view: the selected surface's points inside it become a new surface");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!some);
  ImGui::SetNextItemWidth(-1);
  // Entries 1-6 are SurfaceKind's Floor..Other, in its order; the last hands the kind back to the rules.
  static const char* kKinds[] = {"kind...", "floor", "wall", "ceiling", "table", "seat", "other", "as the rules say"};
  int kind = 0;
  if (ImGui::Combo("##kind", &kind, kKinds, 8) && kind > 0)
    (void)doc.edit({Op::SetKind, selection, {}, kind == 7 ? core::SurfaceKind::Unset : core::SurfaceKind(kind)});
  ImGui::EndDisabled();

  historyButton(doc, false);
  ImGui::SameLine();
  historyButton(doc, true);
  ImGui::SameLine();
  ImGui::TextDisabled("%zu edits", doc.history().current().edits.size());
}

// A primitive's parameters, one line each, for the shape column's tooltip.
std::string shapeDetails(const core::Primitive& p) {
  char b[256];
  switch (p.shape) {
    case core::Shape::Sphere:
      std::snprintf(b, sizeof b, "sphere: radius %.1f cm, centre %s m", 100.0 * double(p.radius),
                    core::formatVector(p.center).c_str());
      break;
    case core::Shape::Cylinder:
      std::snprintf(b, sizeof b, "cylinder: radius %.1f cm, %.0f cm long, over %.0f deg\naxis %s", 100.0 * double(p.radius),
                    100.0 * double(p.axialMax - p.axialMin), double(p.angleMaxDeg - p.angleMinDeg),
                    core::formatVector(p.axis).c_str());
      break;
    case core::Shape::Cone:
      std::snprintf(b, sizeof b, "cone: half-angle %.1f deg, %.0f-%.0f cm from the apex\naxis %s",
                    double(p.halfAngleDeg), 100.0 * double(p.axialMin), 100.0 * double(p.axialMax),
                    core::formatVector(p.axis).c_str());
      break;
    default: std::snprintf(b, sizeof b, "no sphere, cylinder or cone fits it within its noise"); break;
  }
  return std::string(b) + "\nfit: rms " + std::to_string(int(std::lround(1000.0 * double(p.rms)))) + " mm, " +
         std::to_string(int(std::lround(100.0 * double(p.inlierShare)))) + " % of its points within 3 sigma";
}

}  // namespace

void surfacesPanel(Document& doc, Ui& ui) {
  if (!doc.hasScene() || !ImGui::CollapsingHeader("Surfaces", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const auto seg = doc.scene().segmentation;  // kept: an edit below replaces the document's
  const core::Cloud& c = *doc.scene().cloud;
  std::size_t planes = 0;
  for (const auto& s : seg->surfaces) planes += s.type == core::SurfaceType::Plane;
  ImGui::Text("%zu points (%zu valid)%s", c.size(), c.validCount(),
              c.organized() ? (", " + std::to_string(c.width) + "x" + std::to_string(c.height)).c_str() : "");
  ImGui::Text("%u supervoxels, %u seeds, %zu surfaces: %zu planes, %zu curved", seg->stats.supervoxels,
              seg->stats.seeds, seg->surfaces.size(), planes, seg->surfaces.size() - planes);
  editTools(doc, ui);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("surfaces", 8, flags, ImVec2(0, 240))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  for (const char* h : {"id", "shape", "points", "m²", "1/m", "orientation", "normal", "kind"})
    ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (const auto& s : seg->surfaces) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::ColorButton("##c", toImVec(render::surfaceColor(s)), ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
    ImGui::SameLine();
    char label[32];
    std::snprintf(label, sizeof label, "%u", s.id);
    const bool ctrl = ImGui::GetIO().KeyCtrl;
    if (ImGui::Selectable(label, doc.isSelected(s.id) || ui.hovered == s.id, ImGuiSelectableFlags_SpanAllColumns))
      doc.select(doc.isSelected(s.id) && !ctrl ? 0 : s.id, ctrl);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("centroid %s m\nrms %.1f mm against a noise sigma of %.1f mm, %u supervoxels",
                        core::formatVector(s.centroid).c_str(), double(s.rms) * 1000.0, double(s.noiseSigma) * 1000.0,
                        s.supervoxelCount);
    ImGui::TableNextColumn();  // a plane, or the primitive a curved surface was fitted as
    ImGui::TextUnformatted(std::string(core::toString(s.primitive.shape)).c_str());
    if (s.primitive.shape != core::Shape::Plane && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", shapeDetails(s.primitive).c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%u", s.pointCount);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", double(s.area));
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", double(s.curvature));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(std::string(core::toString(s.orientation)).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(core::formatVector(s.normal).c_str());
    ImGui::TableNextColumn();
    if (s.kindByUser)
      ImGui::Text("%s (yours)", std::string(core::toString(s.kind)).c_str());
    else if (s.kind != core::SurfaceKind::Unset)
      ImGui::Text("%s %.0f%%", std::string(core::toString(s.kind)).c_str(), 100.0 * double(s.kindConfidence));
  }
  ImGui::EndTable();
}

}  // namespace arsurf::app::panels
