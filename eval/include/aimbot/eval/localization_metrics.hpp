// Scoring a localization estimate against the truth over a run: when it
// first converged (distance travelled), when it recovered after a
// kidnapping, and how well it tracked from then on. The estimate is the
// robot's (never fed back); the truth is the simulator's.
#pragma once

#include <limits>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

struct LocalizationScoreOptions {
  double good_xy_m = 0.10;       // "converged" when the estimate says so and is this close
  double good_yaw_rad = 3.0 * M_PI / 180.0;
};

class LocalizationScore {
 public:
  explicit LocalizationScore(const LocalizationScoreOptions& options = {}) : options_(options) {}
  // One estimate at travelled_m of true path length.
  void add(const hal::Pose2& estimate, bool converged, const hal::Pose2& truth, double travelled_m);
  // The robot was carried away (kidnapped) at travelled_m.
  void kidnapped(double travelled_m) { kidnap_m_ = travelled_m; }
  // Sets <prefix>_converged_after_m, _recovered_after_m (after a kidnapping),
  // _tracking_rmse_m, _tracking_max_m (NaN when never tracking).
  void report(MetricsReport& r, const std::string& prefix) const;

 private:
  LocalizationScoreOptions options_;
  double converged_after_m_ = std::numeric_limits<double>::quiet_NaN();
  double recovered_after_m_ = std::numeric_limits<double>::quiet_NaN();
  double kidnap_m_ = -1.0;
  double sum_sq_ = 0.0, max_m_ = 0.0;
  int tracked_ = 0;
};

}  // namespace aimbot::eval
