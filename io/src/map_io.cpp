// map_server / map_saver compatible map reading and writing (see map_io.hpp).
#include "aimbot/io/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/atomic_file.hpp"

namespace aimbot::io {
namespace {

namespace fs = std::filesystem;

// ---- PGM -------------------------------------------------------------------

struct Pgm {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first, 0..255
};

// Header/ASCII tokenizer that skips whitespace and '#' comments and remembers
// the line number, so errors can point at the offending line.
class PgmScanner {
 public:
  PgmScanner(const std::string& path, const std::string& data) : path_(path), data_(data) {}

  std::string where() const { return "line " + std::to_string(line_); }

  // Next whitespace-delimited token; empty at end of data.
  std::string token() {
    skip_space_and_comments();
    std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_]) && data_[pos_] != '#') ++pos_;
    return data_.substr(start, pos_ - start);
  }

  // Bytes after the current position (the pixel data once the header is read).
  std::size_t remaining() const { return data_.size() - pos_; }

  long number(const char* what, long lo, long hi) {
    const std::string t = token();
    if (t.empty()) throw input_error(path_, where(), std::string("truncated: expected ") + what);
    long v = 0;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || v < lo || v > hi)
      throw input_error(path_, where(), std::string("bad ") + what + " '" + t + "'");
    return v;
  }

  // Binary data starts after exactly one whitespace byte following maxval.
  std::size_t binary_start() {
    if (pos_ >= data_.size() || !is_space(data_[pos_]))
      throw input_error(path_, where(), "truncated: no pixel data after header");
    return pos_ + 1;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
  void skip_space_and_comments() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (is_space(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  const std::string& path_;
  const std::string& data_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

Pgm read_pgm(const std::string& path) {
  // A regular file first: /dev/zero would be read for ever, a FIFO block.
  const std::string data = read_regular_file(path, kMaxMapImageBytes, "map image");
  PgmScanner scan(path, data);
  const std::string magic = scan.token();
  if (magic != "P5" && magic != "P2")
    throw input_error(path, "line 1", "unsupported image format '" + magic.substr(0, 8) + "' (expected PGM P5 or P2)");
  Pgm pgm;
  pgm.width = static_cast<int>(scan.number("width", 1, 1 << 16));
  pgm.height = static_cast<int>(scan.number("height", 1, 1 << 16));
  const std::string size_where = scan.where();
  const long maxval = scan.number("maxval", 1, 65535);
  const std::size_t n = static_cast<std::size_t>(pgm.width) * pgm.height;  // <= 2^32: no overflow
  if (n > kMaxMapCells)
    throw input_error(path, size_where, "width * height = " + std::to_string(pgm.width) + " * " + std::to_string(pgm.height) +
                                            " cells is more than the " + std::to_string(kMaxMapCells) + " accepted");
  // map_server loads through SDL_image, which hands it 8-bit values; rescale
  // other depths the same way so thresholds keep their meaning.
  auto to8 = [maxval](long v) { return static_cast<std::uint8_t>(maxval == 255 ? v : (v * 255 + maxval / 2) / maxval); };
  // The header's size is checked against the bytes that follow it before
  // anything is allocated: ASCII values take at least 2 bytes ("0 ", the
  // last one needing no separator), binary ones 1 or 2.
  if (magic == "P2") {
    if ((scan.remaining() + 1) / 2 < n)
      throw input_error(path, "pixel data", "truncated: " + std::to_string(n) + " ASCII pixels need at least " +
                                                std::to_string(2 * n - 1) + " bytes, got " + std::to_string(scan.remaining()));
    pgm.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) pgm.pixels[i] = to8(scan.number("pixel value", 0, maxval));
    return pgm;
  }
  const std::size_t start = scan.binary_start();
  const std::size_t bytes_per_px = maxval > 255 ? 2 : 1;
  const std::size_t have = data.size() - std::min(start, data.size());
  if (have < n * bytes_per_px)
    throw input_error(path, "pixel data",
                      "truncated: expected " + std::to_string(n * bytes_per_px) + " bytes, got " + std::to_string(have));
  pgm.pixels.resize(n);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data() + start);
  for (std::size_t i = 0; i < n; ++i) {
    const long v = bytes_per_px == 1 ? p[i] : (long{p[2 * i]} << 8 | p[2 * i + 1]);  // 16-bit PGM is big-endian
    if (v > maxval) throw input_error(path, "pixel data", "value " + std::to_string(v) + " exceeds maxval");
    pgm.pixels[i] = to8(v);
  }
  return pgm;
}

// ---- YAML ------------------------------------------------------------------

YAML::Node require(const YAML::Node& root, const std::string& file, const char* key) {
  const YAML::Node n = root[key];
  if (!n) throw input_error(file, key, "missing key");
  return n;
}

double as_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw input_error(file, key, "not a finite number");
    return v;
  } catch (const YAML::Exception&) {
    throw input_error(file, key, "expected a number");
  }
}

double threshold(const YAML::Node& root, const std::string& file, const char* key) {
  const double v = as_number(require(root, file, key), file, key);
  if (v < 0.0 || v > 1.0) throw input_error(file, key, "must be within [0, 1]");
  return v;
}

enum class Mode { kTrinary, kScale, kRaw };

// ---- writing ---------------------------------------------------------------


// Shortest text that reads back to the same double.
std::string exact(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace

hal::OccupancyGrid read_map(const std::string& yaml_path) {
  // A regular file of sane size first (a FIFO would block yaml-cpp's open,
  // /dev/zero never end); a map YAML is a few hundred bytes.
  const std::string text = read_regular_file(yaml_path, kMaxMapYamlBytes, "map YAML");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw input_error(yaml_path, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw input_error(yaml_path, "", "expected a YAML mapping of map_server keys");

  hal::OccupancyGrid grid;
  const YAML::Node image = require(root, yaml_path, "image");
  std::string image_name;
  try {
    image_name = image.as<std::string>();
  } catch (const YAML::Exception&) {
    throw input_error(yaml_path, "image", "expected a file name");
  }
  if (image_name.empty()) throw input_error(yaml_path, "image", "empty file name");

  grid.resolution_m = as_number(require(root, yaml_path, "resolution"), yaml_path, "resolution");
  // A tiny resolution is not harmless: code that sizes images or kernels in
  // cells from metres allocates (metres / resolution)^2 bytes; 1e-9 m/cell
  // made OpenCV ask for 2.5e17.
  if (!(grid.resolution_m >= kMinMapResolutionM && grid.resolution_m <= kMaxMapResolutionM))
    throw input_error(yaml_path, "resolution",
                      "must be within [" + exact(kMinMapResolutionM) + ", " + exact(kMaxMapResolutionM) + "] m per cell, got " +
                          exact(grid.resolution_m));

  const YAML::Node origin = require(root, yaml_path, "origin");
  if (!origin.IsSequence() || origin.size() != 3)
    throw input_error(yaml_path, "origin", "expected [x, y, yaw]");
  grid.origin.x_m = as_number(origin[0], yaml_path, "origin");
  grid.origin.y_m = as_number(origin[1], yaml_path, "origin");
  grid.origin.yaw_rad = as_number(origin[2], yaml_path, "origin");
  if (std::abs(grid.origin.x_m) > kMaxMapOriginM || std::abs(grid.origin.y_m) > kMaxMapOriginM)
    throw input_error(yaml_path, "origin", "beyond 1000 km: a corrupt value");

  // map_server reads negate as an int; accept true/false too.
  bool negate = false;
  {
    const YAML::Node n = require(root, yaml_path, "negate");
    int iv = 0;
    bool bv = false;
    if (YAML::convert<int>::decode(n, iv) && (iv == 0 || iv == 1)) negate = iv == 1;
    else if (YAML::convert<bool>::decode(n, bv)) negate = bv;
    else throw input_error(yaml_path, "negate", "expected 0 or 1");
  }
  const double occ_th = threshold(root, yaml_path, "occupied_thresh");
  const double free_th = threshold(root, yaml_path, "free_thresh");
  if (free_th >= occ_th) throw input_error(yaml_path, "free_thresh", "must be below occupied_thresh");

  Mode mode = Mode::kTrinary;
  if (const YAML::Node m = root["mode"]) {
    const std::string s = m.IsScalar() ? m.Scalar() : "";
    if (s == "trinary") mode = Mode::kTrinary;
    else if (s == "scale") mode = Mode::kScale;
    else if (s == "raw") mode = Mode::kRaw;
    else throw input_error(yaml_path, "mode", "expected trinary, scale or raw, got '" + s + "'");
  }

  fs::path image_path(image_name);
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  const Pgm pgm = read_pgm(image_path.string());

  grid.width = pgm.width;
  grid.height = pgm.height;
  grid.cells.assign(static_cast<std::size_t>(grid.width) * grid.height, -1);
  for (int r = 0; r < pgm.height; ++r) {
    const int row = pgm.height - 1 - r;  // image top = highest y
    for (int c = 0; c < pgm.width; ++c) {
      int p = pgm.pixels[static_cast<std::size_t>(r) * pgm.width + c];
      if (negate) p = 255 - p;
      std::int8_t& cell = grid.at(c, row);
      if (mode == Mode::kRaw) {
        cell = static_cast<std::int8_t>(p);
        continue;
      }
      const double occ = (255.0 - p) / 255.0;
      if (occ > occ_th) cell = 100;
      else if (occ < free_th) cell = 0;
      else if (mode == Mode::kTrinary) cell = -1;
      else cell = static_cast<std::int8_t>(1 + 98 * (occ - free_th) / (occ_th - free_th));
    }
  }
  return grid;
}

void write_map(const hal::OccupancyGrid& grid, const std::string& yaml_path) {
  AIMBOT_CHECK(grid.width > 0 && grid.height > 0, "empty grid");
  AIMBOT_CHECK(grid.cells.size() == static_cast<std::size_t>(grid.width) * grid.height, "cells.size() != width*height");
  AIMBOT_CHECK(grid.resolution_m > 0.0, "resolution must be > 0");

  const fs::path pgm_path = fs::path(yaml_path).replace_extension(".pgm");

  char header[128];
  std::snprintf(header, sizeof header, "P5\n# CREATOR: aimbot write_map %.3f m/pix\n%d %d\n255\n", grid.resolution_m,
                grid.width, grid.height);
  std::string pgm = header;
  const std::size_t head = pgm.size();
  pgm.resize(head + static_cast<std::size_t>(grid.width) * grid.height);
  std::size_t i = head;
  for (int row = grid.height - 1; row >= 0; --row) {
    for (int c = 0; c < grid.width; ++c) {
      const int v = grid.at(c, row);
      // map_saver thresholds (percent): free <= 25, occupied >= 65.
      pgm[i++] = static_cast<char>(v >= 0 && v <= 25 ? 254 : v >= 65 ? 0 : 205);
    }
  }

  std::string yaml = "image: " + pgm_path.filename().string() + "\nmode: trinary\nresolution: " +
                     exact(grid.resolution_m) + "\norigin: [" + exact(grid.origin.x_m) + ", " + exact(grid.origin.y_m) +
                     ", " + exact(grid.origin.yaw_rad) + "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

  // Image first: once the YAML appears, the image it names is complete.
  write_file_atomic(pgm_path.string(), pgm);
  write_file_atomic(yaml_path, yaml);
}

}  // namespace aimbot::io
