// The Live panel, while a stream is open: its rates and latency, the player's controls for recordings, recording.
#include "panels.h"

namespace arsurf::app::panels {

void livePanel(Document& doc, Ui& ui) {
  LiveSession* live = doc.live();
  if (!live || !ImGui::CollapsingHeader("Live", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const LiveStats st = live->stats();
  const auto& frame = doc.liveFrame();
  if (frame) ImGui::Text("frame %zu  %s", frame->index, frame->name.c_str());
  if (ui.stillClocks)  // screenshots: the same picture every run
    ImGui::TextUnformatted("input - fps, processed - fps, latency - ms");
  else
    ImGui::Text("input %.1f fps, processed %.1f fps, latency %.0f ms", st.inputFps, st.processedFps,
                doc.liveLatencyMs());
  ImGui::TextDisabled("%llu frames, %llu processed, %llu dropped, %llu skipped",
                      static_cast<unsigned long long>(st.received), static_cast<unsigned long long>(st.processed),
                      static_cast<unsigned long long>(st.dropped), static_cast<unsigned long long>(st.skipped));
  if (!st.errors.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", st.errors.back().c_str());
  if (st.ended) ImGui::TextDisabled("%s", st.endMessage.empty() ? "the recording has ended" : st.endMessage.c_str());
  if (SequencePlayer* player = doc.player()) {
    const SequencePlayer::State ps = player->state();
    if (ImGui::Button(ps.paused ? "Play" : "Pause")) ps.paused ? player->play() : player->pause();
    ImGui::SameLine();
    ImGui::BeginDisabled(!ps.paused);
    if (ImGui::Button("Step")) player->step();
    ImGui::EndDisabled();
    ImGui::SameLine();
    bool loop = ps.loop;
    if (ImGui::Checkbox("loop", &loop)) player->setLoop(loop);
    int at = static_cast<int>(frame ? frame->index : 0);
    ImGui::SliderInt("frame", &at, 0, static_cast<int>(ps.length) - 1);
    if (ImGui::IsItemDeactivatedAfterEdit()) player->seek(static_cast<std::size_t>(at));
  }
  if (const auto rec = live->recording()) {
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "recording into %s", rec->string().c_str());
    ImGui::SameLine();
    if (ImGui::Button("Stop recording")) live->stopRecording();
  } else {
    ImGui::SetNextItemWidth(-70);
    ImGui::InputText("##record", ui.recordPath, sizeof ui.recordPath);
    ImGui::SameLine();
    if (ImGui::Button("Record")) {
      if (auto r = live->startRecording(ui.recordPath); !r) doc.say(r.error().message, true);
    }
  }
}

}  // namespace arsurf::app::panels
