// The status line at the top of the side window: the running job's progress with Cancel, else what is shown; the
// document's message under it (errors in red).
#include "panels.h"

namespace arsurf::app::panels {

void statusLine(Document& doc, Ui&) {
  const auto st = doc.worker().status();
  if (st.busy) {
    ImGui::ProgressBar(st.fraction > 0 ? st.fraction : -1.0f * float(ImGui::GetTime()), ImVec2(-70, 0),
                       st.stage.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) doc.cancel();
  } else if (doc.live()) {
    ImGui::TextWrapped("live: %s", doc.live()->source().describe().c_str());
  } else if (doc.hasScene()) {
    ImGui::TextDisabled("%s", doc.shown().request.input.c_str());
  } else {
    ImGui::TextDisabled("nothing loaded");
  }
  if (!doc.message().empty()) {
    if (doc.messageIsError()) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", doc.message().c_str());
    if (doc.messageIsError()) ImGui::PopStyleColor();
  }
}

}  // namespace arsurf::app::panels
