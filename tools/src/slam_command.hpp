// `aimbot slam LOG --out DIR`: runs graph SLAM on a recorded log (ROS 1 bag
// or CARMEN) and writes trajectory.tum, map.pgm + map.yaml and timing.json.
#pragma once

#include <string>

namespace aimbot::tools {

struct SlamCommandOptions {
  std::string log_path;
  std::string out_dir;
  bool use_odometry = true;
  bool loop_closure = true;
  bool global_loop_closure = true;  // the wide search after long loops (graph front end)
  // "graph": graph SLAM matching every scan against submaps (default);
  // "pipeline": PLICP scan matcher + EKF, graph SLAM for loops and the map.
  std::string front_end = "graph";
};

int slam_command(const SlamCommandOptions& options);

}  // namespace aimbot::tools
