// hal/dds's conversions and its ros2: YAML block, without DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "aimbot/hal/dds/ros2_bridge_yaml.hpp"
#include "aimbot/hal/dds/ros2_convert.hpp"
#include "aimbot/hal/error.hpp"

namespace aimbot::hal::dds {
namespace {

TEST(Ros2Convert, TimeIsFloorSecondsAndTheRestInNanoseconds) {
  EXPECT_EQ(to_ros_time(1234.75).sec, 1234);
  EXPECT_EQ(to_ros_time(1234.75).nanosec, 750000000u);
  EXPECT_EQ(to_ros_time(-0.25).sec, -1);  // floor, so nanosec stays positive
  EXPECT_EQ(to_ros_time(-0.25).nanosec, 750000000u);
  const RosTime carry = to_ros_time(2.9999999999);  // rounds up to the next second
  EXPECT_EQ(carry.sec, 3);
  EXPECT_EQ(carry.nanosec, 0u);
  EXPECT_DOUBLE_EQ(from_ros_time(to_ros_time(17.5)), 17.5);
  EXPECT_THROW(to_ros_time(std::nan("")), LogicError);
  EXPECT_THROW(to_ros_time(3e9), LogicError);
}

TEST(Ros2Convert, YawQuaternionRoundTripsAndIsAboutZ) {
  for (double yaw : {0.0, 0.3, -2.0, 3.1}) {
    const Eigen::Quaterniond q = yaw_quaternion(yaw);
    EXPECT_NEAR(q.z(), std::sin(yaw / 2), 1e-15);
    EXPECT_NEAR(q.w(), std::cos(yaw / 2), 1e-15);
    EXPECT_NEAR(quaternion_yaw(q), yaw, 1e-12);
  }
}

TEST(Ros2Convert, RgbPacksAsPclDoes) {
  const float f = pack_rgb_float(Rgb8(0x12, 0x34, 0x56));
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  EXPECT_EQ(u, 0x00123456u);
  EXPECT_EQ(unpack_rgb_float(f), Rgb8(0x12, 0x34, 0x56));
}

TEST(Ros2Convert, TopicNamesCarryThePrefixAndNamespace) {
  EXPECT_EQ(ros2_topic_name("", "scan"), "rt/scan");
  EXPECT_EQ(ros2_topic_name("robot1", "camera/points"), "rt/robot1/camera/points");
  EXPECT_EQ(ros2_topic_name("/fleet/robot_2", "tf"), "rt/fleet/robot_2/tf");
  EXPECT_EQ(ros2_topic_name("/", "scan"), "rt/scan");  // the root namespace
  for (const char* bad : {"1robot", "a//b", "a/", "a-b", "//"}) EXPECT_EQ(ros2_topic_name(bad, "scan"), "") << bad;
}

std::string write_yaml(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Ros2Yaml, ReadsTheBlockAndRejectsUnknownKeys) {
  Ros2Config c;
  read_ros2_config(io::CheckedYaml::load_file(write_yaml("ros2_ok.yaml", "enabled: true\ndomain_id: 7\nnamespace: robot1\n")), c);
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.bridge.domain_id, 7);
  EXPECT_EQ(c.bridge.namespace_prefix, "robot1");
  Ros2Config d;
  EXPECT_THROW(read_ros2_config(io::CheckedYaml::load_file(write_yaml("ros2_typo.yaml", "enabeld: true\n")), d), InputError);
  EXPECT_THROW(read_ros2_config(io::CheckedYaml::load_file(write_yaml("ros2_dom.yaml", "domain_id: 300\n")), d), InputError);
  try {
    read_ros2_config(io::CheckedYaml::load_file(write_yaml("ros2_ns.yaml", "namespace: 'a b'\n")), d);
    ADD_FAILURE() << "bad namespace accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("namespace"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimbot::hal::dds
