// Renders of a reconstruction for the report (OSMesa, eval/render.hpp): the
// model in its colours, the model as an error heat map (blue 0 to red at
// max_error_m), and the ground truth's seen surface in its albedo, each from
// the same views around the seen truth, so a reader compares them side by
// side. Evaluation code: it reads the truth.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::tools {

struct ModelViewInputs {
  std::vector<Eigen::Vector3f> model_world;  // the model in the world frame
  std::vector<hal::Rgb8> model_colours;      // one per point, or empty (grey)
  std::vector<float> model_errors_m;         // one per point (eval::evaluate_model)
  std::vector<Eigen::Vector3f> truth_points, truth_rgb;  // rgb 0..1
  std::vector<std::uint8_t> truth_seen;      // non-zero: seen by a shot
};

// Writes model_view_K.png, error_view_K.png and truth_view_K.png (K = 1..count)
// into dir and returns their names in that order, view by view. Nothing
// (empty) when the model or the seen truth is empty.
std::vector<std::string> write_model_views(const ModelViewInputs& in, const std::string& dir, int count = 3,
                                           double max_error_m = 0.02);

}  // namespace aimbot::tools
