// TUM RGB-D trajectory files: one pose per line,
//   timestamp tx ty tz qx qy qz qw
// seconds, metres, and the unit quaternion of the body's orientation in the
// world frame (Hamilton, w last). Lines that are empty or start with '#' are
// skipped; spaces, tabs and commas separate fields (as associate.py allows).
#pragma once

#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::io {

// Reads a trajectory in file order. Stamps need not increase (association
// sorts them). Poses follow checked_pose.hpp: a translation beyond 1e6 m is
// refused; quaternions are normalised, and one whose norm is more than 1%
// from 1 is refused (it usually means swapped columns).
// Throws InputError "FILE: line N: what" on a wrong column count, a field
// that is not a number, a NaN/inf field, a pose out of range or a bad
// quaternion; "FILE: TUM trajectory not found" or "... is not a regular
// file ..." before opening a missing file, folder, FIFO or device; and
// "FILE: cannot open" if the file cannot be read.
std::vector<hal::StampedPose> read_tum(const std::string& path);

// Writes poses in the same format: stamp %.6f, the other fields %.9g
// (sub-micrometre for positions below 100 m). Written to a temporary file and
// renamed. Throws InputError if the file cannot be written, LogicError
// (nothing written) if a pose or stamp is not finite.
void write_tum(const std::string& path, const std::vector<hal::StampedPose>& poses);

// Planar pose -> 3D pose at z = 0 with rotation yaw about +z.
hal::StampedPose pose2_to_stamped(double stamp, const hal::Pose2& pose);

}  // namespace aimbot::io
