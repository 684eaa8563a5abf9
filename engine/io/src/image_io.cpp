// Image decoding for RGB-D frames: stb for PNG/JPG/PNM colour and PNG depth, libtiff for TIFF, a small PGM parser.
#include "image_io.h"

#include <stb/stb_image.h>
#include <tiffio.h>

#include <algorithm>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "arsurf/core/limits.h"
#include "file_access.h"

namespace arsurf::io::detail {

namespace {

// The size an image's header gives, checked before anything is decoded: a mostly-blank image compresses to almost
// nothing, so only its pixel count bounds what decoding it costs (core::limits::kMaxImagePixels).
core::Status checkDimensions(const std::string& name, long long w, long long h) {
  if (w <= 0 || h <= 0)
    return core::makeError(name + ": image has no pixels (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  const auto pixels = core::checkedMul(static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h));
  if (!pixels || *pixels > core::limits::kMaxImagePixels)
    return core::makeError(name + ": image size " + std::to_string(w) + "x" + std::to_string(h) + " is " +
                           (pixels ? std::to_string(*pixels) : std::string("more than 2^64")) +
                           " pixels, more than the " + std::to_string(core::limits::kMaxImagePixels) +
                           " arsurf decodes (3840 x 2160 fits)");
  return {};
}

// A colour image's size from its header against the depth image's, before the colour is decoded.
core::Status checkSameSize(const std::string& name, long long w, long long h, const FrameSize& depth) {
  if (auto s = checkDimensions(name, w, h); !s) return s;
  if (w != depth.width || h != depth.height)
    return core::makeError(name + ": colour image is " + std::to_string(w) + "x" + std::to_string(h) +
                           " but the depth image is " + std::to_string(depth.width) + "x" +
                           std::to_string(depth.height) + " (they must match pixel for pixel)");
  return {};
}

// libtiff reports problems through callbacks; this one keeps the first error for our message instead of printing.
int tiffErrorHandler(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto* message = static_cast<std::string*>(user);
  if (message->empty()) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    *message = (module ? std::string(module) + ": " : std::string()) + buf;
  }
  return 1;
}
int tiffWarningHandler(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}  // unknown tags and the like

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffPtr = std::unique_ptr<TIFF, TiffCloser>;

TiffPtr openTiff(const std::filesystem::path& path, std::string* errors) {
  TIFFOpenOptions* opts = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(opts, &tiffErrorHandler, errors);
  TIFFOpenOptionsSetWarningHandlerExtR(opts, &tiffWarningHandler, nullptr);
  TiffPtr tif(TIFFOpenExt(path.c_str(), "r", opts));
  TIFFOpenOptionsFree(opts);
  return tif;
}

std::string tiffWhy(const std::string& errors) {
  return errors.empty() ? std::string() : " (" + errors + ")";
}

core::Result<DepthImage> readDepthTiff(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  std::string errors;
  TiffPtr tif = openTiff(path, &errors);
  if (!tif) return core::makeError(name + ": not a readable TIFF" + tiffWhy(errors));
  std::uint32_t w = 0, h = 0;
  std::uint16_t bits = 0, channels = 0, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
  TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &h);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &channels);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_PLANARCONFIG, &planar);
  if (auto s = checkDimensions(name, w, h); !s) return s.error();
  if (bits != 16 || channels != 1 || format != SAMPLEFORMAT_UINT)
    return core::makeError(name + ": a depth TIFF must be 16-bit unsigned, one channel; this one has " +
                           std::to_string(bits) + "-bit samples, " + std::to_string(channels) + " channel(s)" +
                           (format == SAMPLEFORMAT_UINT ? "" : ", not unsigned"));
  if (TIFFIsTiled(tif.get())) return core::makeError(name + ": tiled TIFFs are not supported for depth");
  if (TIFFScanlineSize64(tif.get()) != std::uint64_t{w} * 2)
    return core::makeError(name + ": unexpected TIFF row size" + tiffWhy(errors));

  DepthImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(std::size_t{w} * h);
  for (std::uint32_t row = 0; row < h; ++row)
    if (TIFFReadScanline(tif.get(), img.pixels.data() + std::size_t{row} * w, row) < 0)
      return core::makeError(name + ": cannot decode TIFF row " + std::to_string(row) + tiffWhy(errors));
  return img;
}

core::Result<ColorImage> readColorTiff(const std::filesystem::path& path, const FrameSize& depth) {
  const std::string name = displayName(path);
  std::string errors;
  TiffPtr tif = openTiff(path, &errors);
  if (!tif) return core::makeError(name + ": not a readable TIFF" + tiffWhy(errors));
  std::uint32_t w = 0, h = 0;
  TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &h);
  if (auto s = checkSameSize(name, w, h, depth); !s) return s.error();
  // libtiff's RGBA interface handles every photometric interpretation, bit depth and compression it knows.
  std::vector<std::uint32_t> raster(std::size_t{w} * h);
  if (!TIFFReadRGBAImageOriented(tif.get(), w, h, raster.data(), ORIENTATION_TOPLEFT, 0))
    return core::makeError(name + ": cannot decode the TIFF as colour" + tiffWhy(errors));
  ColorImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(raster.size());
  for (std::size_t i = 0; i < raster.size(); ++i)
    img.pixels[i] = {static_cast<std::uint8_t>(TIFFGetR(raster[i])), static_cast<std::uint8_t>(TIFFGetG(raster[i])),
                     static_cast<std::uint8_t>(TIFFGetB(raster[i]))};
  return img;
}

core::Result<DepthImage> readDepthPng(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info(path.c_str(), &w, &h, &channels))
    return core::makeError(name + ": not a readable image (" + stbi_failure_reason() + ")");
  if (auto s = checkDimensions(name, w, h); !s) return s.error();
  const bool sixteen = stbi_is_16_bit(path.c_str()) != 0;
  if (!sixteen || channels != 1)
    return core::makeError(name + ": a depth image must be 16-bit, one channel; this one is " + (sixteen ? "16" : "8") +
                           "-bit with " + std::to_string(channels) + " channel(s)");
  std::unique_ptr<stbi_us, void (*)(void*)> data(stbi_load_16(path.c_str(), &w, &h, &channels, 1), &stbi_image_free);
  if (!data) return core::makeError(name + ": cannot decode the image (" + stbi_failure_reason() + ")");
  DepthImage img;
  img.width = static_cast<std::uint32_t>(w);
  img.height = static_cast<std::uint32_t>(h);
  img.pixels.assign(data.get(), data.get() + std::size_t{img.width} * img.height);
  return img;
}

// Binary PGM: "P5", width, height, maxval (whitespace and #-comments between), one whitespace byte, then samples.
core::Result<DepthImage> readDepthPgm(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  auto size = fileSize(path);
  if (!size) return size.error();
  auto head = readBytes(path, 0, std::min<std::uint64_t>(size.value(), 4096));
  if (!head) return head.error();
  const std::string& s = head.value();
  if (s.size() < 2 || s[0] != 'P' || s[1] != '5')
    return core::makeError(name + ": not a binary PGM (it must start with P5)");
  std::size_t pos = 2;
  long long values[3] = {0, 0, 0};
  for (long long& value : values) {
    while (pos < s.size() && (std::isspace(static_cast<unsigned char>(s[pos])) || s[pos] == '#')) {
      if (s[pos] == '#') pos = s.find('\n', pos);
      if (pos == std::string::npos) break;
      ++pos;
    }
    if (pos == std::string::npos || pos >= s.size() || !std::isdigit(static_cast<unsigned char>(s[pos])))
      return core::makeError(name + ": malformed PGM header (expected width, height and maxval)");
    value = 0;
    while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos])) && value < (1ll << 40))
      value = value * 10 + (s[pos++] - '0');
  }
  if (pos >= s.size() || !std::isspace(static_cast<unsigned char>(s[pos])))
    return core::makeError(name + ": malformed PGM header (no whitespace after maxval)");
  ++pos;
  const long long w = values[0], h = values[1], maxval = values[2];
  if (auto st = checkDimensions(name, w, h); !st) return st.error();
  if (maxval < 256 || maxval > 65535)
    return core::makeError(name + ": a depth PGM must have 16-bit samples (maxval 256..65535); maxval is " +
                           std::to_string(maxval));
  const std::uint64_t needed = static_cast<std::uint64_t>(w * h) * 2;  // w * h <= kMaxImagePixels
  if (size.value() - pos < needed)
    return core::makeError(name + ": PGM is truncated: " + std::to_string(size.value() - pos) +
                           " bytes of samples, needs " + std::to_string(needed));
  auto body = readBytes(path, pos, needed);
  if (!body) return body.error();
  DepthImage img;
  img.width = static_cast<std::uint32_t>(w);
  img.height = static_cast<std::uint32_t>(h);
  img.pixels.resize(static_cast<std::size_t>(w * h));
  const auto* b = reinterpret_cast<const unsigned char*>(body.value().data());
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint16_t>((b[2 * i] << 8) | b[2 * i + 1]);  // big-endian, as Netpbm defines
  return img;
}

core::Result<ColorImage> readColorStb(const std::filesystem::path& path, const FrameSize& depth) {
  const std::string name = displayName(path);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info(path.c_str(), &w, &h, &channels))
    return core::makeError(name + ": not a readable image (" + stbi_failure_reason() + ")");
  if (auto s = checkSameSize(name, w, h, depth); !s) return s.error();
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &channels, 3), &stbi_image_free);
  if (!data) return core::makeError(name + ": cannot decode the image (" + stbi_failure_reason() + ")");
  if (auto s = checkSameSize(name, w, h, depth); !s) return s.error();  // the file read twice: the same size still
  ColorImage img;
  img.width = static_cast<std::uint32_t>(w);
  img.height = static_cast<std::uint32_t>(h);
  img.pixels.resize(std::size_t{img.width} * img.height);
  const stbi_uc* p = data.get();
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  return img;
}

}  // namespace

core::Result<DepthImage> readDepthImage(const std::filesystem::path& path) {
  if (auto s = checkReadableFile(path); !s) return s.error();
  const std::string ext = lowerExtension(path);
  if (ext == ".png") return readDepthPng(path);
  if (ext == ".tif" || ext == ".tiff") return readDepthTiff(path);
  if (ext == ".pgm") return readDepthPgm(path);
  return core::makeError(displayName(path) + ": unknown depth image extension '" + ext +
                         "' (expected .png, .tif, .tiff or .pgm)");
}

core::Result<ColorImage> readColorImage(const std::filesystem::path& path, const FrameSize& depth) {
  if (auto s = checkReadableFile(path); !s) return s.error();
  const std::string ext = lowerExtension(path);
  if (ext == ".tif" || ext == ".tiff") return readColorTiff(path, depth);
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".ppm" || ext == ".pgm" || ext == ".bmp")
    return readColorStb(path, depth);
  return core::makeError(displayName(path) + ": unknown colour image extension '" + ext +
                         "' (expected .png, .jpg, .jpeg, .tif, .tiff, .ppm, .pgm or .bmp)");
}

}  // namespace arsurf::io::detail
