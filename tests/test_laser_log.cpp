// CARMEN laser logs (plain and gzip) and odometry interpolation: errors naming
// file and line, and the real benchmark logs when present. Bags: test_rosbag_log.cpp.
#include <gtest/gtest.h>

#include "non_regular_files.hpp"
#include "test_util.hpp"
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/laser_log.hpp"

#ifdef AIMBOT_TEST_HAVE_ZLIB
#include <zlib.h>
#endif

namespace fs = std::filesystem;
using aimbot::InputError;
using aimbot::io::LaserLog;
using aimbot::io::StampedPose2;

namespace {

constexpr double kPi = 3.14159265358979323846;

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("aimbot_test_laser_log_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string write_text(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

fs::path data_dir() { return aimbot::test::data_dir(); }

// The InputError message of read_carmen_log on `text`, which must be exactly
// one line starting with "PATH: line N: ".
std::string carmen_error(const std::string& text, int line_no) {
  const std::string path = write_text("bad.clf", text);
  try {
    aimbot::io::read_carmen_log(path);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    const std::string prefix = path + ": line " + std::to_string(line_no) + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    return msg;
  }
  ADD_FAILURE() << "no InputError for: " << text;
  return "";
}

const std::string kFlaserTail = " 1.0 2.0 0.5 1.1 2.1 0.6 1000.25 host 0.25\n";

const std::string kSyntheticLog =
    "# message formats defined: PARAM ODOM FLASER\n"
    "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
    "\n"
    "ODOM 0.5 0.25 0.1 0.3 0.0 0.0 999.5 host 0.1\n"
    "FLASER 3 1.50 81.91 nan" +
    kFlaserTail +
    "# a comment\n"
    "NEFF 15\n"
    "ODOM 1.5 0.75 -0.1 0.3 0.0 0.0 1000.5 host 0.6\n"
    "FLASER 5 1 2 3 4 5 3.0 4.0 -3.0 3.1 4.1 -3.1 1001.0 host 1.0";  // no final newline

void expect_synthetic(const LaserLog& log) {
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.comment_lines, 2u);
  EXPECT_EQ(log.skipped_messages, 2u);  // PARAM and NEFF
  EXPECT_EQ(log.invalid_beams, 1u);
  ASSERT_EQ(log.odometry.size(), 2u);
  EXPECT_DOUBLE_EQ(log.odometry[0].stamp, 999.5);
  EXPECT_DOUBLE_EQ(log.odometry[1].pose.x_m, 1.5);
  EXPECT_DOUBLE_EQ(log.odometry[1].pose.yaw_rad, -0.1);

  const auto& r = log.records[0];
  EXPECT_DOUBLE_EQ(r.scan.stamp, 1000.25);
  EXPECT_EQ(r.scan.frame_id, "laser");
  EXPECT_FLOAT_EQ(r.scan.angle_min_rad, static_cast<float>(-kPi / 2));
  EXPECT_FLOAT_EQ(r.scan.angle_max_rad, static_cast<float>(kPi / 2));
  EXPECT_FLOAT_EQ(r.scan.angle_increment_rad, static_cast<float>(kPi / 2));
  EXPECT_FLOAT_EQ(r.scan.range_max_m, 50.0f);
  ASSERT_EQ(r.scan.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(r.scan.ranges_m[0], 1.5f);
  EXPECT_TRUE(std::isinf(r.scan.ranges_m[1]) && r.scan.ranges_m[1] > 0) << "81.91 m is CARMEN's no-return";
  EXPECT_TRUE(std::isnan(r.scan.ranges_m[2]));
  ASSERT_TRUE(r.has_laser_pose && r.has_odom);
  EXPECT_DOUBLE_EQ(r.laser_pose.x_m, 1.0);
  EXPECT_DOUBLE_EQ(r.laser_pose.yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(r.odom.x_m, 1.1);
  EXPECT_DOUBLE_EQ(r.odom.y_m, 2.1);
  EXPECT_DOUBLE_EQ(r.odom.yaw_rad, 0.6);

  const auto& r2 = log.records[1];
  EXPECT_FLOAT_EQ(r2.scan.angle_increment_rad, static_cast<float>(kPi / 4));
  EXPECT_NEAR(r2.odom.yaw_rad, -3.1, 1e-12);
  EXPECT_NEAR(r2.laser_pose.yaw_rad, -3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r2.scan.stamp, 1001.0);
}

}  // namespace

TEST(CarmenLog, ParsesSyntheticLog) {
  expect_synthetic(aimbot::io::read_carmen_log(write_text("a.clf", kSyntheticLog)));
}

TEST(CarmenLog, ReadLaserLogDispatchesOnExtension) {
  expect_synthetic(aimbot::io::read_laser_log(write_text("a.log", kSyntheticLog)));
}

TEST(CarmenLog, BadLinesNameFileAndLine) {
  const std::string head = "# header\nPARAM a b c d\n";
  EXPECT_NE(carmen_error(head + "FLASER 3 1 2 3 1.0 2.0 0.5 1.1 2.1 0.6 1000.25\n", 3).find("truncated FLASER"),
            std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 3 1 2 3 4" + kFlaserTail, 3).find("beam count mismatch"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 2 1 2 3" + kFlaserTail, 3).find("beam count mismatch"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 3 1 abc 3" + kFlaserTail, 3).find("range is not a number: 'abc'"),
            std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 0" + kFlaserTail, 3).find("must be positive"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER x 1 2" + kFlaserTail, 3).find("beam count is not a number"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER\n", 3).find("no beam count"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 2 1 2 nan 2.0 0.5 1.1 2.1 0.6 1000.25 host 0.25\n", 3).find("not finite"),
            std::string::npos);
  // A pose jumping to 1e9 m is a corrupt line, not a place (issue 14: it
  // overflowed the SLAM grid's cell index).
  EXPECT_NE(carmen_error(head + "FLASER 2 1 2 1e9 2.0 0.5 1.1 2.1 0.6 1000.25 host 0.25\n", 3).find("beyond 1000 km"), std::string::npos);
  EXPECT_NE(carmen_error(head + "ODOM 1 -2e9 3 0 0 0 1000.0 host 0.5\n", 3).find("beyond 1000 km"), std::string::npos);
  EXPECT_NE(carmen_error(head + "FLASER 2 1 2 1.0 2.0 0.5 1.1 2.1 0.6 inf host 0.25\n", 3).find("ipc_timestamp"),
            std::string::npos);
  EXPECT_NE(carmen_error(head + "ODOM 1 2 3 0 0 0 1000.0 host\n", 3).find("ODOM needs 10 fields"), std::string::npos);
  EXPECT_NE(carmen_error("ODOM 1 2 3 0 0 0 1000.0 host 0.5\nODOM 1 2 x 0 0 0 1 h 0\n", 2).find("'x'"),
            std::string::npos);
}

TEST(CarmenLog, MissingFileIsInputError) {
  const std::string path = (scratch("none") / "no.clf").string();
  try {
    aimbot::io::read_carmen_log(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": CARMEN log not found", 0), 0u) << e.what();
  }
}

// /dev/zero as a log spun for ever, a FIFO blocked in open: refused before
// opening, as are folders, symlink loops and over-long names, .gz or not.
TEST(CarmenLog, NonRegularFilesAreRefusedQuickly) {
  for (const char* name : {"x.clf", "x.log.gz"})
    aimbot::test::expect_non_regular_refused(scratch(name).string() + ".d", name,
                                             [](const std::string& p) { aimbot::io::read_carmen_log(p); });
  aimbot::test::expect_non_regular_refused(scratch("laser").string(), "x.log",
                                           [](const std::string& p) { aimbot::io::read_laser_log(p); });
}

// A regular file that is not text: a NUL byte was silently cut out of the
// line, and a line without end grew without bound (a gzip bomb, or zeros).
TEST(CarmenLog, NulBytesAndEndlessLinesAreErrors) {
  EXPECT_NE(carmen_error("ODOM 1 2 3 0 0 0 1000.0 host 0.5\nODOM 1 2" + std::string(1, '\0') + " 3 0 0 0 1000.0 host 0.5\n", 2).find("NUL byte"),
            std::string::npos);
  EXPECT_NE(carmen_error(std::string(std::size_t{17} << 20, '1'), 1).find("longer than"), std::string::npos);
}

#ifdef AIMBOT_TEST_HAVE_ZLIB
TEST(CarmenLog, ReadsGzipAndRejectsTruncatedGzip) {
  ASSERT_TRUE(aimbot::io::carmen_gzip_supported());
  std::string big = kSyntheticLog + "\n";
  for (int i = 0; i < 2000; ++i)  // large enough that a truncated copy ends inside the deflate stream
    big += "ODOM " + std::to_string(i) + " 0.25 0.1 0.3 0.0 0.0 " + std::to_string(2000 + i) + " host 0.1\n";
  const std::string path = scratch("log.gz").string();
  gzFile gz = gzopen(path.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, big.data(), static_cast<unsigned>(big.size())), static_cast<int>(big.size()));
  ASSERT_EQ(gzclose(gz), Z_OK);
  const LaserLog log = aimbot::io::read_carmen_log(path);
  EXPECT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.odometry.size(), 2002u);

  const std::string cut = scratch("cut.gz").string();
  fs::copy_file(path, cut);
  fs::resize_file(cut, fs::file_size(path) / 2);
  try {
    aimbot::io::read_carmen_log(cut);
    FAIL() << "truncated gzip accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(cut + ": line ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("read error"), std::string::npos) << e.what();
  }
}
#endif

TEST(InterpolateOdometry, LinearWithShortestYawArc) {
  const std::vector<StampedPose2> odo = {{10.0, {0.0, 0.0, 3.0}}, {11.0, {1.0, 2.0, -3.0}}, {20.0, {5.0, 5.0, 0.0}}};
  const auto mid = aimbot::io::interpolate_odometry(odo, 10.25, 1.0);
  ASSERT_TRUE(mid);
  EXPECT_DOUBLE_EQ(mid->x_m, 0.25);
  EXPECT_DOUBLE_EQ(mid->y_m, 0.5);
  // 3.0 -> -3.0 the short way passes through pi: a quarter of 2pi-6.
  EXPECT_NEAR(mid->yaw_rad, 3.0 + 0.25 * (2 * kPi - 6.0), 1e-12);
  const auto exact = aimbot::io::interpolate_odometry(odo, 11.0, 1.0);
  ASSERT_TRUE(exact);
  EXPECT_DOUBLE_EQ(exact->x_m, 1.0);
  EXPECT_FALSE(aimbot::io::interpolate_odometry(odo, 9.99, 1.0));
  EXPECT_FALSE(aimbot::io::interpolate_odometry(odo, 20.01, 1.0));
  EXPECT_FALSE(aimbot::io::interpolate_odometry(odo, 15.0, 1.0)) << "9 s gap";
  EXPECT_TRUE(aimbot::io::interpolate_odometry(odo, 15.0, 10.0));
  EXPECT_FALSE(aimbot::io::interpolate_odometry({}, 15.0, 10.0));
}

TEST(CarmenLog, RealMitCsail) {
  const fs::path path = data_dir() / "slam2d" / "mit-csail.clf";
  if (!fs::exists(path)) GTEST_SKIP() << "not found: " << path << " (set AIMBOT_DATA_DIR)";
  const LaserLog log = aimbot::io::read_carmen_log(path.string());
  ASSERT_EQ(log.records.size(), 1988u);
  EXPECT_EQ(log.comment_lines, 3u);
  EXPECT_EQ(log.skipped_messages, 0u);
  EXPECT_EQ(log.invalid_beams, 0u);
  std::size_t no_return = 0;
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const auto& s = log.records[i].scan;
    ASSERT_EQ(s.ranges_m.size(), 361u) << i;
    EXPECT_NEAR(s.angle_increment_rad * 180.0 / kPi, 0.5, 1e-5);
    if (i > 0) {
      EXPECT_GT(s.stamp, log.records[i - 1].scan.stamp) << i;
    }
    for (float r : s.ranges_m) no_return += std::isinf(r) ? 1 : 0;
  }
  EXPECT_EQ(no_return, 23711u);  // every 81.91 in the file, and nothing else
  EXPECT_DOUBLE_EQ(log.records.front().scan.stamp, 1134864629.895182);
}

TEST(CarmenLog, RealCorrectedGzipLogs) {
  const fs::path intel = data_dir() / "slam2d" / "intel-corrected.log.gz";
  const fs::path csail = data_dir() / "slam2d" / "csail-corrected.log.gz";
  if (!fs::exists(intel) || !fs::exists(csail)) GTEST_SKIP() << "not found: " << intel << " (set AIMBOT_DATA_DIR)";
  if (!aimbot::io::carmen_gzip_supported()) GTEST_SKIP() << "built without zlib";
  const LaserLog a = aimbot::io::read_carmen_log(intel.string());
  EXPECT_EQ(a.records.size(), 910u);
  EXPECT_EQ(a.odometry.size(), 14541u);
  EXPECT_EQ(a.skipped_messages, 912u);  // 910 NEFF + 2 PARAM
  EXPECT_EQ(a.records.front().scan.ranges_m.size(), 180u);
  const LaserLog b = aimbot::io::read_carmen_log(csail.string());
  EXPECT_EQ(b.records.size(), 406u);
  EXPECT_EQ(b.records.front().scan.ranges_m.size(), 361u);
}
