// floor() to a cell index, shared by the correlative searches (not an
// interface).
#pragma once

#include <algorithm>

namespace aimbot::stack::slam_detail {

// floor(v) as an int for |v| up to 1e9 (clamped beyond: a pose gone wild
// reads empty cells, never overflows): truncation of a shifted positive
// value, which compiles to one conversion where std::floor without SSE4.1
// is a dozen instructions, and this runs per point and rotation.
inline int cell_floor(double v) {
  constexpr double kShift = 1073741824.0;  // 2^30
  return static_cast<int>(static_cast<long long>(std::clamp(v, -1e9, 1e9) + kShift) - 1073741824LL);
}

}  // namespace aimbot::stack::slam_detail
