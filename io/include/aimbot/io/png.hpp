// PNG images in memory, through libpng (only in io/src/png.cpp). Why not
// OpenCV's imgcodecs: that module links every codec OpenCV knows (GDAL,
// OpenEXR, TIFF, JPEG 2000, DICOM and the libraries behind each), which every
// program that used it paid for at each start (issue 15); PNG is the one
// format written or read here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aimbot::io {

// Pixels to encode, rows top to bottom.
struct PngPixels {
  int width = 0, height = 0;
  int channels = 3;                   // 1 grey, 3 colour, 4 colour with alpha
  int bit_depth = 8;                  // 8, or 16 with samples as host-order uint16
  bool bgr = false;                   // colour samples stored B, G, R (OpenCV's order)
  const std::uint8_t* data = nullptr;
  std::size_t row_bytes = 0;          // the stride; 0: width * channels * bit_depth / 8
};

// The PNG file's bytes (zlib's fastest level: these are reports and frames,
// written often and read once). Throws std::invalid_argument for a size,
// channel count or depth outside the above, std::runtime_error if libpng fails.
std::string encode_png(const PngPixels& pixels);

// 8-bit RGB, rows top to bottom, no padding.
struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// Decodes a PNG of any colour type and depth to 8-bit RGB (palette and grey
// expanded, 16-bit samples reduced to their high byte, alpha dropped, no
// gamma applied): what OpenCV's IMREAD_COLOR gave, in RGB order. Throws
// InputError naming `path` for bytes that are not a PNG libpng can read, or
// an image over `max_pixels`; libpng's own warnings are not printed.
Rgb8Image decode_png_rgb8(const std::string& bytes, const std::string& path, std::size_t max_pixels = std::size_t{1} << 28);

}  // namespace aimbot::io
