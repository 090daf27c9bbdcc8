// `aimbot slam-eval` (see slam_eval_command.hpp).
#include "slam_eval_command.hpp"

#include <iostream>

#include "aimbot/eval/slam_benchmark.hpp"
#include "aimbot/io/tum.hpp"

namespace aimbot::tools {

int slam_eval_command(const std::string& trajectory_tum, const std::string& relations) {
  const std::vector<hal::StampedPose> estimate = io::read_tum(trajectory_tum);
  const std::vector<eval::SlamRelation> rel = eval::read_slam_relations(relations);
  std::cout << eval::slam_benchmark_json(eval::slam_benchmark(estimate, rel)) << std::endl;
  return 0;
}

}  // namespace aimbot::tools
