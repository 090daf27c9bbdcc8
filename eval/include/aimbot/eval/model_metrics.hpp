// A reconstructed 3D model against the world's ground-truth surface samples
// (sim::sample_surface), in the usual multi-view-stereo terms (Knapitsch et
// al., "Tanks and Temples", 2017):
//  - accuracy: distance of each model point to the truth surface, taken as
//    the point-to-plane distance to the nearest truth sample (its normal), so
//    the sample spacing does not bias it; mean, median and RMS; distances are
//    capped at `cap_m` (a model point farther than that counts as cap_m);
//  - completeness: share of truth samples with a model point within 2 cm;
//  - precision / recall / F-score at 1, 2 and 5 cm.
// Both sets in the same (truth world) frame; `truth_mask` (optional, same
// size as the truth, non-zero = counted) restricts the truth to the surfaces
// the cameras saw. Empty inputs give NaN values with zero counts.
// `point_errors_m` (optional) receives each model point's accuracy distance;
// `truth_covered` (optional) one flag per truth sample: 1 when counted and a
// model point lies within 2 cm of it.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

struct ModelMetrics {
  std::size_t model_points = 0, truth_points = 0;
  double accuracy_mean_m = 0, accuracy_median_m = 0, accuracy_rms_m = 0;
  double completeness_2cm = 0;
  double precision[3] = {0, 0, 0}, recall[3] = {0, 0, 0}, fscore[3] = {0, 0, 0};  // at 1, 2, 5 cm
};

ModelMetrics evaluate_model(const std::vector<Eigen::Vector3f>& model_points, const std::vector<Eigen::Vector3f>& truth_points,
                            const std::vector<Eigen::Vector3f>& truth_normals, const std::vector<std::uint8_t>* truth_mask = nullptr,
                            double cap_m = 0.5, std::vector<float>* point_errors_m = nullptr,
                            std::vector<std::uint8_t>* truth_covered = nullptr);

// The check the original robot proposed: model points within +-slab_m of
// the LiDAR's height, each one's distance to the nearest occupied cell of the
// 2D map (both in the map's frame). Returns the mean squared distance (m^2)
// and the number of points used; NaN / 0 when none.
struct SliceMetrics {
  double mean_sq_m2 = 0.0;
  double rms_m = 0.0;
  std::size_t points = 0;
};
SliceMetrics slice_vs_map(const std::vector<Eigen::Vector3f>& model_points, const hal::OccupancyGrid& map, double height_m,
                          double slab_m = 0.02);

}  // namespace aimbot::eval
