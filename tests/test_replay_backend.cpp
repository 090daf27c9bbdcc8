// The replay backend plays a log through the HAL roles in log time.
#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "test_util.hpp"

namespace aimbot::hal {
namespace {

TEST(ReplayBackend, PlaysScansAndOdometryInLogTime) {
  const std::string dir = test::temp_dir("replay");
  // Two FLASER lines of 3 beams: ranges, laser pose, odometry pose, stamps.
  const std::string log = test::write_file(dir + "/two.clf",
      "FLASER 3 1.0 2.0 3.0 0 0 0 0.5 0.25 0.1 100.0 host 100.0\n"
      "FLASER 3 1.5 2.5 3.5 0 0 0 0.7 0.25 0.2 100.2 host 100.2\n");
  ReplayBackend replay = ReplayBackend::open(log);
  const RobotInterfaces io = replay.interfaces();
  ASSERT_TRUE(io.clock && io.laser && io.odometry);
  EXPECT_EQ(io.drive, nullptr);  // a log cannot be driven
  EXPECT_FALSE(io.laser->take_scan().has_value());  // nothing before the first advance
  ASSERT_TRUE(replay.advance());
  EXPECT_DOUBLE_EQ(io.clock->now(), 100.0);
  auto scan = io.laser->take_scan();
  ASSERT_TRUE(scan.has_value());
  EXPECT_FLOAT_EQ(scan->ranges_m[1], 2.0f);
  EXPECT_FALSE(io.laser->take_scan().has_value());  // taken once
  ASSERT_TRUE(io.odometry->pose().has_value());
  EXPECT_DOUBLE_EQ(io.odometry->pose()->x_m, 0.5);
  ASSERT_TRUE(replay.advance());
  EXPECT_DOUBLE_EQ(io.clock->now(), 100.2);
  EXPECT_DOUBLE_EQ(io.odometry->pose()->yaw_rad, 0.2);
  EXPECT_FALSE(replay.advance());
  EXPECT_NEAR(replay.span_s(), 0.2, 1e-9);
}

TEST(ReplayBackend, ABadLogIsAnInputError) {
  const std::string dir = test::temp_dir("replay_bad");
  EXPECT_THROW(ReplayBackend::open(dir + "/missing.clf"), InputError);
}

}  // namespace
}  // namespace aimbot::hal
