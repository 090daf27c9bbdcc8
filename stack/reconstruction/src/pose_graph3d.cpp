#include "aimbot/stack/pose_graph3d.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/huber.hpp"

namespace aimbot::stack {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Perturbation x = [dt; dphi] applied on the left: t += dt, R = exp(dphi) R.
// Left (global) increments keep the Jacobians of both ends of an edge
// symmetric and are well defined for any pose.
Eigen::Isometry3d perturbed(const Eigen::Isometry3d& T, const Vec6& x) {
  Eigen::Isometry3d out = T;
  out.translation() += x.head<3>();
  const double angle = x.tail<3>().norm();
  if (angle > 0.0) out.linear() = Eigen::AngleAxisd(angle, x.tail<3>() / angle).toRotationMatrix() * T.linear();
  return out;
}

}  // namespace

int PoseGraph3d::add_node(const Eigen::Isometry3d& T_world_node, bool fixed) {
  poses_.push_back(T_world_node);
  fixed_.push_back(fixed);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph3d::add_edge(const PoseGraph3dEdge& edge) {
  const int n = static_cast<int>(poses_.size());
  AIMBOT_CHECK(edge.from >= 0 && edge.from < n && edge.to >= 0 && edge.to < n && edge.from != edge.to,
               "PoseGraph3d: edge between missing nodes");
  edges_.push_back(edge);
}

Vec6 PoseGraph3d::residual(const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j, const Eigen::Isometry3d& Z_ij) {
  const Eigen::Isometry3d E = Z_ij.inverse() * T_i.inverse() * T_j;
  const Eigen::AngleAxisd aa(E.linear());
  Vec6 r;
  r.head<3>() = E.translation();
  r.tail<3>() = aa.angle() * aa.axis();
  return r;
}

double PoseGraph3d::chi2(const std::vector<Eigen::Isometry3d>& poses, double huber_delta) const {
  double sum = 0.0;
  for (const auto& e : edges_) {
    const Vec6 r = residual(poses[static_cast<std::size_t>(e.from)], poses[static_cast<std::size_t>(e.to)], e.measurement);
    const double e2 = r.dot(e.information * r);
    sum += e.robust ? hal::huber_cost(e2, huber_delta) : e2;
  }
  return sum;
}

PoseGraph3dResult PoseGraph3d::optimize(const PoseGraph3dOptions& options) {
  PoseGraph3dResult result;
  const int n = static_cast<int>(poses_.size());
  result.initial_chi2 = result.final_chi2 = chi2(poses_, options.huber_delta);
  if (n < 2 || edges_.empty()) {
    result.converged = true;
    return result;
  }
  // Free nodes get consecutive 6-blocks in the system.
  if (std::none_of(fixed_.begin(), fixed_.end(), [](bool f) { return f; })) fixed_[0] = true;
  std::vector<int> block(static_cast<std::size_t>(n), -1);
  int free_nodes = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed_[static_cast<std::size_t>(i)]) block[static_cast<std::size_t>(i)] = free_nodes++;
  if (free_nodes == 0) {
    result.converged = true;
    return result;
  }
  double lambda = options.initial_lambda;
  double current = result.initial_chi2;
  const double h = 1e-6;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * free_nodes);
    for (const auto& e : edges_) {
      const auto& Ti = poses_[static_cast<std::size_t>(e.from)];
      const auto& Tj = poses_[static_cast<std::size_t>(e.to)];
      const Vec6 r = residual(Ti, Tj, e.measurement);
      // Central differences: cheap at scan-graph sizes (10^2 nodes) and
      // exact enough (1e-10 relative) for Gauss-Newton steps.
      Eigen::Matrix<double, 6, 12> J;
      for (int k = 0; k < 6; ++k) {
        Vec6 d = Vec6::Zero();
        d[k] = h;
        J.col(k) = (residual(perturbed(Ti, d), Tj, e.measurement) - residual(perturbed(Ti, -d), Tj, e.measurement)) / (2 * h);
        J.col(6 + k) = (residual(Ti, perturbed(Tj, d), e.measurement) - residual(Ti, perturbed(Tj, -d), e.measurement)) / (2 * h);
      }
      const double w = e.robust ? hal::huber_weight(std::sqrt(r.dot(e.information * r)), options.huber_delta) : 1.0;
      const Mat6 W = w * e.information;
      const int bi = block[static_cast<std::size_t>(e.from)], bj = block[static_cast<std::size_t>(e.to)];
      const int ends[2] = {bi, bj};
      for (int a = 0; a < 2; ++a) {
        if (ends[a] < 0) continue;
        const auto Ja = J.middleCols<6>(6 * a);
        b.segment<6>(6 * ends[a]) -= Ja.transpose() * W * r;
        for (int c = 0; c < 2; ++c) {
          if (ends[c] < 0) continue;
          const Mat6 H = Ja.transpose() * W * J.middleCols<6>(6 * c);
          for (int x = 0; x < 6; ++x)
            for (int y = 0; y < 6; ++y) triplets.emplace_back(6 * ends[a] + x, 6 * ends[c] + y, H(x, y));
        }
      }
    }
    Eigen::SparseMatrix<double> H(6 * free_nodes, 6 * free_nodes);
    H.setFromTriplets(triplets.begin(), triplets.end());
    bool improved = false, factored = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::SparseMatrix<double> A = H;
      for (int k = 0; k < A.rows(); ++k) A.coeffRef(k, k) += lambda * (1.0 + H.coeff(k, k));
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if (solver.info() != Eigen::Success) {
        lambda *= 10;
        continue;
      }
      factored = true;
      const Eigen::VectorXd dx = solver.solve(b);
      std::vector<Eigen::Isometry3d> trial = poses_;
      for (int i = 0; i < n; ++i)
        if (block[static_cast<std::size_t>(i)] >= 0)
          trial[static_cast<std::size_t>(i)] = perturbed(poses_[static_cast<std::size_t>(i)], dx.segment<6>(6 * block[static_cast<std::size_t>(i)]));
      const double next = chi2(trial, options.huber_delta);
      if (std::isfinite(next) && next < current) {
        const double decrease = (current - next) / std::max(current, 1e-300);
        poses_ = std::move(trial);
        current = next;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (decrease < options.relative_decrease) {
          result.converged = true;
          result.final_chi2 = current;
          return result;
        }
      } else {
        lambda *= 10;
      }
    }
    if (!improved) {
      // No damped step lowers the cost: a (local) minimum, unless the
      // system could not be factored at all.
      result.converged = factored;
      break;
    }
  }
  // Running out of iterations while still decreasing is not convergence.
  result.final_chi2 = current;
  return result;
}

}  // namespace aimbot::stack
