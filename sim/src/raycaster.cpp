// Embree adapter. Static surfaces live in one scene; when there are moving
// obstacles that scene is instanced next to one instance per obstacle, so
// moving an obstacle only rebuilds a top level of a few instances instead of
// the whole world's BVH.
#include "aimbot/sim/raycaster.hpp"

#include <cmath>
#include <limits>

#include <embree3/rtcore.h>

#include "aimbot/hal/error.hpp"

namespace aimbot::sim {
namespace {

RTCScene build_mesh_scene(RTCDevice device, const std::vector<TriangleMesh>& meshes) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const TriangleMesh& m = meshes[i];
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), m.vertices.size()));
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
      v[3 * k] = m.vertices[k].x();
      v[3 * k + 1] = m.vertices[k].y();
      v[3 * k + 2] = m.vertices[k].z();
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t k = 0; k < m.triangles.size(); ++k)
      for (int j = 0; j < 3; ++j) idx[3 * k + j] = m.triangles[k][j];
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    AIMBOT_CHECK(id == i, "embree geometry ids must follow insertion order");
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  return scene;
}

constexpr float kMaxRayOriginM = 1e9f;

void fill_packet(RTCRayHit8& rh, int valid[8], const Eigen::Vector3f* o, const Eigen::Vector3f* d, int count,
                 float near_m, float far_m) {
  for (int k = 0; k < 8; ++k) {
    const int j = k < count ? k : count - 1;  // pad with a copy; marked invalid
    valid[k] = k < count ? -1 : 0;
    // Embree asserts (and aborts the process) on a ray it cannot trace: a
    // non-finite origin or direction, or one beyond about 1.8e18. Inputs are
    // range-checked long before this; reaching here means a defect upstream.
    AIMBOT_CHECK(o[j].allFinite() && d[j].allFinite() && o[j].cwiseAbs().maxCoeff() < kMaxRayOriginM,
                 "a ray from a non-finite or far-away origin");
    rh.ray.org_x[k] = o[j].x();
    rh.ray.org_y[k] = o[j].y();
    rh.ray.org_z[k] = o[j].z();
    rh.ray.dir_x[k] = d[j].x();
    rh.ray.dir_y[k] = d[j].y();
    rh.ray.dir_z[k] = d[j].z();
    rh.ray.tnear[k] = near_m;
    rh.ray.tfar[k] = far_m;
    rh.ray.time[k] = 0.0f;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.id[k] = static_cast<unsigned>(k);
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
}

}  // namespace

struct Raycaster::Impl {
  RTCDevice device = nullptr;
  RTCScene static_scene = nullptr;
  std::vector<RTCScene> obstacle_scenes;
  RTCScene top = nullptr;  // == static_scene when there are no obstacles
  std::vector<RTCGeometry> obstacle_instances;
  unsigned static_instance_id = RTC_INVALID_GEOMETRY_ID;
};

Raycaster::Raycaster(const std::vector<TriangleMesh>& surfaces, const std::vector<TriangleMesh>& obstacles)
    : impl_(std::make_unique<Impl>()), surfaces_(surfaces), obstacles_(obstacles),
      obstacle_poses_(obstacles.size(), Eigen::Isometry3f::Identity()) {
  // One thread: the simulator is measured and run on one core, and a fixed
  // thread count keeps BVH builds reproducible. At most AVX2: Embree picks
  // its kernels (BVH width, packet code) by the CPU, and AVX-512 ones give
  // other last bits, so the same scenario would score differently on another
  // machine.
  impl_->device = rtcNewDevice("threads=1,max_isa=avx2");
  AIMBOT_CHECK(impl_->device != nullptr, "rtcNewDevice failed");
  impl_->static_scene = build_mesh_scene(impl_->device, surfaces_);
  if (obstacles_.empty()) {
    impl_->top = impl_->static_scene;
    return;
  }
  impl_->top = rtcNewScene(impl_->device);
  auto add_instance = [&](RTCScene child) {
    RTCGeometry inst = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, child);
    const Eigen::Matrix4f I = Eigen::Matrix4f::Identity();
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, I.data());
    rtcCommitGeometry(inst);
    const unsigned id = rtcAttachGeometry(impl_->top, inst);
    return std::make_pair(inst, id);
  };
  auto [static_inst, static_id] = add_instance(impl_->static_scene);
  rtcReleaseGeometry(static_inst);
  impl_->static_instance_id = static_id;
  for (const TriangleMesh& m : obstacles_) {
    RTCScene s = build_mesh_scene(impl_->device, {m});
    impl_->obstacle_scenes.push_back(s);
    auto [inst, id] = add_instance(s);
    AIMBOT_CHECK(id == impl_->obstacle_instances.size() + 1, "instance ids must follow insertion order");
    impl_->obstacle_instances.push_back(inst);
  }
  rtcCommitScene(impl_->top);
}

Raycaster::~Raycaster() {
  for (RTCGeometry g : impl_->obstacle_instances) rtcReleaseGeometry(g);
  if (impl_->top != impl_->static_scene) rtcReleaseScene(impl_->top);
  for (RTCScene s : impl_->obstacle_scenes) rtcReleaseScene(s);
  rtcReleaseScene(impl_->static_scene);
  rtcReleaseDevice(impl_->device);
}

void Raycaster::set_obstacle_pose(int obstacle, const Eigen::Isometry3f& T_world_obstacle) {
  AIMBOT_CHECK(obstacle >= 0 && obstacle < static_cast<int>(obstacles_.size()), "obstacle index out of range");
  obstacle_poses_[static_cast<std::size_t>(obstacle)] = T_world_obstacle;
  const Eigen::Matrix4f M = T_world_obstacle.matrix();
  RTCGeometry inst = impl_->obstacle_instances[static_cast<std::size_t>(obstacle)];
  rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, M.data());
  rtcCommitGeometry(inst);
}

void Raycaster::commit() {
  if (impl_->top != impl_->static_scene) rtcCommitScene(impl_->top);
}

void Raycaster::cast(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int n, float near_m,
                     float far_m, bool coherent, RayHit* hits) const {
  for (int start = 0; start < n; start += 8)
    cast8(origins + start, directions + start, std::min(8, n - start), near_m, far_m, coherent, hits + start);
}

void Raycaster::cast8(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int count, float near_m,
                      float far_m, bool coherent, RayHit* hits) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  const bool instanced = impl_->top != impl_->static_scene;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[8];
  fill_packet(rh, valid, origins, directions, count, near_m, far_m);
  rtcIntersect8(valid, impl_->top, &ctx, &rh);
  for (int k = 0; k < count; ++k) {
    RayHit& h = hits[k];
    if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
      h.distance_m = std::numeric_limits<float>::infinity();
      h.surface = -1 - static_cast<int>(obstacles_.size());  // no surface at all
      continue;
    }
    h.distance_m = rh.ray.tfar[k];
    Eigen::Vector3f ng(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
    const TriangleMesh* mesh = nullptr;
    const unsigned inst = rh.hit.instID[0][k];
    if (!instanced || inst == impl_->static_instance_id) {
      h.surface = static_cast<int>(rh.hit.geomID[k]);
      if (need_uv_.empty() || need_uv_[rh.hit.geomID[k]]) mesh = &surfaces_[rh.hit.geomID[k]];
    } else {
      const int ob = static_cast<int>(inst) - 1;
      h.surface = -1 - ob;
      mesh = &obstacles_[static_cast<std::size_t>(ob)];
      ng = obstacle_poses_[static_cast<std::size_t>(ob)].linear() * ng;  // Ng is in instance space
    }
    ng.normalize();
    h.normal_world = ng.dot(directions[k]) > 0.0f ? -ng : ng;
    if (!mesh) {
      h.uv.setZero();
      continue;
    }
    const auto& tri = mesh->triangles[rh.hit.primID[k]];
    const float u = rh.hit.u[k], v = rh.hit.v[k];
    h.uv = (1.0f - u - v) * mesh->uvs[tri[0]] + u * mesh->uvs[tri[1]] + v * mesh->uvs[tri[2]];
  }
}

void Raycaster::cast_distance_only(const Eigen::Vector3f* origins, const Eigen::Vector3f* directions, int n,
                                   float far_m, bool coherent, float* distances) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[8];
  for (int start = 0; start < n; start += 8) {
    const int count = std::min(8, n - start);
    fill_packet(rh, valid, origins + start, directions + start, count, 0.0f, far_m);
    rtcIntersect8(valid, impl_->top, &ctx, &rh);
    for (int k = 0; k < count; ++k)
      distances[start + k] = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<float>::infinity()
                                                                         : rh.ray.tfar[k];
  }
}

}  // namespace aimbot::sim
