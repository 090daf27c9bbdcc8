#include "model_views.hpp"

#include <algorithm>

#include "aimbot/eval/render.hpp"

namespace aimbot::tools {
namespace {

// Every k-th point, so that one render stays well under a second.
constexpr std::size_t kMaxPoints = 400000;

std::size_t stride_for(std::size_t n) { return std::max<std::size_t>(1, (n + kMaxPoints - 1) / kMaxPoints); }

}  // namespace

std::vector<std::string> write_model_views(const ModelViewInputs& in, const std::string& dir, int count, double max_error_m) {
  std::vector<Eigen::Vector3f> truth;
  std::vector<std::array<std::uint8_t, 3>> truth_colours;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e18), hi = -lo;
  for (std::size_t i = 0; i < in.truth_points.size(); ++i) {
    if (i < in.truth_seen.size() && !in.truth_seen[i]) continue;
    truth.push_back(in.truth_points[i]);
    const Eigen::Vector3f c = (in.truth_rgb[i].cwiseMax(0.0f).cwiseMin(1.0f) * 255.0f).array().round();
    truth_colours.push_back({static_cast<std::uint8_t>(c.x()), static_cast<std::uint8_t>(c.y()), static_cast<std::uint8_t>(c.z())});
    lo = lo.cwiseMin(in.truth_points[i].cast<double>());
    hi = hi.cwiseMax(in.truth_points[i].cast<double>());
  }
  if (truth.empty() || in.model_world.empty()) return {};
  std::vector<Eigen::Vector3f> model;
  std::vector<std::array<std::uint8_t, 3>> colours, heat;
  const std::size_t k = stride_for(in.model_world.size());
  for (std::size_t i = 0; i < in.model_world.size(); i += k) {
    model.push_back(in.model_world[i]);
    if (i < in.model_colours.size()) colours.push_back({in.model_colours[i].x(), in.model_colours[i].y(), in.model_colours[i].z()});
    else colours.push_back({150, 150, 150});
    heat.push_back(eval::error_colour(i < in.model_errors_m.size() ? in.model_errors_m[i] : max_error_m, max_error_m));
  }
  std::vector<std::string> names;
  const std::vector<eval::RenderView> views = eval::views_around(lo, hi, count, 35.0, 640, 480);
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string n = std::to_string(v + 1);
    eval::write_png(eval::render_points(model, colours, views[v], 2.0f), dir + "/model_view_" + n + ".png");
    eval::write_png(eval::render_points(model, heat, views[v], 2.0f), dir + "/error_view_" + n + ".png");
    eval::write_png(eval::render_points(truth, truth_colours, views[v], 2.0f), dir + "/truth_view_" + n + ".png");
    for (const char* kind : {"model_view_", "error_view_", "truth_view_"}) names.push_back(kind + n + ".png");
  }
  return names;
}

}  // namespace aimbot::tools
