// The method catalogue and the arsurf pipeline as a benchmarked method (no PCL here: see pcl_methods.cpp).
#include "bench_method.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "arsurf/segment/boundary.h"
#include "arsurf/segment/pipeline.h"

namespace arsurf::bench {
namespace {

class Ours final : public Method {
 public:
  Ours(core::SupervoxelParams::Method supervoxels, int threads) {
    params_.supervoxels.method = supervoxels;
    params_.describe.threads = threads;
  }

  core::Status prepare(const core::Cloud& cloud) override {
    cloud_ = &cloud;
    return {};
  }

  core::Result<MethodRun> run() override {
    // detectSurfaces builds a fresh Pipeline, so nothing is cached from an earlier repeat.
    auto seg = segment::detectSurfaces(*cloud_, params_);
    if (!seg) return seg.error();
    MethodRun out;
    for (const auto& t : seg->timings) out.stages.push_back({t.stage, t.ms});
    out.segments = static_cast<std::uint32_t>(seg->surfaces.size());
    std::size_t planes = 0;
    for (const auto& s : seg->surfaces) planes += s.type == core::SurfaceType::Plane ? 1 : 0;
    char typing[64];
    std::snprintf(typing, sizeof typing, "; of the description, fits and kinds %.2f ms", seg->stats.typingMs);
    out.note = std::to_string(seg->stats.supervoxels) + " supervoxels, " + std::to_string(seg->stats.seeds) +
               " seeds, " + std::to_string(planes) + " planes + " + std::to_string(seg->surfaces.size() - planes) +
               " curved" + typing;
    out.labels = std::move(seg->labels);
    return out;
  }

  // What a viewer user waits for after moving the μ slider: the pipeline re-runs growing and refinement on the
  // cached supervoxels (and the description, which turns the result into per-point labels). Median of 21 changes
  // between μ = 0.2 and 0.3. Then what the planes' boundaries cost when asked (segment::outlinePlanes, which
  // detect, render and the viewer call and the detection does not): median of 21 tracings.
  std::string afterRuns() override {
    segment::Pipeline p;
    p.setCloud(std::shared_ptr<const core::Cloud>(std::shared_ptr<const core::Cloud>(), cloud_));
    p.setParams(params_);
    if (!p.update()) return {};
    std::vector<double> relabel, describe;
    for (int i = 0; i < 21; ++i) {
      core::DetectParams q = params_;
      q.growing.mu = i % 2 ? 0.2f : 0.3f;
      p.setParams(q);
      if (!p.update()) return {};
      double ms = 0.0;
      for (const auto& t : p.result()->timings) {
        if (t.stage == "growing" || t.stage == "refinement") ms += t.ms;
        if (t.stage == "description") describe.push_back(t.ms);
      }
      relabel.push_back(ms);
    }
    std::vector<double> outline;
    for (int i = 0; i < 21; ++i) {
      core::Segmentation seg = *p.result();
      const auto t0 = std::chrono::steady_clock::now();
      segment::outlinePlanes(*cloud_, seg);
      outline.push_back(msSince(t0));
    }
    std::sort(relabel.begin(), relabel.end());
    std::sort(describe.begin(), describe.end());
    std::sort(outline.begin(), outline.end());
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "after a μ change: growing + refinement %.2f ms, description %.2f ms; boundaries when asked %.2f ms",
                  relabel[relabel.size() / 2], describe[describe.size() / 2], outline[outline.size() / 2]);
    return buf;
  }

 private:
  core::DetectParams params_;
  const core::Cloud* cloud_ = nullptr;
};

}  // namespace

const std::vector<MethodInfo>& methodCatalogue() {
  static const std::vector<MethodInfo> kMethods = {
      {"ours", "ours (VCCS)", false},
      {"fast", "ours (fast)", true},
      {"fast2", "ours (fast, 2 thr)", true},
      {"lccp", "VCCS+LCCP", false},
      {"omps", "OrganizedMultiPlane", true},
      {"rg", "RegionGrowing", false},
  };
  return kMethods;
}

const MethodInfo* findMethod(std::string_view key) {
  for (const auto& m : methodCatalogue())
    if (m.key == key) return &m;
  return nullptr;
}

std::unique_ptr<Method> makeOurs(core::SupervoxelParams::Method supervoxels, int threads) {
  return std::make_unique<Ours>(supervoxels, threads);
}

std::unique_ptr<Method> makeMethod(std::string_view key) {
  if (key == "ours") return makeOurs(core::SupervoxelParams::Method::Vccs, 1);
  if (key == "fast") return makeOurs(core::SupervoxelParams::Method::Fast, 1);
  if (key == "fast2") return makeOurs(core::SupervoxelParams::Method::Fast, 2);
  if (key == "lccp") return makeVccsLccp(core::DetectParams{}.supervoxels);
  if (key == "omps") return makeOrganizedMultiPlane();
  if (key == "rg") return makeRegionGrowing();
  return nullptr;
}

}  // namespace arsurf::bench
