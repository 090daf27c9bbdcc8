// `aimbot slam-eval` (see slam_eval_command.hpp).
#include "slam_eval_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "aimbot/eval/slam_benchmark.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/tum.hpp"

namespace aimbot::tools {

int slam_eval_command(const std::string& trajectory_tum, const std::string& relations, const SlamEvalSpan& span) {
  const std::vector<hal::StampedPose> estimate = io::read_tum(trajectory_tum);
  // Two poses at one stamp make "the pose at t" ambiguous: the relations
  // would be measured against whichever comes first.
  std::vector<double> stamps;
  for (const hal::StampedPose& p : estimate) stamps.push_back(p.stamp);
  std::sort(stamps.begin(), stamps.end());
  if (const auto dup = std::adjacent_find(stamps.begin(), stamps.end()); dup != stamps.end())
    throw input_error(trajectory_tum, "", "two poses share the stamp " + std::to_string(*dup) + ": not a trajectory");
  std::vector<eval::SlamRelation> rel = eval::read_slam_relations(relations);
  std::erase_if(rel, [&](const eval::SlamRelation& r) {
    const double dt = std::abs(r.t2_s - r.t1_s);
    return dt < span.min_s || dt > span.max_s;
  });
  const eval::SlamBenchmarkResult result = eval::slam_benchmark(estimate, rel);
  std::cout << eval::slam_benchmark_json(result) << std::endl;
  // Nothing measured is a failure, not a success with null numbers.
  if (result.matched == 0) {
    std::fprintf(stderr, "aimbot: slam-eval: none of the %zu relations in %s has both stamps in %s (within 1 ms)\n",
                 result.relations, relations.c_str(), trajectory_tum.c_str());
    return 1;
  }
  return 0;
}

}  // namespace aimbot::tools
