// CARMEN log reading and the helpers shared with the bag reader (see
// laser_log.hpp).
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/hal/pose2.hpp"
#include "aimbot/io/laser_log.hpp"
#include "aimbot/io/tum.hpp"

#ifdef AIMBOT_HAVE_ZLIB
#include <zlib.h>
#endif

namespace aimbot::io {
namespace {

// Far above any real scanner (SICK: 361, Hokuyo UTM: 1081); a larger count is
// a corrupt line, and refusing it avoids a huge allocation.
constexpr long kMaxBeams = 100000;

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Far above the longest real line (kMaxBeams beams of ~10 characters); a
// longer one is not a CARMEN log (or a gzip bomb), and refusing it bounds the
// memory a line can take.
constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

// Reads lines from a plain or gzip'ed file. gzopen reads plain files
// transparently, so with zlib every file goes through it. Lines are split
// here rather than by gzgets/getline, so a NUL byte (a binary file, not a
// log) and an over-long line are errors instead of a silent cut or an
// unbounded string.
class LineSource {
 public:
  explicit LineSource(const std::string& path) : path_(path) {
    // Before opening: a FIFO would block in open, /dev/zero never end.
    require_regular_file(path, "CARMEN log");
#ifdef AIMBOT_HAVE_ZLIB
    gz_ = gzopen(path.c_str(), "rb");
    if (gz_ == nullptr) throw input_error(path, "", std::string("cannot open: ") + std::strerror(errno));
    gzbuffer(gz_, 1 << 17);
#else
    in_.open(path, std::ios::binary);
    if (!in_) throw input_error(path, "", std::string("cannot open: ") + std::strerror(errno));
    char magic[2] = {0, 0};
    in_.read(magic, 2);
    if (ends_with(path, ".gz") || (magic[0] == '\x1f' && magic[1] == '\x8b'))
      throw input_error(path, "", "gzip'ed log, but this build has no zlib (install zlib1g-dev and rebuild)");
    in_.clear();
    in_.seekg(0);
#endif
  }
  ~LineSource() {
#ifdef AIMBOT_HAVE_ZLIB
    if (gz_ != nullptr) gzclose(gz_);
#endif
  }
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  // Next line without its '\n'; false at the end. `line_no` names the line in
  // a read error (a truncated or corrupt gzip stream shows up here).
  bool next(std::string& line, int line_no) {
    line.clear();
    for (;;) {
      if (at_ == buf_.size() && !fill(line_no)) return !line.empty();  // last line without '\n'
      const char* begin = buf_.data() + at_;
      const std::size_t avail = buf_.size() - at_;
      const char* nl = static_cast<const char*>(std::memchr(begin, '\n', avail));
      const std::size_t take = nl != nullptr ? static_cast<std::size_t>(nl - begin) : avail;
      if (std::memchr(begin, '\0', take) != nullptr)
        throw input_error(path_, "line " + std::to_string(line_no), "NUL byte: a binary file, not a CARMEN text log");
      if (line.size() + take > kMaxLineBytes)
        throw input_error(path_, "line " + std::to_string(line_no),
                          "longer than " + std::to_string(kMaxLineBytes) + " bytes: not a CARMEN log");
      line.append(begin, take);
      at_ += take;
      if (nl != nullptr) {
        ++at_;
        return true;
      }
    }
  }

 private:
  // Refills buf_; false at the end of the data.
  bool fill(int line_no) {
    buf_.resize(std::size_t{1} << 16);
    at_ = 0;
#ifdef AIMBOT_HAVE_ZLIB
    const int got = gzread(gz_, buf_.data(), static_cast<unsigned>(buf_.size()));
    int err = Z_OK;
    const char* msg = gzerror(gz_, &err);
    if (got < 0 || (err != Z_OK && err != Z_STREAM_END))
      throw input_error(path_, "line " + std::to_string(line_no), std::string("read error: ") + msg);
    buf_.resize(static_cast<std::size_t>(got));
#else
    in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    if (in_.bad()) throw input_error(path_, "line " + std::to_string(line_no), "read error");
    buf_.resize(static_cast<std::size_t>(in_.gcount()));
#endif
    return !buf_.empty();
  }

  std::string path_;
  std::string buf_;
  std::size_t at_ = 0;
#ifdef AIMBOT_HAVE_ZLIB
  gzFile gz_ = nullptr;
#else
  std::ifstream in_;
#endif
};

std::vector<std::string_view> split(const std::string& line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto sep = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !sep(line[i])) ++i;
    out.push_back(std::string_view(line).substr(start, i - start));
  }
  return out;
}

// Field parsers bound to one line, so every error names file and line.
struct LineParser {
  const std::string& path;
  int line_no;

  InputError error(const std::string& what) const { return input_error(path, "line " + std::to_string(line_no), what); }

  template <class T>
  T number(std::string_view f, const char* name) const {
    T v{};
    auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size())
      throw error(std::string(name) + " is not a number: '" + std::string(f) + "'");
    return v;
  }
  double finite(std::string_view f, const char* name) const {
    const double v = number<double>(f, name);
    // from_chars accepts "nan"/"inf"; a pose or stamp with them is corrupt.
    if (!std::isfinite(v)) throw error(std::string(name) + " is not finite");
    return v;
  }
  hal::Pose2 pose(const std::vector<std::string_view>& f, std::size_t at, const char* name) const {
    const hal::Pose2 p{finite(f[at], name), finite(f[at + 1], name), hal::wrap_angle(finite(f[at + 2], name))};
    if (std::abs(p.x_m) > kMaxLogPositionM || std::abs(p.y_m) > kMaxLogPositionM)
      throw error(std::string(name) + " (" + std::string(f[at]) + ", " + std::string(f[at + 1]) + ") is beyond 1000 km: a corrupt line");
    return p;
  }
};

void parse_flaser(const LineParser& p, const std::vector<std::string_view>& f, LaserLog& log) {
  if (f.size() < 2) throw p.error("truncated FLASER line: no beam count");
  const long n = p.number<long>(f[1], "beam count");
  if (n <= 0) throw p.error("FLASER beam count must be positive, got " + std::to_string(n));
  if (n > kMaxBeams) throw p.error("FLASER beam count " + std::to_string(n) + " is implausible");
  const std::size_t beams = static_cast<std::size_t>(n);
  const std::size_t expected = beams + 11;  // type, n, ranges, 6 pose values, 3 trailer fields
  if (f.size() != expected)
    throw p.error(std::string(f.size() < expected ? "truncated FLASER line" : "beam count mismatch") + ": " +
                  std::to_string(n) + " beams need " + std::to_string(expected) + " fields, got " +
                  std::to_string(f.size()));

  LaserLogRecord r;
  hal::LaserScan& s = r.scan;
  s.frame_id = "laser";
  s.angle_min_rad = static_cast<float>(-kCarmenFieldOfViewRad / 2.0);
  s.angle_max_rad = static_cast<float>(kCarmenFieldOfViewRad / 2.0);
  s.angle_increment_rad = beams > 1 ? static_cast<float>(kCarmenFieldOfViewRad / static_cast<double>(beams - 1)) : 0.0f;
  s.range_min_m = kCarmenRangeMinM;
  s.range_max_m = kCarmenRangeMaxM;
  s.ranges_m.resize(beams);
  for (std::size_t i = 0; i < beams; ++i) {
    const float v = p.number<float>(f[2 + i], "range");
    if (!std::isfinite(v) || v < 0.0f) {
      s.ranges_m[i] = std::numeric_limits<float>::quiet_NaN();
      ++log.invalid_beams;
    } else {
      s.ranges_m[i] = v >= kCarmenRangeMaxM ? std::numeric_limits<float>::infinity() : v;
    }
  }
  const std::size_t at = 2 + beams;
  r.laser_pose = p.pose(f, at, "laser pose");
  r.has_laser_pose = true;
  r.odom = p.pose(f, at + 3, "odometry pose");
  r.has_odom = true;
  s.stamp = p.finite(f[at + 6], "ipc_timestamp");
  p.finite(f[at + 8], "logger_timestamp");  // unused, but a garbled one means a garbled line
  log.records.push_back(std::move(r));
}

void parse_odom(const LineParser& p, const std::vector<std::string_view>& f, LaserLog& log) {
  if (f.size() != 10)
    throw p.error("ODOM needs 10 fields (ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp), got " +
                  std::to_string(f.size()));
  StampedPose2 o;
  o.pose = p.pose(f, 1, "odometry pose");
  for (std::size_t k = 4; k < 7; ++k) p.finite(f[k], "velocity");
  o.stamp = p.finite(f[7], "ipc_timestamp");
  p.finite(f[9], "logger_timestamp");
  log.odometry.push_back(o);
}

}  // namespace

bool carmen_gzip_supported() {
#ifdef AIMBOT_HAVE_ZLIB
  return true;
#else
  return false;
#endif
}

LaserLog read_carmen_log(const std::string& path) {
  LineSource src(path);
  LaserLog log;
  std::string line;
  int line_no = 0;
  while (src.next(line, line_no + 1)) {
    ++line_no;
    const std::vector<std::string_view> f = split(line);
    if (f.empty()) continue;
    if (f[0].front() == '#') {
      ++log.comment_lines;
      continue;
    }
    const LineParser p{path, line_no};
    if (f[0] == "FLASER")
      parse_flaser(p, f, log);
    else if (f[0] == "ODOM")
      parse_odom(p, f, log);
    else
      ++log.skipped_messages;
  }
  std::stable_sort(log.odometry.begin(), log.odometry.end(),
                   [](const StampedPose2& a, const StampedPose2& b) { return a.stamp < b.stamp; });
  return log;
}

LaserLog read_laser_log(const std::string& path) {
  return ends_with(path, ".bag") ? read_rosbag_log(path) : read_carmen_log(path);
}

std::optional<hal::Pose2> interpolate_odometry(const std::vector<StampedPose2>& odometry, hal::Stamp stamp,
                                               double max_gap_s) {
  if (odometry.empty() || !(stamp >= odometry.front().stamp) || !(stamp <= odometry.back().stamp)) return std::nullopt;
  // First sample with stamp >= the query; it exists because of the range check.
  const auto hi = std::lower_bound(odometry.begin(), odometry.end(), stamp,
                                   [](const StampedPose2& o, double t) { return o.stamp < t; });
  if (hi->stamp == stamp) return hi->pose;
  const auto lo = hi - 1;
  const double dt = hi->stamp - lo->stamp;
  if (dt > max_gap_s) return std::nullopt;
  const double a = (stamp - lo->stamp) / dt;
  hal::Pose2 p;
  p.x_m = lo->pose.x_m + a * (hi->pose.x_m - lo->pose.x_m);
  p.y_m = lo->pose.y_m + a * (hi->pose.y_m - lo->pose.y_m);
  p.yaw_rad = hal::wrap_angle(lo->pose.yaw_rad + a * hal::wrap_angle(hi->pose.yaw_rad - lo->pose.yaw_rad));
  return p;
}

std::vector<hal::StampedPose> odometry_trajectory(const LaserLog& log) {
  std::vector<hal::StampedPose> out;
  out.reserve(log.records.size());
  for (const LaserLogRecord& r : log.records)
    if (r.has_odom) out.push_back(pose2_to_stamped(r.scan.stamp, r.odom));
  return out;
}

}  // namespace aimbot::io
