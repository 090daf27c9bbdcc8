// What the sensors see: the raycaster plus the colour of every surface.
// Built once per world (and its moving obstacles); read-only while sensing.
#pragma once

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
  Eigen::Vector3f sample(const Eigen::Vector2f& uv) const;  // linear 0..1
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
  // Surface colour (albedo, 0..1) at a hit; black for a miss.
  Eigen::Vector3f albedo(const RayHit& hit) const;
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
