#include "aimbot/eval/localization_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace aimbot::eval {

void LocalizationScore::add(const hal::Pose2& e, bool converged, const hal::Pose2& t, double travelled_m) {
  const double err = std::hypot(e.x_m - t.x_m, e.y_m - t.y_m);
  const double yaw_err = std::abs(std::remainder(e.yaw_rad - t.yaw_rad, 2 * M_PI));
  const bool good = converged && err <= options_.good_xy_m && yaw_err <= options_.good_yaw_rad;
  if (kidnap_m_ < 0) {
    if (good && std::isnan(converged_after_m_)) converged_after_m_ = travelled_m;
  } else if (good && std::isnan(recovered_after_m_)) {
    recovered_after_m_ = travelled_m - kidnap_m_;
  }
  const bool tracking = !std::isnan(kidnap_m_ < 0 ? converged_after_m_ : recovered_after_m_);
  if (tracking) {
    sum_sq_ += err * err;
    max_m_ = std::max(max_m_, err);
    ++tracked_;
  }
}

void LocalizationScore::report(MetricsReport& r, const std::string& prefix) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.set(prefix + "_converged_after_m", converged_after_m_);
  if (kidnap_m_ >= 0) r.set(prefix + "_recovered_after_m", recovered_after_m_);
  r.set(prefix + "_tracking_rmse_m", tracked_ ? std::sqrt(sum_sq_ / tracked_) : nan);
  r.set(prefix + "_tracking_max_m", tracked_ ? max_m_ : nan);
}

}  // namespace aimbot::eval
