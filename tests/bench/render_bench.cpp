// arsurf_render_bench: frame and upload times of the off-screen renderer (OSMesa, llvmpipe) at 1280×720 on the
// built-in room at 640×480 (307k points) and at 1155×866 (1.0M points), the latter also at a 300k-point level of
// detail (what the viewer draws while the camera moves). Google Benchmark; not a test.
//   build/tests/bench/arsurf_render_bench [--benchmark_format=console|json]
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <map>
#include <memory>

#include "arsurf/render/headless_context.h"
#include "arsurf/render/renderer.h"
#include "arsurf/scene/builtin.h"
#include "arsurf/segment/pipeline.h"

namespace {

using namespace arsurf;

constexpr int kWidth = 1280, kHeight = 720;

render::HeadlessContext& context() {
  static auto ctx = render::HeadlessContext::create(64, 64);
  if (!ctx) {
    std::fprintf(stderr, "arsurf_render_bench: %s\n", ctx.error().message.c_str());
    std::exit(1);
  }
  return *ctx.value();
}

// The room at w × h pixels, detected once (labels need a segmentation).
const render::Scene& room(int w, int h) {
  static std::map<int, render::Scene> cache;
  auto it = cache.find(w);
  if (it != cache.end()) return it->second;
  auto built = scene::makeBuiltin("room?width=" + std::to_string(w) + "&height=" + std::to_string(h));
  if (!built) std::exit(1);
  auto cloud = std::make_shared<const core::Cloud>(std::move(built->cloud));
  segment::Pipeline p;
  p.setCloud(cloud);
  if (!p.update()) std::exit(1);
  render::Scene s{cloud, p.snapshot().supervoxels, p.snapshot().result, nullptr};
  return cache.emplace(w, s).first->second;
}

render::Camera camera() { return render::Camera({0.45f, -0.2f, 0.0f}, {0.0f, 0.2f, 2.6f}, {0, -1, 0}, 55.0f); }

std::unique_ptr<render::Renderer> makeRenderer() {
  context().makeCurrent();
  auto r = render::Renderer::create(render::HeadlessContext::procLoader());
  if (!r) std::exit(1);
  return std::move(r.value());
}

// One frame of an already uploaded scene: draw + glFinish (what a window pays per frame before the swap).
void BM_Frame(benchmark::State& state, int w, int h, const char* views, std::uint32_t maxPoints = 0) {
  const render::Scene& s = room(w, h);
  auto r = makeRenderer();
  auto v = render::parseViews(views);
  v->pointSizePx = 2.0f;
  v->maxPoints = maxPoints;
  r->setScene(s);
  (void)r->draw(camera(), v.value(), kWidth, kHeight);  // uploads
  for (auto _ : state) {
    (void)r->draw(camera(), v.value(), kWidth, kHeight);
    glFinish();
  }
  state.counters["points"] = static_cast<double>(s.cloud->validCount());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Uploading a new snapshot of everything (cloud, labels, supervoxels) and drawing it once.
void BM_UploadAndFrame(benchmark::State& state, int w, int h) {
  const render::Scene& s = room(w, h);
  auto r = makeRenderer();
  const render::ViewOptions v;
  for (auto _ : state) {
    state.PauseTiming();
    // Fresh copies, so the renderer sees new snapshots and uploads them all.
    render::Scene fresh{std::make_shared<const core::Cloud>(*s.cloud),
                        std::make_shared<const segment::SupervoxelGraph>(*s.supervoxels),
                        std::make_shared<const core::Segmentation>(*s.segmentation), nullptr};
    state.ResumeTiming();
    r->setScene(fresh);
    (void)r->draw(camera(), v, kWidth, kHeight);
    glFinish();
    state.PauseTiming();
    fresh = {};
    state.ResumeTiming();
  }
  state.counters["MB"] = static_cast<double>(r->uploads().bytes) / 1e6 / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_Frame, cloud_307k, 640, 480, "cloud")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, labels_307k, 640, 480, "labels")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, cloud_1M, 1155, 866, "cloud")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, labels_1M, 1155, 866, "labels")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, labels_1M_lod300k, 1155, 866, "labels", 300000u)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, labels_layers_1M, 1155, 866, "labels,outlines,normals,frames")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_UploadAndFrame, all_307k, 640, 480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_UploadAndFrame, all_1M, 1155, 866)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
