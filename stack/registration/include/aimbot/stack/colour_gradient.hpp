// Intensity and its gradient on a cloud's tangent planes: the photometric
// half of coloured ICP (Park, Zhou & Koltun, "Colored Point Cloud
// Registration Revisited", ICCV 2017, section 3.2), shared by the Fast
// registration and the reconstruction's registration information.
//
// Units: intensity is (R + G + B) / (3 * 255), 0..1 (the paper's C(p));
// a gradient is in intensity per metre, in the cloud's frame, and lies in
// the point's tangent plane (orthogonal to its normal), so that near a
// point q with normal n the intensity is modelled as
//   C(x) ~ C(q) + d_q . (x - q)      for x on or near the plane.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/stack/kdtree.hpp"

namespace aimbot::stack {

// Photometric residuals in metres: r / sqrt(|d|^2 + floor^2) for an
// intensity residual r at a gradient d (intensity per metre); see
// RegistrationOptions::colour_gradient_floor. On faint texture (|d| below
// the floor) this is the paper's intensity residual scaled by 1/floor; on a
// sharp edge it saturates at the offset along the gradient, so an edge pins
// a pair no harder than a plane pins its normal (edge positions are as
// noisy as the depth). Measured on the paper's lateral drive (weights 0.5 to
// 0.99, each floor at its best): floors of 3,
// 10 and 30 /m drifted 2.0, 1.1 and 0.8 % frame to frame, 50 and 100 /m
// 0.47 and 0.42 %.
inline double photometric_weight(const Eigen::Vector3d& gradient, double floor_per_m) {
  return 1.0 / (gradient.squaredNorm() + floor_per_m * floor_per_m);
}

inline float intensity_of(const hal::Rgb8& c) {
  return (static_cast<float>(c[0]) + static_cast<float>(c[1]) + static_cast<float>(c[2])) * (1.0f / 765.0f);
}

// One intensity per point; empty when the cloud has no colours.
std::vector<float> intensities(const hal::PointCloud& cloud);

// True when the intensities vary enough to carry information (their spread
// exceeds min_spread; default about one grey level in 255 four times over).
// A cloud without colours, or all one colour, gives false: registration then
// stays geometric.
bool has_texture(const std::vector<float>& intensities, float min_spread = 4.0f / 255.0f);

// Least-squares fit of one tangent-plane gradient (the paper's eq. 10 with
// the constraint d . n = 0): add each neighbour's offset from the centre
// point and its intensity difference, then solve. `tangent` is the projector
// onto the tangent plane (I - n n^T; the identity when the point has no
// normal, which gives an unconstrained 3D gradient).
class TangentGradientFit {
 public:
  explicit TangentGradientFit(const Eigen::Matrix3d& tangent) : P_(tangent) {}
  void add(const Eigen::Vector3d& offset_m, double intensity_difference);
  // Zero when fewer than 3 neighbours or the offsets do not span the plane.
  Eigen::Vector3f solve() const;

 private:
  Eigen::Matrix3d P_;
  Eigen::Matrix3d A_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b_ = Eigen::Vector3d::Zero();
  int n_ = 0;
};

// Affine brightness between two views of the same surfaces (the camera's
// per-frame exposure and white balance change the intensity of everything
// it sees): target ~ gain * source + bias, fitted by weighted least squares
// over the pairs. Without it the photometric term aligns the exposure
// change instead of the texture (measured: 1.9 -> 5-15 mm on the bench's
// RGB-D pair). The gain is kept in [0.5, 2]; too little spread of the
// source's intensities leaves the identity model.
struct BrightnessModel {
  double gain = 1.0, bias = 0.0;
  double apply(double source) const { return gain * source + bias; }
};
class BrightnessFit {
 public:
  void add(double source, double target, double weight) {
    w_ += weight;
    s_ += weight * source;
    t_ += weight * target;
    ss_ += weight * source * source;
    st_ += weight * source * target;
    tt_ += weight * target * target;
  }
  BrightnessModel solve() const;
  // Weighted mean squared residual of target - model(source) for `model`.
  double mean_squared_residual(const BrightnessModel& model) const;
  double weight_sum() const { return w_; }

 private:
  double w_ = 0, s_ = 0, t_ = 0, ss_ = 0, st_ = 0, tt_ = 0;
};

// The tangent projector of a GICP plane-regularised covariance
// U diag(eps, 1, 1) U^T (cloud_ops.hpp): (C - eps I) / (1 - eps).
Eigen::Matrix3d tangent_projector(const Eigen::Matrix3f& plane_covariance, float eps = 1e-3f);

// Per point the gradient fitted over its k nearest neighbours within
// radius_m (k <= 64). `tree` must be built over `points`; `tangents[i]`
// from the point's normal or plane covariance (one of normals / covs is
// given: same size as points).
std::vector<Eigen::Vector3f> colour_gradients_from_normals(const std::vector<Eigen::Vector3f>& points,
                                                           const std::vector<float>& intensity,
                                                           const std::vector<Eigen::Vector3f>& normals, const KdTree& tree,
                                                           int k, float radius_m);
std::vector<Eigen::Vector3f> colour_gradients_from_covariances(const std::vector<Eigen::Vector3f>& points,
                                                               const std::vector<float>& intensity,
                                                               const std::vector<Eigen::Matrix3f>& covs, const KdTree& tree,
                                                               int k, float radius_m);

}  // namespace aimbot::stack
