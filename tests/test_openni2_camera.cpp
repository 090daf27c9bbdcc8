// The Xtion's driver through OpenNI2 (issue 13), on OpenNI2's own test
// device ("Dummy", in Debian's libopenni2-0: no hardware): frames arrive in
// metres with the stream's intrinsics and the pan-tilt pose of the moment;
// a device that is not there is refused with its name.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "wall_clock.hpp"

#include "aimbot/hal/real/openni2_camera.hpp"
#include "aimbot/hal/real/serial_port.hpp"

namespace aimbot::hal::real {
namespace {

using test::WallClock;

class FixedPtu : public PanTilt {
 public:
  double pan = 0.5, tilt = -0.2;
  void command(double, double) override {}
  PanTiltState state() const override { return {0.0, pan, tilt, false}; }
};

RobotDescription robot() {
  RobotDescription r;
  r.T_pan_tilt.translation() = Eigen::Vector3d(0.0, 0.0, 0.1);
  return r;
}

TEST(OpenNi2Camera, StreamsFramesFromOpenNi2sTestDevice) {
  WallClock clock;
  FixedPtu ptu;
  OpenNi2Config c;
  c.uri = "Dummy";
  OpenNi2Camera camera(c, robot(), &ptu, clock);
  const CameraIntrinsics k = camera.intrinsics();
  EXPECT_EQ(k.width_px, 320);
  EXPECT_EQ(k.height_px, 240);
  EXPECT_GT(k.fx_px, 100.0);
  std::optional<RgbdFrame> f;
  for (int i = 0; i < 300 && !f; ++i) {
    f = camera.take_frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(f) << "no frame in 3 s";
  EXPECT_EQ(f->depth_m.size(), 320u * 240u);
  EXPECT_EQ(f->rgb.size(), 3u * 320u * 240u);
  for (const float d : f->depth_m) ASSERT_TRUE(d >= 0.0f && d < 65.6f);
  EXPECT_TRUE(f->T_base_camera.isApprox(robot().T_base_camera(0.5, -0.2))) << "the pan-tilt pose of the moment";
  EXPECT_GE(camera.status().frames, 1u);
}

TEST(OpenNi2Camera, ADeviceThatIsNotThereIsRefusedWithItsName) {
  WallClock clock;
  OpenNi2Config c;
  c.uri = "no-such-xtion";
  try {
    OpenNi2Camera camera(c, robot(), nullptr, clock);
    ADD_FAILURE() << "opened a device that is not there";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-xtion"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimbot::hal::real
