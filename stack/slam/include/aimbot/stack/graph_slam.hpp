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
//  - after long loops, also where the drift since could have put the robot:
//    metres away, exactly, by branch and bound, kept when two in a row agree;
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
  // Revisits after long loops (a hospital's corridors): there the estimate
  // may be off by more than loop_window. At every `global_every_keyframes`-th
  // loop search, finished submaps are also searched where the drift could have
  // put them: over +- r, r = global_drift_per_m x the path length from the
  // submap to the node through the pose graph (capped at
  // global_max_window_m), those whose r exceeds loop_window and whose centre
  // lies within loop_search_radius_m + r; exactly, by branch and bound
  // (branch_and_bound.hpp). Corridors repeat: the best match, if it scores
  // global_min_score, becomes a closure only once the next such search's best
  // agrees with it after the motion between them (global_agreement_m, _rad);
  // a match that slides along a corridor moves with the robot and does not.
  // The defaults were chosen on the Freiburg hospital log (README).
  bool global_loop_closure = true;
  int global_every_keyframes = 10;
  double global_drift_per_m = 0.1;
  double global_max_window_m = 25.0;
  double global_min_score = 0.35;
  double global_agreement_m = 0.3, global_agreement_rad = 0.05;
  int global_cached_fields = 24;  // submaps whose precomputed levels are kept
  int optimize_every_keyframes = 10;  // after a new loop edge
  double map_resolution_m = 0.05;
  // Lost and found (a kidnapping, a map the scans no longer fit): after
  // `lost_after_failed_matches` consecutive failed scan-to-submap matches
  // (0: never) whose points, at least `lost_min_contradiction` of them, lie
  // on cells the submap has seen free with no surface near (a scan of new
  // ground fails to match without contradicting anything) the robot is lost;
  // a match that scores but sends that share of its beams through the
  // submap's sure walls fails too (carried, while driving, to a view that
  // half fits the map near the prediction). While lost, scans enter neither
  // the map nor the trajectory, and every `relocalize_period_s` the scan is
  // searched in every submap (`relocalize_window` around its centre, all headings).
  // A best match of at least `relocalize_min_score` that the next
  // `relocalize_confirmations` searches confirm, each where odometry says
  // the robot went since (the navigator turns a lost robot), over views
  // spanning `relocalize_view_change_m` or `_rad`, ends it: the active
  // submaps are finished and the next keyframe is tied to the matched
  // submap only (odometry did not see the jump).
  // Off by default: on logs whose odometry jumps past the local window
  // (MIT CSAIL) the front end fails without a kidnapping, and the global
  // search is slow there; the robot program's pipeline turns it on
  // (mapping_pipeline.cpp), where the prediction is the EKF's.
  int lost_after_failed_matches = 0;
  double lost_min_contradiction = 0.25;
  // A robot standing still is matched this often to check the map still
  // fits (the result only counts failures; the pose is left alone).
  double verify_period_s = 0.2;
  bool relocalize = true;
  SearchWindow relocalize_window{4.0, 3.2, 0.0};
  double relocalize_min_score = 0.8;
  int relocalize_confirmations = 2;
  double relocalize_view_change_m = 0.5, relocalize_view_change_rad = 1.2;
  double relocalize_period_s = 0.5;
  double relocalize_agreement_m = 0.15, relocalize_agreement_rad = 0.1;
  // After the last scan: every scan a node, raw scans matched pairwise
  // (scan_graph.hpp) and the graph optimized from the submap solution.
  // Keeps a copy of every scan until then.
  bool refine_scan_graph = true;
  ScanGraphOptions scan_graph;
};

struct GraphSlamStats {
  std::size_t scans = 0, skipped_scans = 0, keyframes = 0, submaps = 0;
  std::size_t local_fallbacks = 0, loop_searches = 0, loop_closures = 0, loop_rejected = 0, optimizations = 0;
  // Wide searches (one per submap searched), searches' best matches, and
  // pairs that agreed (each adds two edges to loop_closures).
  std::size_t global_searches = 0, global_matches = 0, global_closures = 0;
  std::size_t optimize_iterations = 0;  // Levenberg-Marquardt iterations over all optimizations
  std::size_t grid_refused = 0;  // keyframe insertions a submap refused (a pose gone wild)
  std::size_t lost_events = 0, lost_scans = 0, relocalize_searches = 0, relocalizations = 0;
  // Where the time goes (s, steady clock): building matching fields, the
  // front end's scan-to-submap matches, loop-closure searches, optimizations.
  double field_build_s = 0.0, local_match_s = 0.0, loop_search_s = 0.0, optimize_s = 0.0, relocalize_s = 0.0;
  double global_search_s = 0.0;  // part of loop_search_s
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
  // While lost (see GraphSlamOptions), odometry's dead reckoning from the
  // last matched pose: a guess, not an estimate.
  hal::Pose2 current_pose() const { return last_pose_; }
  bool lost() const { return lost_; }
  // Stamp of the newest scan that fitted the map (matched, or a keyframe
  // placed before there was a map to match): poses up to it are vouched for.
  hal::Stamp last_fit_s() const { return last_fit_s_; }
  // Match the next scan even if the robot stands (a caller is about to rely
  // on the pose: a camera shot).
  void check_next_scan() { last_match_stamp_s_ = -1e18; }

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
  // The wide search after long loops (GraphSlamOptions::global_*).
  void try_global_loop_closure(int node, const std::vector<Eigen::Vector2d>& points);
  // Path length (m) through the pose graph from `node` to every node.
  std::vector<double> graph_distances(int node) const;
  const PrecomputedField& precomputed(int submap);
  struct GlobalMatch {
    int node = -1, anchor = -1;
    MatchResult match;       // node in the anchor's frame
    hal::Pose2 T_map_node;   // where the match puts the node
  };
  std::optional<GlobalMatch> pending_global_;
  std::vector<int> precomputed_lru_;  // submaps with precomputed levels, oldest use first
  struct Relocalization {
    int submap = -1;
    MatchResult match;       // in the submap's anchor frame
    hal::Pose2 T_map_scan;
    hal::Pose2 predicted;    // dead reckoning when it was found
  };
  // The best match over every submap, or none above the score.
  std::optional<Relocalization> search_everywhere(const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted);
  // While lost: a confirmed relocalization (the active submaps then finished).
  std::optional<Relocalization> try_relocalize(const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted,
                                               hal::Stamp stamp);
  void finish_submap(int index);
  MatchResult match_local(int submap, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted);
  // The front end's placement of one scan.
  struct Placement {
    hal::Pose2 T_map_scan;  // the prediction until a match moves it
    MatchResult local;
    int matched = -1;       // submap the local edge goes to, -1: none
    bool keyframe = false;
    bool match_now = false;
  };
  // Matches (or, standing, checks) the scan against the newest active
  // submap; false when that made the robot lost (the scan is dropped).
  bool place_by_local_match(Placement& p, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted,
                            hal::Stamp stamp);
  void become_lost();
  // Share of `points` (base frame) at T_map_scan on open floor the submap
  // has seen (far from any surface) or whose beam, traced from the laser,
  // passed through one of its sure walls; with `through_walls_only`, only
  // the latter (a door shut or a person in the way puts points on open
  // floor, only a wrong pose sees through walls).
  double contradiction(int submap, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& T_map_scan,
                       bool through_walls_only = false) const;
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
  bool lost_ = false;
  int failed_matches_ = 0;
  bool skip_odometry_edge_ = false;  // the next keyframe's: a relocalization crossed a jump
  hal::Stamp last_relocalize_s_ = -1e18;
  hal::Stamp last_match_stamp_s_ = -1e18;
  hal::Stamp last_fit_s_ = -1e18;
  std::size_t scans_before_doubt_ = 0;  // scans_ up to the last one that fitted
  std::optional<Relocalization> relocalize_candidate_;
  hal::Pose2 relocalize_first_predicted_;
  int relocalize_agreements_ = 0;
  GraphSlamStats stats_;
};

// The scan's valid beams as points in base (finite, within range limits and
// max_range_m), and the ends of no-return beams 5 m out (or max_range_m).
void scan_points_in_base(const hal::LaserScan& scan, const hal::Pose2& T_base_laser, double max_range_m,
                         std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& no_returns);

}  // namespace aimbot::stack
