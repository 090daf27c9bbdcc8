// The simulator's readers (SDF world, OBJ mesh, PNG texture) and the URDF
// robot description as fuzz targets (see fuzz_targets.hpp).
#include <cmath>
#include <limits>
#include <string>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/mesh.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/world.hpp"
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"

namespace aimbot::fuzz {
namespace {

// The raycaster aborts the process on a vertex that is not finite or is far
// out (Embree), so the readers keep geometry finite and near: load_obj within
// 1e5 m per axis; a world's shapes within their pose (1e5 m) and size limits.
void check_mesh(const char* target, const sim::TriangleMesh& m, float max_m) {
  expect(!m.triangles.empty(), target, "a mesh that reads has triangles");
  expect(m.uvs.size() == m.vertices.size(), target, "one texture coordinate per vertex");
  for (const auto& v : m.vertices) expect(v.allFinite() && v.cwiseAbs().maxCoeff() <= max_m, target, "vertices are finite and near");
  for (const auto& t : m.triangles)
    for (const std::uint32_t i : t) expect(i < m.vertices.size(), target, "triangle indices name vertices");
}

// CRC-32 (ISO 3309, as PNG chunks use it), bitwise: inputs are small.
std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

// Recomputes the CRC of every whole chunk of a PNG. Without this nearly
// every mutation dies at libpng's first CRC check, and the dimensions, bit
// depths and chunk lengths behind it would never be fuzzed.
void fix_png_crcs(std::string& png) {
  auto* b = reinterpret_cast<std::uint8_t*>(png.data());
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::size_t len = std::size_t{b[at]} << 24 | std::size_t{b[at + 1]} << 16 | std::size_t{b[at + 2]} << 8 | b[at + 3];
    if (len > png.size() - at - 12) break;
    const std::uint32_t crc = crc32(b + at + 4, 4 + len);
    for (int k = 0; k < 4; ++k) b[at + 8 + len + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
    at += 12 + len;
  }
}

}  // namespace

void fuzz_sdf(const std::uint8_t* data, std::size_t size) {
  // The shipped worlds name meshes/X.obj and textures/X.png beside them.
  link_source("world/meshes", "worlds/meshes");
  link_source("world/textures", "worlds/textures");
  const std::string path = write_scratch("world/input.sdf", data, size);
  check_contract("sdf", [&] {
    const sim::World w = sim::load_world(path);
    expect(!w.visuals.empty(), "sdf", "a world that reads has visuals");
    for (const auto* shapes : {&w.visuals, &w.collisions})
      for (const sim::Shape& s : *shapes) {
        expect(is_rigid(s.T_world_shape, std::numeric_limits<double>::max()), "sdf", "shape poses are rigid");
        check_mesh("sdf", sim::shape_mesh(s), 1e6f);
      }
  });
}

void fuzz_obj(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("mesh/input.obj", data, size);
  check_contract("obj", [&] { check_mesh("obj", sim::load_obj(path, Eigen::Vector3d::Ones()), 1e5f); });
}

void fuzz_texture(const std::uint8_t* data, std::size_t size) {
  std::string png(reinterpret_cast<const char*>(data), size);
  fix_png_crcs(png);
  const std::string path = write_scratch("input.png", png.data(), png.size());
  check_contract("texture", [&] {
    const sim::Texture t = sim::load_texture(path);
    expect(t.width > 0 && t.height > 0, "texture", "the image is not empty");
    expect(t.rgb.size() == 3 * static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height), "texture",
           "three bytes per texel");
  });
}

void fuzz_urdf(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.urdf", data, size);
  check_contract("urdf", [&] {
    const hal::RobotDescription d = hal::load_robot_description(path);
    // robot_description.hpp: every value in its range, transforms rigid.
    expect(d.wheel_radius_m > 0 && d.track_m > 0 && d.body_radius_m > 0 && d.body_height_m > 0, "urdf", "sizes are positive");
    for (const Eigen::Isometry3d* T : {&d.T_base_laser, &d.T_base_ptu, &d.T_ptu_pan, &d.T_pan_tilt, &d.T_camlink_optical})
      expect(is_rigid(*T, 200.0), "urdf", "joint origins are rigid and within 100 m per axis");
    expect(d.pan_min_rad <= d.pan_max_rad && d.tilt_min_rad <= d.tilt_max_rad, "urdf", "joint limits are ordered");
    expect(d.encoder_counts_per_rev >= 1, "urdf", "encoder resolution is positive");
  });
}

}  // namespace aimbot::fuzz
