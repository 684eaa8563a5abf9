// No command: the viewer, on INPUT or the built-in room (the AR demo), in a window or, for --screenshot, off screen.
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "arsurf/core/parse.h"
#include "cli/command_line.h"
#include "cli/expect.h"
#include "input.h"
#include "viewer/window.h"

namespace arsurf::app {

cli::Command cli::addViewerCommand(CLI::App& app) {
  struct State {
    std::string input = kDefaultInput;
    ScreenshotOptions shot;
    bool offscreen = false, walkable = false;
    std::vector<std::string> clicks, drags, doubleClicks;
    std::string placeModel, spawn, goal;
    CLI::Option* inputOption = nullptr;
    ExpectOptions expect;
  };
  auto st = std::make_shared<State>();
  st->inputOption = app.add_option("INPUT", st->input,
                                   "the viewer opens this cloud, depth image or builtin:NAME (without one: "
                                   "the AR demo, builtin:room with a tower and a walker placed)")
                        ->capture_default_str();
  app.add_option("--screenshot", st->shot.path,
                 "draw the whole app (panels included) and write it as PNG, then exit (wall-clock values drawn as -)");
  app.add_option("--frames", st->shot.frames, "frames drawn before the screenshot")->capture_default_str();
  app.add_option("--width", st->shot.width, "window width, pixels")->capture_default_str();
  app.add_option("--height", st->shot.height, "window height, pixels")->capture_default_str();
  app.add_flag("--offscreen", st->offscreen, "with --screenshot: draw off screen (OSMesa) even when a display exists");
  app.add_option("--click", st->clicks, "with --screenshot: click at window pixel X,Y first (repeatable; off screen)");
  app.add_flag("--ctrl", st->shot.ctrlClicks, "hold Ctrl for the --click clicks (select several surfaces)");
  app.add_option("--shift-drag", st->drags,
                 "with --screenshot: Shift+drag X0,Y0,X1,Y1 after the clicks (slides the "
                 "selected AR model; repeatable; off screen)");
  app.add_option("--double-click", st->doubleClicks,
                 "with --screenshot: double-click at window pixel X,Y after the drags (the orbit's pivot; repeatable)");
  app.add_option("--keys", st->shot.keys,
                 "with --screenshot: type these keys last, one every third frame (^S is Ctrl+S, \\n Enter, \\e Esc; "
                 "as the Help lists)");
  app.add_option("--place", st->placeModel,
                 "start placing this model (builtin:tower, builtin:walker, a .glb): the "
                 "first click on a surface places it");
  app.add_flag("--walkable", st->walkable, "start with the navigation on, the walkable ground shown");
  app.add_option("--spawn", st->spawn, "start with the enemies' spawn here, x,y,z in metres (navigation on)");
  app.add_option("--goal", st->goal, "start with the enemies' goal here, x,y,z in metres (navigation on)");
  addExpectOptions(app, st->expect);
  return {nullptr, [st] {
            ScreenshotOptions& shot = st->shot;
            if (auto bad = sizeError(shot.width, shot.height, 64)) return usage(*bad);
            if (shot.frames < 1 || shot.frames > 600) return usage("--frames must be in 1..600");
            if (st->offscreen && shot.path.empty()) return usage("--offscreen needs --screenshot PNG");
            if (auto bad = expectError(st->expect, shot.path)) return usage(*bad);
            if (!st->expect.golden.empty() && shot.path.empty()) return usage("--expect needs --screenshot PNG");
            // --click and --double-click: X,Y window pixels each; the option's message for the first that is not.
            auto pixels = [](const std::vector<std::string>& texts, const char* option,
                             std::vector<std::pair<float, float>>& into) -> std::optional<std::string> {
              for (const auto& c : texts) {
                const auto xy = core::parseNumbers(c, 2);
                if (!xy) return std::string(option) + " takes X,Y in window pixels, got '" + c + "'";
                into.emplace_back(static_cast<float>((*xy)[0]), static_cast<float>((*xy)[1]));
              }
              return std::nullopt;
            };
            if (auto bad = pixels(st->clicks, "--click", shot.clicks)) return usage(*bad);
            for (const auto& d : st->drags) {
              const auto v = core::parseNumbers(d, 4);
              if (!v) return usage("--shift-drag takes X0,Y0,X1,Y1 in window pixels, got '" + d + "'");
              shot.shiftDrags.push_back({float((*v)[0]), float((*v)[1]), float((*v)[2]), float((*v)[3])});
            }
            if (auto bad = pixels(st->doubleClicks, "--double-click", shot.doubleClicks)) return usage(*bad);
            if (shot.keys.size() > 256) return usage("--keys takes at most 256 keys");
            // "\n" (backslash, n) is Enter and "\e" Esc, as a shell passes them.
            for (const auto& [from, to] : {std::pair{"\\n", "\n"}, std::pair{"\\e", "\x1b"}})
              for (std::size_t at; (at = shot.keys.find(from)) != std::string::npos;) shot.keys.replace(at, 2, to);
            const bool scripted = !shot.clicks.empty() || !shot.shiftDrags.empty() || !shot.doubleClicks.empty() ||
                                  !shot.keys.empty();
            if (scripted && shot.path.empty())
              return usage("--click, --shift-drag, --double-click and --keys need --screenshot PNG");
            ViewerOptions vo;
            vo.start.input = st->input;
            // Screenshots are for documentation and tests: the same picture whatever the user's saved layout.
            vo.configDir = shot.path.empty() ? defaultConfigDir() : std::string();
            vo.ignoreMouse = !shot.path.empty() && !scripted;
            vo.stillClocks = !shot.path.empty();
            vo.placeModel = st->placeModel;
            vo.demo = st->inputOption->count() == 0 && st->placeModel.empty();
            vo.walkable = st->walkable;
            for (const auto& [text, slot, name] :
                 {std::tuple{&st->spawn, &vo.spawn, "--spawn"}, std::tuple{&st->goal, &vo.goal, "--goal"}}) {
              if (text->empty()) continue;
              *slot = core::parseVector3(*text);
              if (!*slot) return usage(std::string(name) + " takes x,y,z in metres, got '" + *text + "'");
            }
            const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
            // Scripted input is for the off-screen app.
            const int code = !shot.path.empty() && (st->offscreen || scripted || !display) ? runOffscreen(vo, shot)
                                                                                           : runWindow(vo, shot);
            return code == kExitDone && !shot.path.empty() ? checkExpected(shot.path, st->expect) : code;
          }};
}

}  // namespace arsurf::app
