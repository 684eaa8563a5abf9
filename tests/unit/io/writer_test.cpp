// Labelled PLY / PCD writers (read back through readCloud) and writeAtomically's all-or-nothing guarantee.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <stdexcept>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::io {
namespace {

namespace fs = std::filesystem;

const float kNan = std::numeric_limits<float>::quiet_NaN();

// A 3x2 organized cloud with one missing point (index 2) and colours; labels and curvatures made up per point.
core::Cloud organizedCloud() {
  core::Cloud c;
  c.width = 3;
  c.height = 2;
  c.positions = {{0, 0, 1}, {0.5f, 0, 1}, core::missingPoint(), {0, 0.5f, 1.5f}, {0.5f, 0.5f, 2}, {1, 1, 3}};
  c.colors = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {13, 14, 15}, {200, 100, 50}};
  return c;
}

core::Segmentation segmentationFor(const core::Cloud& c) {
  core::Segmentation s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    s.labels.push_back(c.isValid(i) ? static_cast<std::uint32_t>(i % 2 + 1) : 0u);
    s.curvature.push_back(c.isValid(i) ? 0.25f * static_cast<float>(i) : kNan);
  }
  return s;
}

std::vector<std::string> folderEntries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// PLY keeps valid points only, in input order, so point j of the file is the j-th valid input point.
TEST(LabelledWriters, PlyRoundTripValidPointsInOrder) {
  const auto dir = test::scratchDir("io_write_ply");
  const core::Cloud c = organizedCloud();
  const core::Segmentation s = segmentationFor(c);
  ASSERT_TRUE(writeLabelled(dir / "out.ply", c, s).ok());
  auto r = readCloud(dir / "out.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 5u);
  std::size_t j = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.isValid(i)) continue;
    EXPECT_EQ(r->positions[j], c.positions[i]) << i;
    EXPECT_EQ(r->colors.at(j), c.colors[i]) << i;
    EXPECT_EQ(r->labels.at(j), s.labels[i]) << i;
    ++j;
  }
  // The header is the documented one (docs/formats.md): binary little-endian, x y z red green blue label, the label
  // again as a float scalar field and the curvature in 1/m.
  const std::string bytes = test::readFile(dir / "out.ply");
  EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(bytes.find("element vertex 5\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                       "property uchar green\nproperty uchar blue\nproperty uint label\nproperty float scalar_label\n"
                       "property float scalar_curvature_per_m\nend_header\n"),
            std::string::npos);
  EXPECT_EQ(bytes.size(), bytes.find("end_header\n") + 11 + 5 * 27);  // 3 floats + 3 bytes + uint + 2 floats
}

// The input's normals are kept, in both formats, and read back.
TEST(LabelledWriters, BothFormatsKeepTheInputsNormals) {
  const auto dir = test::scratchDir("io_write_normals");
  core::Cloud c = organizedCloud();
  for (std::size_t i = 0; i < c.size(); ++i)
    c.normals.push_back(Eigen::Vector3f(0.0f, 0.6f, 0.8f) * (i % 2 ? 1.0f : -1.0f));
  const core::Segmentation s = segmentationFor(c);
  ASSERT_TRUE(writeLabelledPly(dir / "out.ply", c, s).ok());
  ASSERT_TRUE(writeLabelledPcd(dir / "out.pcd", c, s).ok());
  EXPECT_NE(test::readFile(dir / "out.ply").find("property float nx\nproperty float ny\nproperty float nz\n"),
            std::string::npos);
  EXPECT_NE(test::readFile(dir / "out.pcd").find("FIELDS x y z rgb normal_x normal_y normal_z label curvature_per_m\n"),
            std::string::npos);
  for (const char* file : {"out.ply", "out.pcd"}) {
    SCOPED_TRACE(file);
    auto r = readCloud(dir / file);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->normals.size(), r->size());
    std::size_t j = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c.isValid(i)) continue;
      const std::size_t k = r->organized() ? i : j++;
      EXPECT_EQ(r->normals[k], c.normals[i]) << i;
    }
  }
}

TEST(LabelledWriters, PlyWithoutColoursIsGrey) {
  const auto dir = test::scratchDir("io_write_ply_grey");
  core::Cloud c = organizedCloud();
  c.colors.clear();
  ASSERT_TRUE(writeLabelledPly(dir / "out.ply", c, segmentationFor(c)).ok());
  auto r = readCloud(dir / "out.ply");
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (const auto& col : r->colors) EXPECT_EQ(col, (core::Rgb{128, 128, 128}));  // the documented grey
}

// PCD keeps the grid: 3x2, the missing point still missing, with label 0.
TEST(LabelledWriters, PcdRoundTripKeepsGridAndNan) {
  const auto dir = test::scratchDir("io_write_pcd");
  const core::Cloud c = organizedCloud();
  core::Segmentation s = segmentationFor(c);
  s.labels[2] = 99;  // whatever the segmentation says, a missing point is written with label 0
  ASSERT_TRUE(writeLabelled(dir / "out.pcd", c, s).ok());
  auto r = readCloud(dir / "out.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->width, 3u);
  EXPECT_EQ(r->height, 2u);
  ASSERT_EQ(r->size(), 6u);
  EXPECT_FALSE(r->isValid(2));
  EXPECT_EQ(r->labels.at(2), 0u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.isValid(i)) continue;
    EXPECT_EQ(r->positions[i], c.positions[i]) << i;
    EXPECT_EQ(r->colors.at(i), c.colors[i]) << i;
    EXPECT_EQ(r->labels.at(i), s.labels[i]) << i;
  }
  const std::string bytes = test::readFile(dir / "out.pcd");
  EXPECT_NE(bytes.find("FIELDS x y z rgb label curvature_per_m\nSIZE 4 4 4 4 4 4\nTYPE F F F F U F\n"),
            std::string::npos);
  EXPECT_NE(bytes.find("DATA binary\n"), std::string::npos);
}

TEST(LabelledWriters, PcdWithoutColoursHasNoRgbField) {
  const auto dir = test::scratchDir("io_write_pcd_nocolour");
  core::Cloud c = organizedCloud();
  c.colors.clear();
  ASSERT_TRUE(writeLabelledPcd(dir / "out.pcd", c, segmentationFor(c)).ok());
  EXPECT_NE(test::readFile(dir / "out.pcd").find("FIELDS x y z label curvature_per_m\n"), std::string::npos);
  auto r = readCloud(dir / "out.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->hasColors());
  EXPECT_EQ(r->labels, segmentationFor(c).labels);
}

TEST(LabelledWriters, PcdViewpointRoundTrips) {
  const auto dir = test::scratchDir("io_write_pcd_viewpoint");
  core::Cloud c = organizedCloud();
  c.viewpoint = Eigen::Vector3f(0.5f, 1.25f, -2.0f);
  ASSERT_TRUE(writeLabelledPcd(dir / "out.pcd", c, segmentationFor(c)).ok());
  auto r = readCloud(dir / "out.pcd");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->viewpoint.has_value());
  EXPECT_EQ(*r->viewpoint, *c.viewpoint);
}

TEST(LabelledWritersErrors, SegmentationSizeMismatch) {
  const auto dir = test::scratchDir("io_write_mismatch");
  const core::Cloud c = organizedCloud();
  core::Segmentation s = segmentationFor(c);
  s.labels.pop_back();
  for (const char* file : {"out.ply", "out.pcd"}) {
    auto st = writeLabelled(dir / file, c, s);
    ASSERT_FALSE(st.ok()) << file;
    EXPECT_NE(st.error().message.find("5 labels but the cloud has 6 points"), std::string::npos) << st.error().message;
  }
  s = segmentationFor(c);
  s.curvature.clear();
  auto st = writeLabelledPcd(dir / "out.pcd", c, s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("0 curvatures"), std::string::npos) << st.error().message;
  EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(LabelledWritersErrors, UnknownExtension) {
  const auto dir = test::scratchDir("io_write_ext");
  const core::Cloud c = organizedCloud();
  auto st = writeLabelled(dir / "out.obj", c, segmentationFor(c));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("'.obj'"), std::string::npos) << st.error().message;
}

TEST(WriteAtomically, ReplacesTheFileAndLeavesNoTemporary) {
  const auto dir = test::scratchDir("io_atomic_ok");
  test::writeFile(dir / "f.txt", "old");
  auto st = writeAtomically(dir / "f.txt", [](std::ostream& os) {
    os << "new contents";
    return core::Status{};
  });
  ASSERT_TRUE(st.ok()) << st.error().message;
  EXPECT_EQ(test::readFile(dir / "f.txt"), "new contents");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"f.txt"});
}

TEST(WriteAtomically, FailingWriteLeavesTheOldFileAndNoTemporary) {
  const auto dir = test::scratchDir("io_atomic_fail");
  const std::string old = std::string("old\0bytes\n", 10);
  test::writeFile(dir / "f.pcd", old);
  auto st = writeAtomically(dir / "f.pcd", [](std::ostream& os) -> core::Status {
    os << "half a file";
    return core::makeError("f.pcd: made-up failure half way");
  });
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "f.pcd: made-up failure half way");
  EXPECT_EQ(test::readFile(dir / "f.pcd"), old);
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"f.pcd"});
}

TEST(WriteAtomically, ThrowingWriteIsAnErrorNotAnException) {
  const auto dir = test::scratchDir("io_atomic_throw");
  test::writeFile(dir / "f.pcd", "old");
  auto st = writeAtomically(dir / "f.pcd", [](std::ostream&) -> core::Status { throw std::runtime_error("boom"); });
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("boom"), std::string::npos) << st.error().message;
  EXPECT_EQ(test::readFile(dir / "f.pcd"), "old");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"f.pcd"});
}

TEST(WriteAtomically, MissingFolderIsAnError) {
  const auto dir = test::scratchDir("io_atomic_nofolder");
  const core::Cloud c = organizedCloud();
  auto st = writeLabelledPcd(dir / "absent" / "out.pcd", c, segmentationFor(c));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("does not exist"), std::string::npos) << st.error().message;
  EXPECT_TRUE(folderEntries(dir).empty());
}

// Renaming a file over a directory fails: the directory and its contents stay, and the temporary is removed.
TEST(WriteAtomically, TargetIsADirectory) {
  const auto dir = test::scratchDir("io_atomic_dir");
  fs::create_directory(dir / "out.ply");
  test::writeFile(dir / "out.ply" / "keep.txt", "keep");
  const core::Cloud c = organizedCloud();
  auto st = writeLabelledPly(dir / "out.ply", c, segmentationFor(c));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(test::readFile(dir / "out.ply" / "keep.txt"), "keep");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"out.ply"});
}

// ---- OutputSet: the outputs of one command, all or nothing ---------------------------------------------------

Writer text(const std::string& t) { return textWriter(t); }

// A writer that fails, as a full disk or a bad value would.
Writer failing() {
  return [](std::ostream& os, const std::string& name) -> core::Status {
    os << "half";
    return core::makeError(name + ": made-up failure");
  };
}

TEST(OutputSet, WritesEveryOutputOnlyWhenAllWereWritten) {
  const auto dir = test::scratchDir("io_outputs_all");
  test::writeFile(dir / "a.json", "old a");
  {
    OutputSet out;
    ASSERT_TRUE(out.claim(dir / "a.json").ok());
    ASSERT_TRUE(out.claim(dir / "b.ply").ok());
    ASSERT_TRUE(out.write(dir / "a.json", text("new a")).ok());
    EXPECT_FALSE(out.write(dir / "b.ply", failing()).ok());
    // No commit: the run failed. The first output must not have been moved into place.
  }
  EXPECT_EQ(test::readFile(dir / "a.json"), "old a");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"a.json"}) << "no temporary file left, no b.ply";
  OutputSet out;
  ASSERT_TRUE(out.claim(dir / "a.json").ok());
  ASSERT_TRUE(out.claim(dir / "b.ply").ok());
  ASSERT_TRUE(out.write(dir / "a.json", text("new a")).ok());
  ASSERT_TRUE(out.write(dir / "b.ply", text("b")).ok());
  ASSERT_TRUE(out.commit().ok());
  EXPECT_EQ(test::readFile(dir / "a.json"), "new a");
  EXPECT_EQ(test::readFile(dir / "b.ply"), "b");
  EXPECT_EQ(folderEntries(dir), (std::vector<std::string>{"a.json", "b.ply"}));
}

// Claiming checks each output before any work: a folder that does not exist, a directory, the same file twice.
TEST(OutputSet, ClaimRefusesWhatCannotBeWrittenBeforeAnyWork) {
  const auto dir = test::scratchDir("io_outputs_claim");
  fs::create_directory(dir / "folder.json");
  OutputSet out;
  auto missing = out.claim(dir / "absent" / "x.ply");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("does not exist"), std::string::npos) << missing.error().message;
  auto folder = out.claim(dir / "folder.json");
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("is a directory"), std::string::npos) << folder.error().message;
  ASSERT_TRUE(out.claim(dir / "x.ply").ok());
  auto twice = out.claim(dir / "." / "x.ply");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("two outputs"), std::string::npos) << twice.error().message;
  EXPECT_TRUE(out.claim("").ok()) << "an optional output not asked for";
}

// A name of 250 characters (NAME_MAX is 255): the temporary file's own name must fit too.
TEST(OutputSet, ALongFileNameIsWritten) {
  const auto dir = test::scratchDir("io_outputs_long");
  const std::string name = std::string(245, 'n') + ".json";
  ASSERT_TRUE(writeTextAtomically(dir / name, "{}").ok());
  EXPECT_EQ(test::readFile(dir / name), "{}");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{name});
}

// A target that is not a regular file is written through, never renamed over: as root, renaming over /dev/null
// would replace the system's /dev/null with a regular file.
TEST(OutputSet, ACharacterDeviceIsWrittenThroughNotReplaced) {
  const auto dir = test::scratchDir("io_outputs_dev");
  fs::create_symlink("/dev/null", dir / "sink.json");
  ASSERT_TRUE(writeTextAtomically(dir / "sink.json", "{}").ok());
  EXPECT_TRUE(fs::is_symlink(dir / "sink.json")) << "the link stays a link";
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  ASSERT_TRUE(writeTextAtomically("/dev/null", "{}").ok());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"sink.json"});
}

// A symbolic link to a regular file: the file it points to is replaced, the link stays.
TEST(OutputSet, ALinkToAFileReplacesTheFileAndKeepsTheLink) {
  const auto dir = test::scratchDir("io_outputs_link");
  fs::create_directory(dir / "real");
  test::writeFile(dir / "real" / "out.json", "old");
  fs::create_symlink("real/out.json", dir / "out.json");
  ASSERT_TRUE(writeTextAtomically(dir / "out.json", "new").ok());
  EXPECT_TRUE(fs::is_symlink(dir / "out.json"));
  EXPECT_EQ(test::readFile(dir / "real" / "out.json"), "new");
  EXPECT_EQ(folderEntries(dir / "real"), std::vector<std::string>{"out.json"});
}

// A FIFO nothing reads is refused at once (opening it for writing would wait for a reader for ever); one with a
// reader is written through.
TEST(OutputSet, AFifoWithoutAReaderIsRefusedAtOnce) {
  const auto dir = test::scratchDir("io_outputs_fifo");
  const fs::path fifo = dir / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto st = writeTextAtomically(fifo, "{}");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("FIFO"), std::string::npos) << st.error().message;
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  ASSERT_TRUE(writeTextAtomically(fifo, "{\"a\":1}").ok());
  char buf[16] = {};
  EXPECT_EQ(::read(reader, buf, sizeof buf), 7);
  EXPECT_EQ(std::string(buf), "{\"a\":1}");
  ::close(reader);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// A full disk (here: the file size limit, with SIGXFSZ ignored, fails the write as ENOSPC would): an error that
// says so, the old file kept, no temporary left.
TEST(OutputSet, AWriteThatFailsOnTheDiskLeavesTheOldFile) {
  const auto dir = test::scratchDir("io_outputs_full");
  test::writeFile(dir / "big.ply", "old");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    auto st = writeTextAtomically(dir / "big.ply", std::string(1 << 20, 'x'));
    std::_Exit(!st.ok() && st.error().message.find("big.ply: writing failed") != std::string::npos ? 0 : 3);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the failed write is an error naming the file";
  EXPECT_EQ(test::readFile(dir / "big.ply"), "old");
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"big.ply"});
}

}  // namespace
}  // namespace arsurf::io
