// `aimbot register SOURCE TARGET [--init FILE] [--method NAME] [--voxel M]
// [--max-distance M] [--colour-weight W] --out FILE`: registers two clouds (PLY or PCD) and writes
// the 4x4 source-to-target transform (p_target = T p_source) as four lines of
// four numbers. --init reads the same format as the initial guess (default
// identity).
//
// Exit status: 0 converged; 1 not converged: the fallback (the initial guess)
// is still written to --out, so a pipeline always has a pose, and the failure
// is printed; 2 bad input (InputError: unreadable cloud, malformed transform
// file, unknown method, bad number).
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "aimbot/stack/registration.hpp"

namespace aimbot::tools {

struct RegisterCommandOptions {
  std::string source_path, target_path, init_path, out_path;
  std::string method = "fast";
  double voxel_m = 0.02;
  double max_correspondence_m = 0.10;
  double colour_weight = stack::RegistrationOptions{}.colour_weight;  // fast: 0 = geometric only
};

int register_command(const RegisterCommandOptions& options);

// Four lines "r00 r01 r02 tx" ... "0 0 0 1". Throws InputError naming the file
// and line when a line is not four numbers, the last row is not 0 0 0 1 or the
// rotation is not orthonormal (to 1e-3; then re-orthonormalised).
Eigen::Isometry3d read_transform_file(const std::string& path);
std::string format_transform(const Eigen::Isometry3d& T);

}  // namespace aimbot::tools
