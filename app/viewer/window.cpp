// The platform joined to the renderer in one place (as Dear ImGui's example_glfw_opengl3/main.cpp does): GLFW for
// the window and input, Dear ImGui's GLFW and OpenGL3 backends, and the same Viewer in an OSMesa context off screen.
#include "window.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE  // glad has declared GL; GLFW must not include a GL header of its own
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <atomic>
#include <cfloat>
#include <csignal>
#include <cstdio>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "arsurf/io/outputs.h"
#include "arsurf/io/png.h"
#include "arsurf/io/text_file.h"
#include "arsurf/render/headless_context.h"
#include "arsurf/render/ui_font.h"

namespace arsurf::app {
namespace {

int fail(const std::string& m) {
  std::fprintf(stderr, "arsurf: error: %s\n", m.c_str());
  return 1;
}

// The panel layout (Dear ImGui's ini text) is read and written here rather than by Dear ImGui itself, which opens
// its file with fopen(): an imgui.ini that is a FIFO would block the window before it opens, out of reach of the
// close button and of SIGTERM. Read as every input is read (never waiting on a FIFO or device, at most 1 MB),
// written as every output (atomically; a FIFO nothing reads is refused). A layout that cannot be read or written
// is passed over: it is a convenience, not the user's data.
constexpr std::uint64_t kMaxIniBytes = 1u << 20;

void loadLayout(const std::string& iniPath) {
  if (iniPath.empty()) return;
  if (auto text = io::readTextFile(iniPath, kMaxIniBytes))
    ImGui::LoadIniSettingsFromMemory(text.value().data(), text.value().size());
}

void saveLayout(const std::string& iniPath) {
  ImGuiIO& io = ImGui::GetIO();
  io.WantSaveIniSettings = false;
  if (iniPath.empty()) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  (void)io::writeTextAtomically(iniPath, std::string(text, size));
}

// Dear ImGui with DejaVu Sans (the renderer's font) and a dark style; the layout only when persisting.
void setUpImGui(const std::string& iniPath) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // loadLayout/saveLayout instead (see there)
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // static storage, embedded in the binary
  const auto ttf = render::uiFontTtf();
  io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(ttf.data()), static_cast<int>(ttf.size()), 15.0f, &cfg,
                                 io.Fonts->GetGlyphRangesDefault());
  loadLayout(iniPath);
}

// One frame after ImGui::NewFrame(): the cleared window, the scene and panels, then Dear ImGui's draw lists.
void drawFrame(Viewer& viewer, int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(0.086f, 0.094f, 0.114f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  viewer.frame(w, h);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

core::Status savePicture(const std::string& path, int w, int h) {
  const core::Image img = render::Renderer::readWindow(w, h);
  return io::writePng(path, img);
}

// Ctrl-C in the terminal that started the viewer, or SIGTERM (a session ending): closed as the window's close
// button closes it, so the layout is saved and the process exits 0 at once, whatever the worker is doing.
std::atomic<bool> closeAsked{false};
extern "C" void onCloseSignal(int) { closeAsked.store(true); }

}  // namespace

std::string defaultConfigDir() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return (std::filesystem::path(x) / "arsurf").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (std::filesystem::path(h) / ".config" / "arsurf").string();
  return {};
}

namespace {

// A screenshot of an input that could not be opened is no picture of it: the input's error is the run's (exit 1,
// nothing written), not a message inside an image of the empty viewer.
int nothingToShow(const Viewer& viewer) {
  if (viewer.shown() || viewer.message().empty()) return 0;
  return fail(viewer.message());
}

}  // namespace

int runWindow(const ViewerOptions& options, const ScreenshotOptions& shot) {
  closeAsked.store(false);
  struct Handlers {  // from the start, so that a signal while the window opens closes it too
    void (*previousInt)(int) = std::signal(SIGINT, onCloseSignal);
    void (*previousTerm)(int) = std::signal(SIGTERM, onCloseSignal);
    ~Handlers() { std::signal(SIGINT, previousInt), std::signal(SIGTERM, previousTerm); }
  } handlers;
  const bool hasDisplay = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
  if (!hasDisplay || !glfwInit())
    return fail("no display to open a window on. Run it under a virtual display: xvfb-run -a build/app/arsurf; "
                "or draw off screen: arsurf --screenshot app.png (the whole app) or arsurf render INPUT --out "
                "view.png (one view)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(shot.width, shot.height, "arsurf", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return fail("the display gives no OpenGL 3.3 core window; arsurf --screenshot draws the app off screen");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  const std::string ini =
      options.configDir.empty() ? "" : (std::filesystem::path(options.configDir) / "imgui.ini").string();
  setUpImGui(ini);
  if (!options.configDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.configDir, ec);
  }
  int code = 0;
  {
    Viewer viewer(options);
    if (auto s = viewer.init(reinterpret_cast<render::GlProcLoader>(&glfwGetProcAddress)); !s) {
      code = fail(s.error().message);
    } else {
      ImGui_ImplGlfw_InitForOpenGL(window, true);
      ImGui_ImplOpenGL3_Init("#version 330 core");
      glfwSetWindowUserPointer(window, &viewer);
      glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        if (count > 0) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->open(paths[0]);
      });
      if (!shot.path.empty() && !viewer.settle(600.0)) code = fail("detection did not finish in 10 minutes");
      if (!shot.path.empty() && code == 0) code = nothingToShow(viewer);
      for (int frame = 0; code == 0 && !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        if (closeAsked.load()) break;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        drawFrame(viewer, w, h);
        if (ImGui::GetIO().WantSaveIniSettings) saveLayout(ini);
        if (!shot.path.empty() && frame + 1 >= shot.frames) {
          if (auto saved = savePicture(shot.path, w, h); !saved) code = fail(saved.error().message);
          else std::printf("wrote %s (%dx%d, the window)\n", shot.path.c_str(), w, h);
          break;
        }
        glfwSwapBuffers(window);
      }
      saveLayout(ini);
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
    }
  }  // the viewer's GL objects go while the context is still current
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

int runOffscreen(const ViewerOptions& options, const ScreenshotOptions& shot) {
  auto context = render::HeadlessContext::create(shot.width, shot.height);
  if (!context) return fail(context.error().message);
  setUpImGui("");  // off screen: a fixed layout, never the user's
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(shot.width), static_cast<float>(shot.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  // The keys the scripted input presses, at GLFW's codes as the window's platform layer maps them (letters are
  // their upper-case ASCII codes there).
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  int code = 0;
  {
    Viewer viewer(options);
    if (auto s = viewer.init(render::HeadlessContext::procLoader()); !s) {
      code = fail(s.error().message);
    } else if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
      code = fail("Dear ImGui's OpenGL backend did not start");
    } else {
      if (!viewer.settle(600.0)) code = fail("detection did not finish in 10 minutes");
      if (code == 0) code = nothingToShow(viewer);
      // Each scripted click takes two frames (press, release) after a first frame that lays the panels out; then
      // the drags (six frames each), the double-clicks (four) and the keys (three: pressed, released, and one for
      // what a key opens to take the keyboard, as a dialog's name box does on the frame after it appears).
      const int clickFrames = 2 * static_cast<int>(shot.clicks.size());
      const int dragFrames = 6 * static_cast<int>(shot.shiftDrags.size());
      const int doubleFrames = 4 * static_cast<int>(shot.doubleClicks.size());
      std::vector<std::pair<char, bool>> keys;  // the character (or letter), and whether Ctrl is held
      for (std::size_t k = 0; k < shot.keys.size(); ++k) {
        const bool ctrl = shot.keys[k] == '^' && k + 1 < shot.keys.size();
        keys.emplace_back(ctrl ? shot.keys[++k] : shot.keys[k], ctrl);
      }
      const int scripted = 1 + clickFrames + dragFrames + doubleFrames + 3 * static_cast<int>(keys.size());
      const int frames = std::max({1, shot.frames, scripted + 1});
      for (int frame = 0; code == 0 && frame < frames; ++frame) {
        io.DeltaTime = 1.0f / 60.0f;  // a fixed clock: the same picture every run
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        io.MouseDown[0] = false;
        io.KeyCtrl = false;
        io.KeyShift = false;
        const int drag = (frame - 1 - clickFrames) / 6, step = (frame - 1 - clickFrames) % 6;
        if (frame >= 1 + clickFrames && drag < static_cast<int>(shot.shiftDrags.size())) {
          const auto& d = shot.shiftDrags[static_cast<std::size_t>(drag)];
          const float f = std::min(1.0f, float(step) / 4.0f);  // press, move over four frames, release
          io.MousePos = ImVec2(d[0] + f * (d[2] - d[0]), d[1] + f * (d[3] - d[1]));
          io.MouseDown[0] = step < 5;
          io.KeyShift = true;
        }
        const int click = (frame - 1) / 2;
        if (frame >= 1 && click < static_cast<int>(shot.clicks.size())) {
          io.MousePos = ImVec2(shot.clicks[click].first, shot.clicks[click].second);
          io.MouseDown[0] = (frame - 1) % 2 == 0;
          io.KeyCtrl = shot.ctrlClicks;
        }
        const int dbl = frame - 1 - clickFrames - dragFrames;
        if (dbl >= 0 && dbl < doubleFrames) {
          const auto& at = shot.doubleClicks[static_cast<std::size_t>(dbl / 4)];
          io.MousePos = ImVec2(at.first, at.second);
          io.MouseDown[0] = dbl % 2 == 0;
        }
        for (int c = 'A'; c <= 'Z'; ++c) io.KeysDown[c] = false;
        io.KeysDown[GLFW_KEY_ENTER] = io.KeysDown[GLFW_KEY_ESCAPE] = false;
        const int key = frame - 1 - clickFrames - dragFrames - doubleFrames;
        if (key >= 0 && key % 3 == 0 && key / 3 < static_cast<int>(keys.size())) {
          const auto [ch, ctrl] = keys[static_cast<std::size_t>(key / 3)];
          io.KeyCtrl = ctrl;
          if (ctrl) io.KeysDown[std::toupper(static_cast<unsigned char>(ch))] = true;
          else if (ch == '\n') io.KeysDown[GLFW_KEY_ENTER] = true;
          else if (ch == '\x1b') io.KeysDown[GLFW_KEY_ESCAPE] = true;
          else io.AddInputCharacter(static_cast<unsigned char>(ch));
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        drawFrame(viewer, shot.width, shot.height);
      }
      // What the keys began (a file opened with Ctrl+O) is finished and drawn before the picture is taken.
      if (code == 0 && !keys.empty() && viewer.settle(600.0)) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        drawFrame(viewer, shot.width, shot.height);
      }
      if (code == 0) {
        const render::Camera camera = viewer.camera();
        if (auto saved = savePicture(shot.path, shot.width, shot.height); !saved) code = fail(saved.error().message);
        else
          std::printf("wrote %s (%dx%d, the app drawn off screen; showing %s; camera %s, points %.3g px)\n",
                      shot.path.c_str(), shot.width, shot.height, viewer.shownInput().c_str(),
                      camera.toString().c_str(), double(viewer.pointSizePx()));
      }
      ImGui_ImplOpenGL3_Shutdown();
    }
  }
  ImGui::DestroyContext();
  return code;
}

}  // namespace arsurf::app
