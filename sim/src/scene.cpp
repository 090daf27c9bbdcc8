#include "aimbot/sim/scene.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"

namespace aimbot::sim {

Texture load_texture(const std::string& path) {
  // Read here, decoded from memory: the file check refuses devices and pipes,
  // and OpenCV's own warning lines are silenced so the error is one line.
  const std::string bytes = read_regular_file(path, 256u << 20, "texture");
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat bgr;
  if (!bytes.empty()) {
    // libpng prints its warnings and errors to stderr itself, past OpenCV's
    // log level; our one line below says what went wrong. Worlds load before
    // any worker thread starts, so nothing else is writing to stderr.
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
    if (saved >= 0 && null >= 0) ::dup2(saved, STDERR_FILENO);
    if (null >= 0) ::close(null);
    if (saved >= 0) ::close(saved);
  }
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
  std::vector<bool> need_uv;
  for (int t : texture_of_surface_) need_uv.push_back(t >= 0);
  raycaster_->set_surfaces_need_uv(std::move(need_uv));
}

const Texture* Scene::surface_texture(int surface) const {
  const int t = texture_of_surface_[static_cast<std::size_t>(surface)];
  return t < 0 ? nullptr : &textures_[static_cast<std::size_t>(t)];
}

}  // namespace aimbot::sim
