// arsurf_nav_bench: the navigation's costs, each beside the peer that does the same job, on the same data in the
// same process (Google Benchmark; not a test).
//   - per 640×480 frame (builtin:room; PCL's office1 when ../shared/data is there): our Szudzik-hashed voxelization
//     against PCL's VoxelGrid filter, and our randomized Hough normals per voxel against PCL's PCA
//     NormalEstimation at the same voxels over the same neighbourhood (a radius of 2.5 voxels, single-threaded);
//   - on a walkable graph of over 100k voxels (a 17 × 17 m floor with 60 boxes on it): D* Lite re-planning after a
//     tower is put on the path against A* planning from scratch on the same graph with the same tower.
// After the runs it prints each pair's ratio.
//   build/tests/bench/arsurf_nav_bench [--data DIR] [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "arsurf/core/rng.h"
#include "arsurf/io/cloud_io.h"
#include "arsurf/nav/navigation.h"
#include "arsurf/scene/builtin.h"

namespace {

using namespace arsurf;

std::string dataDir() {
  if (const char* d = std::getenv("ARSURF_DATA")) return d;
  return ARSURF_DATA_DIR_DEFAULT;
}

// The frames, loaded once; a missing data file is skipped with a message.
const core::Cloud* frame(const std::string& name) {
  static std::map<std::string, std::unique_ptr<core::Cloud>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  std::unique_ptr<core::Cloud> c;
  if (name == "room") {
    auto s = scene::makeBuiltin("room");
    if (s) c = std::make_unique<core::Cloud>(std::move(s->cloud));
  } else {
    auto r = io::readCloud(std::filesystem::path(dataDir()) / "organized/pcl" / (name + ".pcd"));
    if (r) c = std::make_unique<core::Cloud>(std::move(r.value()));
  }
  return cache.emplace(name, std::move(c)).first->second.get();
}

constexpr float kVoxel = 0.05f;

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const core::Cloud& c) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.isValid(i)) out->push_back({c.positions[i].x(), c.positions[i].y(), c.positions[i].z()});
  return out;
}

void BM_Voxelize(benchmark::State& state, const std::string& name) {
  const core::Cloud* c = frame(name);
  if (!c) return state.SkipWithError(("no " + name + " frame (set ARSURF_DATA)").c_str());
  for (auto _ : state) benchmark::DoNotOptimize(nav::voxelize(*c, kVoxel));
  state.counters["voxels"] = double(nav::voxelize(*c, kVoxel)->size());
}

void BM_PclVoxelGrid(benchmark::State& state, const std::string& name) {
  const core::Cloud* c = frame(name);
  if (!c) return state.SkipWithError(("no " + name + " frame (set ARSURF_DATA)").c_str());
  const auto in = toPcl(*c);
  pcl::PointCloud<pcl::PointXYZ> out;
  for (auto _ : state) {
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(in);
    vg.setLeafSize(kVoxel, kVoxel, kVoxel);
    vg.filter(out);
    benchmark::DoNotOptimize(out.size());
  }
  state.counters["voxels"] = double(out.size());
}

void BM_HoughNormals(benchmark::State& state, const std::string& name) {
  const core::Cloud* c = frame(name);
  if (!c) return state.SkipWithError(("no " + name + " frame (set ARSURF_DATA)").c_str());
  const auto grid = nav::voxelize(*c, kVoxel);
  for (auto _ : state) benchmark::DoNotOptimize(nav::houghNormals(*c, *grid, nav::HoughParams{}, c->sensorOrigin()));
  state.counters["voxels"] = double(grid->size());
}

// PCL's PCA normals at the same voxels (their centroids), from the full cloud within 2.5 voxels: the neighbourhood
// our Hough normals draw from (the 5 × 5 × 5 block), so both give one normal per voxel from the same points.
void BM_PclPcaNormals(benchmark::State& state, const std::string& name) {
  const core::Cloud* c = frame(name);
  if (!c) return state.SkipWithError(("no " + name + " frame (set ARSURF_DATA)").c_str());
  const auto grid = nav::voxelize(*c, kVoxel);
  auto surface = toPcl(*c);
  auto centres = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (std::uint32_t v = 0; v < grid->size(); ++v) {
    Eigen::Vector3f m = Eigen::Vector3f::Zero();
    for (std::uint32_t k = grid->start[v]; k < grid->start[v + 1]; ++k) m += c->positions[grid->points[k]];
    m /= float(grid->count(v));
    centres->push_back({m.x(), m.y(), m.z()});
  }
  pcl::PointCloud<pcl::Normal> normals;
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(centres);
    ne.setSearchSurface(surface);
    ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setRadiusSearch(2.5 * double(kVoxel));
    ne.compute(normals);
    benchmark::DoNotOptimize(normals.size());
  }
  state.counters["voxels"] = double(centres->size());
}

// A 17 × 17 m floor (1.25 cm point spacing: 16 points per voxel; 2 mm noise) with 60 boxes, 0.4 m cubes, at seeded random places.
struct BigFloor {
  nav::NavMap map;
  std::uint32_t start = 0, goal = 0;
  nav::Path path;  // the open path, start to goal
};
const BigFloor& bigFloor() {
  static const BigFloor f = [] {
    BigFloor b;
    core::Cloud c;
    core::Rng rng(3);
    auto add = [&](const Eigen::Vector3f& p) { c.positions.push_back(p); };
    const float side = 17.0f, step = 0.0125f;
    for (float x = 0; x <= side; x += step)
      for (float y = 0; y <= side; y += step) add({x, y, 0.002f * float(rng.normal())});
    for (int k = 0; k < 60; ++k) {
      const float x0 = float(rng.uniform(1.0, double(side) - 1.5)), y0 = float(rng.uniform(1.0, double(side) - 1.5));
      for (float u = 0; u <= 0.4f; u += step)
        for (float w = 0; w <= 0.4f; w += step) {
          add({x0 + u, y0 + w, 0.4f});
          add({x0 + u, y0, w}), add({x0 + u, y0 + 0.4f, w}), add({x0, y0 + u, w}), add({x0 + 0.4f, y0 + u, w});
        }
    }
    c.width = static_cast<std::uint32_t>(c.size());
    c.up = Eigen::Vector3f::UnitZ();
    auto m = nav::buildNavMap(c, nullptr, nav::NavParams{});
    if (!m) std::exit(1);
    b.map = std::move(m.value());
    b.start = *b.map.nearestNode({0.5f, 0.5f, 0.0f}, 0.3f);
    b.goal = *b.map.nearestNode({side - 0.5f, side - 0.5f, 0.0f}, 0.3f);
    b.path = *nav::aStar(b.map.graph, b.start, b.goal);
    std::fprintf(stderr, "big floor: %zu walkable voxels, path %.1f m\n", b.map.graph.nodes(), b.path.lengthM);
    return b;
  }();
  return f;
}

// The tower of the benchmark: 25 cm radius, on the open path at a fraction `at` of its nodes.
std::vector<std::uint32_t> towerNodes(const BigFloor& f, double at) {
  const std::uint32_t n = f.path.nodes[static_cast<std::size_t>(at * double(f.path.nodes.size() - 1))];
  return nav::nodesBlockedBy(f.map, {f.map.graph.position[n], 0.25f});
}

void BM_AStarFromScratch(benchmark::State& state) {
  const BigFloor& f = bigFloor();
  std::vector<std::uint8_t> blocked(f.map.graph.nodes(), 0);
  for (std::uint32_t n : towerNodes(f, 0.5)) blocked[n] = 1;
  for (auto _ : state) benchmark::DoNotOptimize(nav::aStar(f.map.graph, f.start, f.goal, blocked));
  state.counters["nodes"] = double(f.map.graph.nodes());
}

// The agent has walked a tenth of the way; a tower lands on the path halfway: move, block, re-plan. Each iteration
// starts from a planner that has planned the open path (prepared outside the timing).
void BM_DStarLiteReplan(benchmark::State& state) {
  const BigFloor& f = bigFloor();
  const auto tower = towerNodes(f, 0.5);
  const std::uint32_t walked = f.path.nodes[f.path.nodes.size() / 10];
  for (auto _ : state) {
    state.PauseTiming();
    auto planner = std::make_unique<nav::DStarLite>(f.map.graph, f.start, f.goal);
    planner->plan();
    state.ResumeTiming();
    planner->setStart(walked);
    for (std::uint32_t n : tower) planner->setBlocked(n, true);
    benchmark::DoNotOptimize(planner->plan());
    state.PauseTiming();
    planner.reset();
    state.ResumeTiming();
  }
  state.counters["nodes"] = double(f.map.graph.nodes());
}

// Collects each run's time per iteration, for the ratios printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (!r.error_occurred) ms[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

BENCHMARK_CAPTURE(BM_Voxelize, room, std::string("room"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PclVoxelGrid, room, std::string("room"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_HoughNormals, room, std::string("room"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PclPcaNormals, room, std::string("room"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Voxelize, office1, std::string("office1"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PclVoxelGrid, office1, std::string("office1"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_HoughNormals, office1, std::string("office1"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PclPcaNormals, office1, std::string("office1"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AStarFromScratch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DStarLiteReplan)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto ratio = [&](const std::string& ours, const std::string& theirs, const char* what) {
    const auto a = reporter.ms.find(ours), b = reporter.ms.find(theirs);
    if (a == reporter.ms.end() || b == reporter.ms.end() || a->second <= 0.0) return;
    std::printf("%-44s %6.2f× (%s %.2f ms, %s %.2f ms)\n", what, b->second / a->second, theirs.c_str(), b->second,
                ours.c_str(), a->second);
  };
  for (const char* f : {"room", "office1"}) {
    const std::string s = f;
    ratio("BM_Voxelize/" + s + "/real_time", "BM_PclVoxelGrid/" + s + "/real_time",
          ("voxelize vs PCL VoxelGrid, " + s).c_str());
    ratio("BM_HoughNormals/" + s + "/real_time", "BM_PclPcaNormals/" + s + "/real_time",
          ("Hough normals vs PCL PCA normals, " + s).c_str());
  }
  ratio("BM_DStarLiteReplan/real_time", "BM_AStarFromScratch/real_time", "D* Lite re-plan vs A* from scratch");
  benchmark::Shutdown();
  return 0;
}
