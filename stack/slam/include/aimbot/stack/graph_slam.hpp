// 2D graph SLAM (Cartographer-like, Hess et al. ICRA 2016, simplified):
//  - front end: every scan is matched against the older of two overlapping
//    submaps (correlative search + chamfer refinement) from a prediction by
//    odometry (or, with no odometry, by the previous scan's increment);
//  - keyframes (every `keyframe_distance_m` / `keyframe_angle_rad`) become
//    pose-graph nodes with an edge from their submap's anchor and, with
//    odometry, an odometry edge from the previous keyframe (which carries the
//    directions a featureless corridor leaves unobservable);
//  - loop closure: keyframes are searched in finished submaps nearby over a
//    wide window (coarse max-pooled field, then fine), accepted above a score
//    and added with a Huber kernel; the graph is optimized (pose_graph.hpp);
//  - the map is a log-odds grid of all scans at their optimized poses.
// Frames: poses are T_map_base; the map frame is the first scan's base pose.
// The laser's mount pose in base is given per scan. Nothing here sees ground
// truth. Never throws on data: empty or all-invalid scans are counted and
// skipped.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/correlative_matcher.hpp"
#include "aimbot/stack/pose_graph.hpp"
#include "aimbot/stack/probability_grid.hpp"
#include "aimbot/stack/scan_graph.hpp"

namespace aimbot::stack {

struct GraphSlamOptions {
  double resolution_m = 0.05;
  double likelihood_sigma_m = 0.05;
  double max_range_m = 25.0;
  double keyframe_distance_m = 0.2;
  double keyframe_angle_rad = 0.15;
  int keyframes_per_submap = 30;
  // A scan is matched once the robot moved this far since the last matched
  // scan (keyframes always are); in between, odometry carries the pose.
  // false: trust the given odometry between loop closures (when it is an EKF
  // already fusing a scan matcher and the IMU); submaps still serve loops.
  bool local_matching = true;
  double match_distance_m = 0.05;
  double match_angle_rad = 0.03;
  // Front-end search around the prediction: coarse-to-fine, wide enough for
  // odometry that jumps (the MIT log's odometry turns 0.8 rad in one scan).
  SearchWindow local_window{0.35, 0.6, 0.0};
  int local_candidates = 4;
  double local_translation_weight = 20.0;  // 1/m^2
  double local_rotation_weight = 2.0;     // 1/rad^2
  // Refinement prior at the prediction: keeps the pose where the scan is
  // degenerate (corridors). Weaker in yaw: odometry heading is the weak part.
  Eigen::Vector3d local_prior_info{400.0, 400.0, 10.0};  // sigma 5 cm, 0.3 rad
  double min_local_score = 0.25; // below: keep the prediction, count a fallback
  // Odometry edges: sigma = floor + slope * motion.
  double odom_sigma_xy_floor_m = 0.02, odom_sigma_xy_per_m = 0.1;
  double odom_sigma_yaw_floor_rad = 0.01, odom_sigma_yaw_per_rad = 0.1;
  // Loop closure.
  bool loop_closure = true;
  int loop_every_keyframes = 2;
  double loop_search_radius_m = 6.0;
  SearchWindow loop_window{1.5, 0.45, 0.0};
  int loop_candidates = 6;
  double loop_min_score = 0.55;
  // Smallest / largest eigenvalue of the closure's translation information.
  // Largest correction of the current estimate a closure may ask for.
  double loop_max_correction_m = 1e9;
  double loop_max_correction_rad = 1e9;
  double loop_min_conditioning = 0.0;  // off: on the corridor loop it removed needed closures
  int loop_min_node_gap = 1;  // keyframes between a submap's last node and the query
  int optimize_every_keyframes = 10;  // after a new loop edge
  double map_resolution_m = 0.05;
  // After the last scan: every scan a node, raw scans matched pairwise
  // (scan_graph.hpp) and the graph optimized from the submap solution.
  // Keeps a copy of every scan until then.
  bool refine_scan_graph = true;
  ScanGraphOptions scan_graph;
};

struct GraphSlamStats {
  std::size_t scans = 0, skipped_scans = 0, keyframes = 0, submaps = 0;
  std::size_t local_fallbacks = 0, loop_searches = 0, loop_closures = 0, loop_rejected = 0, optimizations = 0;
  std::size_t grid_refused = 0;  // keyframe insertions a submap refused (a pose gone wild)
  // Where the time goes (s, steady clock): building matching fields, the
  // front end's scan-to-submap matches, loop-closure searches, optimizations.
  double field_build_s = 0.0, local_match_s = 0.0, loop_search_s = 0.0, optimize_s = 0.0;
  ScanGraphStats scan_graph;  // zero when refine_scan_graph is off
};

class GraphSlam {
 public:
  explicit GraphSlam(const GraphSlamOptions& options = {});
  ~GraphSlam();

  // One scan with the laser's pose in base and, when available, the wheel
  // odometry pose (odom frame) at the scan's stamp.
  void add_scan(const hal::LaserScan& scan, const hal::Pose2& T_base_laser, const std::optional<hal::Pose2>& odom);
  // Final optimization; call once after the last scan.
  void finish();

  // One pose per accepted scan (map frame, base), in input order.
  std::vector<hal::StampedPose> trajectory() const;
  hal::OccupancyGrid map() const;
  // The map from the keyframes' scans only (one scan per keyframe_distance_m
  // or keyframe_angle_rad of motion): what a robot navigating live refreshes
  // every few seconds, at a fraction of map()'s cost. Empty before the first
  // keyframe.
  hal::OccupancyGrid keyframe_map() const;
  const GraphSlamStats& stats() const { return stats_; }
  // Heap bytes the submaps hold now (grids of active submaps, all fields),
  // counted when asked (the benchmark's accounting, not the hot path).
  std::size_t submap_bytes() const;
  hal::Pose2 current_pose() const { return last_pose_; }

 private:
  struct Submap;
  struct ScanRecord {
    hal::Stamp stamp;
    int keyframe;            // node this scan hangs off
    hal::Pose2 T_key_scan;   // its pose relative to that node
    bool is_keyframe = false;
    std::vector<Eigen::Vector2d> points;      // base frame
    std::vector<Eigen::Vector2d> no_returns;  // base frame, at max range
    hal::LaserScan scan;                      // kept for the scan graph only
  };
  hal::Pose2 scan_pose(std::size_t k) const;
  void add_keyframe(ScanRecord& record, const hal::Pose2& T_map_scan, const MatchResult& local, int matched_submap);
  void try_loop_closure(int node, const std::vector<Eigen::Vector2d>& points_base);
  void optimize();
  hal::Pose2 node_pose(int node) const { return graph_.poses()[static_cast<std::size_t>(node)]; }

  GraphSlamOptions options_;
  PoseGraph graph_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  std::vector<int> active_;  // indices into submaps_, oldest first
  std::vector<ScanRecord> scans_;
  std::vector<hal::Pose2> keyframe_odom_;
  std::optional<hal::Pose2> last_odom_;
  hal::Pose2 last_pose_;
  hal::Pose2 last_increment_;
  std::optional<hal::Pose2> last_matched_;
  int last_keyframe_ = -1;
  hal::Pose2 T_base_laser_;
  std::vector<hal::Pose2> refined_;  // per scan, after finish() with refine_scan_graph
  int keyframes_since_optimize_ = 0;
  bool pending_loop_ = false;
  GraphSlamStats stats_;
};

// The scan's valid beams as points in base (finite, within range limits and
// max_range_m), and the ends of no-return beams 5 m out (or max_range_m).
void scan_points_in_base(const hal::LaserScan& scan, const hal::Pose2& T_base_laser, double max_range_m,
                         std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& no_returns);

}  // namespace aimbot::stack
