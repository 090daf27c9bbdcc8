// Recorded 2D laser logs: CARMEN text logs (.clf/.log, optionally gzip'ed)
// and ROS 1 bags, read into one value type so SLAM code and benchmarks do not
// care where a log came from.
//
// Stamps are the log's own absolute times in seconds (CARMEN ipc_timestamp,
// ROS header.stamp; seconds since the Unix epoch for the benchmark logs), not
// "time since start": the benchmark relations files use the same absolute
// stamps. A double resolves them to about 0.2 us.
//
// Ranges follow REP-117: +inf = no return within range_max, NaN = invalid
// reading. Every reading >= range_max becomes +inf. NaN and negative beams
// (and, in CARMEN text, which has no infinities, "inf" too) become NaN and
// are counted in invalid_beams; a bag's +inf already means no return.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::io {

// A planar pose with its time (odometry samples).
struct StampedPose2 {
  hal::Stamp stamp = 0.0;
  hal::Pose2 pose;
};

// No robot's log holds a pose this far from its origin: a larger one is a
// corrupt record (InputError naming the line or message), not a place.
inline constexpr double kMaxLogPositionM = 1e6;

struct LaserLogRecord {
  hal::LaserScan scan;
  // Wheel odometry of the robot (base frame in the odometry frame) at
  // scan.stamp. false when the log has none for this scan.
  hal::Pose2 odom;
  bool has_odom = false;
  // CARMEN FLASER "x y theta": the laser pose as logged. In raw logs it equals
  // odometry (plus the laser offset); in Radish "corrected" logs it is the
  // published SLAM solution. Bags have none.
  hal::Pose2 laser_pose;
  bool has_laser_pose = false;
};

struct LaserLog {
  std::vector<LaserLogRecord> records;  // file order (bags: bag time order)
  std::vector<StampedPose2> odometry;   // CARMEN ODOM lines / bag odometry, sorted by stamp
  std::size_t skipped_messages = 0;     // CARMEN: lines of other types (PARAM, NEFF...); bag: other topics
  std::size_t comment_lines = 0;        // CARMEN lines starting with '#'
  std::size_t invalid_beams = 0;        // beams stored as NaN (see above)
};

// CARMEN FLASER beam geometry and range limit. CARMEN's FLASER carries no
// geometry; the benchmark logs (SICK LMS) cover 180 degrees from the robot's
// right to its left, so beam i of n is at -pi/2 + i * pi/(n-1). CARMEN marks
// "no return" with the sensor's maximum code (81.91 m in the MIT log; no real
// reading there exceeds 43 m), so readings >= 50 m are taken as no return.
constexpr double kCarmenFieldOfViewRad = 3.14159265358979323846;
constexpr float kCarmenRangeMaxM = 50.0f;
constexpr float kCarmenRangeMinM = 0.0f;

// Reads a CARMEN log. Understood lines:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp
//   ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp
// Blank lines are ignored, '#' lines counted in comment_lines, every other
// message type counted in skipped_messages. FLASER gives a record whose odom
// is (odom_x, odom_y, odom_theta) and laser_pose (x, y, theta); ODOM lines go
// to odometry. Scans: frame_id "laser", stamp = ipc_timestamp, geometry and
// limits as above, no intensities. A path ending in ".gz" (or any file with
// the gzip magic) is decompressed when built with zlib.
// Throws InputError "FILE: line N: what" for a truncated line, a beam count
// that disagrees with the number of fields, a non-numeric field, a NaN/inf
// pose or stamp, n <= 0, a NUL byte (a binary file) or a line over 16 MB;
// "FILE: CARMEN log not found" / "... is not a regular file ..." before
// opening anything that is missing or not a regular file (a folder, a FIFO,
// which would block, or a device such as /dev/zero, which never ends; see
// hal/input_file.hpp); "FILE: line N: read error ..." for unreadable or
// corrupt (e.g. truncated gzip) files.
LaserLog read_carmen_log(const std::string& path);

// True when read_carmen_log can read gzip'ed logs (built with zlib).
bool carmen_gzip_supported();

// Reads a ROS 1 bag (v2.0, any compression rosbag_storage supports):
// sensor_msgs/LaserScan on scan_topic become records (ranges normalised as
// above, other fields as in the message, stamp = header.stamp);
// nav_msgs/Odometry on odom_topic become odometry (x, y and the yaw of the
// orientation, stamp = header.stamp). Each scan's odom is the odometry pose
// interpolated at the scan stamp (see interpolate_odometry); scans outside the
// odometry's time span, or in a gap longer than max_odom_gap_s, get
// has_odom = false (no extrapolation). The default gap is generous because
// Intel's /odom has 268 gaps over 1 s (up to 3.1 s, the robot moving up to
// 0.75 m): interpolating across them is still the best the log offers, and it
// leaves only the last scan (8.8 ms after the last odometry) without odom.
// Messages on other topics are counted in skipped_messages.
// Throws InputError "FILE: what" when the file is not a readable bag
// (missing, not a regular file, checked before opening as above; a first
// line other than "#ROSBAG V2.0"; truncated, corrupt), when a topic carries
// another message type
// or definition (md5sum), when there is no scan on scan_topic, and
// "FILE: message K on TOPIC: what" for a scan without beams or a non-finite
// stamp or pose.
LaserLog read_rosbag_log(const std::string& path, const std::string& scan_topic = "/scan",
                         const std::string& odom_topic = "/odom", double max_odom_gap_s = 5.0);

// read_rosbag_log for "*.bag", read_carmen_log otherwise.
LaserLog read_laser_log(const std::string& path);

// Pose at `stamp` from odometry sorted by stamp: linear in x and y, along the
// shorter arc in yaw (result in (-pi, pi]). nullopt when stamp lies outside
// [first, last] stamp or the two samples around it are more than max_gap_s
// apart. An exact stamp returns that sample.
std::optional<hal::Pose2> interpolate_odometry(const std::vector<StampedPose2>& odometry, hal::Stamp stamp,
                                               double max_gap_s);

// The odometry of every record with has_odom, at its scan stamp, as 3D poses
// (z = 0, rotation about +z): the raw-odometry "estimate" for a benchmark.
std::vector<hal::StampedPose> odometry_trajectory(const LaserLog& log);

}  // namespace aimbot::io
