#include "aimbot/hal/robot_description.hpp"


#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"

namespace aimbot::hal {
namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return T;
}

urdf::JointConstSharedPtr need_joint(const urdf::ModelInterface& model, const std::string& file,
                                     const std::string& name) {
  auto joint = model.getJoint(name);
  if (!joint) throw input_error(file, "joint " + name, "missing");
  return joint;
}

const urdf::Cylinder* first_cylinder(const urdf::ModelInterface& model, const std::string& file,
                                     const std::string& link_name, urdf::Pose* origin) {
  auto link = model.getLink(link_name);
  if (!link) throw input_error(file, "link " + link_name, "missing");
  if (!link->collision || !link->collision->geometry ||
      link->collision->geometry->type != urdf::Geometry::CYLINDER)
    throw input_error(file, "link " + link_name, "needs a <collision> cylinder");
  if (origin) *origin = link->collision->origin;
  return static_cast<const urdf::Cylinder*>(link->collision->geometry.get());
}

// A value the robot could have: finite and within [min, max].
double in_range(const std::string& file, const std::string& where, double v, double min, double max) {
  if (!(v >= min && v <= max))
    throw input_error(file, where, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v));
  return v;
}

void check_transform(const std::string& file, const std::string& where, const Eigen::Isometry3d& T) {
  for (int i = 0; i < 3; ++i) in_range(file, where + " origin", T.translation()[i], -100.0, 100.0);
  if (!T.linear().allFinite()) throw input_error(file, where, "rotation is not finite");
}

// <aimbot_base .../>: robot facts URDF has no element for. urdfdom ignores
// unknown elements, so this reads the file's XML again for it.
void read_base_facts(const std::string& file, const std::string& text, RobotDescription& d) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) throw input_error(file, "", "not valid XML");
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  const tinyxml2::XMLElement* base = robot ? robot->FirstChildElement("aimbot_base") : nullptr;
  if (!base) throw input_error(file, "aimbot_base", "missing (encoder resolution and base limits)");
  auto number = [&](const char* name, double min, double max) {
    double v = 0.0;
    if (base->QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS)
      throw input_error(file, std::string("aimbot_base ") + name, "missing or not a number");
    return in_range(file, std::string("aimbot_base ") + name, v, min, max);
  };
  d.encoder_counts_per_rev = static_cast<int>(number("encoder_counts_per_rev", 1, 1 << 24));
  d.limits.max_linear_mps = number("max_linear_mps", 0.01, 5.0);
  d.limits.max_angular_radps = number("max_angular_radps", 0.01, 10.0);
  d.limits.max_linear_accel_mps2 = number("max_linear_accel_mps2", 0.01, 20.0);
  d.limits.max_angular_accel_radps2 = number("max_angular_accel_radps2", 0.01, 50.0);
}

}  // namespace

Eigen::Isometry3d RobotDescription::T_base_camera(double pan_rad, double tilt_rad) const {
  const Eigen::Isometry3d pan(Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d tilt(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()));
  return T_base_ptu * T_ptu_pan * pan * T_pan_tilt * tilt * T_camlink_optical;
}

Eigen::Isometry3d RobotDescription::T_footprint_laser() const {
  Eigen::Isometry3d T = T_base_laser;
  T.translation().z() += base_link_height_m;
  return T;
}

RobotDescription load_robot_description(const std::string& urdf_path) {
  // A robot description is a few kB; the cap keeps /dev/zero or a wrong file
  // from being read into memory.
  const std::string text = read_regular_file(urdf_path, 16u << 20, "URDF file");
  // urdfdom logs its parse errors to the console (console_bridge); we report
  // our own one line instead.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) throw input_error(urdf_path, "", "not a valid URDF robot");

  RobotDescription d;
  d.source_path = urdf_path;
  d.base_link_height_m = need_joint(*model, urdf_path, "base_footprint_joint")->parent_to_joint_origin_transform.position.z;

  const auto left = need_joint(*model, urdf_path, "left_wheel_joint");
  const auto right = need_joint(*model, urdf_path, "right_wheel_joint");
  d.track_m = left->parent_to_joint_origin_transform.position.y - right->parent_to_joint_origin_transform.position.y;
  if (!(d.track_m > 0.0)) throw input_error(urdf_path, "joint left_wheel_joint", "left wheel must be at +y of the right wheel");
  d.wheel_radius_m = first_cylinder(*model, urdf_path, "left_wheel", nullptr)->radius;
  if (!(d.wheel_radius_m > 0.0)) throw input_error(urdf_path, "link left_wheel", "wheel radius must be positive");

  urdf::Pose body_origin;
  const urdf::Cylinder* body = first_cylinder(*model, urdf_path, "base_link", &body_origin);
  d.body_radius_m = body->radius;
  d.body_height_m = body->length;
  d.body_center_z_m = d.base_link_height_m + body_origin.position.z;

  d.T_base_laser = to_eigen(need_joint(*model, urdf_path, "laser_joint")->parent_to_joint_origin_transform);
  d.T_base_ptu = to_eigen(need_joint(*model, urdf_path, "ptu_joint")->parent_to_joint_origin_transform);
  const auto pan = need_joint(*model, urdf_path, "ptu_pan");
  const auto tilt = need_joint(*model, urdf_path, "ptu_tilt");
  for (const auto& j : {pan, tilt}) {
    if (j->type != urdf::Joint::REVOLUTE || !j->limits)
      throw input_error(urdf_path, "joint " + j->name, "must be revolute with <limit>");
  }
  d.T_ptu_pan = to_eigen(pan->parent_to_joint_origin_transform);
  d.T_pan_tilt = to_eigen(tilt->parent_to_joint_origin_transform);
  d.T_camlink_optical = to_eigen(need_joint(*model, urdf_path, "camera_optical_joint")->parent_to_joint_origin_transform);
  d.pan_min_rad = pan->limits->lower;
  d.pan_max_rad = pan->limits->upper;
  d.tilt_min_rad = tilt->limits->lower;
  d.tilt_max_rad = tilt->limits->upper;
  d.ptu_speed_radps = std::min(pan->limits->velocity, tilt->limits->velocity);
  in_range(urdf_path, "joint ptu_pan limit velocity", d.ptu_speed_radps, 1e-3, 100.0);
  in_range(urdf_path, "joint ptu_pan limit lower", d.pan_min_rad, -M_PI, M_PI);
  in_range(urdf_path, "joint ptu_pan limit upper", d.pan_max_rad, d.pan_min_rad, M_PI);
  in_range(urdf_path, "joint ptu_tilt limit lower", d.tilt_min_rad, -M_PI_2, M_PI_2);
  in_range(urdf_path, "joint ptu_tilt limit upper", d.tilt_max_rad, d.tilt_min_rad, M_PI_2);
  in_range(urdf_path, "link left_wheel radius", d.wheel_radius_m, 0.01, 2.0);
  in_range(urdf_path, "joint left_wheel_joint track", d.track_m, 0.05, 5.0);
  in_range(urdf_path, "link base_link cylinder radius", d.body_radius_m, 0.05, 5.0);
  in_range(urdf_path, "link base_link cylinder length", d.body_height_m, 0.05, 5.0);
  in_range(urdf_path, "joint base_footprint_joint origin", d.base_link_height_m, -5.0, 5.0);
  check_transform(urdf_path, "joint laser_joint", d.T_base_laser);
  check_transform(urdf_path, "joint ptu_joint", d.T_base_ptu);
  check_transform(urdf_path, "joint ptu_pan", d.T_ptu_pan);
  check_transform(urdf_path, "joint ptu_tilt", d.T_pan_tilt);
  check_transform(urdf_path, "joint camera_optical_joint", d.T_camlink_optical);
  read_base_facts(urdf_path, text, d);
  return d;
}

}  // namespace aimbot::hal
