// PNG through libpng (png.hpp). libpng reports errors by longjmp: the
// functions that call setjmp hold only plain data (no destructor may be
// skipped), errors are carried out as text and thrown after libpng's state
// is destroyed, and nothing is thrown through libpng's C frames (the write
// and read callbacks catch everything and call png_error instead).
#include "aimbot/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include "aimbot/hal/error.hpp"

namespace aimbot::io {
namespace {

struct Sink {
  std::string bytes;
  char error[200] = {};
};

struct Source {
  const std::string* bytes = nullptr;
  std::size_t pos = 0;
  char error[200] = {};
};

void on_error(png_structp png, png_const_charp message) {
  char* out = static_cast<char*>(png_get_error_ptr(png));
  std::strncpy(out, message ? message : "libpng error", 199);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // a decoded image or an error, never a stray line

void write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), n);
  } catch (...) {
    png_error(png, "out of memory while encoding");
  }
}

void flush_bytes(png_structp) {}

void read_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* src = static_cast<Source*>(png_get_io_ptr(png));
  if (n > src->bytes->size() - src->pos) png_error(png, "truncated PNG data");
  std::memcpy(data, src->bytes->data() + src->pos, n);
  src->pos += n;
}

// Returns false with sink.error set when libpng failed.
bool encode(const PngPixels& p, const std::vector<png_bytep>& rows, Sink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink.error, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, write_bytes, flush_bytes);
  const int type = p.channels == 1 ? PNG_COLOR_TYPE_GRAY : p.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(p.width), static_cast<png_uint_32>(p.height), p.bit_depth, type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (p.bgr) png_set_bgr(png);
  if (p.bit_depth == 16) png_set_swap(png);  // PNG is big-endian; ours are host-order (little-endian x86)
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Fills out (already sized by the caller after the header) or returns false
// with src.error set. Two passes: header first (size check), then pixels.
bool decode_header(Source& src, png_uint_32& w, png_uint_32& h) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, src.error, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &src, read_bytes);
  png_read_info(png, info);
  w = png_get_image_width(png, info);
  h = png_get_image_height(png, info);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool decode_pixels(Source& src, std::uint8_t* rgb, png_uint_32 w, png_uint_32 h, png_bytep* rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, src.error, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &src, read_bytes);
  png_read_info(png, info);
  png_set_expand(png);        // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  png_set_strip_16(png);      // the high byte, as OpenCV's 8-bit read
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(w) * 3) png_error(png, "unexpected row layout after conversion to RGB");
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = rgb + static_cast<std::size_t>(y) * w * 3;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const PngPixels& p) {
  if (p.width <= 0 || p.height <= 0 || !p.data || (p.channels != 1 && p.channels != 3 && p.channels != 4) ||
      (p.bit_depth != 8 && p.bit_depth != 16))
    throw std::invalid_argument("encode_png: want width, height > 0, pixels, 1/3/4 channels, 8 or 16 bits");
  const std::size_t stride = p.row_bytes ? p.row_bytes : static_cast<std::size_t>(p.width) * p.channels * (p.bit_depth / 8);
  std::vector<png_bytep> rows(static_cast<std::size_t>(p.height));
  for (int y = 0; y < p.height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(p.data + static_cast<std::size_t>(y) * stride);
  Sink sink;
  if (!encode(p, rows, sink)) throw std::runtime_error(std::string("PNG encoding failed: ") + sink.error);
  return std::move(sink.bytes);
}

Rgb8Image decode_png_rgb8(const std::string& bytes, const std::string& path, std::size_t max_pixels) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw input_error(path, "", "not a PNG image");
  Source src;
  src.bytes = &bytes;
  png_uint_32 w = 0, h = 0;
  if (!decode_header(src, w, h)) throw input_error(path, "", std::string("cannot read PNG: ") + src.error);
  if (w == 0 || h == 0 || static_cast<std::size_t>(w) * h > max_pixels)
    throw input_error(path, "", "PNG of " + std::to_string(w) + " x " + std::to_string(h) + " pixels (at most " +
                                    std::to_string(max_pixels) + ")");
  Rgb8Image out;
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  std::vector<png_bytep> rows(h);
  Source again;
  again.bytes = &bytes;
  if (!decode_pixels(again, out.rgb.data(), w, h, rows.data())) throw input_error(path, "", std::string("cannot read PNG: ") + again.error);
  return out;
}

}  // namespace aimbot::io
