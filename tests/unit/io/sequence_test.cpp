// Sequences: a recording played back as written, the folder layouts openSequence reads, frame times, and errors.
#include <gtest/gtest.h>

#include <cmath>

#include "arsurf/io/sequence.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::io {
namespace {

namespace fs = std::filesystem;
using test::writeFile;

// A small organized frame: a plane at depth z with one missing pixel, coloured by `shade`.
core::Cloud frame(float z, std::uint8_t shade) {
  core::Cloud c;
  c.width = 4;
  c.height = 3;
  for (std::uint32_t v = 0; v < c.height; ++v)
    for (std::uint32_t u = 0; u < c.width; ++u) {
      c.positions.push_back(u == 1 && v == 1 ? core::missingPoint() : Eigen::Vector3f(0.01f * u, 0.01f * v, z));
      c.colors.push_back({shade, std::uint8_t(shade / 2), 7});
    }
  c.intrinsics = core::Intrinsics{500.0, 501.0, 1.5, 1.0};
  c.up = Eigen::Vector3f(0.1f, -0.9f, 0.3f).normalized();  // a camera tilted as the built-in room's is
  return c;
}

// 16-bit PGM depth (big-endian samples, as Netpbm says), w × h millimetres all `mm`.
void writeDepthPgm(const fs::path& p, std::uint32_t w, std::uint32_t h, std::uint16_t mm) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n65535\n";
  for (std::uint32_t i = 0; i < w * h; ++i) s.push_back(char(mm >> 8)), s.push_back(char(mm & 0xFF));
  writeFile(p, s);
}

TEST(Stamps, RoundTripPclRecorderNames) {
  // PCL's test grabber frame frame_20121214T142255.814212.pcd: 2012-12-14 14:22:55.814212 UTC.
  const double t = stampSeconds("frame_20121214T142255.814212.pcd");
  // 2012-12-14 is day 15,688 after 1970-01-01 (date arithmetic: 42 years with 10 leap days, plus 348 days).
  EXPECT_NEAR(t, 15688.0 * 86400.0 + 14 * 3600 + 22 * 60 + 55.814212, 1e-5);
  EXPECT_EQ(formatStamp(t), "20121214T142255.814212");
  EXPECT_LT(stampSeconds("frame_000012.pcd"), 0.0);
  EXPECT_LT(stampSeconds("x_20121314T142255.pcd"), 0.0);  // month 13
}

TEST(Sequence, ARecordingPlaysBackAsWrittenWithItsTimesAndCamera) {
  const auto dir = test::scratchDir("seq_record");
  auto rec = SequenceRecorder::create(dir / "take");
  ASSERT_TRUE(rec) << rec.error().message;
  const double times[] = {0.0, 1.0 / 30, 2.0 / 30, 3.5 / 30};  // a late frame: times, not a fixed rate
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(rec->write(frame(1.0f + 0.5f * k, std::uint8_t(40 * k)), times[k]));
  EXPECT_EQ(rec->written(), 4u);

  auto seq = openSequence(dir / "take");
  ASSERT_TRUE(seq) << seq.error().message;
  ASSERT_EQ(seq->size(), 4u);
  EXPECT_TRUE(seq->timed());
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(seq->frame(k).time, times[k], 2e-6) << k;  // microsecond stamps
    auto c = seq->load(k);
    ASSERT_TRUE(c) << c.error().message;
    const core::Cloud want = frame(1.0f + 0.5f * k, std::uint8_t(40 * k));
    ASSERT_EQ(c->width, want.width);
    ASSERT_EQ(c->height, want.height);
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(c->isValid(i), want.isValid(i)) << k << " " << i;
      if (want.isValid(i)) {
        EXPECT_EQ(c->positions[i], want.positions[i]);
      }
      EXPECT_EQ(c->colors[i], want.colors[i]);
    }
    ASSERT_TRUE(c->intrinsics.has_value());  // from the intrinsics.json the recorder wrote
    EXPECT_EQ(*c->intrinsics, *want.intrinsics);
    ASSERT_TRUE(c->up.has_value());  // from the frame's "# arsurf up" comment: the walk's gravity, frame by frame
    EXPECT_LT((*c->up - *want.up).norm(), 1e-6f);
  }
  // 3 intervals over 3.5/30 s.
  EXPECT_NEAR(seq->frameRate(), 3.0 / (3.5 / 30), 1e-3);
}

TEST(Sequence, OnlyAUnitUpCommentGivesTheCloudAnUp) {
  const auto dir = test::scratchDir("seq_up");
  ASSERT_TRUE(writeCloudPcd(dir / "a.pcd", frame(1.0f, 1)));
  std::string bytes = test::readFile(dir / "a.pcd");
  const std::size_t at = bytes.find("# arsurf up ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = bytes.find('\n', at);
  writeFile(dir / "b.pcd", bytes.substr(0, at) + "# arsurf up 0 2 0" + bytes.substr(end));  // not unit: ignored
  writeFile(dir / "c.pcd", bytes.substr(0, at) + "# a comment" + bytes.substr(end));
  auto a = readCloud(dir / "a.pcd"), b = readCloud(dir / "b.pcd"), c = readCloud(dir / "c.pcd");
  ASSERT_TRUE(a && b && c);
  EXPECT_TRUE(a->up.has_value());
  EXPECT_FALSE(b->up.has_value());
  EXPECT_FALSE(c->up.has_value());
}

TEST(Sequence, ARecorderRefusesAFolderThatHoldsFramesOrAFile) {
  const auto dir = test::scratchDir("seq_refuse");
  writeFile(dir / "frame_0.pcd", "x");
  auto r = SequenceRecorder::create(dir);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("already holds frames"), std::string::npos) << r.error().message;
  writeFile(dir / "file", "x");
  auto f = SequenceRecorder::create(dir / "file");
  ASSERT_FALSE(f);
  EXPECT_NE(f.error().message.find("is a file"), std::string::npos) << f.error().message;
}

// "f<k>.pcd" (appended piece by piece: GCC 12 warns, wrongly, on "f" + std::to_string(k) + ".pcd").
std::string frameName(int k) {
  std::string s = "f";
  s += std::to_string(k);
  s += ".pcd";
  return s;
}

TEST(Sequence, UntimedFramesPlayInNameOrderAtTheGivenRate) {
  const auto dir = test::scratchDir("seq_untimed");
  // Written out of order: the sequence follows the names, as PCL's PCDGrabber plays a sorted list.
  for (int k : {2, 0, 1}) ASSERT_TRUE(writeCloudPcd(dir / frameName(k), frame(1.0f + k, 9)));
  auto seq = openSequence(dir, {}, 15.0);
  ASSERT_TRUE(seq) << seq.error().message;
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_FALSE(seq->timed());
  EXPECT_DOUBLE_EQ(seq->frameRate(), 15.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(seq->frame(k).name, frameName(k));
    EXPECT_DOUBLE_EQ(seq->frame(k).time, k / 15.0);
    auto c = seq->load(k);
    ASSERT_TRUE(c);
    EXPECT_FLOAT_EQ(c->positions[0].z(), 1.0f + k);
    EXPECT_FALSE(c->intrinsics.has_value());  // no intrinsics.json here
  }
}

TEST(Sequence, RedwoodAndTumAssociationFilesPairDepthWithColour) {
  const auto dir = test::scratchDir("seq_assoc");
  fs::create_directories(dir / "redwood/depth");
  fs::create_directories(dir / "redwood/color");
  for (int k = 0; k < 2; ++k) {
    writeDepthPgm(dir / "redwood/depth" / (std::to_string(k) + ".pgm"), 4, 3, std::uint16_t(1000 + 500 * k));
    writeFile(dir / "redwood/color" / (std::to_string(k) + ".ppm"), "P6\n4 3\n255\n" + std::string(36, char(k ? 200 : 100)));
  }
  writeFile(dir / "redwood/rgbd.match", "depth/0.pgm color/0.ppm\ndepth/1.pgm color/1.ppm\n");
  // Open3D's intrinsics JSON (column-major 3x3), as in the Redwood folders.
  writeFile(dir / "redwood/camera.json",
            R"({"width": 4, "height": 3, "intrinsic_matrix": [400, 0, 0, 0, 410, 0, 1.5, 1.0, 1]})");
  auto rw = openSequence(dir / "redwood");
  ASSERT_TRUE(rw) << rw.error().message;
  ASSERT_EQ(rw->size(), 2u);
  EXPECT_FALSE(rw->timed());
  EXPECT_EQ(rw->frame(1).name, "depth/1.pgm");
  auto c = rw->load(1);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(c->positions[0].z(), 1.5f, 1e-6);  // 1500 mm
  ASSERT_TRUE(c->intrinsics.has_value());
  EXPECT_DOUBLE_EQ(c->intrinsics->fx, 400.0);
  ASSERT_TRUE(c->hasColors());
  EXPECT_EQ(c->colors[0].r, 200);  // frame 1's colour image, not frame 0's

  // TUM: "t_rgb rgb t_depth depth", timed by the depth's times.
  fs::create_directories(dir / "tum");
  fs::copy(dir / "redwood/depth", dir / "tum/depth");
  fs::copy(dir / "redwood/color", dir / "tum/rgb");
  writeFile(dir / "tum/associations.txt",
            "# timestamp rgb timestamp depth\n100.00 rgb/0.ppm 100.01 depth/0.pgm\n100.05 rgb/1.ppm 100.06 depth/1.pgm\n");
  auto tum = openSequence(dir / "tum");
  ASSERT_TRUE(tum) << tum.error().message;
  EXPECT_TRUE(tum->timed());
  EXPECT_NEAR(tum->frame(1).time, 0.05, 1e-9);
  EXPECT_NEAR(tum->frameRate(), 20.0, 1e-6);
}

TEST(Sequence, BadFoldersAndFramesSayWhatIsWrong) {
  const auto dir = test::scratchDir("seq_bad");
  auto missing = openSequence(dir / "nope");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("no such folder"), std::string::npos) << missing.error().message;
  auto empty = openSequence(dir);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("no frames"), std::string::npos) << empty.error().message;
  auto rate = openSequence(dir, {}, 0.0);
  ASSERT_FALSE(rate);
  EXPECT_NE(rate.error().message.find("frame rate"), std::string::npos) << rate.error().message;

  fs::create_directories(dir / "assoc");
  writeFile(dir / "assoc/rgbd.match", "depth/0.pgm color/0.ppm\njust-one-token\n");
  auto line = openSequence(dir / "assoc");
  ASSERT_FALSE(line);
  EXPECT_NE(line.error().message.find("line 2"), std::string::npos) << line.error().message;

  // A truncated frame opens (the folder is fine) but fails to load, naming the sequence and the frame.
  fs::create_directories(dir / "trunc");
  ASSERT_TRUE(writeCloudPcd(dir / "trunc/a.pcd", frame(1.0f, 1)));
  const std::string whole = test::readFile(dir / "trunc/a.pcd");
  writeFile(dir / "trunc/b.pcd", whole.substr(0, whole.size() - 20));
  auto seq = openSequence(dir / "trunc");
  ASSERT_TRUE(seq) << seq.error().message;
  EXPECT_TRUE(seq->load(0));
  auto broken = seq->load(1);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("b.pcd"), std::string::npos) << broken.error().message;
}

}  // namespace
}  // namespace arsurf::io
