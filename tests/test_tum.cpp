// TUM trajectory files: round trip, tolerated variants, errors naming the
// line, non-regular files refused quickly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/tum.hpp"
#include "non_regular_files.hpp"

namespace fs = std::filesystem;
using aimbot::InputError;
using aimbot::hal::StampedPose;

namespace {

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = "aimbot_test_tum_" + std::string(info->name()) + "_" + std::to_string(::getpid());
  fs::path d = fs::temp_directory_path() / dir;
  fs::create_directories(d);
  return d / name;
}

fs::path write_text(const std::string& name, const std::string& s) {
  const fs::path p = scratch(name);
  std::ofstream(p) << s;
  return p;
}

std::string read_error(const fs::path& p) {
  try {
    aimbot::io::read_tum(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Tum, RoundTripKeepsStampsPositionsAndRotations) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    StampedPose p;
    p.stamp = 1305031102.160407 + 0.0333 * i;
    const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(i), std::cos(2.0 * i), 0.3).normalized();
    p.T = Eigen::Translation3d(12.345678 * std::sin(0.1 * i), -3.0 + 0.01 * i, 0.5) * Eigen::AngleAxisd(0.07 * i - 1.5, axis);
    poses.push_back(p);
  }
  const fs::path path = scratch("traj.txt");
  aimbot::io::write_tum(path.string(), poses);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const std::vector<StampedPose> back = aimbot::io::read_tum(path.string());
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back[i].stamp, poses[i].stamp, 1e-6) << i;
    EXPECT_LT((back[i].T.translation() - poses[i].T.translation()).norm(), 1e-7) << i;
    const double angle = Eigen::AngleAxisd(back[i].T.rotation().transpose() * poses[i].T.rotation()).angle();
    EXPECT_LT(angle, 1e-7) << i;
  }
}

TEST(Tum, SkipsCommentsAndBlankLinesAcceptsTabsCommasAndUnsortedStamps) {
  const fs::path p = write_text("ok.txt",
                                "# timestamp tx ty tz qx qy qz qw\n"
                                "\n"
                                "2.0 1 2 3 0 0 0 1\n"
                                "   # indented comment\n"
                                "1.5\t4\t5\t6\t0\t0\t0.7071068\t0.7071068\r\n"
                                "1.5,7,8,9,0,0,0,1\n");
  const auto poses = aimbot::io::read_tum(p.string());
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[0].stamp, 2.0);
  EXPECT_DOUBLE_EQ(poses[1].stamp, 1.5);  // kept in file order
  EXPECT_EQ(poses[1].T.translation(), Eigen::Vector3d(4, 5, 6));
  EXPECT_NEAR(Eigen::AngleAxisd(poses[1].T.rotation()).angle(), M_PI / 2, 1e-6);
  EXPECT_NEAR((poses[1].T.rotation() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-6);
  EXPECT_EQ(poses[2].T.translation(), Eigen::Vector3d(7, 8, 9));
}

TEST(Tum, WrongColumnCountNamesFileAndLine) {
  const fs::path p = write_text("cols.txt",
                                "# header\n"
                                "1.0 0 0 0 0 0 0 1\n"
                                "2.0 0 0 0 0 0 0 1\n"
                                "3.0 0 0 0 0 0 1\n");
  const std::string msg = read_error(p);
  EXPECT_NE(msg.find(p.string() + ": line 4: expected 8 columns"), std::string::npos) << msg;
  EXPECT_NE(msg.find("got 7"), std::string::npos) << msg;

  const fs::path q = write_text("extra.txt", "1.0 0 0 0 0 0 0 1 9\n");
  EXPECT_NE(read_error(q).find("line 1: expected 8 columns"), std::string::npos);
}

TEST(Tum, BadFieldsNameLineAndColumn) {
  struct Case {
    std::string line, expect;
  } cases[] = {
      {"1.0 0 0 zero 0 0 0 1", "line 2: tz is not a number"},
      {"1.0 0 0 0 0 0 0 1x", "line 2: qw is not a number"},
      {"nan 0 0 0 0 0 0 1", "line 2: timestamp is not finite"},
      {"1.0 0 NaN 0 0 0 0 1", "line 2: ty is not finite"},
      {"1.0 0 0 0 0 0 0 inf", "line 2: qw is not finite"},
      {"1.0 0 0 0 0 0 0 0", "line 2: quaternion norm"},
      {"1.0 0 0 0 1 2 3 4", "line 2: quaternion norm"},
      {"1.0 0 0 0 0 0 0 1.02", "line 2: quaternion norm"},  // more than 1% off
      {"1.0 1e308 0 0 0 0 0 1", "line 2: translation of"},
      {"1.0 0 -2e6 0 0 0 0 1", "line 2: translation of 2000000"},
  };
  for (const Case& c : cases) {
    const fs::path p = write_text("bad.txt", "0.5 0 0 0 0 0 0 1\n" + c.line + "\n");
    const std::string msg = read_error(p);
    EXPECT_NE(msg.find(p.string() + ": " + c.expect), std::string::npos) << c.line << " -> " << msg;
  }
}

TEST(Tum, MissingFileNamesFile) {
  const std::string msg = read_error("/nonexistent/dir/traj.txt");
  EXPECT_NE(msg.find("/nonexistent/dir/traj.txt: TUM trajectory not found"), std::string::npos) << msg;
}

TEST(Tum, Pose2ToStampedIsYawAboutZAtZeroHeight) {
  const StampedPose p = aimbot::io::pose2_to_stamped(4.5, {1.0, -2.0, M_PI / 2});
  EXPECT_DOUBLE_EQ(p.stamp, 4.5);
  EXPECT_TRUE(p.T.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 0.0)));
  // Body x points along world +y after a +90 deg yaw (REP-103, CCW).
  EXPECT_LT((p.T.rotation() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((p.T.rotation() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(Tum, NearUnitQuaternionIsNormalised) {
  const auto poses = aimbot::io::read_tum(write_text("near.txt", "1.0 1e6 0 0 0 0 0 1.009\n").string());
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_LT((poses[0].T.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_EQ(poses[0].T.translation().x(), 1e6);
}

TEST(Tum, NonRegularFilesAreRefusedQuickly) {
  aimbot::test::expect_non_regular_refused(scratch("nonregular").string(), "traj.txt",
                                           [](const std::string& p) { aimbot::io::read_tum(p); });
}

TEST(Tum, NonFinitePosesAreNeverWritten) {
  for (const double bad : {std::nan(""), static_cast<double>(INFINITY)}) {
    std::vector<StampedPose> poses(3);
    poses[1].T.translation().y() = bad;
    const fs::path path = scratch("traj.txt");
    fs::remove(path);
    EXPECT_THROW(aimbot::io::write_tum(path.string(), poses), aimbot::LogicError);
    EXPECT_FALSE(fs::exists(path));
    poses[1].T.translation().y() = 0.0;
    poses[2].stamp = bad;
    EXPECT_THROW(aimbot::io::write_tum(path.string(), poses), aimbot::LogicError);
    EXPECT_FALSE(fs::exists(path));
  }
}
