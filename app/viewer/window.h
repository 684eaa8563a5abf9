// The viewer's two shells: a GLFW window (GLX/Wayland through GLFW) and an off-screen OSMesa context for the
// full-app screenshots that documentation and the golden test use. Both run the same Viewer::frame.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "viewer.h"

namespace arsurf::app {

struct ScreenshotOptions {
  std::string path;        // PNG of the whole window, panels included; empty = run interactively
  int frames = 3;          // frames drawn before the picture is taken (after the first detection has finished)
  int width = 1280, height = 800;  // window pixels
  // Off screen only: left clicks at these window pixels, one per frame from the second frame on (to show a
  // selected surface in a documentation picture, and to test clicking). Ctrl held when `ctrlClicks`.
  std::vector<std::pair<float, float>> clicks;
  bool ctrlClicks = false;
  // Off screen only, after the clicks: Shift+left drags from (x0, y0) to (x1, y1), six frames each.
  std::vector<std::array<float, 4>> shiftDrags;
  // Off screen only, after the drags: left double-clicks at these window pixels (four frames each).
  std::vector<std::pair<float, float>> doubleClicks;
  // Off screen only, last: keys typed one every third frame; "^X" is Ctrl+X (a letter), '\n' Enter, '\x1b' Esc.
  std::string keys;
};

// Opens the window and runs until it is closed (or, with a screenshot path, for `frames` frames). Returns the
// process exit code; without a display it says how to run headless and returns 1.
int runWindow(const ViewerOptions& options, const ScreenshotOptions& shot);

// Draws `frames` frames of the full app off screen (no display, fixed 1/60 s frame time, no ini file) and writes
// the picture to `shot.path`. Returns the process exit code.
int runOffscreen(const ViewerOptions& options, const ScreenshotOptions& shot);

// The user's config folder for the layout and recent files: $XDG_CONFIG_HOME/arsurf or ~/.config/arsurf.
std::string defaultConfigDir();

}  // namespace arsurf::app
