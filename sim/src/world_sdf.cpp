// SDF adapter: the only file that includes libsdformat. It turns an SDF world
// into our own World value and checks what the rest of sim/ relies on.
#include <filesystem>

#include <console_bridge/console.h>
#include <sdf/sdf.hh>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/sim/world.hpp"

namespace aimbot::sim {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d to_eigen(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  const auto& q = p.Rot();
  T.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  return T;
}

std::string resolve(const fs::path& base_dir, const std::string& uri) {
  std::string rel = uri;
  if (rel.rfind("file://", 0) == 0) rel = rel.substr(7);
  fs::path p(rel);
  if (p.is_relative()) p = base_dir / p;
  std::error_code ec;  // a symlink loop: the file check after this names it
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p.string() : canonical.string();
}

// A building, in metres: a size or position beyond these is a typo or a
// fuzzer, and single-precision ray tracing cannot resolve millimetres there.
constexpr double kMaxSizeM = 1e4;
constexpr double kMaxPositionM = 1e5;

void need_positive(double v, const std::string& file, const std::string& where, const char* what) {
  if (!(v > 0.0 && v <= kMaxSizeM))
    throw input_error(file, where, std::string(what) + " must be positive and at most " + std::to_string(static_cast<int>(kMaxSizeM)) + " m");
}

void check_pose(const Eigen::Isometry3d& T, const std::string& file, const std::string& where) {
  if (!T.matrix().allFinite() || T.translation().cwiseAbs().maxCoeff() > kMaxPositionM)
    throw input_error(file, where + "/pose", "must be finite and within " + std::to_string(static_cast<int>(kMaxPositionM)) + " m of the origin");
}

// Fills the geometry part of a Shape; throws on what we do not support.
void read_geometry(const sdf::Geometry* geom, const fs::path& dir, const std::string& file, Shape& s) {
  if (!geom) throw input_error(file, s.name, "has no <geometry>");
  switch (geom->Type()) {
    case sdf::GeometryType::BOX: {
      const auto size = geom->BoxShape()->Size();
      s.kind = ShapeKind::kBox;
      s.box_size_m = Eigen::Vector3d(size.X(), size.Y(), size.Z());
      for (int i = 0; i < 3; ++i) need_positive(s.box_size_m[i], file, s.name + "/geometry/box/size", "every size");
      return;
    }
    case sdf::GeometryType::CYLINDER: {
      s.kind = ShapeKind::kCylinder;
      s.cylinder_radius_m = geom->CylinderShape()->Radius();
      s.cylinder_length_m = geom->CylinderShape()->Length();
      need_positive(s.cylinder_radius_m, file, s.name + "/geometry/cylinder/radius", "radius");
      need_positive(s.cylinder_length_m, file, s.name + "/geometry/cylinder/length", "length");
      return;
    }
    case sdf::GeometryType::MESH: {
      s.kind = ShapeKind::kMesh;
      s.mesh_path = resolve(dir, geom->MeshShape()->Uri());
      const auto sc = geom->MeshShape()->Scale();
      s.mesh_scale = Eigen::Vector3d(sc.X(), sc.Y(), sc.Z());
      for (int i = 0; i < 3; ++i) need_positive(s.mesh_scale[i], file, s.name + "/geometry/mesh/scale", "every scale");
      try {
        require_regular_file(s.mesh_path, "mesh file");
      } catch (const InputError& e) {
        throw input_error(file, s.name + "/geometry/mesh/uri", e.what());
      }
      return;
    }
    default:
      throw input_error(file, s.name + "/geometry", "unsupported geometry (use box, cylinder or mesh)");
  }
}

Material read_material(const sdf::Material* m, const fs::path& dir, const std::string& file, const std::string& where) {
  Material out;
  if (!m) return out;
  const auto d = m->Diffuse();
  out.diffuse_rgb = Eigen::Vector3f(d.R(), d.G(), d.B()).cwiseMax(0.0f).cwiseMin(1.0f);
  if (const sdf::Pbr* pbr = m->PbrMaterial()) {
    if (const sdf::PbrWorkflow* wf = pbr->Workflow(sdf::PbrWorkflowType::METAL)) {
      if (!wf->AlbedoMap().empty()) {
        out.texture_path = resolve(dir, wf->AlbedoMap());
        try {
          require_regular_file(out.texture_path, "texture");
        } catch (const InputError& e) {
          throw input_error(file, where + "/material/pbr/metal/albedo_map", e.what());
        }
      }
    }
  }
  return out;
}

}  // namespace

World load_world(const std::string& sdf_path) {
  // Worlds are small XML; a larger file is not one (and /dev/zero never ends).
  if (require_regular_file(sdf_path, "world file") > (256u << 20)) throw input_error(sdf_path, "", "larger than 256 MB: not a world file");
  // libsdformat prints its own coloured errors to stderr; we report one line.
  sdf::Console::Instance()->SetQuiet(true);
  // libsdformat tries a file that is not SDF as URDF, and urdfdom logs its
  // own errors through console_bridge.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  sdf::Root root;
  const sdf::Errors errors = root.Load(sdf_path);
  if (!errors.empty()) {
    std::string msg = errors.front().Message();
    for (char& c : msg) if (c == '\n') c = ' ';
    const auto line = errors.front().LineNumber();
    throw input_error(sdf_path, line ? "line " + std::to_string(*line) : "", msg);
  }
  if (root.WorldCount() != 1) throw input_error(sdf_path, "", "must contain exactly one <world>");
  const sdf::World* w = root.WorldByIndex(0);
  const fs::path dir = fs::path(sdf_path).parent_path();

  World world;
  world.name = w->Name();
  world.source_path = sdf_path;
  for (uint64_t mi = 0; mi < w->ModelCount(); ++mi) {
    const sdf::Model* model = w->ModelByIndex(mi);
    if (model->ModelCount() > 0) throw input_error(sdf_path, "model " + model->Name(), "nested models are not supported");
    const Eigen::Isometry3d T_world_model = to_eigen(model->RawPose());
    for (uint64_t li = 0; li < model->LinkCount(); ++li) {
      const sdf::Link* link = model->LinkByIndex(li);
      const Eigen::Isometry3d T_world_link = T_world_model * to_eigen(link->RawPose());
      const std::string prefix = model->Name() + "/" + link->Name() + "/";
      for (uint64_t vi = 0; vi < link->VisualCount(); ++vi) {
        const sdf::Visual* v = link->VisualByIndex(vi);
        Shape s;
        s.name = prefix + v->Name();
        s.T_world_shape = T_world_link * to_eigen(v->RawPose());
        check_pose(s.T_world_shape, sdf_path, s.name);
        read_geometry(v->Geom(), dir, sdf_path, s);
        s.material = read_material(v->Material(), dir, sdf_path, s.name);
        world.visuals.push_back(std::move(s));
      }
      for (uint64_t ci = 0; ci < link->CollisionCount(); ++ci) {
        const sdf::Collision* c = link->CollisionByIndex(ci);
        Shape s;
        s.name = prefix + c->Name();
        s.T_world_shape = T_world_link * to_eigen(c->RawPose());
        check_pose(s.T_world_shape, sdf_path, s.name);
        read_geometry(c->Geom(), dir, sdf_path, s);
        world.collisions.push_back(std::move(s));
      }
    }
  }
  if (world.visuals.empty()) throw input_error(sdf_path, "world " + world.name, "has no visuals");
  return world;
}

}  // namespace aimbot::sim
