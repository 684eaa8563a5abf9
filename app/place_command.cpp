// `arsurf place`: detect, place a model on a surface (RANSAC plane, ARCore frame), report the fit, and draw it.
#include <cmath>
#include <cstdio>

#include "arsurf/ar/augment.h"
#include "arsurf/ar/placement.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/core/parse.h"
#include "arsurf/io/gltf_writer.h"
#include "arsurf/io/json_style.h"
#include "arsurf/io/outputs.h"
#include "arsurf/io/png.h"
#include "arsurf/io/surfaces_json.h"
#include "arsurf/segment/description.h"
#include "ar_scene.h"
#include "cli/command_line.h"
#include "commands.h"
#include "input.h"

namespace arsurf::app {

int runPlace(const PlaceOptions& o) {
  // Every output claimed first: all are written, or (a failure anywhere) none.
  io::OutputSet outputs;
  if (!o.out.empty() && io::lowerExtension(o.out) != ".glb") return fail(o.out + ": the AR scene is written as .glb");
  if (auto bad = cloudOutputError(o.cloudOut)) return fail(*bad);
  for (const std::string& out : {o.out, o.cloudOut, o.screenshot, o.json})
    if (auto st = outputs.claim(out); !st) return fail(st.error().message);
  std::optional<Eigen::Vector3f> at;
  if (!o.at.empty()) {
    at = core::parseVector3(o.at);
    if (!at) return fail("--at takes x,y,z in metres, got '" + o.at + "'");
  }
  auto model = loadModel(o.model);  // before detection: a broken model fails fast
  if (!model) return fail(model.error().message);
  auto loaded = loadAndDetect(o.detect, o.camera);
  if (!loaded) return fail(loaded.error().message);
  const auto cloud = loaded->scene.cloud;
  const render::Camera& camera = loaded->camera;
  const render::Scene& detected = loaded->scene;
  const auto seg = detected.segmentation;

  std::uint32_t id = 0;
  if (o.surface == "largest-horizontal") {
    id = ar::largestHorizontalSurface(*seg, seg->up);
    if (id == 0) return fail(o.detect.input + ": no horizontal surface facing up to place on; give --surface ID");
  } else {
    const auto v = core::parseNumbers(o.surface, 1);
    if (!v || (*v)[0] < 1 || (*v)[0] != std::floor((*v)[0]))
      return fail("--surface takes a surface id (1, 2, ...) or largest-horizontal, got '" + o.surface + "'");
    id = static_cast<std::uint32_t>((*v)[0]);
  }
  // The viewer's eye: the sensor for camera clouds, else the render camera.
  const Eigen::Vector3f eye = cloud->sensorOrigin() ? *cloud->sensorOrigin() : camera.eye();
  auto placed = ar::placeOnSurface(*cloud, *seg, id, at, eye);
  if (!placed) return fail(o.detect.input + ": " + placed.error().message);
  std::uint32_t snappedTo = 0;
  if (o.snap == "axis") {
    const auto snap = ar::snapToAxis(*seg, placed.value());
    if (!snap)
      return fail(o.detect.input + ": --snap axis: no cylinder's axis meets surface #" + std::to_string(id) +
                  " within 1.5 radii of the point (the top of a drum or a can is one)");
    placed = snap->placement;
    snappedTo = snap->cylinder;
  }
  if (o.upright) {
    auto against = ar::uprightAgainst(placed.value(), *seg, seg->up);
    if (!against) return fail(o.detect.input + ": --upright: surface #" + std::to_string(id) + ": " + against.error().message);
    placed = std::move(against);
  }
  const ar::Placement& p = placed.value();
  const core::Surface& s = seg->surfaces[id - 1];
  std::printf("%s: surface #%u (%s, %s, %u points)\n", o.detect.input.c_str(), id,
              std::string(core::toString(s.type)).c_str(), std::string(core::toString(s.orientation)).c_str(),
              s.pointCount);
  std::printf("placed %s at %.3f, %.3f, %.3f m, normal %.4f, %.4f, %.4f; RANSAC inliers %.1f %% of %zu points, "
              "RMS %.2f mm%s\n",
              model->name.c_str(), double(p.position.x()), double(p.position.y()), double(p.position.z()),
              double(p.normal.x()), double(p.normal.y()), double(p.normal.z()), 100.0 * double(p.inlierRatio),
              p.pointsFitted, 1000.0 * double(p.rmsM), p.local ? " (local fit around the point)" : "");
  if (snappedTo)
    std::printf("snapped to the axis of surface #%u (a cylinder of radius %.1f cm)\n", snappedTo,
                100.0 * double(seg->surfaces[snappedTo - 1].primitive.radius));

  const Eigen::Matrix4f pose = ar::modelPose(*model, p, o.heightM, o.yawDeg);
  std::vector<std::string> wrote;
  const io::GlbScene glb = arScene(*cloud, *seg, {{&model.value(), pose}});
  if (!o.out.empty()) {
    if (auto st = outputs.write(o.out, io::glbWriter(glb)); !st) return fail(st.error().message);
    wrote.push_back(o.out + " (the cloud with its labels and the placed model, +Y up)");
  }
  if (!o.cloudOut.empty()) {
    // The paper's advice (docs/method.md §6): add points to sparse clouds, reproject RGB on dense (organized) ones.
    const bool combineMode = o.mode == "combine" || (o.mode == "auto" && !cloud->organized());
    const ar::ModelSamples samples = ar::sampleModel(*model, pose);
    char note[160] = "";
    if (samples.spacingM > 0.0041f)
      std::snprintf(note, sizeof note, "; the model's surface sampled every %.1f mm, not 4, to stay within %zu samples",
                    1000.0 * double(samples.spacingM), ar::kMaxModelSamples);
    if (combineMode) {
      const core::Cloud aug = ar::combine(*cloud, samples);
      core::Segmentation labels;  // the real points keep their surfaces; the model's samples are one more label
      for (std::size_t i = 0; i < cloud->size(); ++i)
        if (cloud->isValid(i)) labels.labels.push_back(seg->labels[i]), labels.curvature.push_back(seg->curvature[i]);
      const auto modelLabel = static_cast<std::uint32_t>(seg->surfaces.size() + 1);
      labels.labels.resize(aug.size(), modelLabel);
      labels.curvature.resize(aug.size(), 0.0f);
      auto writer = io::labelledCloud(o.cloudOut, aug, labels);
      if (!writer) return fail(writer.error().message);
      if (auto st = outputs.write(o.cloudOut, writer.value()); !st) return fail(st.error().message);
      wrote.push_back(o.cloudOut + " (combine: " + std::to_string(samples.positions.size()) +
                      " model points added as label " + std::to_string(modelLabel) + note + ")");
    } else {
      std::size_t changed = 0;
      const core::Cloud aug = ar::reproject(*cloud, samples, 0.02f, &changed);
      auto writer = io::labelledCloud(o.cloudOut, aug, *seg);
      if (!writer) return fail(writer.error().message);
      if (auto st = outputs.write(o.cloudOut, writer.value()); !st) return fail(st.error().message);
      wrote.push_back(o.cloudOut + " (reproject: " + std::to_string(changed) +
                      " points within 2 cm of the model took its colours" + note + ")");
    }
  }
  if (!o.json.empty()) {
    io::Json j = io::jsonHeader("place", o.detect.input);
    io::addJsonFrame(j, seg->up, seg->upSource, seg->normalsFace);
    j["model"] = model->name;
    j["surface"] = io::surfaceJson(s);
    j["position_m"] = io::jsonVector(p.position);
    j["snapped_to"] = snappedTo ? io::Json(snappedTo) : io::Json(nullptr);
    j["normal"] = io::jsonVector(p.normal);
    j["inlier_share"] = io::jsonNumber(p.inlierRatio);
    j["points_fitted"] = p.pointsFitted;
    j["rms_m"] = io::jsonNumber(p.rmsM);
    j["local_fit"] = p.local;
    j["model_pose"] = io::jsonMatrix(pose);  // model → input frame
    j["gltf_from_input"] = io::jsonMatrix(gltfFrame(*seg));  // as the .glb's
    if (auto st = outputs.write(o.json, io::textWriter(io::jsonText(j))); !st) return fail(st.error().message);
    wrote.push_back(o.json);
  }
  if (!o.screenshot.empty()) {
    // The .glb and the cloud were written above (OutputSet::write runs its writer at once): the model moves on.
    auto overlays = std::make_shared<render::Overlays>();
    overlays->models.push_back({std::make_shared<const core::Model>(std::move(model.value())), pose});
    auto picture = drawAugmented(detected, overlays, camera, o.width, o.height);
    if (!picture) return fail(picture.error().message);
    if (auto st = outputs.write(o.screenshot, io::pngWriter(picture.value())); !st) return fail(st.error().message);
    wrote.push_back(o.screenshot);
  }
  if (auto st = outputs.commit(); !st) return fail(st.error().message);
  for (const auto& w : wrote) printWrote(w);
  return 0;
}


cli::Command cli::addPlaceCommand(CLI::App& app) {
  struct State {
    PlaceOptions o;
    DetectArgs args;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("place", "detect, then stand a glTF model on a surface and report the fit");
  addDetectOptions(*cmd, st->o.detect, st->args);
  cmd->add_option("MODEL", st->o.model, "a .gltf/.glb model, or builtin:tower, builtin:walker")->capture_default_str();
  cmd->add_option("--surface", st->o.surface, "surface id, or largest-horizontal (the floor)")->capture_default_str();
  cmd->add_option("--at", st->o.at, "x,y,z on the surface, metres in the cloud's frame (default: its centre)");
  cmd->add_option("--scale", st->o.heightM, "the model's height in metres (default: its own size)");
  cmd->add_option("--yaw", st->o.yawDeg, "turn about the surface normal, degrees")->capture_default_str();
  cmd->add_flag("--upright", st->o.upright, "stand the model upright against the surface (a wall), its back to it, "
                                          "on the floor below");
  cmd->add_option("--snap", st->o.snap, "axis: onto the axis of the cylinder whose top the model stands on")
      ->check(CLI::IsMember({"none", "axis"}))
      ->capture_default_str();
  cmd->add_option("--screenshot", st->o.screenshot, "draw the placed model over the cloud into this PNG");
  cmd->add_option("--out", st->o.out, "the AR scene as glTF binary (.glb): the cloud with labels, the model");
  cmd->add_option("--cloud-out", st->o.cloudOut, "the augmented cloud (.ply or .pcd)");
  cmd->add_option("--json", st->o.json,
                  "the placement as JSON (docs/json.md): surface, pose, fit, glTF frame; - for standard output");
  cmd->add_option("--mode", st->o.mode, "augmentation: combine (add model points), reproject (recolour real points "
                                    "within 2 cm), auto (reproject organized clouds, else combine)")
      ->check(CLI::IsMember({"auto", "combine", "reproject"}))
      ->capture_default_str();
  cmd->add_option("--camera", st->o.camera, "as for render")->capture_default_str();
  cmd->add_option("--width", st->o.width, "screenshot pixels")->capture_default_str();
  cmd->add_option("--height", st->o.height, "screenshot pixels")->capture_default_str();
  cmd->footer(builtinList());
  return {cmd, [st] {
            PlaceOptions& o = st->o;
            if (auto bad = applyDetectArgs(st->args, o.detect)) return usage(*bad);
            if (!(o.heightM >= 0.0f && o.heightM <= 100.0f)) return usage("--scale must be a height in (0, 100] m");
            if (auto bad = sizeError(o.width, o.height, 1)) return usage(*bad);
            // Each of these decides the model's pose by itself; given together, one would silently undo the other.
            if (o.upright && o.yawDeg != 0.0f)
              return usage("--yaw turns a model about a surface's normal; --upright stands it with its back to the "
                           "surface: give one");
            if (o.upright && o.snap == "axis")
              return usage("--snap axis stands a model on a cylinder's top; --upright stands it against a wall: "
                           "give one");
            return runPlace(o);
          }};
}

}  // namespace arsurf::app
