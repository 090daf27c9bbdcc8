// Voxel grid (as PCL's VoxelGrid: centroid per cell), PCA normals and GICP's
// plane-regularised covariances (Segal, Haehnel & Thrun 2009, section III.B;
// the same regularisation small_gicp calls "plane").
#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/colour_gradient.hpp"
#include "voxel_hash.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>

namespace aimbot::stack {

hal::PointCloud voxel_downsample(const hal::PointCloud& cloud, double voxel_m) {
  if (voxel_m <= 0 || cloud.empty()) return cloud;
  const float inv = static_cast<float>(1.0 / voxel_m);
  // One pass with a hash map cell -> output slot (cells in order of first
  // appearance, so the result is deterministic): O(n), unlike sorting.
  detail::VoxelHash slot(cloud.size() / 4);
  std::vector<Eigen::Vector3d> sum_p, sum_n, sum_c;
  std::vector<std::uint32_t> count, first;
  const bool col = cloud.has_colors(), nor = cloud.has_normals();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3i c = detail::cell_of(cloud.points[i], inv);
    bool fresh = false;
    const auto k = static_cast<std::uint32_t>(
        slot.find_or_insert(detail::cell_key(c.x(), c.y(), c.z()), static_cast<std::int32_t>(count.size()), fresh));
    if (fresh) {
      sum_p.emplace_back(Eigen::Vector3d::Zero());
      if (nor) sum_n.emplace_back(Eigen::Vector3d::Zero());
      if (col) sum_c.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
      first.push_back(static_cast<std::uint32_t>(i));
    }
    sum_p[k] += cloud.points[i].cast<double>();
    if (nor) sum_n[k] += cloud.normals[i].cast<double>();
    if (col) sum_c[k] += cloud.colors[i].cast<double>();
    ++count[k];
  }
  hal::PointCloud out;
  out.points.reserve(count.size());
  for (std::size_t k = 0; k < count.size(); ++k) {
    const double m = count[k];
    out.points.push_back((sum_p[k] / m).cast<float>());
    // Opposite normals in one cell cancel: keep the first point's then.
    if (nor) out.normals.push_back(sum_n[k].norm() > 1e-9 ? sum_n[k].normalized().cast<float>() : cloud.normals[first[k]]);
    if (col) out.colors.push_back((sum_c[k] / m).array().round().cast<std::uint8_t>().matrix());
  }
  return out;
}

void estimate_normals(hal::PointCloud& cloud, int k, const Eigen::Vector3f& viewpoint) {
  const KdTree tree(cloud.points);
  k = std::clamp(k, 3, 64);
  std::vector<int> idx(static_cast<std::size_t>(k));
  std::vector<float> d2(static_cast<std::size_t>(k));
  cloud.normals.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const int found = tree.knn(p, k, 1e30f, idx.data(), d2.data());
    Eigen::Vector3f n = viewpoint - p;
    if (found >= 3) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int j = 0; j < found; ++j) mean += cloud.points[static_cast<std::size_t>(idx[j])].cast<double>();
      mean /= found;
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (int j = 0; j < found; ++j) {
        const Eigen::Vector3d d = cloud.points[static_cast<std::size_t>(idx[j])].cast<double>() - mean;
        C += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      n = es.eigenvectors().col(0).cast<float>();
      if (n.dot(viewpoint - p) < 0) n = -n;
    }
    cloud.normals[i] = n.norm() > 1e-12f ? n.normalized() : Eigen::Vector3f::UnitZ();
  }
}

std::vector<Eigen::Matrix3f> plane_covariances(const std::vector<Eigen::Vector3f>& points, const KdTree& tree, int k,
                                               float radius_m) {
  k = std::clamp(k, 3, 64);
  std::vector<int> idx(static_cast<std::size_t>(k));
  std::vector<float> d2(static_cast<std::size_t>(k));
  std::vector<Eigen::Matrix3f> covs(points.size(), Eigen::Matrix3f::Identity());
  for (const std::int32_t oi : tree.tree_order()) {
    const auto i = static_cast<std::size_t>(oi);
    const int found = tree.knn(points[i], k, radius_m, idx.data(), d2.data());
    if (found < 3) continue;  // isotropic: no shape information
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int j = 0; j < found; ++j) mean += points[static_cast<std::size_t>(idx[j])];
    mean /= static_cast<float>(found);
    Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
    for (int j = 0; j < found; ++j) {
      const Eigen::Vector3f d = points[static_cast<std::size_t>(idx[j])] - mean;
      C += d * d.transpose();
    }
    // Closed-form 3x3 eigen decomposition: much cheaper than the iterative solver.
    // (in double: the smallest eigenvalue of a metre-scale plane is ~1e-8).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(C.cast<double>());
    const Eigen::Matrix3f U = es.eigenvectors().cast<float>();
    covs[i] = U * Eigen::Vector3f(1e-3f, 1.0f, 1.0f).asDiagonal() * U.transpose();
  }
  return covs;
}

VoxelGaussians voxel_gaussians(const std::vector<Eigen::Vector3f>& points, double voxel_m, const std::vector<float>& intensity,
                               bool gradients, double denoise_thickness_ratio) {
  const float inv = static_cast<float>(1.0 / voxel_m);
  // Pass 1: first and second moments of the raw points per cell, relative to
  // the cell's corner (so float keeps its precision far from the origin). A
  // scan in image order puts runs of points in one cell: the previous cell is
  // checked before the hash.
  struct Moments {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
    double n = 0;
  };
  struct Raw {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    float n = 0;
    float c = 0;  // intensity sum
  };
  const bool colour = !intensity.empty() && intensity.size() == points.size();
  detail::VoxelHash index(points.size() / 4);
  std::vector<Raw> raw;
  std::vector<Eigen::Vector3i> coords;
  std::uint64_t last_key = detail::VoxelHash::kEmpty;
  std::size_t last = 0;
  const float v = static_cast<float>(voxel_m);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    const Eigen::Vector3i c = detail::cell_of(p, inv);
    const std::uint64_t key = detail::cell_key(c.x(), c.y(), c.z());
    if (key != last_key) {
      bool fresh = false;
      last = static_cast<std::size_t>(index.find_or_insert(key, static_cast<std::int32_t>(raw.size()), fresh));
      if (fresh) {
        raw.emplace_back();
        coords.push_back(c);
      }
      last_key = key;
    }
    const Eigen::Vector3f q = p - c.cast<float>() * v;
    Raw& r = raw[last];
    r.sum += q;
    r.xx += q.x() * q.x(); r.xy += q.x() * q.y(); r.xz += q.x() * q.z();
    r.yy += q.y() * q.y(); r.yz += q.y() * q.z(); r.zz += q.z() * q.z();
    r.n += 1;
    if (colour) r.c += intensity[i];
  }
  // Back to absolute moments in double for the neighbourhood sums.
  std::vector<Moments> cells(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const Raw& r = raw[k];
    const Eigen::Vector3d o = coords[k].cast<double>() * voxel_m, s1 = r.sum.cast<double>();
    Eigen::Matrix3d sq;
    sq << r.xx, r.xy, r.xz, r.xy, r.yy, r.yz, r.xz, r.yz, r.zz;
    // sum (o + q)(o + q)^T = n o o^T + o s^T + s o^T + sum q q^T
    cells[k].sq = r.n * o * o.transpose() + o * s1.transpose() + s1 * o.transpose() + sq;
    cells[k].sum = r.n * o + s1;
    cells[k].n = r.n;
  }
  // Pass 2: per cell, the centroid, and the covariance of the raw points of
  // its 3x3x3 neighbourhood, regularised to a plane; for the denoising test
  // the centroid on that plane and the neighbourhood's thickness.
  VoxelGaussians out;
  const std::size_t n_cells = cells.size();
  out.points.resize(n_cells);
  out.covs.assign(n_cells, Eigen::Matrix3f::Identity());
  if (colour) {
    out.intensities.resize(n_cells);
    for (std::size_t k = 0; k < n_cells; ++k) out.intensities[k] = raw[k].c / raw[k].n;
  }
  for (std::size_t k = 0; k < n_cells; ++k) out.points[k] = (cells[k].sum / cells[k].n).cast<float>();
  const bool fit_gradients = colour && gradients;
  const bool may_denoise = denoise_thickness_ratio >= 0.0;
  // Neighbour lists are kept when a later pass needs them (gradients, smoothing).
  const bool keep_neighbours = fit_gradients || (may_denoise && colour);
  std::vector<std::int32_t> neighbours(keep_neighbours ? 27 * n_cells : 27);
  std::vector<std::uint8_t> neighbour_count(keep_neighbours ? n_cells : 0);
  std::vector<Eigen::Vector3f> on_plane;
  std::vector<float> thickness;
  if (may_denoise) on_plane = out.points;
  for (std::size_t k = 0; k < n_cells; ++k) {
    Moments m;
    int occupied = 0;
    std::int32_t* nb = neighbours.data() + (keep_neighbours ? 27 * k : 0);
    const Eigen::Vector3i& c = coords[k];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int32_t j = index.find(detail::cell_key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (j < 0) continue;
          const Moments& o = cells[static_cast<std::size_t>(j)];
          m.sum += o.sum;
          m.sq += o.sq;
          m.n += o.n;
          nb[occupied++] = j;
        }
    if (keep_neighbours) neighbour_count[k] = static_cast<std::uint8_t>(occupied);
    if (occupied >= 3 && m.n >= 5) {  // else isotropic: no shape information
      const Eigen::Vector3d mean = m.sum / m.n;
      const Eigen::Matrix3d C = m.sq / m.n - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(C);
      const Eigen::Matrix3f U = es.eigenvectors().cast<float>();
      out.covs[k] = U * Eigen::Vector3f(1e-3f, 1.0f, 1.0f).asDiagonal() * U.transpose();
      if (may_denoise) {
        const Eigen::Vector3d normal = es.eigenvectors().col(0), p = out.points[k].cast<double>();
        on_plane[k] = (p - normal.dot(p - mean) * normal).cast<float>();
        thickness.push_back(static_cast<float>(std::sqrt(std::max(0.0, es.eigenvalues()[0]))));
      }
    }
  }
  // Depth noise a sizeable part of the voxel (disparity steps of raw depth):
  // a centroid sits on its cell's terrace, off the surface, so it is put on
  // its neighbourhood's plane; the colour samples it holds were placed by
  // that noise too, so its intensity becomes the neighbourhood's
  // (centre-weighted: 8 / 4 / 2 / 1 for the cell, faces, edges, corners).
  bool denoise = false;
  if (may_denoise && !thickness.empty()) {
    const auto mid = thickness.begin() + static_cast<std::ptrdiff_t>(thickness.size() / 2);
    std::nth_element(thickness.begin(), mid, thickness.end());
    denoise = *mid > denoise_thickness_ratio * voxel_m;
  }
  out.denoised = denoise;
  if (denoise) {
    out.points = std::move(on_plane);
    for (std::size_t k = 0; colour && k < n_cells; ++k) {
      double sum_c = 0, sum_n = 0;
      for (int q = 0; q < neighbour_count[k]; ++q) {
        const auto j = static_cast<std::size_t>(neighbours[27 * k + static_cast<std::size_t>(q)]);
        const Eigen::Vector3i d = (coords[j] - coords[k]).cwiseAbs();
        const double w = std::ldexp(1.0, 3 - d.sum());
        sum_c += w * raw[j].c;
        sum_n += w * raw[j].n;
      }
      out.intensities[k] = static_cast<float>(sum_c / sum_n);
    }
  }
  if (!fit_gradients) return out;
  // The intensity gradient on each neighbourhood's tangent plane, from the
  // neighbouring cells' centroids and intensities (no search).
  out.gradients.assign(n_cells, Eigen::Vector3f::Zero());
  for (std::size_t k = 0; k < n_cells; ++k) {
    TangentGradientFit fit(tangent_projector(out.covs[k]));
    for (int q = 0; q < neighbour_count[k]; ++q) {
      const auto j = static_cast<std::size_t>(neighbours[27 * k + static_cast<std::size_t>(q)]);
      if (j == k) continue;
      fit.add((out.points[j] - out.points[k]).cast<double>(), static_cast<double>(out.intensities[j] - out.intensities[k]));
    }
    out.gradients[k] = fit.solve();
  }
  return out;
}

}  // namespace aimbot::stack
