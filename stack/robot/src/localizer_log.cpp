#include "aimbot/stack/robot/localizer_log.hpp"

#include <cstring>
#include <filesystem>
#include <vector>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::robot {
namespace {

constexpr char kMagic[] = "AIMBOTLL1\n";
constexpr std::size_t kMagicBytes = sizeof kMagic - 1;
// A scan of more beams than any LiDAR has is corruption, not data.
constexpr std::uint32_t kMaxBeams = 1u << 20;

template <typename T>
void put(std::string& b, T v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));  // the machines this runs on are little-endian
  b.append(raw, sizeof(T));
}

class Reader {
 public:
  Reader(std::string path, std::vector<char> data) : path_(std::move(path)), data_(std::move(data)) {}
  bool done() const { return at_ >= data_.size(); }
  std::size_t at() const { return at_; }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  void need(std::size_t n) const {
    if (data_.size() - at_ < n) throw InputError(path_ + ": byte " + std::to_string(at_) + ": the log ends inside a record");
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": byte " + std::to_string(at_) + ": " + what); }
  std::vector<float> floats() {
    const auto n = get<std::uint32_t>();
    if (n > kMaxBeams) fail("a scan of " + std::to_string(n) + " beams");
    need(std::size_t{n} * sizeof(float));
    std::vector<float> v(n);
    if (n) std::memcpy(v.data(), data_.data() + at_, std::size_t{n} * sizeof(float));
    at_ += std::size_t{n} * sizeof(float);
    return v;
  }

 private:
  std::string path_;
  std::vector<char> data_;
  std::size_t at_ = 0;
};

}  // namespace

LocalizerLogWriter::LocalizerLogWriter(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw InputError(path + ": cannot write the localizer log");
  out_.write(kMagic, static_cast<std::streamsize>(kMagicBytes));
  bytes_ = kMagicBytes;
}

LocalizerLogWriter::LocalizerLogWriter(const std::string& path, std::uint64_t keep_bytes) : path_(path) {
  std::error_code ec;
  std::filesystem::resize_file(path, keep_bytes, ec);
  if (ec) throw InputError(path + ": cannot keep its first " + std::to_string(keep_bytes) + " bytes: " + ec.message());
  out_.open(path, std::ios::binary | std::ios::app);
  if (!out_) throw InputError(path + ": cannot append to the localizer log");
  bytes_ = keep_bytes;
}

void LocalizerLogWriter::odometry(const hal::Pose2& p, hal::Stamp stamp) {
  std::string b(1, 'O');
  for (const double v : {stamp, p.x_m, p.y_m, p.yaw_rad}) put(b, v);
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  bytes_ += b.size();
}

void LocalizerLogWriter::imu(const hal::ImuSample& s) {
  std::string b(1, 'I');
  put(b, s.stamp);
  for (int i = 0; i < 3; ++i) put(b, s.angular_velocity_radps[i]);
  for (int i = 0; i < 3; ++i) put(b, s.linear_acceleration_mps2[i]);
  for (const double v : {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()}) put(b, v);
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  bytes_ += b.size();
}

void LocalizerLogWriter::scan(const hal::LaserScan& s) {
  std::string b(1, 'S');
  put(b, s.stamp);
  for (const float v : {s.angle_min_rad, s.angle_max_rad, s.angle_increment_rad, s.time_increment_s, s.scan_time_s, s.range_min_m, s.range_max_m})
    put(b, v);
  for (const auto* list : {&s.ranges_m, &s.intensities}) {
    put(b, static_cast<std::uint32_t>(list->size()));
    b.append(reinterpret_cast<const char*>(list->data()), list->size() * sizeof(float));
  }
  put(b, static_cast<std::uint32_t>(s.frame_id.size()));
  b += s.frame_id;
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  bytes_ += b.size();
}

std::uint64_t LocalizerLogWriter::flush() {
  out_.flush();
  if (!out_) throw InputError(path_ + ": cannot write the localizer log");
  return bytes_;
}

LocalizerReplay replay_localizer_log(const std::string& path, std::uint64_t bytes, Localizer& localizer) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": missing (the checkpoint's localizer log)");
  if (std::filesystem::file_size(path, ec) < bytes || bytes < kMagicBytes)
    throw InputError(path + ": shorter than the " + std::to_string(bytes) + " bytes its checkpoint names");
  std::ifstream in(path, std::ios::binary);
  std::vector<char> data(static_cast<std::size_t>(bytes));
  if (!in.read(data.data(), static_cast<std::streamsize>(bytes))) throw InputError(path + ": cannot be read");
  if (std::memcmp(data.data(), kMagic, kMagicBytes) != 0) throw InputError(path + ": not a localizer log");
  Reader r(path, std::move(data));
  for (std::size_t i = 0; i < kMagicBytes; ++i) r.get<char>();
  LocalizerReplay out;
  while (!r.done()) {
    const char kind = r.get<char>();
    if (kind == 'O') {
      const double stamp = r.get<double>();
      hal::Pose2 p;
      p.x_m = r.get<double>();
      p.y_m = r.get<double>();
      p.yaw_rad = r.get<double>();
      localizer.add_odometry(p, stamp);
      out.last_odometry = p;
    } else if (kind == 'I') {
      hal::ImuSample s;
      s.stamp = r.get<double>();
      for (int i = 0; i < 3; ++i) s.angular_velocity_radps[i] = r.get<double>();
      for (int i = 0; i < 3; ++i) s.linear_acceleration_mps2[i] = r.get<double>();
      const double w = r.get<double>(), x = r.get<double>(), y = r.get<double>(), z = r.get<double>();
      s.orientation = Eigen::Quaterniond(w, x, y, z);
      localizer.add_imu(s);
    } else if (kind == 'S') {
      hal::LaserScan s;
      s.stamp = r.get<double>();
      for (float* f : {&s.angle_min_rad, &s.angle_max_rad, &s.angle_increment_rad, &s.time_increment_s, &s.scan_time_s, &s.range_min_m, &s.range_max_m})
        *f = r.get<float>();
      s.ranges_m = r.floats();
      s.intensities = r.floats();
      const auto n = r.get<std::uint32_t>();
      if (n > 256) r.fail("a frame id of " + std::to_string(n) + " bytes");
      s.frame_id.clear();
      for (std::uint32_t i = 0; i < n; ++i) s.frame_id += r.get<char>();
      localizer.add_scan(s);
    } else {
      r.fail("unknown record kind");
    }
    ++out.records;
  }
  return out;
}

}  // namespace aimbot::stack::robot
