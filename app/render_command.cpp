// `arsurf render`: detect as `arsurf detect` does, then draw one view off screen (OSMesa) and write it as PNG.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "arsurf/io/png.h"
#include "arsurf/render/headless_context.h"
#include "arsurf/render/renderer.h"
#include "arsurf/segment/boundary.h"
#include "arsurf/segment/pipeline.h"
#include "cli/command_line.h"
#include "cli/expect.h"
#include "cli/progress.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {

core::Result<render::Camera> chooseCamera(const std::string& spec, const core::Cloud& cloud) {
  if (spec == "sensor") {
    if (!cloud.organized() && !cloud.intrinsics)
      return core::makeError("--camera sensor needs an organized cloud (a depth camera's frame); this one is "
                             "unorganized: use fit or an explicit camera");
    return render::Camera::sensorView(cloud);
  }
  if (spec == "fit") return render::Camera::fit(cloud);
  if (spec == "auto")
    return cloud.organized() ? render::Camera::sensorView(cloud) : render::Camera::fit(cloud);
  auto c = render::Camera::parse(spec);
  if (!c) return core::makeError("--camera: " + c.error().message);
  return c;
}

core::Result<LoadedScene> loadAndDetect(const DetectOptions& o, const std::string& cameraSpec) {
  cli::TerminalProgress bar(o.input);  // on a terminal, for work over a second
  bar.report("loading");
  auto loaded = loadInput(o.input, o.rgbd);
  if (!loaded) return loaded.error();
  auto cloud = std::make_shared<const core::Cloud>(std::move(loaded.value()));
  auto camera = chooseCamera(cameraSpec, *cloud);
  if (!camera) return camera.error();
  auto detected = detectScene(cloud, o, core::Progress(bar.callback()));
  if (!detected) return detected.error();
  return LoadedScene{std::move(detected.value()), camera.value()};
}

core::Result<core::Image> drawAugmented(render::Scene scene, std::shared_ptr<const render::Overlays> overlays,
                                        const render::Camera& camera, int width, int height) {
  render::ViewOptions view;
  view.color = scene.cloud && scene.cloud->hasColors() ? render::ColorMode::Rgb : render::ColorMode::Labels;
  view.legend = false;
  view.pointSizePx = 2.0f;
  scene.overlays = std::move(overlays);
  return drawOffscreen(scene, camera, view, width, height);
}

core::Result<core::Image> drawOffscreen(const render::Scene& scene, const render::Camera& camera,
                                        const render::ViewOptions& view, int width, int height) {
  auto context = render::HeadlessContext::create(width, height);
  if (!context) return context.error();
  auto renderer = render::Renderer::create(render::HeadlessContext::procLoader());
  if (!renderer) return renderer.error();
  renderer.value()->setScene(scene);
  if (auto s = renderer.value()->draw(camera, view, width, height); !s) return s.error();
  return renderer.value()->readPixels();
}

core::Result<render::Scene> detectScene(std::shared_ptr<const core::Cloud> cloud, const DetectOptions& o,
                                        const core::Progress& progress) {
  render::Scene scene;
  scene.cloud = std::move(cloud);
  segment::Pipeline pipeline;
  pipeline.setCloud(scene.cloud);
  pipeline.setParams(o.params);
  if (auto s = pipeline.update(progress); !s) return core::makeError(o.input + ": " + s.error().message);
  scene.supervoxels = pipeline.snapshot().supervoxels;
  auto seg = std::make_shared<core::Segmentation>(*pipeline.snapshot().result);
  segment::outlinePlanes(*scene.cloud, *seg);  // the planes' polygons: the outlines layer, place's JSON
  scene.segmentation = std::move(seg);
  return scene;
}

int runRender(const RenderOptions& o, const cli::ExpectOptions& expect) {
  auto view = render::parseViews(o.view);
  if (!view) return fail("--view: " + view.error().message);
  view->pointSizePx = o.pointSize;
  io::OutputSet outputs;
  if (auto s = outputs.claim(o.out); !s) return fail(s.error().message);

  cli::TerminalProgress bar(o.detect.input);  // on a terminal, for work over a second
  bar.report("loading");
  auto loaded = loadInput(o.detect.input, o.detect.rgbd);
  if (!loaded) return bar.done(), fail(loaded.error().message);
  auto cloud = std::make_shared<const core::Cloud>(std::move(loaded.value()));
  auto camera = chooseCamera(o.camera, *cloud);
  if (!camera) return bar.done(), fail(camera.error().message);

  render::Scene scene;
  scene.cloud = cloud;
  if (render::needsDetection(view.value())) {
    auto detected = detectScene(cloud, o.detect, core::Progress(bar.callback()));
    bar.done();
    if (!detected) return fail(detected.error().message);
    scene = std::move(detected.value());
    std::printf("%s: %zu surfaces, %zu supervoxels (detection %.0f ms)\n", o.detect.input.c_str(),
                scene.segmentation->surfaces.size(), scene.supervoxels->size(), scene.segmentation->totalMs());
  }
  bar.done();

  auto picture = drawOffscreen(scene, camera.value(), view.value(), o.width, o.height);
  if (!picture) return fail(picture.error().message);
  if (auto s = outputs.write(o.out, io::pngWriter(picture.value())); !s) return fail(s.error().message);
  if (auto s = outputs.commit(); !s) return fail(s.error().message);
  std::printf("wrote %s (%dx%d, camera %s)\n", o.out.c_str(), o.width, o.height, camera->toString().c_str());
  return cli::checkExpected(o.out, expect);
}


cli::Command cli::addRenderCommand(CLI::App& app) {
  struct State {
    RenderOptions o;
    DetectArgs args;
    ExpectOptions expect;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd =
      app.add_subcommand("render", "detect, then draw a view off screen (no display needed) and write it as PNG");
  addDetectOptions(*cmd, st->o.detect, st->args);
  cmd->add_option("--view", st->o.view, "what to draw: " + render::viewHelp())->capture_default_str();
  cmd->add_option("--out", st->o.out, "the picture, .png")->capture_default_str();
  cmd->add_option("--width", st->o.width, "pixels")->capture_default_str();
  cmd->add_option("--height", st->o.height, "pixels")->capture_default_str();
  cmd->add_option("--camera", st->o.camera,
                  "auto (the sensor's view for organized clouds, else fit), sensor, fit, or "
                  "\"eye=x,y,z;target=x,y,z;up=x,y,z;fov=deg\"")
      ->capture_default_str();
  cmd->add_option("--point-size", st->o.pointSize, "point diameter, pixels")->capture_default_str();
  addExpectOptions(*cmd, st->expect);
  cmd->footer(builtinList());
  return {cmd, [st] {
            RenderOptions& o = st->o;
            if (auto bad = applyDetectArgs(st->args, o.detect)) return usage(*bad);
            if (auto bad = sizeError(o.width, o.height, 1)) return usage(*bad);
            if (!(o.pointSize > 0.0f && o.pointSize <= 64.0f)) return usage("--point-size must be in (0, 64] pixels");
            if (auto v = render::parseViews(o.view); !v) return usage("--view: " + v.error().message);
            if (o.camera != "auto" && o.camera != "sensor" && o.camera != "fit")
              if (auto c = render::Camera::parse(o.camera); !c) return usage("--camera: " + c.error().message);
            if (auto bad = expectError(st->expect, o.out)) return usage(*bad);
            return runRender(o, st->expect);
          }};
}

}  // namespace arsurf::app
