// Conversion of a LaserScan to the ordered Cartesian points the matcher uses.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "aimbot/stack/scan_matcher.hpp"

namespace aimbot::stack {

ScanPoints scan_to_points(const hal::LaserScan& scan) {
  ScanPoints out;
  const std::size_t n = scan.ranges_m.size();
  const double a0 = scan.angle_min_rad, da = scan.angle_increment_rad;
  // Inconsistent geometry yields no points rather than garbage bearings.
  if (n == 0 || !std::isfinite(a0) || !std::isfinite(da) || (n > 1 && da == 0.0)) return out;
  const double rmin = std::isfinite(scan.range_min_m) ? std::max(0.0f, scan.range_min_m) : 0.0;
  const double rmax = scan.range_max_m;  // NaN compares false: every beam dropped
  out.xy_m.reserve(n);
  out.bearing_rad.reserve(n);
  out.range_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges_m[i];
    // REP-117: NaN is invalid, +inf is "nothing within range"; neither is a point.
    if (!std::isfinite(r) || !(r >= rmin && r <= rmax) || r <= 0.0) continue;
    const double a = a0 + static_cast<double>(i) * da;
    out.xy_m.emplace_back(r * std::cos(a), r * std::sin(a));
    out.bearing_rad.push_back(a);
    out.range_m.push_back(r);
  }
  // The search needs bearings in [-pi, pi] in increasing order: reorder scans
  // with a negative increment or a span across the +-pi seam.
  for (double& a : out.bearing_rad) a = std::remainder(a, 2.0 * M_PI);
  if (!std::is_sorted(out.bearing_rad.begin(), out.bearing_rad.end())) {
    std::vector<std::size_t> order(out.bearing_rad.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t l, std::size_t r) { return out.bearing_rad[l] < out.bearing_rad[r]; });
    ScanPoints sorted;
    for (const std::size_t i : order) {
      sorted.xy_m.push_back(out.xy_m[i]);
      sorted.bearing_rad.push_back(out.bearing_rad[i]);
      sorted.range_m.push_back(out.range_m[i]);
    }
    out = std::move(sorted);
  }
  return out;
}

}  // namespace aimbot::stack
