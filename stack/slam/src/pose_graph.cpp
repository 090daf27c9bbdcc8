#include "aimbot/stack/pose_graph.hpp"

#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "aimbot/hal/huber.hpp"

namespace aimbot::stack {

namespace {

// Residual e = z^-1 * (T_i^-1 T_j) as (x, y, yaw) and its Jacobians with
// respect to (x_i, y_i, th_i) and (x_j, y_j, th_j) (Grisetti et al. 2010, eq. 30
// with the measurement rotation applied).
struct Linearized {
  Eigen::Vector3d e;
  Eigen::Matrix3d A, B;
};

Linearized linearize(const hal::Pose2& ti, const hal::Pose2& tj, const hal::Pose2& z) {
  const double ci = std::cos(ti.yaw_rad), si = std::sin(ti.yaw_rad);
  const double cz = std::cos(z.yaw_rad), sz = std::sin(z.yaw_rad);
  Eigen::Matrix2d Ri, Rz;
  Ri << ci, -si, si, ci;
  Rz << cz, -sz, sz, cz;
  const Eigen::Vector2d dt(tj.x_m - ti.x_m, tj.y_m - ti.y_m);
  Linearized l;
  l.e.head<2>() = Rz.transpose() * (Ri.transpose() * dt - Eigen::Vector2d(z.x_m, z.y_m));
  l.e.z() = wrap_angle(tj.yaw_rad - ti.yaw_rad - z.yaw_rad);
  Eigen::Matrix2d dRi_T;  // d(Ri^T)/d(th_i)
  dRi_T << -si, ci, -ci, -si;
  l.A.setZero();
  l.A.topLeftCorner<2, 2>() = -Rz.transpose() * Ri.transpose();
  l.A.block<2, 1>(0, 2) = Rz.transpose() * dRi_T * dt;
  l.A(2, 2) = -1.0;
  l.B.setZero();
  l.B.topLeftCorner<2, 2>() = Rz.transpose() * Ri.transpose();
  l.B(2, 2) = 1.0;
  return l;
}

}  // namespace

int PoseGraph::add_node(const hal::Pose2& T_map_node, bool fixed) {
  poses_.push_back(T_map_node);
  fixed_.push_back(fixed || poses_.size() == 1);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::add_edge(const PoseGraphEdge& edge) { edges_.push_back(edge); }

double PoseGraph::chi2(const PoseGraphOptions& o) const {
  double sum = 0.0;
  for (const PoseGraphEdge& e : edges_) {
    const Linearized l = linearize(poses_[static_cast<std::size_t>(e.from)], poses_[static_cast<std::size_t>(e.to)], e.measurement);
    const double r2 = l.e.dot(e.information * l.e);
    sum += e.robust ? hal::huber_cost(r2, o.huber_delta) : r2;
  }
  return sum;
}

PoseGraphResult PoseGraph::optimize(const PoseGraphOptions& o) {
  PoseGraphResult result;
  const int n = static_cast<int>(poses_.size());
  result.initial_chi2 = result.final_chi2 = chi2(o);
  if (n < 2 || edges_.empty()) {
    result.converged = true;
    return result;
  }
  // Variable index of each free node (fixed nodes have none).
  std::vector<int> var(static_cast<std::size_t>(n), -1);
  int free_count = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed_[static_cast<std::size_t>(i)]) var[static_cast<std::size_t>(i)] = free_count++;
  if (free_count == 0) {
    result.converged = true;
    return result;
  }
  double lambda = o.initial_lambda;
  double current = result.initial_chi2;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  bool pattern_analyzed = false;
  for (int it = 0; it < o.max_iterations; ++it) {
    result.iterations = it + 1;
    std::vector<Eigen::Triplet<double>> triplets;
    // The lower triangle only: the solver reads no more (half the triplets).
    triplets.reserve(edges_.size() * 21 + static_cast<std::size_t>(free_count) * 3);  // + the diagonal
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * free_count);
    for (const PoseGraphEdge& e : edges_) {
      const Linearized l = linearize(poses_[static_cast<std::size_t>(e.from)], poses_[static_cast<std::size_t>(e.to)], e.measurement);
      const double w = e.robust ? hal::huber_weight(std::sqrt(l.e.dot(e.information * l.e)), o.huber_delta) : 1.0;
      const Eigen::Matrix3d info = w * e.information;
      const int vi = var[static_cast<std::size_t>(e.from)], vj = var[static_cast<std::size_t>(e.to)];
      const Eigen::Matrix3d* J[2] = {&l.A, &l.B};
      const int v[2] = {vi, vj};
      for (int a = 0; a < 2; ++a) {
        if (v[a] < 0) continue;
        b.segment<3>(3 * v[a]) += J[a]->transpose() * info * l.e;
        for (int c = 0; c < 2; ++c) {
          if (v[c] < 0 || v[c] > v[a]) continue;
          const Eigen::Matrix3d H = J[a]->transpose() * info * *J[c];
          for (int r = 0; r < 3; ++r)
            for (int k = 0; k < (v[c] == v[a] ? r + 1 : 3); ++k) triplets.emplace_back(3 * v[a] + r, 3 * v[c] + k, H(r, k));
        }
      }
    }
    // Levenberg-Marquardt damping on the diagonal (plus a tiny floor so nodes
    // that only see robust-downweighted edges stay solvable).
    // Every diagonal entry in the pattern, so the damping below writes in
    // place (coeffRef never inserts, the pointers stay valid).
    for (int k = 0; k < 3 * free_count; ++k) triplets.emplace_back(k, k, 0.0);
    Eigen::SparseMatrix<double> H(3 * free_count, 3 * free_count);
    H.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd diag = H.diagonal();
    std::vector<double*> diag_entry(static_cast<std::size_t>(3 * free_count));
    for (int k = 0; k < 3 * free_count; ++k) diag_entry[static_cast<std::size_t>(k)] = &H.coeffRef(k, k);
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      for (int k = 0; k < 3 * free_count; ++k)
        *diag_entry[static_cast<std::size_t>(k)] = diag[k] + lambda * std::max(diag[k], 1e-9) + 1e-12;
      if (!pattern_analyzed) {
        solver.analyzePattern(H);
        pattern_analyzed = true;
      }
      solver.factorize(H);
      if (solver.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd dx = solver.solve(-b);
      const std::vector<hal::Pose2> saved = poses_;
      for (int i = 0; i < n; ++i) {
        const int vi = var[static_cast<std::size_t>(i)];
        if (vi < 0) continue;
        hal::Pose2& p = poses_[static_cast<std::size_t>(i)];
        p.x_m += dx[3 * vi];
        p.y_m += dx[3 * vi + 1];
        p.yaw_rad = wrap_angle(p.yaw_rad + dx[3 * vi + 2]);
      }
      const double next = chi2(o);
      if (next < current) {
        improved = true;
        const double decrease = (current - next) / std::max(current, 1e-300);
        current = next;
        lambda = std::max(lambda / 3.0, 1e-12);
        if (decrease < o.relative_decrease || current < 1e-12) {
          result.converged = true;
          result.final_chi2 = current;
          return result;
        }
      } else {
        poses_ = saved;
        lambda *= 10.0;
      }
    }
    if (!improved) {
      // No step lowers the cost: at a minimum (to numerical precision).
      result.converged = current < 1e-12 || lambda > 1e6;
      break;
    }
  }
  result.final_chi2 = current;
  return result;
}

}  // namespace aimbot::stack
