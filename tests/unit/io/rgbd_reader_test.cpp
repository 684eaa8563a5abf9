// readRgbd / readCloud on depth images: PGM, PNG and TIFF decoding, back-projection, intrinsics sources, errors;
// image sizes checked from the header before decoding, the RGB-D options' ranges, messages that quote the file.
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
  EXPECT_NE(r.error().message.find("d.pgm: depth scale must be in [1e-06, 1] m per unit, got -1"), std::string::npos)
      << r.error().message;
}

// --- Image sizes, from the header, against core::limits::kMaxImagePixels (2^23) before anything is decoded. ---

std::uint32_t crc32(const std::string& bytes) {  // PNG's chunk checksum
  std::uint32_t c = 0xFFFFFFFFu;
  for (const unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string bigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG's signature and IHDR (16-bit grey when `depth`, else 8-bit RGB) for a w x h image, and an IDAT that holds
// no image: what stbi_info reads is all there is.
std::string pngHeaderOnly(std::uint32_t w, std::uint32_t h, bool depth) {
  auto chunk = [](const std::string& type, const std::string& data) {
    return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data + bigEndian(crc32(type + data));
  };
  const std::string ihdr = bigEndian(w) + bigEndian(h) +
                           std::string{static_cast<char>(depth ? 16 : 8), static_cast<char>(depth ? 0 : 2), 0, 0, 0};
  return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", "not zlib") + chunk("IEND", "");
}

// The review's 522 kB 16384 x 16384 depth PNG took 3.7 GB to decode; 2^28 pixels are refused from the header now.
// 3840 x 2160 (8294400 pixels) is within the limit: its header passes, and decoding then finds no image.
TEST(RgbdReaderLimits, DepthImageSizeFromTheHeader) {
  const auto dir = test::scratchDir("io_rgbd_big_png");
  writeFile(dir / "d.png", pngHeaderOnly(16384, 16384, true));
  auto r = readRgbd(dir / "d.png");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("d.png: image size 16384x16384 is 268435456 pixels, more than the 8388608"),
            std::string::npos)
      << r.error().message;
  writeFile(dir / "uhd.png", pngHeaderOnly(3840, 2160, true));
  auto uhd = readRgbd(dir / "uhd.png");
  ASSERT_FALSE(uhd.ok());
  EXPECT_NE(uhd.error().message.find("uhd.png: cannot decode the image"), std::string::npos) << uhd.error().message;

  // PGM: 5000 x 5000 with no samples at all is too large before it is truncated; 2^32 x 2^32 overflows 64 bits.
  writeFile(dir / "d.pgm", "P5\n5000 5000\n65535\n");
  auto pgm = readRgbd(dir / "d.pgm");
  ASSERT_FALSE(pgm.ok());
  EXPECT_NE(pgm.error().message.find("d.pgm: image size 5000x5000 is 25000000 pixels"), std::string::npos)
      << pgm.error().message;
  writeFile(dir / "wrap.pgm", "P5\n4294967296 4294967296\n65535\n");
  auto wrap = readRgbd(dir / "wrap.pgm");
  ASSERT_FALSE(wrap.ok());
  EXPECT_NE(wrap.error().message.find("wrap.pgm: image size 4294967296x4294967296 is more than 2^64 pixels"),
            std::string::npos)
      << wrap.error().message;

  // TIFF: 4096 x 2049 is 8392704 pixels, one row past 2^23 = 4096 x 2048.
  std::vector<std::uint16_t> rows(std::size_t{4096} * 2049, 0);
  writeTiff(dir / "d.tiff", rows.data(), nullptr, 4096, 2049);
  auto tiff = readRgbd(dir / "d.tiff");
  ASSERT_FALSE(tiff.ok());
  EXPECT_NE(tiff.error().message.find("d.tiff: image size 4096x2049 is 8392704 pixels"), std::string::npos)
      << tiff.error().message;
}

// The colour image's header is checked against the depth's before the colour is decoded: a PPM header saying
// 2000 x 2000 with no pixels behind it is refused for its size, not for failing to decode; so is a 16384^2 PNG.
TEST(RgbdReaderLimits, ColourSizeFromTheHeader) {
  const auto dir = test::scratchDir("io_rgbd_colour_header");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "c.ppm", "P6\n2000 2000\n255\n");
  RgbdOptions opt;
  opt.color = dir / "c.ppm";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find((dir / "d.pgm").string() + ": " + (dir / "c.ppm").string() +
                                   ": colour image is 2000x2000 but the depth image is 3x2"),
            std::string::npos)
      << r.error().message;
  writeFile(dir / "c.png", pngHeaderOnly(16384, 16384, false));
  opt.color = dir / "c.png";
  auto big = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("c.png: image size 16384x16384 is 268435456 pixels"), std::string::npos)
      << big.error().message;
}

// --- The RGB-D options' ranges (cloud_io.h): one function for the command line and intrinsics files. ---

// The ranges' ends are in them; just past them, and NaN, are not. Messages as cloud_io.h gives them.
TEST(RgbdOptionsValidate, Ranges) {
  RgbdOptions ok;
  EXPECT_FALSE(validate(ok).has_value());  // nothing given, nothing to check
  ok.intrinsics = core::Intrinsics{1, 1e5, -1e5, 1e5};
  ok.depthScale = 1e-6;
  EXPECT_FALSE(validate(ok).has_value());
  ok.depthScale = 1;
  EXPECT_FALSE(validate(ok).has_value());

  const auto message = [](std::optional<core::Intrinsics> k, std::optional<double> scale) {
    RgbdOptions o;
    o.intrinsics = k;
    o.depthScale = scale;
    return validate(o).value_or("");
  };
  EXPECT_EQ(message(std::nullopt, 1e30), "depth scale must be in [1e-06, 1] m per unit, got 1e+30");
  EXPECT_EQ(message(std::nullopt, 0), "depth scale must be in [1e-06, 1] m per unit, got 0");
  EXPECT_EQ(message(core::Intrinsics{1e-30, 1e-30, 0, 0}, std::nullopt),
            "focal length fx must be in [1, 100000] pixels, got 1e-30");
  EXPECT_EQ(message(core::Intrinsics{525, 0.99, 0, 0}, std::nullopt),
            "focal length fy must be in [1, 100000] pixels, got 0.99");
  EXPECT_EQ(message(core::Intrinsics{525, 525, std::nan(""), 0}, std::nullopt),
            "principal point cx must be in [-100000, 100000] pixels, got nan");
  EXPECT_EQ(message(core::Intrinsics{525, 525, 0, -100001}, std::nullopt),
            "principal point cy must be in [-100000, 100000] pixels, got -100001");
}

// readRgbd checks the values it uses, from the options (naming the depth file) or the intrinsics file (naming the
// depth file, then the intrinsics file).
// Before, 1e-30 and 1e30 made points 1e30 m away and PCL's octree asserted.
TEST(RgbdOptionsValidate, ReadRgbdRefusesValuesOutOfRange) {
  const auto dir = test::scratchDir("io_rgbd_ranges");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  RgbdOptions opt;
  opt.intrinsics = core::Intrinsics{1e-30, 1e-30, 0, 0};
  auto k = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(k.ok());
  EXPECT_NE(k.error().message.find("d.pgm: focal length fx must be in [1, 100000] pixels, got 1e-30"),
            std::string::npos)
      << k.error().message;

  writeTiff(dir / "f_depth.tiff", kDepth, nullptr, kW, kH);
  writeFile(dir / "f_intrinsics.xml",
            "<depth><focal_length_x>525</focal_length_x><focal_length_y>525</focal_length_y><principal_point_x>1"
            "</principal_point_x><principal_point_y>1</principal_point_y><z_multiplication_factor>1e30"
            "</z_multiplication_factor></depth>\n");
  auto xml = readRgbd(dir / "f_depth.tiff");
  ASSERT_FALSE(xml.ok());
  EXPECT_NE(xml.error().message.find("f_depth.tiff: " + (dir / "f_intrinsics.xml").string() +
                                     ": depth scale must be in [1e-06, 1] m per unit, got 1e+30"),
            std::string::npos)
      << xml.error().message;
  // The file's depth scale is not used when the options give one, but its intrinsics are still read and checked.
  opt = {};
  opt.depthScale = 0.001;
  writeFile(dir / "cam.json", R"({"intrinsic_matrix": [525, 0, 0, 0, 525, 0, 1000000, 1, 1]})");
  opt.intrinsicsFile = dir / "cam.json";
  auto json = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(json.ok());
  EXPECT_NE(json.error().message.find("d.pgm: " + (dir / "cam.json").string() +
                                      ": principal point cx must be in [-100000, 100000] pixels, got 1e+06"),
            std::string::npos)
      << json.error().message;
}

// Within the ranges a point can still land far out: with fx 1, cx -1e5 and metres, kDepth's pixel (0, 0) of 1000
// is at x = (0 + 1e5) * 1000 = 1e8 m, the limit, and pixel (2, 0) of 2000 at (2 + 1e5) * 2000 = 2.00004e8 m,
// refused as a cloud's coordinate beyond 1e8 m is.
TEST(RgbdOptionsValidate, PointsBeyond1e8Metres) {
  const auto dir = test::scratchDir("io_rgbd_far");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  RgbdOptions opt;
  opt.intrinsics = core::Intrinsics{1, 1, -1e5, 0};
  opt.depthScale = 1;
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("d.pgm: pixel (2, 0) of depth 2000 makes the point (2.00004e+08, 0, 2000) m"),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("beyond 1e8 m"), std::string::npos) << r.error().message;
}

// An intrinsics JSON nested past core::limits::kMaxJsonDepth (64) is refused before it is parsed; brackets inside
// strings do not count, and 64 levels are read.
TEST(RgbdOptionsValidate, IntrinsicsJsonDepth) {
  const auto dir = test::scratchDir("io_rgbd_json_depth");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  const std::string matrix = R"("intrinsic_matrix": [7, 0, 0, 0, 8, 0, 1, 0.5, 1])";
  const auto nested = [&](int levels) {
    return "{" + matrix + R"(, "x": )" + std::string(levels - 1, '[') + std::string(levels - 1, ']') + "}";
  };
  RgbdOptions opt;
  opt.intrinsicsFile = dir / "cam.json";
  writeFile(dir / "cam.json", nested(65));
  auto deep = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(deep.ok());
  EXPECT_NE(deep.error().message.find("cam.json: JSON nested 65 levels deep, more than the 64"), std::string::npos)
      << deep.error().message;
  writeFile(dir / "cam.json", "{" + matrix + R"(, "note": "[[[[" })");
  EXPECT_TRUE(readRgbd(dir / "d.pgm", opt).ok());
  writeFile(dir / "cam.json", nested(64));
  auto r = readRgbd(dir / "d.pgm", opt);
  EXPECT_TRUE(r.ok()) << r.error().message;
}

// --- Text of the file in messages: cut and masked (core::quoted). ---

TEST(RgbdReaderErrors, IntrinsicsTextIsQuotedCut) {
  const auto dir = test::scratchDir("io_rgbd_quoted");
  writePgm16(dir / "d.pgm", kDepth, kW, kH);
  writeFile(dir / "cam.xml",
            "<depth><focal_length_x>" + std::string(100000, '5') + "\x1b" + "</focal_length_x></depth>\n");
  RgbdOptions opt;
  opt.intrinsicsFile = dir / "cam.xml";
  auto r = readRgbd(dir / "d.pgm", opt);
  ASSERT_FALSE(r.ok());
  EXPECT_LT(r.error().message.size(), 400u);
  EXPECT_NE(r.error().message.find("cam.xml: <focal_length_x> '5555"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("(100001 characters) is not a number"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace arsurf::io
