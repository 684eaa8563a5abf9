// The Detect panel: a control per parameter of the detector's table (core/param_table.h), in its order — first the
// cheap stages' (growing, refinement: re-run while a slider moves), then the supervoxels' (re-run when it is
// released) — Reset, and each stage's last time and how often it has run.
#include "panels.h"

#include <string>

#include "arsurf/core/param_table.h"

namespace arsurf::app::panels {
namespace {

// The parameter's control; sets `cheap` or `heavy` (by its stage) when its value changed and should be detected.
void control(const core::ParamSpec& spec, core::DetectParams& p, bool& cheap, bool& heavy) {
  const auto& c = spec.control;
  const std::string label(c.label), format(c.format);
  bool& flag = spec.stage == core::Stage::Supervoxels ? heavy : cheap;
  if (spec.real) {
    ImGui::SliderFloat(label.c_str(), spec.real(p), c.lo, c.hi, format.c_str(),
                       c.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  } else if (spec.integer) {
    ImGui::SliderInt(label.c_str(), spec.integer(p), int(c.lo), int(c.hi));
  } else if (spec.count) {
    int v = static_cast<int>(*spec.count(p));
    if (ImGui::InputInt(label.c_str(), &v) && v >= 0) *spec.count(p) = static_cast<std::uint64_t>(v), flag = true;
  } else if (spec.setWord) {
    // A builder that cannot take the cloud says so and the last result stays.
    for (std::size_t k = 0; k < spec.words.size(); ++k) {
      if (k > 0) ImGui::SameLine();
      const std::string wordLabel(k < c.wordLabels.size() ? c.wordLabels[k] : spec.words[k]);
      if (ImGui::RadioButton(wordLabel.c_str(), spec.word(p) == spec.words[k]))
        spec.setWord(p, spec.words[k]), flag = true;
    }
  }
  if (!c.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(c.tooltip).c_str());
  if (spec.real || spec.integer) {
    if (spec.stage == core::Stage::Supervoxels)
      heavy = heavy || ImGui::IsItemDeactivatedAfterEdit();
    else
      cheap = cheap || ImGui::IsItemEdited();
  }
}

// One row per stage: its last time and how often it has run (a μ change must not re-run supervoxels). The time is
// "-" in screenshots (Ui::stillClocks).
void stageTable(const Document& doc, const Ui& ui) {
  const auto& seg = *doc.scene().segmentation;
  const auto& runs = doc.shown().runs;
  if (!ImGui::BeginTable("stages", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("stage", ImGuiTableColumnFlags_WidthFixed, 110.0f);
  ImGui::TableSetupColumn("ms", ImGuiTableColumnFlags_WidthFixed, 70.0f);
  ImGui::TableSetupColumn("runs", ImGuiTableColumnFlags_WidthFixed, 50.0f);
  ImGui::TableHeadersRow();
  const int count[4] = {runs.supervoxels, runs.growing, runs.refinement, runs.description};
  for (std::size_t k = 0; k < seg.timings.size(); ++k) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(seg.timings[k].stage.c_str());
    ImGui::TableNextColumn();
    if (ui.stillClocks)
      ImGui::TextUnformatted("      -");
    else
      ImGui::Text("%7.1f", seg.timings[k].ms);
    ImGui::TableNextColumn();
    ImGui::Text("%d", k < 4 ? count[k] : 0);
  }
  ImGui::EndTable();
}

}  // namespace

void detectPanel(Document& doc, Ui& ui) {
  if (!ImGui::CollapsingHeader("Detect", ImGuiTreeNodeFlags_DefaultOpen)) return;
  core::DetectParams& p = doc.wanted().params;
  bool cheap = false, heavy = false;
  for (const core::ParamSpec& spec : core::detectParamTable())
    if (!spec.control.label.empty() && spec.stage != core::Stage::Supervoxels) control(spec, p, cheap, heavy);
  ImGui::Separator();
  ImGui::TextDisabled("supervoxels (re-run when the slider is released)");
  for (const core::ParamSpec& spec : core::detectParamTable())
    if (!spec.control.label.empty() && spec.stage == core::Stage::Supervoxels) control(spec, p, cheap, heavy);
  if (ImGui::Button("Reset to defaults")) doc.resetParams(), cheap = true;
  // The history gets one step per finished slider movement, not one per dragged frame.
  const bool finished = heavy || ImGui::IsMouseReleased(ImGuiMouseButton_Left) ||
                        ImGui::IsKeyReleased(ImGui::GetKeyIndex(ImGuiKey_Enter));
  doc.paramsEdited(cheap || heavy, finished);
  if (doc.hasScene()) stageTable(doc, ui);
}

}  // namespace arsurf::app::panels
