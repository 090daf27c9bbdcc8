// Embree 3 raycasting over the world's visual meshes. The Embree types stay in
// raycaster.cpp; callers see rays and hits as plain values.
//
// Contract: rays are in the world frame, directions need not be normalised
// (distance_m is then in units of the direction's length; pass unit vectors
// for metres). Moving obstacles are instances whose pose the caller sets;
// call commit() after moving them and before casting. Not thread-safe while
// committing; casting from several threads at once is safe.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aimbot/sim/mesh.hpp"

namespace aimbot::sim {

struct RayHit {
  float distance_m = 0.0f;  // +inf when nothing was hit within [near, far]
  int surface = -1;         // index of the static surface, or -1 - obstacle index
  Eigen::Vector3f normal_world = Eigen::Vector3f::Zero();  // unit, facing the ray
  Eigen::Vector2f uv = Eigen::Vector2f::Zero();            // texture coordinates
};

class Raycaster {
 public:
  // `surfaces` are world-frame meshes (one per visual); `obstacles` are meshes
  // in their own frame, posed later with set_obstacle_pose().
  Raycaster(const std::vector<TriangleMesh>& surfaces, const std::vector<TriangleMesh>& obstacles);
  ~Raycaster();
  Raycaster(const Raycaster&) = delete;
  Raycaster& operator=(const Raycaster&) = delete;

  // Hits on surfaces marked false here get no texture coordinates (uv stays
  // zero): interpolating them costs a third of the hit record. Default: all.
  void set_surfaces_need_uv(std::vector<bool> need_uv) { need_uv_ = std::move(need_uv); }

  void set_obstacle_pose(int obstacle, const Eigen::Isometry3f& T_world_obstacle);
  void commit();

  // Casts n rays in packets of 8. `coherent` tells Embree the rays are
  // neighbours (camera tiles), which lets it traverse them as a packet.
  void cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int n, float near_m, float far_m,
            bool coherent, RayHit* hits) const;
  // One packet of up to 8 rays (count <= 8): the building block for callers
  // that shade as they go, keeping their working set in cache.
  void cast8(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int count, float near_m, float far_m,
             bool coherent, RayHit* hits) const;
  // Distance only (no hit record): the bare primary-ray cost for benchmarks.
  void cast_distance_only(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int n, float far_m,
                          bool coherent, float* distances) const;

  const TriangleMesh& surface_mesh(int surface) const { return surfaces_[static_cast<std::size_t>(surface)]; }
  int surface_count() const { return static_cast<int>(surfaces_.size()); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<TriangleMesh> surfaces_;
  std::vector<TriangleMesh> obstacles_;
  std::vector<Eigen::Isometry3f> obstacle_poses_;
  std::vector<bool> need_uv_;
};

}  // namespace aimbot::sim
