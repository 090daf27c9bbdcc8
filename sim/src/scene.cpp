#include "aimbot/sim/scene.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/png.hpp"

namespace aimbot::sim {

Texture load_texture(const std::string& path) {
  // Read here, decoded from memory: the file check refuses devices and pipes,
  // and the decoder prints nothing, so an error is one line.
  const std::string bytes = read_regular_file(path, 256u << 20, "texture");
  io::Rgb8Image image;
  try {
    image = io::decode_png_rgb8(bytes, path);
  } catch (const InputError&) {
    throw input_error(path, "", "cannot read texture image (PNG expected)");
  }
  Texture t;
  t.width = image.width;
  t.height = image.height;
  t.rgb = std::move(image.rgb);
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
  std::vector<bool> need_uv;
  for (int t : texture_of_surface_) need_uv.push_back(t >= 0);
  raycaster_->set_surfaces_need_uv(std::move(need_uv));
}

const Texture* Scene::surface_texture(int surface) const {
  const int t = texture_of_surface_[static_cast<std::size_t>(surface)];
  return t < 0 ? nullptr : &textures_[static_cast<std::size_t>(t)];
}

}  // namespace aimbot::sim
