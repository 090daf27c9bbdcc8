// The two costmaps the navigation uses, each the layers combined (cell-wise
// maximum, unknown kept unless a sensor layer marks the cell) and inflated:
//  - GlobalCostmap, in the map frame over the static map's extent: the
//    static layer (a saved map, or the SLAM map as it grows), LiDAR and
//    depth obstacles. The global planner plans on it.
//  - LocalCostmap, in the odom frame, a rolling window centred on the robot:
//    LiDAR and depth obstacles only (odometry is smooth where the map pose
//    jumps). The controller checks its trajectories on it.
// Contract: add_* then update(); inflated() is valid after update().
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"
#include "aimbot/stack/costmap/layers.hpp"

namespace aimbot::stack::costmap {

struct CostmapOptions {
  double resolution_m = 0.05;
  double local_size_m = 6.0;  // side of the rolling window
  bool use_lidar = true;
  bool use_depth = true;
  ObstacleLayerOptions lidar;
  DepthLayerOptions depth;
  InflationOptions inflation;
  // The global costmap inflates by this much more (radius and inscribed
  // band): paths keep a margin the controller's tracking and the local
  // costmap's finer view of a door jamb can use, so a plan never hugs a
  // corner the local costmap then calls too close.
  double global_margin_m = 0.05;
};

class GlobalCostmap {
 public:
  explicit GlobalCostmap(const CostmapOptions& options);
  // Replaces the static layer. When the new map's frame differs (a growing
  // SLAM map), the sensor layers are carried over cell by cell in the map frame.
  void set_static_map(const hal::OccupancyGrid& map);
  bool has_map() const { return !static_.empty(); }
  void add_scan(const hal::LaserScan& scan, const hal::Pose2& T_map_laser);
  void add_depth(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_map_optical, hal::Stamp now);
  void clear_obstacles();
  void update();
  const Costmap& inflated() const { return inflated_; }
  const Costmap& combined() const { return combined_; }
  const Costmap& static_layer() const { return static_; }

 private:
  CostmapOptions options_;
  Costmap static_;
  std::optional<ObstacleLayer> lidar_;
  std::optional<DepthLayer> depth_;
  Inflator inflator_;
  Costmap combined_, inflated_;
  hal::Stamp now_ = 0.0;
};

class LocalCostmap {
 public:
  explicit LocalCostmap(const CostmapOptions& options);
  // Centres the window on the robot (whole-cell shifts; cheap when it moved little).
  void recenter(const Eigen::Vector2d& robot_odom_m);
  void add_scan(const hal::LaserScan& scan, const hal::Pose2& T_odom_laser);
  void add_depth(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_odom_optical, hal::Stamp now);
  void clear_obstacles();
  void clear_disc(const Eigen::Vector2d& center_m, double radius_m);
  void update();
  const Costmap& inflated() const { return inflated_; }
  const Costmap& combined() const { return combined_; }

 private:
  CostmapOptions options_;
  GridFrame frame_;
  ObstacleLayer lidar_;
  DepthLayer depth_;
  Inflator inflator_;
  Costmap combined_, inflated_;
  hal::Stamp now_ = 0.0;
};

}  // namespace aimbot::stack::costmap
