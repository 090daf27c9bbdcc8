// Reading a robot bag (robot_bag.hpp) through rosbag_storage, with the same
// defences as read_rosbag_log (rosbag_log.cpp): the framing checked before
// rosbag opens the file, every topic's type and md5sum checked, decoding
// bounded by DecodeLimit, every library exception an InputError.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/robot_bag.hpp"
#include "robot_bag_decode.hpp"
#include "rosbag_framing.hpp"

namespace aimbot::io {
namespace {

using namespace detail;

// A depth image's parts waiting to be joined by header stamp (ns).
struct FrameParts {
  std::map<std::int64_t, Received<std::vector<float>>> depth;  // with its size below
  std::map<std::int64_t, std::pair<std::uint32_t, std::uint32_t>> size;
  std::map<std::int64_t, ImageMsg> colour;
  std::map<std::int64_t, hal::CameraIntrinsics> info;
  std::map<std::int64_t, Eigen::Isometry3d> T_base_camera;
};

class Reader {
 public:
  Reader(const std::string& path, const RobotBagTopics& topics) : path_(path), t_(topics) {}

  RobotBag read() {
    require_regular_file(path_, "ROS bag");
    check_framing(path_);
    rosbag::Bag bag;
    bag.open(path_, rosbag::bagmode::Read);
    read_exact_stamps(bag);
    rosbag::View view(bag);
    check_types(view);
    for (const rosbag::MessageInstance& m : view) dispatch(m);
    join_frames();
    if (out_.pan_tilt.size() != moving_.size())
      throw input_error(path_, "", std::to_string(moving_.size()) + " messages on " + t_.pan_tilt_moving + " for " +
                                       std::to_string(out_.pan_tilt.size()) + " on " + t_.pan_tilt_state);
    for (std::size_t i = 0; i < moving_.size(); ++i) out_.pan_tilt[i].value.moving = moving_[i];
    return std::move(out_);
  }

 private:
  void read_exact_stamps(rosbag::Bag& bag) {
    rosbag::View view(bag, rosbag::TopicQuery(t_.exact_stamps));
    check_connections<Float64Msg>(path_, view, t_.exact_stamps);
    std::size_t index = 0;
    for (const rosbag::MessageInstance& m : view) {
      const auto msg = instance<Float64Msg>(m, index++);
      const std::optional<ros::Time> r = ros_time_of(msg->data);
      if (!r || ns_of(*r) != ns_of(m.getTime()))
        Where{path_, t_.exact_stamps, index - 1}.fail("stamp " + std::to_string(msg->data) + " s is not its bag time");
      exact_.emplace(ns_of(m.getTime()), msg->data);
      out_.exact_stamps = true;
    }
  }

  void check_types(rosbag::View& view) {
    check_connections<ScanMsg>(path_, view, t_.scan);
    check_connections<ImuMsg>(path_, view, t_.imu);
    check_connections<ImageMsg>(path_, view, t_.depth);
    check_connections<ImageMsg>(path_, view, t_.colour);
    check_connections<CameraInfoMsg>(path_, view, t_.camera_info);
    check_connections<TfMsg>(path_, view, t_.tf);
    check_connections<JointStateMsg>(path_, view, t_.wheel_ticks);
    check_connections<OdomMsg>(path_, view, t_.odometry);
    check_connections<JointStateMsg>(path_, view, t_.pan_tilt_state);
    check_connections<BoolMsg>(path_, view, t_.pan_tilt_moving);
    check_connections<TwistMsg>(path_, view, t_.drive_command);
    check_connections<JointStateMsg>(path_, view, t_.pan_tilt_command);
    check_connections<HeaderMsg>(path_, view, t_.capture_request);
  }

  // HAL seconds of a ROS time in this bag (robot_bag.hpp, "Time").
  hal::Stamp hal_of(const ros::Time& t) const {
    const std::int64_t ns = ns_of(t);
    if (!out_.exact_stamps) return static_cast<double>(ns) / 1e9;
    const auto it = exact_.find(ns);
    return it != exact_.end() ? it->second : static_cast<double>(ns - 1'000'000'000) / 1e9;
  }

  template <class Msg>
  boost::shared_ptr<Msg> instance(const rosbag::MessageInstance& m, std::size_t index) const {
    const DecodeLimit limit(m.size());
    boost::shared_ptr<Msg> msg = m.instantiate<Msg>();
    if (!msg) Where{path_, m.getTopic(), index}.fail("cannot be read as " + m.getDataType());
    return msg;
  }

  void dispatch(const rosbag::MessageInstance& m) {
    const std::string& topic = m.getTopic();
    const std::size_t index = count_[topic]++;
    const Where w{path_, topic, index};
    const hal::Stamp received = hal_of(m.getTime());
    if (topic == t_.scan) {
      const auto msg = instance<ScanMsg>(m, index);
      out_.scans.push_back({received, decode_scan(w, *msg, hal_of(msg->header.stamp))});
    } else if (topic == t_.imu) {
      const auto msg = instance<ImuMsg>(m, index);
      out_.imu.push_back({received, decode_imu(w, *msg, hal_of(msg->header.stamp))});
    } else if (topic == t_.depth) {
      const auto msg = instance<ImageMsg>(m, index);
      const std::int64_t key = ns_of(msg->header.stamp);
      frames_.depth[key] = {received, decode_depth(w, *msg)};
      frames_.size[key] = {msg->width, msg->height};
    } else if (topic == t_.colour) {
      const auto msg = instance<ImageMsg>(m, index);
      frames_.colour[ns_of(msg->header.stamp)] = *msg;
    } else if (topic == t_.camera_info) {
      const auto msg = instance<CameraInfoMsg>(m, index);
      const hal::CameraIntrinsics c = decode_camera_info(w, *msg);
      out_.camera_info.push_back({received, c});
      frames_.info[ns_of(msg->header.stamp)] = c;
    } else if (topic == t_.tf) {
      const auto msg = instance<TfMsg>(m, index);
      for (const TransformStampedMsg& tr : msg->transforms)
        if (tr.header.frame_id == kBaseFrame && tr.child_frame_id == kCameraOpticalFrame)
          frames_.T_base_camera[ns_of(tr.header.stamp)] = decode_transform(w, tr);
    } else if (topic == t_.wheel_ticks) {
      const auto msg = instance<JointStateMsg>(m, index);
      out_.wheel_ticks.push_back({received, decode_ticks(w, *msg, hal_of(msg->header.stamp))});
    } else if (topic == t_.odometry) {
      out_.odometry.push_back({received, decode_odometry(w, *instance<OdomMsg>(m, index))});
    } else if (topic == t_.pan_tilt_state) {
      const auto msg = instance<JointStateMsg>(m, index);
      const auto [pan, tilt] = decode_joints(w, *msg, "pan", "tilt");
      out_.pan_tilt.push_back({received, hal::PanTiltState{hal_of(msg->header.stamp), pan, tilt, false}});
    } else if (topic == t_.pan_tilt_moving) {
      moving_.push_back(instance<BoolMsg>(m, index)->data != 0);
    } else if (topic == t_.drive_command) {
      out_.drive_commands.push_back({received, decode_twist(w, *instance<TwistMsg>(m, index))});
    } else if (topic == t_.pan_tilt_command) {
      const auto [pan, tilt] = decode_joints(w, *instance<JointStateMsg>(m, index), "pan", "tilt");
      out_.pan_tilt_commands.push_back({received, PanTiltCommand{pan, tilt}});
    } else if (topic == t_.capture_request) {
      instance<HeaderMsg>(m, index);
      out_.capture_requests.push_back(received);
    } else if (topic != t_.exact_stamps) {
      ++out_.skipped_messages;
    }
  }

  void join_frames() {
    std::size_t index = 0;
    for (auto& [key, depth] : frames_.depth) {
      const Where w{path_, t_.depth, index++};
      const ros::Time stamp(static_cast<std::uint32_t>(key / 1'000'000'000), static_cast<std::uint32_t>(key % 1'000'000'000));
      const auto colour = frames_.colour.find(key);
      const auto T = frames_.T_base_camera.find(key);
      auto info = frames_.info.upper_bound(key);
      if (colour == frames_.colour.end()) w.fail("no image on " + t_.colour + " with its stamp");
      if (T == frames_.T_base_camera.end())
        w.fail("no " + std::string(kBaseFrame) + " -> " + kCameraOpticalFrame + " transform on " + t_.tf + " with its stamp");
      if (info == frames_.info.begin()) w.fail("no " + t_.camera_info + " at or before its stamp");
      --info;
      const auto [width, height] = frames_.size[key];
      if (info->second.width_px != static_cast<int>(width) || info->second.height_px != static_cast<int>(height))
        w.fail(t_.camera_info + " is for another image size");
      Received<hal::RgbdFrame> f;
      f.received_s = depth.received_s;
      f.value.stamp = hal_of(stamp);
      f.value.intrinsics = info->second;
      f.value.depth_m = std::move(depth.value);
      f.value.rgb = decode_rgb(Where{path_, t_.colour, index - 1}, colour->second, width, height);
      f.value.T_base_camera = T->second;
      out_.frames.push_back(std::move(f));
    }
    // Bag order, as every other stream.
    std::stable_sort(out_.frames.begin(), out_.frames.end(),
                     [](const auto& a, const auto& b) { return a.received_s < b.received_s; });
  }

  const std::string& path_;
  const RobotBagTopics& t_;
  RobotBag out_;
  std::unordered_map<std::int64_t, double> exact_;
  std::map<std::string, std::size_t> count_;
  FrameParts frames_;
  std::vector<bool> moving_;
};

}  // namespace

RobotBag read_robot_bag(const std::string& path, const RobotBagTopics& topics) {
  return guarded_bag_read(path, [&] { return Reader(path, topics).read(); });
}

bool is_robot_bag(const std::string& path, const RobotBagTopics& t) {
  return guarded_bag_read(path, [&] {
    require_regular_file(path, "ROS bag");
    check_framing(path);
    rosbag::Bag bag;
    bag.open(path, rosbag::bagmode::Read);
    rosbag::View view(bag);  // not const: its accessors are not
    const std::vector<std::string> robot_topics = {t.imu, t.depth, t.colour, t.camera_info, t.wheel_ticks, t.pan_tilt_state,
                                                   t.pan_tilt_moving, t.drive_command, t.pan_tilt_command, t.capture_request,
                                                   t.exact_stamps};
    for (const rosbag::ConnectionInfo* c : view.getConnections())
      if (std::find(robot_topics.begin(), robot_topics.end(), c->topic) != robot_topics.end()) return true;
    return false;
  });
}

}  // namespace aimbot::io
