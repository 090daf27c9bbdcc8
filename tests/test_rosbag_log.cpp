// ROS 1 bags through rosbag_storage: the real Intel bag, and truncated,
// corrupt or foreign files giving one-line InputErrors instead of crashes.
#include <gtest/gtest.h>

#include "non_regular_files.hpp"
#include "test_util.hpp"
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/laser_log.hpp"

namespace fs = std::filesystem;
using aimbot::InputError;
using aimbot::io::LaserLog;

namespace {

constexpr double kPi = 3.14159265358979323846;

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("aimbot_test_rosbag_log_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string write_bytes(const std::string& name, const std::string& bytes) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

fs::path intel_bag() {
  const fs::path data = aimbot::test::data_dir();
  return data / "slam2d" / "intel.orig.bag";
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Expects read_rosbag_log(path) to throw a one-line InputError starting with
// "PATH: " and returns its message.
std::string bag_error(const std::string& path) {
  try {
    aimbot::io::read_rosbag_log(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  return "";
}

}  // namespace

TEST(RosbagLog, RealIntelBag) {
  const fs::path path = intel_bag();
  if (!fs::exists(path)) GTEST_SKIP() << "not found: " << path << " (set AIMBOT_DATA_DIR)";
  const LaserLog log = aimbot::io::read_laser_log(path.string());
  ASSERT_EQ(log.records.size(), 13631u);
  EXPECT_EQ(log.odometry.size(), 26915u);
  EXPECT_GT(log.skipped_messages, 0u);  // /tf, /tf_static
  std::size_t with_odom = 0;
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const auto& s = log.records[i].scan;
    ASSERT_EQ(s.ranges_m.size(), 180u) << i;
    if (i > 0) {
      EXPECT_GT(s.stamp, log.records[i - 1].scan.stamp) << i;
    }
    with_odom += log.records[i].has_odom ? 1 : 0;
  }
  const auto& s0 = log.records.front().scan;
  EXPECT_EQ(s0.frame_id, "laser");
  EXPECT_NEAR(s0.angle_min_rad, -kPi / 2, 1e-5);
  EXPECT_NEAR(s0.angle_increment_rad, kPi / 179, 1e-6);
  EXPECT_NEAR(s0.stamp, 976052857.337530, 1e-6);
  EXPECT_EQ(with_odom, log.records.size() - 1);  // the last scan comes 8.8 ms after the last odometry
  EXPECT_FALSE(log.records.back().has_odom);
  EXPECT_NEAR(log.records.back().scan.stamp - s0.stamp, 2691.0, 1.0);
  EXPECT_EQ(aimbot::io::odometry_trajectory(log).size(), with_odom);
}

TEST(RosbagLog, TruncatedCorruptOrForeignFileIsInputErrorNamingFile) {
  const fs::path path = intel_bag();
  if (!fs::exists(path)) GTEST_SKIP() << "not found: " << path << " (set AIMBOT_DATA_DIR)";
  const std::string bag = read_bytes(path);
  EXPECT_NE(bag_error(write_bytes("cut.bag", bag.substr(0, 100 * 1000))).find("truncated"), std::string::npos);
  EXPECT_NE(bag_error(write_bytes("text.bag", "FLASER 1 2\n")).find("cannot read ROS bag"), std::string::npos);
  bag_error((scratch("x") / "missing.bag").string());

  // The start of the first bz2 chunk overwritten: the codec's checksum fails.
  std::string garbled = bag;
  for (std::size_t i = 5000; i < 60000; ++i) garbled[i] = static_cast<char>((i * 7919) & 0xff);
  bag_error(write_bytes("garbled.bag", garbled));

  // The first message offset of every INDEX_DATA record (op 0x04) pointing
  // past its chunk: rosbag_storage alone reads out of bounds (SIGSEGV).
  std::string bad_index = bag;
  std::size_t pos = 13;  // after "#ROSBAG V2.0\n"; records: u32 header_len, header, u32 data_len, data
  int corrupted = 0;
  while (pos + 8 <= bag.size()) {
    std::uint32_t header_len = 0, data_len = 0;
    std::memcpy(&header_len, bag.data() + pos, 4);
    std::memcpy(&data_len, bag.data() + pos + 4 + header_len, 4);
    if (bag.substr(pos + 4, header_len).find(std::string("\x04\0\0\0op=\x04", 8)) != std::string::npos) {
      for (std::size_t k = 8; k < 12; ++k) bad_index[pos + 8 + header_len + k] = '\x7f';  // entry 0: sec nsec offset
      ++corrupted;
    }
    pos += 8 + header_len + data_len;
  }
  ASSERT_GT(corrupted, 100);
  EXPECT_NE(bag_error(write_bytes("bad_index.bag", bad_index)).find("points to offset 2139062143"), std::string::npos);
}

TEST(RosbagLog, WrongTopicTypeOrMissingTopicIsInputError) {
  const fs::path path = intel_bag();
  if (!fs::exists(path)) GTEST_SKIP() << "not found: " << path << " (set AIMBOT_DATA_DIR)";
  const std::string p = path.string();
  try {
    aimbot::io::read_rosbag_log(p, "/odom", "/scan");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), p + ": topic /odom carries nav_msgs/Odometry, expected sensor_msgs/LaserScan");
  }
  try {
    aimbot::io::read_rosbag_log(p, "/base_scan");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              p + ": no sensor_msgs/LaserScan on /base_scan (topics: /odom, /scan, /tf, /tf_static)");
  }
}

// A FIFO would block the bag's open, /dev/zero be walked for ever: refused
// before opening, through either entry point.
TEST(RosbagLog, NonRegularFilesAreRefusedQuickly) {
  aimbot::test::expect_non_regular_refused(scratch("nonregular").string(), "x.bag",
                                           [](const std::string& p) { aimbot::io::read_rosbag_log(p); });
  aimbot::test::expect_non_regular_refused(scratch("dispatch").string(), "x.bag",
                                           [](const std::string& p) { aimbot::io::read_laser_log(p); });
}
