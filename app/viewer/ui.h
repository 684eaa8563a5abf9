// The viewer's own state beside its document: the camera and the view options, the scene's region of the window,
// what the mouse is doing (hover, the click modes, drags) and the panels' text boxes. The panels (panels/*.cpp)
// and the mouse and keys (interaction.cpp) share it; nothing here is saved with the document.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "arsurf/core/cloud.h"
#include "arsurf/nav/navmap.h"
#include "arsurf/render/camera.h"
#include "arsurf/render/view.h"
#include "document.h"
#include "file_chooser.h"

namespace arsurf::app {

// The points' size on screen, as the View panel's slider and the + and − keys set it.
inline constexpr float kMinPointSizePx = 1.0f, kMaxPointSizePx = 16.0f;

struct Ui {
  render::Camera camera;
  render::ViewOptions view;
  int sceneX = 0, sceneW = 1, sceneH = 1;  // the scene's region of the framebuffer (x from the left)
  bool ignoreMouse = false;                // screenshots: the pointer's position must not hover
  bool stillClocks = false;                // screenshots: wall-clock values (stage times, rates) drawn as "-"

  std::uint32_t hovered = 0;  // surface id under the mouse
  bool hoverStale = true;     // the camera or the surfaces changed since `hovered` was picked

  // What the next click in the scene does.
  bool placeMode = false;  // stands the document's placeWhat() on the clicked surface
  bool moveMode = false;   // moves the selected model there
  enum class NavPick { None, Spawn, Goal } navPick = NavPick::None;
  bool boxMode = false;  // the next left drag selects a box to split the selected surface by
  ImVec2 boxStart{0, 0};
  bool boxDragging = false;
  ImVec2 pressPos{0, 0};
  PlacedModel slideStart;  // the selected model before a Shift+drag, to go back to
  bool sliding = false;

  nav::NavParams navParams;  // as the Navigation panel's sliders set it; applied when a slider is released

  char openPath[1024] = "";
  char modelPath[1024] = "";
  char recordPath[1024] = "arsurf-recording";
  bool showHelp = false;

  // Files: the dialog (Ctrl+O opens, Ctrl+S exports), where exports go, and the question before one replaces a file.
  FileChooser chooser;
  char chooserName[512] = "";  // room for exportName and an extension
  std::string exportFolder;                 // empty: the working folder, until the user chooses another
  char exportName[256] = "arsurf-scene";    // the Export panel's buttons add the extension
  std::string confirmReplace;               // a file the user is asked about replacing; empty: no question
  bool shotWanted = false;                  // P: write the view as the next free arsurf-shot-N.png

  // The file dialog, to open a file (Ctrl+O) or to export (Ctrl+S, "Save as..."), on the exports' folder; saving
  // starts from the Export panel's name as a .ply.
  void startOpening() {
    chooser.start(FileChooser::Purpose::Open, exportFolder);
    chooserName[0] = '\0';
  }
  void startSaving() {
    chooser.start(FileChooser::Purpose::Save, exportFolder);
    std::snprintf(chooserName, sizeof chooserName, "%s.ply", exportName);
  }

  // The fitted view of the whole cloud (F).
  void fitCamera(const core::Cloud& cloud) {
    camera = render::Camera::fit(cloud);
    hoverStale = true;
  }
  // The sensor's view for depth-camera frames, with points just big enough to close the image at this window's
  // size (S); a fitted view for everything else.
  void resetCamera(const core::Cloud& cloud);
};

inline ImVec4 toImVec(core::Rgb c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f}; }

}  // namespace arsurf::app
