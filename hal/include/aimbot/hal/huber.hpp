// The Huber kernel on a whitened residual norm, shared by the 2D and 3D pose
// graphs (stack/slam, stack/reconstruction). Header-only, no Eigen.
#pragma once

#include <cmath>

namespace aimbot::hal {

// IRLS weight for a whitened residual norm r: 1 inside delta, delta / r beyond.
inline double huber_weight(double r, double delta) { return r <= delta ? 1.0 : delta / r; }

// The robust cost of a squared whitened residual r2: r2 inside delta, linear beyond.
inline double huber_cost(double r2, double delta) {
  const double r = std::sqrt(r2);
  return r <= delta ? r2 : 2.0 * delta * r - delta * delta;
}

}  // namespace aimbot::hal
