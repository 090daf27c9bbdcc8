#include "aimbot/stack/reconstruction_yaml.hpp"

#include "aimbot/hal/error.hpp"

namespace aimbot::stack {

using io::CheckedYaml;

void read_reconstruction_options(const CheckedYaml& y, ReconstructionOptions& o) {
  if (y.has("method")) o.registration.method = parse_registration_method(y.string("method"), y.file() + ": " + y.where("method"));
  o.register_scans = y.boolean("register", o.register_scans);
  o.target = y.choice("target", o.target, {{"model", RegistrationTarget::kModel}, {"previous", RegistrationTarget::kPrevious}});
  o.reregister_every = y.integer("reregister_every", o.reregister_every, 0, 1000);
  o.registration.voxel_m = y.number("registration_voxel_m", o.registration.voxel_m, 0.001, 0.5);
  o.registration.max_correspondence_m = y.number("max_correspondence_m", o.registration.max_correspondence_m, 0.001, 2.0);
  o.registration.colour_weight = y.number("colour_weight", o.registration.colour_weight, 0.0, 0.999);
  o.registration.colour_gradient_floor = y.number("colour_gradient_floor", o.registration.colour_gradient_floor, 0.01, 1e4);
  o.registration.max_iterations = y.integer("max_iterations", o.registration.max_iterations, 1, 10000);
  o.registration.min_inlier_ratio = y.number("min_inlier_ratio", o.registration.min_inlier_ratio, 0.0, 1.0);
  o.registration.max_rmse_m = y.number("max_rmse_m", o.registration.max_rmse_m, 0.0001, 1.0);
  o.max_range_m = y.number("max_range_m", o.max_range_m, 0.1, 50.0);
  o.model_max_range_m = y.number("model_max_range_m", o.model_max_range_m, 0.1, 50.0);
  o.model_voxel_m = y.number("model_voxel_m", o.model_voxel_m, 0.001, 0.5);
  o.cluster_filter = y.boolean("cluster_filter", o.cluster_filter);
  o.cluster.tolerance_m = y.number("cluster_tolerance_m", o.cluster.tolerance_m, 0.001, 1.0);
  o.cluster.min_cluster_points = y.integer("cluster_min_points", o.cluster.min_cluster_points, 1, 10000000);
  o.cluster.min_cluster_fraction = y.number("cluster_min_fraction", o.cluster.min_cluster_fraction, 0.0, 1.0);
  o.mls = y.boolean("mls", o.mls);
  o.final_mls = y.boolean("final_mls", o.final_mls);
  o.mls_options.search_radius_m = y.number("mls_radius_m", o.mls_options.search_radius_m, 0.002, 1.0);
  o.mls_options.polynomial_order = y.integer("mls_order", o.mls_options.polynomial_order, 0, 3);
  o.max_correction_m = y.number("max_correction_m", o.max_correction_m, 0.0, 10.0);
  o.max_correction_deg = y.number("max_correction_deg", o.max_correction_deg, 0.0, 180.0);
  o.refine = y.boolean("refine", o.refine);
  o.pose_prior = y.choice("pose_prior", o.pose_prior, {{"relative", PosePrior::kRelative}, {"absolute", PosePrior::kAbsolute}});
  o.prior_sigma_m = y.number("prior_sigma_m", o.prior_sigma_m, 1e-4, 10.0);
  o.prior_sigma_deg = y.number("prior_sigma_deg", o.prior_sigma_deg, 1e-3, 90.0);
  o.min_overlap = y.number("min_overlap", o.min_overlap, 0.0, 1.0);
  o.overlap_voxel_m = y.number("overlap_voxel_m", o.overlap_voxel_m, 0.005, 1.0);
  o.max_pair_gap = y.integer("max_pair_gap", o.max_pair_gap, 0, 1000000);
  o.colour_correction = y.boolean("colour_correction", o.colour_correction);
}

}  // namespace aimbot::stack
