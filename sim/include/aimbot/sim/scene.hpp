// What the sensors see: the raycaster plus the colour of every surface.
// Built once per world (and its moving obstacles); read-only while sensing.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/sim/raycaster.hpp"
#include "aimbot/sim/world.hpp"

namespace aimbot::sim {

// RGB8 image used as a surface texture; sampled with wrap-around.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  // Nearest texel with wrap-around (the camera's own blur is not modelled).
  Eigen::Vector3f sample(const Eigen::Vector2f& uv) const {
    // Integer wrap instead of std::floor, which is a libm call without SSE4.1.
    const int x = wrap(floor_int(uv.x() * static_cast<float>(width)), width);
    const int y = wrap(floor_int(uv.y() * static_cast<float>(height)), height);
    const std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return Eigen::Vector3f(p[0], p[1], p[2]) * (1.0f / 255.0f);
  }
  static int floor_int(float f) {
    const int i = static_cast<int>(f);  // truncates toward zero
    return i - static_cast<int>(f < static_cast<float>(i));
  }
  static int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
  }
};

// Loads a PNG (OpenCV). Throws InputError naming the file.
Texture load_texture(const std::string& path);

// A moving obstacle's look: an upright cylinder (a person, a cart).
struct ObstacleShape {
  double radius_m = 0.25;
  double height_m = 1.7;
  Eigen::Vector3f diffuse_rgb{0.8f, 0.3f, 0.2f};
};

class Scene {
 public:
  Scene(const World& world, const std::vector<ObstacleShape>& obstacles);

  const Raycaster& raycaster() const { return *raycaster_; }
  Raycaster& raycaster() { return *raycaster_; }
  // Surface colour (albedo, 0..1) at a hit; black for a miss. A texture
  // replaces the diffuse colour (world authors need not set it white).
  Eigen::Vector3f albedo(const RayHit& hit) const {
    if (!std::isfinite(hit.distance_m) || hit.surface < -static_cast<int>(obstacle_rgb_.size()))
      return Eigen::Vector3f::Zero();
    if (hit.surface < 0) return obstacle_rgb_[static_cast<std::size_t>(-1 - hit.surface)];
    const auto s = static_cast<std::size_t>(hit.surface);
    const int t = texture_of_surface_[s];
    return t >= 0 ? textures_[static_cast<std::size_t>(t)].sample(hit.uv) : materials_[s].diffuse_rgb;
  }
  const std::vector<TriangleMesh>& surface_meshes() const { return meshes_; }
  const std::vector<Material>& surface_materials() const { return materials_; }
  const Texture* surface_texture(int surface) const;

 private:
  std::vector<TriangleMesh> meshes_;
  std::vector<Material> materials_;
  std::vector<int> texture_of_surface_;  // -1 none
  std::vector<Texture> textures_;
  std::vector<Eigen::Vector3f> obstacle_rgb_;
  std::unique_ptr<Raycaster> raycaster_;
};

}  // namespace aimbot::sim
