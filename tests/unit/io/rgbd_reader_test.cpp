// readRgbd / readCloud on depth images: PGM, PNG and TIFF decoding, back-projection, intrinsics sources, errors.
#include <gtest/gtest.h>
#include <png.h>
#include <tiffio.h>

#include <cmath>

#include "arsurf/io/cloud_io.h"
#include "arsurf_test/data.h"
#include "io_fixtures.h"

namespace arsurf::io {
namespace {

using test::writeFile;

// A 3x2 depth frame in millimetres; 0 = no measurement.
const std::uint32_t kW = 3, kH = 2;
const std::uint16_t kDepth[kW * kH] = {1000, 0, 2000, 1500, 65535, 500};

void writePgm16(const std::filesystem::path& p, const std::uint16_t* px, std::uint32_t w, std::uint32_t h) {
  std::string s = "P5\n# comment\n" + std::to_string(w) + " " + std::to_string(h) + "\n65535\n";
  for (std::uint32_t i = 0; i < w * h; ++i) {
    s.push_back(static_cast<char>(px[i] >> 8));  // Netpbm samples are big-endian
    s.push_back(static_cast<char>(px[i] & 0xFF));
  }
  writeFile(p, s);
}

void writePng16(const std::filesystem::path& p, const std::uint16_t* px, std::uint32_t w, std::uint32_t h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = PNG_FORMAT_LINEAR_Y;  // 16-bit grey, written as is
  ASSERT_TRUE(png_image_write_to_file(&img, p.c_str(), 0, px, 0, nullptr)) << img.message;
}

// A TIFF, PackBits-compressed as PCL's grabber writes them: 16-bit grey when `rgb` is null, else 8-bit RGB.
void writeTiff(const std::filesystem::path& p, const std::uint16_t* depth, const std::uint8_t* rgb, std::uint32_t w,
               std::uint32_t h) {
  TIFF* t = TIFFOpen(p.c_str(), "w");
  ASSERT_NE(t, nullptr);
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, rgb ? 8 : 16);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, rgb ? 3 : 1);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, rgb ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_PACKBITS);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 1);
  for (std::uint32_t v = 0; v < h; ++v) {
    void* row = rgb ? static_cast<void*>(const_cast<std::uint8_t*>(rgb + 3 * w * v))
                    : static_cast<void*>(const_cast<std::uint16_t*>(depth + w * v));
    ASSERT_GE(TIFFWriteScanline(t, row, v, 0), 0);
  }
  TIFFClose(t);
}

// Checks `c` against the pinhole model x = (u - cx) z / fx, y = (v - cy) z / fy, z = raw * scale.
void expectBackProjected(const core::Cloud& c, const core::Intrinsics& k, double scale) {
  ASSERT_EQ(c.width, kW);
  ASSERT_EQ(c.height, kH);
  ASSERT_EQ(c.size(), std::size_t{kW * kH});
  for (std::uint32_t v = 0; v < kH; ++v)
    for (std::uint32_t u = 0; u < kW; ++u) {
      const std::size_t i = v * kW + u;
      if (kDepth[i] == 0) {
        EXPECT_FALSE(c.isValid(i)) << i;
        EXPECT_TRUE(std::isnan(c.positions[i].y()) && std::isnan(c.positions[i].z())) << i;
        continue;
      }
      const double z = kDepth[i] * scale;
      EXPECT_NEAR(c.positions[i].z(), z, 1e-6 * z) << i;
      EXPECT_NEAR(c.positions[i].x(), (u - k.cx) * z / k.fx, 1e-6) << i;
      EXPECT_NEAR(c.positions[i].y(), (v - k.cy) * z / k.fy, 1e-6) << i;
    }
  EXPECT_EQ(c.validCount(), 5u);  // one zero pixel in kDepth
  ASSERT_TRUE(c.intrinsics.has_value());
  EXPECT_EQ(*c.intrinsics, k);
  ASSERT_TRUE(c.viewpoint.has_value());
  EXPECT_EQ(*c.viewpoint, Eigen::Vector3f::Zero());
}

TEST(RgbdReader, Pgm16WithGivenIntrinsicsAndScale) {
  const auto dir = test::scratchDir("io_rgbd_pgm");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  const core::Intrinsics k{2.0, 4.0, 1.0, 0.5};
  RgbdOptions opt;
  opt.intrinsics = k;
  opt.depthScale = 0.002;
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectBackProjected(r.value(), k, 0.002);
  EXPECT_FALSE(r->hasColors());
}

// readCloud dispatches depth images to readRgbd; with no options the Kinect defaults apply (header comment).
TEST(RgbdReader, Png16ThroughReadCloudWithDefaults) {
  const auto dir = test::scratchDir("io_rgbd_png");
  writePng16(dir / "d.png", kDepth, kW, kH);
  auto r = readCloud(dir / "d.png");
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectBackProjected(r.value(), core::Intrinsics{525.0, 525.0, 319.5, 239.5}, 0.001);
}

// PCL grabber layout: NAME_depth.tiff finds NAME_rgb.tiff and NAME_intrinsics.xml (its <depth> section, and its
// z_multiplication_factor as the depth scale).
TEST(RgbdReader, GrabberLayoutIsFoundBesideTheDepth) {
  const auto dir = test::scratchDir("io_rgbd_grabber");
  writeTiff(dir / "frame_1_depth.tiff", kDepth, nullptr, kW, kH);
  std::uint8_t rgb[kW * kH * 3];
  for (std::uint32_t i = 0; i < kW * kH * 3; ++i) rgb[i] = static_cast<std::uint8_t>(10 * i);
  writeTiff(dir / "frame_1_rgb.tiff", nullptr, rgb, kW, kH);
  writeFile(dir / "frame_1_intrinsics.xml",
            "<?xml version=\"1.0\"?>\n<rgb>\n<focal_length_x>1</focal_length_x>\n<focal_length_y>1</focal_length_y>\n"
            "<principal_point_x>0</principal_point_x>\n<principal_point_y>0</principal_point_y>\n</rgb>\n"
            "<depth>\n\t<focal_length_x>3</focal_length_x>\n\t<focal_length_y>5</focal_length_y>\n"
            "\t<principal_point_x>1.5</principal_point_x>\n\t<principal_point_y>0.5</principal_point_y>\n"
            "\t<z_multiplication_factor>0.0001</z_multiplication_factor>\n</depth>\n");
  auto r = readRgbd(dir / "frame_1_depth.tiff");
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectBackProjected(r.value(), core::Intrinsics{3, 5, 1.5, 0.5}, 0.0001);
  ASSERT_EQ(r->colors.size(), std::size_t{kW * kH});
  for (std::uint32_t i = 0; i < kW * kH; ++i)
    EXPECT_EQ(r->colors[i], (core::Rgb{rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]})) << i;
}

// Open3D JSON: a column-major 3x3 matrix, so fx = m[0], fy = m[4], cx = m[6], cy = m[7].
TEST(RgbdReader, Open3dJsonIntrinsicsAndPpmColour) {
  const auto dir = test::scratchDir("io_rgbd_json");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "cam.json", R"({"width": 3, "height": 2, "intrinsic_matrix": [7, 0, 0, 0, 8, 0, 1, 0.5, 1]})");
  std::string ppm = "P6\n3 2\n255\n";
  for (int i = 0; i < 6; ++i)
    ppm += std::string{static_cast<char>(i), static_cast<char>(2 * i), static_cast<char>(3 * i)};
  writeFile(dir / "c.ppm", ppm);
  RgbdOptions opt;
  opt.intrinsicsFile = dir / "cam.json";
  opt.color = dir / "c.ppm";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectBackProjected(r.value(), core::Intrinsics{7, 8, 1, 0.5}, 0.001);
  ASSERT_EQ(r->colors.size(), 6u);
  EXPECT_EQ(r->colors[5], (core::Rgb{5, 10, 15}));
}

TEST(RgbdReaderErrors, ColourSizeMustMatchDepth) {
  const auto dir = test::scratchDir("io_rgbd_colour_size");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "c.ppm", "P6\n2 2\n255\n" + std::string(12, '\x40'));
  RgbdOptions opt;
  opt.color = dir / "c.ppm";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("2x2"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("3x2"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, JsonSizeMustMatchDepth) {
  const auto dir = test::scratchDir("io_rgbd_json_size");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "cam.json",
            R"({"width": 640, "height": 480, "intrinsic_matrix": [525, 0, 0, 0, 525, 0, 319.5, 239.5, 1]})");
  RgbdOptions opt;
  opt.intrinsicsFile = dir / "cam.json";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("640x480"), std::string::npos) << r.error().message;
}

// A row-major matrix has cx, cy in its last row: refused rather than misread.
TEST(RgbdReaderErrors, RowMajorJsonIsRefused) {
  const auto dir = test::scratchDir("io_rgbd_rowmajor");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "cam.json", R"({"intrinsic_matrix": [7, 0, 1, 0, 8, 0.5, 0, 0, 1]})");
  RgbdOptions opt;
  opt.intrinsicsFile = dir / "cam.json";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("row-major"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, AllZeroDepth) {
  const auto dir = test::scratchDir("io_rgbd_zero");
  const std::uint16_t zeros[kW * kH] = {};
  writePgm16(dir / "d.pgm", zeros, kW, kH);
  auto r = readRgbd(dir / "d.pgm");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no valid points"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, EightBitPngIsNotDepth) {
  const auto dir = test::scratchDir("io_rgbd_8bit");
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = 2;
  img.height = 2;
  img.format = PNG_FORMAT_GRAY;
  const std::uint8_t px[4] = {1, 2, 3, 4};
  ASSERT_TRUE(png_image_write_to_file(&img, (dir / "d.png").c_str(), 0, px, 0, nullptr));
  auto r = readRgbd(dir / "d.png");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("16-bit"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, TruncatedPgm) {
  const auto dir = test::scratchDir("io_rgbd_pgm_trunc");
  writeFile(dir / "d.pgm", "P5\n3 2\n65535\n\x01\x02\x03");
  auto r = readRgbd(dir / "d.pgm");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("truncated"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, MissingGivenColourFile) {
  const auto dir = test::scratchDir("io_rgbd_nocolour");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  RgbdOptions opt;
  opt.color = dir / "absent.png";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("absent.png: no such file"), std::string::npos) << r.error().message;
}

TEST(RgbdReaderErrors, BadDepthScale) {
  const auto dir = test::scratchDir("io_rgbd_scale");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  RgbdOptions opt;
  opt.depthScale = -1.0;
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("depthScale"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace arsurf::io
