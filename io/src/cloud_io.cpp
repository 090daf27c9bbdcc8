// Point-cloud files: dispatch by extension, the shared record-to-cloud step,
// and the binary writers (see cloud_io.hpp).
#include "aimbot/io/cloud_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "cloud_io_detail.hpp"

namespace aimbot::io {
namespace detail {

Roles find_roles(const std::vector<Scalar>& fields, const std::string& file, const std::string& where) {
  Roles r;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& n = fields[i].name;
    const int k = static_cast<int>(i);
    if (n == "x") r.x = k;
    else if (n == "y") r.y = k;
    else if (n == "z") r.z = k;
    else if (n == "nx" || n == "normal_x") r.nx = k;
    else if (n == "ny" || n == "normal_y") r.ny = k;
    else if (n == "nz" || n == "normal_z") r.nz = k;
    else if (n == "red" || n == "r") r.r = k;
    else if (n == "green" || n == "g") r.g = k;
    else if (n == "blue" || n == "b") r.b = k;
    else if (n == "rgb" || n == "rgba") r.rgb = k;
  }
  if (r.x < 0 || r.y < 0 || r.z < 0) throw input_error(file, where, "needs fields x, y and z");
  // Partial normals or colours are ignored rather than half-used.
  if (r.nx < 0 || r.ny < 0 || r.nz < 0) r.nx = r.ny = r.nz = -1;
  if (r.r < 0 || r.g < 0 || r.b < 0) r.r = r.g = r.b = -1;
  return r;
}

void append_point(const Roles& roles, const std::vector<double>& v, std::uint32_t rgb_bits, CloudFile& out) {
  // Checked as stored: a double beyond float's range (PLY `double`, PCD F 8,
  // ASCII 1e39) is finite here but +-inf in the cloud.
  const Eigen::Vector3f p = Eigen::Vector3d(v[roles.x], v[roles.y], v[roles.z]).cast<float>();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const bool has_n = roles.nx >= 0;
  if (has_n) n = Eigen::Vector3d(v[roles.nx], v[roles.ny], v[roles.nz]);
  // Scaled by its largest component first: n.norm() overflows to inf for
  // components near 1e308 (and normalized() then gives a zero vector), and
  // underflows for denormal ones.
  const double n_max = has_n ? n.cwiseAbs().maxCoeff() : 0.0;
  const Eigen::Vector3d n_scaled = n_max > 0.0 ? Eigen::Vector3d(n / n_max) : n;
  // A normal that cannot be made unit length counts as non-finite: the
  // PointCloud contract has no "normal unknown" per point.
  if (!p.allFinite() || (has_n && !(n.allFinite() && n_max * n_scaled.norm() > 1e-12))) {
    ++out.dropped_non_finite;
    return;
  }
  out.cloud.points.push_back(p);
  if (has_n) out.cloud.normals.push_back(n_scaled.normalized().cast<float>());
  // Clamped before rounding: lround of 1e308 or NaN has no defined value.
  auto chan = [](double c) { return static_cast<std::uint8_t>(c >= 0.0 ? (c <= 255.0 ? std::lround(c) : 255L) : 0L); };
  if (roles.r >= 0) {
    out.cloud.colors.emplace_back(chan(v[roles.r]), chan(v[roles.g]), chan(v[roles.b]));
  } else if (roles.rgb >= 0) {
    out.cloud.colors.emplace_back(static_cast<std::uint8_t>(rgb_bits >> 16), static_cast<std::uint8_t>(rgb_bits >> 8),
                                  static_cast<std::uint8_t>(rgb_bits));
  }
}

}  // namespace detail

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

template <typename T>
void put(std::string& bytes, T value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace

CloudFile read_cloud(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".ply" && ext != ".pcd") throw input_error(path, "", "unknown point-cloud extension (want .ply or .pcd)");
  // Before opening: a FIFO would block in open and /dev/zero never ends. A
  // regular file's size bounds what the readers below may allocate.
  const std::string bytes = read_regular_file(path, std::numeric_limits<std::uintmax_t>::max(), "point cloud");
  return ext == ".ply" ? detail::read_ply(path, bytes) : detail::read_pcd(path, bytes);
}

namespace {

// Writers refuse what no reader accepts back: a non-finite viewpoint, point
// or normal means the caller computed nothing there (LogicError, nothing
// written), not a result to save.
void check_writable(const std::string& path, const hal::PointCloud& cloud) {
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (!cloud.points[i].allFinite() || (cloud.has_normals() && !cloud.normals[i].allFinite()))
      throw LogicError(path + ": point " + std::to_string(i) + " is not finite; nothing written");
}

}  // namespace

void write_pcd(const std::string& path, const hal::PointCloud& cloud, const Eigen::Isometry3d& viewpoint) {
  if (!viewpoint.matrix().allFinite()) throw LogicError(path + ": the viewpoint is not finite; nothing written");
  check_writable(path, cloud);
  const bool n = cloud.has_normals();
  const Eigen::Quaterniond q(viewpoint.linear());
  const Eigen::Vector3d t = viewpoint.translation();
  char vp[256];
  std::snprintf(vp, sizeof vp, "VIEWPOINT %.9g %.9g %.9g %.12g %.12g %.12g %.12g\n", t.x(), t.y(), t.z(), q.w(), q.x(),
                q.y(), q.z());
  std::string bytes = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  bytes += n ? "FIELDS x y z rgb normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4 4\nTYPE F F F U F F F\nCOUNT 1 1 1 1 1 1 1\n"
             : "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";
  bytes += "WIDTH " + std::to_string(cloud.size()) + "\nHEIGHT 1\n" + vp + "POINTS " + std::to_string(cloud.size()) +
           "\nDATA binary\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(bytes, cloud.points[i][k]);
    const hal::Rgb8 c = cloud.has_colors() ? cloud.colors[i] : hal::Rgb8(255, 255, 255);
    put(bytes, (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2]);
    if (n) for (int k = 0; k < 3; ++k) put(bytes, cloud.normals[i][k]);
  }
  write_file_atomic(path, bytes);
}

void write_ply(const std::string& path, const hal::PointCloud& cloud) {
  check_writable(path, cloud);
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(cloud.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) bytes += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_colors()) bytes += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  bytes += "end_header\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(bytes, cloud.points[i][k]);
    if (cloud.has_normals()) for (int k = 0; k < 3; ++k) put(bytes, cloud.normals[i][k]);
    if (cloud.has_colors()) for (int k = 0; k < 3; ++k) put(bytes, cloud.colors[i][k]);
  }
  write_file_atomic(path, bytes);
}

}  // namespace aimbot::io
