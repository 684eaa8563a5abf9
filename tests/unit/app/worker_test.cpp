// The viewer's detection worker, without a window: stages re-run only when their inputs change, the newest request
// wins, cancellation and bad files keep the previous scene. Supervoxels come from image tiles (a PCL-free test
// builder), so the expected run counts follow from the pipeline's rules alone.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../segment/tile_builder.h"
#include "input.h"
#include "viewer/detection_worker.h"

namespace arsurf::app {
namespace {

using segment::Pipeline;

// Tiles, optionally held at a gate until it opens or the job is cancelled (to test superseding and cancelling).
class GatedTiles final : public segment::SupervoxelBuilder {
 public:
  explicit GatedTiles(std::shared_ptr<std::atomic<bool>> open) : open_(std::move(open)) {}
  std::string_view name() const override { return "gated tiles"; }
  core::Result<segment::SupervoxelGraph> build(const core::Cloud& c, const core::SupervoxelParams& p,
                                               const core::Progress& progress) const override {
    while (!open_->load()) {
      if (progress.cancelled()) return core::makeError("cancelled");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return tiles_.build(c, p, progress);
  }

 private:
  std::shared_ptr<std::atomic<bool>> open_;
  segment::testing::TileBuilder tiles_{8};
};

// Tiles behind a gate that ignores cancellation, as PCL's VCCS does inside its one extract() call: the job can
// only be abandoned, never stopped early. `inside` counts the builds waiting at the gate.
class Uninterruptible final : public segment::SupervoxelBuilder {
 public:
  Uninterruptible(std::shared_ptr<std::atomic<bool>> open, std::shared_ptr<std::atomic<int>> inside)
      : open_(std::move(open)), inside_(std::move(inside)) {}
  std::string_view name() const override { return "uninterruptible tiles"; }
  core::Result<segment::SupervoxelGraph> build(const core::Cloud& c, const core::SupervoxelParams& p,
                                               const core::Progress& progress) const override {
    progress.report("supervoxels", 0.0f);
    ++*inside_;
    while (!open_->load()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    --*inside_;
    return tiles_.build(c, p, progress);
  }

 private:
  std::shared_ptr<std::atomic<bool>> open_;
  std::shared_ptr<std::atomic<int>> inside_;
  segment::testing::TileBuilder tiles_{8};
};

// Waits (up to 60 s) until `n` builds wait at the gate.
bool waitInside(const std::atomic<int>& inside, int n) {
  for (int k = 0; k < 30000 && inside.load() != n; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return inside.load() == n;
}

DetectRequest room() {
  DetectRequest r;
  r.input = "builtin:room?width=160&height=120";
  return r;
}

DetectOutcome finish(DetectionWorker& w) {
  EXPECT_TRUE(w.waitIdle(60.0));
  auto out = w.poll();
  EXPECT_TRUE(out.has_value());
  return out ? std::move(*out) : DetectOutcome{};
}

struct WorkerTest : ::testing::Test {
  std::shared_ptr<std::atomic<bool>> gate = std::make_shared<std::atomic<bool>>(true);
  DetectionWorker worker{[g = gate] { return std::make_unique<GatedTiles>(g); }};
};

// STYLE.md's pipeline rule, seen from the viewer: μ re-runs growing and later stages only, the voxel size re-runs
// the supervoxels too, and asking again with equal values runs nothing.
TEST_F(WorkerTest, SlidersReRunOnlyTheStagesTheyAffect) {
  DetectRequest r = room();
  worker.request(r);
  DetectOutcome a = finish(worker);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.runs, (Pipeline::RunCounts{1, 1, 1, 1}));
  EXPECT_GT(a.loadMs, 0.0);

  worker.request(r);  // equal values
  DetectOutcome same = finish(worker);
  ASSERT_TRUE(same.ok);
  EXPECT_EQ(same.runs, a.runs);
  EXPECT_EQ(same.loadMs, 0.0) << "the same input is not loaded again";
  EXPECT_EQ(same.snapshot.result, a.snapshot.result) << "nothing ran, so the same snapshot";

  r.params.growing.mu = 0.5f;
  worker.request(r);
  DetectOutcome mu = finish(worker);
  ASSERT_TRUE(mu.ok);
  EXPECT_EQ(mu.runs, (Pipeline::RunCounts{1, 2, 2, 2}));
  EXPECT_EQ(mu.snapshot.supervoxels, a.snapshot.supervoxels);

  r.params.refine.mergeAngleDeg = 5.0f;
  worker.request(r);
  EXPECT_EQ(finish(worker).runs, (Pipeline::RunCounts{1, 2, 3, 3}));

  r.params.supervoxels.voxelResolution = 0.02f;
  worker.request(r);
  EXPECT_EQ(finish(worker).runs, (Pipeline::RunCounts{2, 3, 4, 4}));
}

// A new request while one runs: the running one is cancelled at its next stage boundary and only the newest is
// answered (a dragged slider must not queue work).
TEST_F(WorkerTest, NewestRequestWins) {
  gate->store(false);
  worker.request(room());
  DetectRequest newer = room();
  newer.params.growing.mu = 0.4f;
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_TRUE(worker.status().busy);
  worker.request(room());
  const std::uint64_t last = worker.request(newer);
  gate->store(true);
  DetectOutcome out = finish(worker);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_EQ(out.generation, last);
  EXPECT_FLOAT_EQ(out.request.params.growing.mu, 0.4f);
  EXPECT_EQ(out.runs.supervoxels, 1) << "the superseded jobs were cancelled before their supervoxels were made";
}

TEST_F(WorkerTest, CancelAnswersCancelledAndKeepsTheScene) {
  worker.request(room());
  DetectOutcome first = finish(worker);
  ASSERT_TRUE(first.ok);

  gate->store(false);
  DetectRequest r = room();
  r.params.supervoxels.seedResolution = 0.1f;  // needs new supervoxels: held at the gate
  worker.request(r);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  worker.cancel();
  DetectOutcome out = finish(worker);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.error, "cancelled");
  EXPECT_FALSE(worker.status().busy);
  ASSERT_TRUE(worker.waitStopped(60.0)) << "the job checks for cancellation at the gate and stops there";

  gate->store(true);
  worker.request(room());  // the previous parameters: nothing new to run
  DetectOutcome again = finish(worker);
  ASSERT_TRUE(again.ok);
  EXPECT_EQ(again.snapshot.result, first.snapshot.result) << "the cancelled update published nothing";
}

TEST_F(WorkerTest, ABadFileIsAnErrorAndThePreviousCloudStays) {
  worker.request(room());
  DetectOutcome first = finish(worker);
  ASSERT_TRUE(first.ok);

  DetectRequest bad = room();
  bad.input = "/no/such/folder/frame.pcd";
  worker.request(bad);
  DetectOutcome out = finish(worker);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("frame.pcd"), std::string::npos) << out.error;

  DetectRequest r = room();
  r.params.growing.mu = 0.3f;
  worker.request(r);
  DetectOutcome after = finish(worker);
  ASSERT_TRUE(after.ok);
  EXPECT_EQ(after.snapshot.cloud, first.snapshot.cloud);
  EXPECT_EQ(after.runs.supervoxels, 1);
}

TEST(Worker, DestroyingItWhileItWorksReturnsPromptly) {
  auto gate = std::make_shared<std::atomic<bool>>(false);  // never opens: only cancellation ends the job
  const auto t0 = std::chrono::steady_clock::now();
  {
    DetectionWorker w([gate] { return std::make_unique<GatedTiles>(gate); });
    w.request(room());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 5.0) << "closing the viewer during detection must not hang";
}

struct StuckWorkerTest : ::testing::Test {
  std::shared_ptr<std::atomic<bool>> gate = std::make_shared<std::atomic<bool>>(false);
  std::shared_ptr<std::atomic<int>> inside = std::make_shared<std::atomic<int>>(0);
  DetectionWorker::BuilderFactory factory = [g = gate, i = inside] { return std::make_unique<Uninterruptible>(g, i); };
  void TearDown() override { gate->store(true); }  // let abandoned jobs end
};

// Cancel inside a stage that ignores cancellation: the answer "cancelled" is there at once, while the job is still
// stuck, and the worker is idle. A request for the same input then waits for that job and takes over its
// pipeline: the supervoxels it was building are used, not built again.
TEST_F(StuckWorkerTest, CancelAnswersAtOnceAndTheSameInputTakesOverTheAbandonedPipeline) {
  DetectionWorker w(factory);
  w.request(room());
  ASSERT_TRUE(waitInside(*inside, 1));
  EXPECT_EQ(w.status().stage, "supervoxels");
  w.cancel();
  auto out = w.poll();  // no waiting: the answer is already there
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->error, "cancelled");
  EXPECT_FALSE(w.status().busy);
  EXPECT_TRUE(w.waitIdle(0.0));
  EXPECT_EQ(inside->load(), 1) << "the build is still at its gate: the answer did not wait for it";
  EXPECT_EQ(w.status().jobs, 1);

  DetectRequest again = room();
  again.params.growing.mu = 0.4f;
  w.request(again);
  EXPECT_TRUE(w.status().busy);
  EXPECT_EQ(w.status().stage, "waiting for the cancelled run of this input");
  gate->store(true);
  DetectOutcome after = finish(w);
  ASSERT_TRUE(after.ok) << after.error;
  EXPECT_EQ(after.runs, (Pipeline::RunCounts{1, 1, 1, 1})) << "the abandoned job's supervoxels were kept";
  EXPECT_EQ(after.loadMs, 0.0) << "and its cloud";
  EXPECT_TRUE(w.waitStopped(60.0));
}

// Another input while a job is stuck starts at once beside it; a third waits until one of the two stops, so no
// more than two large clouds are ever in memory. Only the newest is answered.
TEST_F(StuckWorkerTest, AnotherInputStartsAtOnceAndNoMoreThanTwoJobsRun) {
  DetectionWorker w(factory);
  w.request(room());
  ASSERT_TRUE(waitInside(*inside, 1));
  DetectRequest b = room();
  b.input += "&seed=2";
  w.request(b);
  ASSERT_TRUE(waitInside(*inside, 2)) << "the second input did not start beside the stuck one";
  DetectRequest c = room();
  c.input += "&seed=3";
  const std::uint64_t last = w.request(c);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(w.status().jobs, 2);
  EXPECT_EQ(inside->load(), 2);
  EXPECT_EQ(w.status().stage, "waiting for a cancelled run");
  gate->store(true);
  DetectOutcome out = finish(w);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_EQ(out.generation, last);
  EXPECT_EQ(out.request.input, c.input);
  EXPECT_TRUE(w.waitStopped(60.0));
  EXPECT_FALSE(w.poll().has_value()) << "the abandoned jobs are not answered";
}

// Closing the viewer while a job is stuck: the worker's destructor returns at once, and the job ends on its own
// thread when it can (it owns everything it uses).
TEST_F(StuckWorkerTest, DestroyingTheWorkerDoesNotWaitForAStuckJob) {
  {
    DetectionWorker w(factory);
    w.request(room());
    ASSERT_TRUE(waitInside(*inside, 1));
  }
  EXPECT_EQ(inside->load(), 1) << "the destructor returned while the job was still stuck";
  gate->store(true);
  EXPECT_TRUE(waitInside(*inside, 0));
}

// The viewer's VCCS / fast choice reaches the worker: the default worker builds with the builder the parameters
// name (it used to build with VCCS whatever they said).
TEST(Worker, TheSupervoxelMethodParameterChoosesTheBuilder) {
  DetectionWorker w;
  auto cloud = loadInput(room().input);
  ASSERT_TRUE(cloud) << cloud.error().message;
  using M = core::SupervoxelParams::Method;
  for (M m : {M::Fast, M::Vccs}) {
    DetectRequest r = room();
    r.params.supervoxels.method = m;
    w.request(r);
    DetectOutcome out = finish(w);
    ASSERT_TRUE(out.ok) << out.error;
    auto builder = m == M::Fast ? segment::makeFastBuilder() : segment::makeVccsBuilder();
    auto want = builder->build(*cloud, r.params.supervoxels, core::Progress());
    ASSERT_TRUE(want) << want.error().message;
    EXPECT_EQ(out.snapshot.supervoxels->size(), want->size()) << core::toString(m);
    EXPECT_EQ(out.snapshot.supervoxels->pointToSupervoxel, want->pointToSupervoxel) << core::toString(m);
  }
}

}  // namespace
}  // namespace arsurf::app
