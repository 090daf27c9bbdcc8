// `aimbot register` (see register_command.hpp).
#include "register_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/stack/registration.hpp"
#include "cli.hpp"

namespace aimbot::tools {

Eigen::Isometry3d read_transform_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error(path, "", "not found or not readable");
  Eigen::Matrix4d M;
  int row = 0, line_no = 0;
  for (std::string line; row < 4 && std::getline(in, line);) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream ss(line);
    for (int c = 0; c < 4; ++c)
      if (!(ss >> M(row, c)) || !std::isfinite(M(row, c)))
        throw input_error(path, "line " + std::to_string(line_no), "want four numbers");
    std::string extra;
    if (ss >> extra) throw input_error(path, "line " + std::to_string(line_no), "more than four values");
    ++row;
  }
  if (row < 4) throw input_error(path, "", "want four lines of four numbers, found " + std::to_string(row));
  if (!M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9) && (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    throw input_error(path, "row 4", "last row must be 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0)
    throw input_error(path, "rows 1-3", "the 3x3 block is not a rotation");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

std::string format_transform(const Eigen::Isometry3d& T) {
  std::string out;
  char buf[160];
  for (int r = 0; r < 4; ++r) {
    std::snprintf(buf, sizeof buf, "%.12g %.12g %.12g %.12g\n", T(r, 0), T(r, 1), T(r, 2), T(r, 3));
    out += buf;
  }
  return out;
}

int register_command(const RegisterCommandOptions& o) {
  const bool auto_voxel = std::isnan(o.voxel_m), auto_distance = std::isnan(o.max_correspondence_m);
  if (!auto_voxel && !(o.voxel_m >= 0 && o.voxel_m <= 1.0)) throw InputError("command line: --voxel must be in [0, 1] m");
  if (!auto_distance && !(o.max_correspondence_m > 0 && o.max_correspondence_m <= 10.0))
    throw InputError("command line: --max-distance must be in (0, 10] m");
  if (!(o.colour_weight >= 0 && o.colour_weight < 1)) throw InputError("command line: --colour-weight must be in [0, 1)");
  stack::RegistrationOptions options;
  options.method = stack::parse_registration_method(o.method, "command line: --method");
  options.colour_weight = o.colour_weight;
  // Stricter than the library's defaults: nothing after the command fills an
  // unconstrained direction from a prior, checks the correction against
  // odometry or verifies the result against other views.
  options.accept_degenerate = false;
  options.verify_restart = true;        // a corridor's flat direction shows only then
  options.min_direction_share = 0.15;   // a start too far off: the floor matched, the walls out of reach
  options.max_plane_rmse_ratio = 0.35;  // raw depth's noise lets a wrong pose fit nearly as well as a right one
  const Eigen::Isometry3d init = o.init_path.empty() ? Eigen::Isometry3d::Identity() : read_transform_file(o.init_path);
  const io::CloudFile source = io::read_cloud(o.source_path), target = io::read_cloud(o.target_path);
  // A given voxel bounds the automatic search radius from below (the
  // coarsest pyramid level must hold more than one cell); the spacing is
  // measured only when the voxel is chosen from it.
  const stack::RegistrationScales scales =
      auto_voxel      ? stack::choose_registration_scales(source.cloud, target.cloud)
      : auto_distance ? stack::registration_scales_for_voxel(source.cloud, target.cloud, o.voxel_m)
                      : stack::RegistrationScales{};
  options.voxel_m = auto_voxel ? scales.voxel_m : o.voxel_m;
  options.max_correspondence_m = auto_distance ? std::max(scales.max_correspondence_m, 2.5 * options.voxel_m) : o.max_correspondence_m;
  if (!(options.max_correspondence_m > 0)) options.max_correspondence_m = stack::RegistrationOptions{}.max_correspondence_m;
  const stack::RegistrationResult r = stack::register_clouds(source.cloud, target.cloud, init, options);
  io::write_file_atomic(o.out_path, format_transform(r.T_target_source));
  std::printf("method %s: source %zu points (%zu non-finite dropped), target %zu points (%zu dropped)\n",
              stack::to_string(options.method), source.cloud.size(), source.dropped_non_finite, target.cloud.size(),
              target.dropped_non_finite);
  std::printf("scales voxel_m %.6g (%s) max_distance_m %.6g (%s)", options.voxel_m, auto_voxel ? "from the data" : "given",
              options.max_correspondence_m, auto_distance ? "from the data" : "given");
  if (auto_voxel) std::printf(": median spacing %.6g m, extent %.6g m", scales.spacing_m, scales.extent_m);
  else if (auto_distance) std::printf(": extent %.6g m", scales.extent_m);
  std::printf("\nconverged %s\niterations %d\ninlier_ratio %.4f\nrmse_m %.6f\nplane_rmse_m %.6f\ndirection_share %.3f\n"
              "degenerate_directions %d\nmotion_m %.6f (allowed %.6f)\nseconds %.4f\n",
              r.converged ? "yes" : "no", r.iterations, r.inlier_ratio, r.rmse_m, r.plane_rmse_m, r.direction_share,
              r.degenerate_directions, r.motion_m, r.allowed_motion_m, r.seconds);
  if (!r.note.empty()) std::printf("note %s\n", r.note.c_str());
  if (!r.converged) std::printf("failure %s (wrote the initial guess to %s)\n", r.failure.c_str(), o.out_path.c_str());
  else std::printf("wrote %s\n", o.out_path.c_str());
  return r.converged ? 0 : 1;
}

RegisterCommandOptions parse_register_args(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--init", 1}, {"--method", 1}, {"--voxel", 1}, {"--max-distance", 1}, {"--colour-weight", 1}});
  if (a.positional.size() != 2) throw InputError("command line: register takes SOURCE and TARGET clouds");
  RegisterCommandOptions o;
  o.source_path = a.positional[0];
  o.target_path = a.positional[1];
  o.out_path = a.need("--out");
  if (a.flag("--init")) o.init_path = a.need("--init");
  if (a.flag("--method")) o.method = a.need("--method");
  o.voxel_m = a.number("--voxel", o.voxel_m);
  o.max_correspondence_m = a.number("--max-distance", o.max_correspondence_m);
  o.colour_weight = a.number("--colour-weight", o.colour_weight);
  return o;
}

}  // namespace aimbot::tools
