// `aimbot slam-eval TRAJECTORY RELATIONS`: the Kümmerle et al. 2009 relation
// error of a trajectory against a benchmark relations file.
#pragma once

#include <string>

namespace aimbot::tools {

// Reads trajectory_tum (TUM format, stamps in the relations' time base) and
// relations ("t1 t2 x y z roll pitch yaw"), prints slam_benchmark_json() of
// eval::slam_benchmark with the default 1 ms stamp tolerance as one line on
// stdout and returns 0, or 1 (with a line on stderr) when no relation matched
// so nothing was measured. InputError from either file propagates, and for a
// trajectory with two poses at one stamp.
// Only relations with min_s <= t2 - t1 <= max_s are used (the rest are left
// out, not counted as unmatched): long relations test global consistency,
// short ones local accuracy.
struct SlamEvalSpan {
  double min_s = 0.0;
  double max_s = 1e9;
};
int slam_eval_command(const std::string& trajectory_tum, const std::string& relations, const SlamEvalSpan& span = {});

}  // namespace aimbot::tools
