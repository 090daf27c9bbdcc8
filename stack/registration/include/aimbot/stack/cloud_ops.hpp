// Cloud preprocessing shared by the registration methods and the
// reconstruction pipeline: voxel-grid downsampling, normal estimation and the
// plane-regularised covariances of GICP.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/stack/kdtree.hpp"

namespace aimbot::stack {

// One point per occupied voxel of edge voxel_m (cells aligned to the origin):
// the centroid, the mean colour and the renormalised mean normal (when the
// input has them). voxel_m <= 0 returns a copy. Deterministic (cells in order
// of their first point).
hal::PointCloud voxel_downsample(const hal::PointCloud& cloud, double voxel_m);

// Unit normals from the k nearest neighbours (PCA, smallest eigenvector),
// flipped to face `viewpoint` (the sensor origin in the cloud's frame).
// Points with fewer than 3 neighbours get the direction to the viewpoint.
void estimate_normals(hal::PointCloud& cloud, int k = 10,
                      const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero());

// Per-point covariance of the k nearest neighbours, regularised to a plane
// (Segal et al. 2009: eigenvalues replaced by 1, 1, epsilon = 1e-3), in units
// of m^0 (shape only). `tree` must be built over `points`. Neighbours are
// searched within radius_m (a bound speeds the search up a lot); a point with
// fewer than 3 gets the identity (no shape information).
std::vector<Eigen::Matrix3f> plane_covariances(const std::vector<Eigen::Vector3f>& points, const KdTree& tree, int k,
                                               float radius_m = 1e30f);

// Voxel grid and GICP covariances in one pass, without neighbour search
// (the voxel Gaussians of small_gicp / VGICP, Koide et al. 2021): per cell
// of edge voxel_m, the centroid of its points, and the plane-regularised
// covariance of the raw points in its 3x3x3 cell neighbourhood (identity when
// fewer than 3 cells or 5 points). Cells in order of their first point.
// With `intensity` (one value per input point, colour_gradient.hpp) also the
// mean intensity per cell, and with `gradients` its tangent-plane gradient
// fitted over the neighbouring cells' centroids (1/m); otherwise those stay
// empty.
// denoise_thickness_ratio >= 0: when the median thickness of the cells'
// neighbourhoods (square root of the covariance's smallest eigenvalue)
// exceeds that fraction of voxel_m, each centroid is replaced by its
// projection on its neighbourhood's plane (along the normal) and each
// intensity by the neighbourhood's, weighted 8 / 4 / 2 / 1 for the cell and
// the face, edge and corner neighbours (times their point counts); the
// gradients are fitted to those. Negative: never (the plain voxel Gaussians).
struct VoxelGaussians {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Matrix3f> covs;
  std::vector<float> intensities;
  std::vector<Eigen::Vector3f> gradients;
  bool denoised = false;
};
VoxelGaussians voxel_gaussians(const std::vector<Eigen::Vector3f>& points, double voxel_m,
                               const std::vector<float>& intensity = {}, bool gradients = false,
                               double denoise_thickness_ratio = -1.0);

}  // namespace aimbot::stack
