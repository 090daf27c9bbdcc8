// `aimbot register SOURCE TARGET [--init FILE] [--method NAME] [--voxel M]
// [--max-distance M] [--colour-weight W] --out FILE`: registers two clouds (PLY or PCD) and writes
// the 4x4 source-to-target transform (p_target = T p_source) as four lines of
// four numbers. --init reads the same format as the initial guess (default
// identity). Without --voxel / --max-distance the scales come from the data
// (stack::choose_registration_scales: a 15 cm scan gets millimetres, a room
// centimetres); the chosen ones are printed either way. Every method's
// result is judged (registration.hpp), and here a degenerate one (a plane,
// a corridor) fails too: the command has no prior to fill the free
// directions with.
//
// Exit status: 0 converged and judged right; 1 not: the fallback (the
// initial guess) is still written to --out, so a pipeline always has a pose,
// and the reason is printed; 2 bad input (InputError: unreadable cloud,
// malformed transform file, unknown method, bad number).
#pragma once

#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/stack/registration.hpp"

namespace aimbot::tools {

struct RegisterCommandOptions {
  std::string source_path, target_path, init_path, out_path;
  std::string method = "fast";
  // kAuto (NaN, which no flag can give): chosen from the data.
  static constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();
  double voxel_m = kAuto;
  double max_correspondence_m = kAuto;
  double colour_weight = stack::RegistrationOptions{}.colour_weight;  // fast: 0 = geometric only
};

int register_command(const RegisterCommandOptions& options);

// The options of `aimbot register ARGS...` (argv[1] is "register"): the
// flags above; InputError on an unknown, bad or missing one. Numbers are
// range-checked by register_command.
RegisterCommandOptions parse_register_args(int argc, char** argv);

// Four lines "r00 r01 r02 tx" ... "0 0 0 1". Throws InputError naming the file
// and line when a line is not four numbers, the last row is not 0 0 0 1 or the
// rotation is not orthonormal (to 1e-3; then re-orthonormalised).
Eigen::Isometry3d read_transform_file(const std::string& path);
std::string format_transform(const Eigen::Isometry3d& T);

}  // namespace aimbot::tools
