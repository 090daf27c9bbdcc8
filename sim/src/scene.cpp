#include "aimbot/sim/scene.hpp"

#include <cmath>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"

namespace aimbot::sim {

Eigen::Vector3f Texture::sample(const Eigen::Vector2f& uv) const {
  // Nearest texel with wrap-around: the camera's own blur is not modelled.
  float u = uv.x() - std::floor(uv.x());
  float v = uv.y() - std::floor(uv.y());
  const int x = std::min(width - 1, static_cast<int>(u * static_cast<float>(width)));
  const int y = std::min(height - 1, static_cast<int>(v * static_cast<float>(height)));
  const std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  return Eigen::Vector3f(p[0], p[1], p[2]) / 255.0f;
}

Texture load_texture(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw input_error(path, "", "cannot read texture image (PNG expected)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Texture t;
  t.width = rgb.cols;
  t.height = rgb.rows;
  t.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return t;
}

Scene::Scene(const World& world, const std::vector<ObstacleShape>& obstacles) {
  std::map<std::string, int> texture_index;
  for (const Shape& s : world.visuals) {
    meshes_.push_back(shape_mesh(s));
    materials_.push_back(s.material);
    int tex = -1;
    if (!s.material.texture_path.empty()) {
      auto it = texture_index.find(s.material.texture_path);
      if (it == texture_index.end()) {
        textures_.push_back(load_texture(s.material.texture_path));
        it = texture_index.emplace(s.material.texture_path, static_cast<int>(textures_.size()) - 1).first;
      }
      tex = it->second;
    }
    texture_of_surface_.push_back(tex);
  }
  std::vector<TriangleMesh> obstacle_meshes;
  for (const ObstacleShape& o : obstacles) {
    TriangleMesh m = make_cylinder(o.radius_m, o.height_m, 32);
    for (auto& v : m.vertices) v.z() += static_cast<float>(0.5 * o.height_m);  // stands on the floor
    obstacle_meshes.push_back(std::move(m));
    obstacle_rgb_.push_back(o.diffuse_rgb);
  }
  raycaster_ = std::make_unique<Raycaster>(meshes_, obstacle_meshes);
}

const Texture* Scene::surface_texture(int surface) const {
  const int t = texture_of_surface_[static_cast<std::size_t>(surface)];
  return t < 0 ? nullptr : &textures_[static_cast<std::size_t>(t)];
}

Eigen::Vector3f Scene::albedo(const RayHit& hit) const {
  if (hit.surface < -static_cast<int>(obstacle_rgb_.size()) || !std::isfinite(hit.distance_m))
    return Eigen::Vector3f::Zero();
  if (hit.surface < 0) return obstacle_rgb_[static_cast<std::size_t>(-1 - hit.surface)];
  const std::size_t s = static_cast<std::size_t>(hit.surface);
  const int t = texture_of_surface_[s];
  // A texture replaces the diffuse colour (world authors need not set it white).
  if (t >= 0) return textures_[static_cast<std::size_t>(t)].sample(hit.uv);
  return materials_[s].diffuse_rgb;
}

}  // namespace aimbot::sim
