// Point-cloud rendering with OSMesa, fixed-function GL 1.x (see render.hpp).
// The only file that includes OSMesa and GL headers. The projection and
// look-at matrices are computed here with Eigen (GLU may be absent).
#include "aimbot/eval/render.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>  // cross()
#include <GL/osmesa.h>  // includes GL/gl.h


#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/png.hpp"

namespace aimbot::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;
double deg_to_rad(double deg) { return deg * kPi / 180.0; }

// World -> camera rotation rows: right, up, backward (GL looks down -z).
Eigen::Matrix3d camera_rows(const RenderView& v) {
  const Eigen::Vector3d forward = (v.target_m - v.eye_m).normalized();
  const Eigen::Vector3d right = forward.cross(v.up);
  if (!(right.norm() > 1e-9 * v.up.norm()) || !(v.up.norm() > 0))
    throw InputError("render_points: view.up is zero or parallel to the viewing direction");
  Eigen::Matrix3d R;
  R.row(0) = right.normalized();
  R.row(1) = R.row(0).transpose().cross(forward);
  R.row(2) = -forward;
  return R;
}

void check_view(const RenderView& v) {
  const std::string size = std::to_string(v.width_px) + "x" + std::to_string(v.height_px);
  if (v.width_px <= 0 || v.height_px <= 0) throw InputError("render_points: view size must be positive (got " + size + ")");
  if (!v.eye_m.allFinite() || !v.target_m.allFinite() || !v.up.allFinite())
    throw InputError("render_points: view eye_m, target_m and up must be finite");
  if (!((v.target_m - v.eye_m).norm() > 0)) throw InputError("render_points: view eye_m equals target_m");
  if (!(v.vfov_deg > 0 && v.vfov_deg < 180))
    throw InputError("render_points: view vfov_deg must be in (0, 180) (got " + std::to_string(v.vfov_deg) + ")");
}

// OpenGL's perspective matrix (gluPerspective), camera looking down -z.
Eigen::Matrix4d perspective(double vfov_deg, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(deg_to_rad(vfov_deg) / 2.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (far_m + near_m) / (near_m - far_m);
  P(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  P(3, 2) = -1.0;
  return P;
}

// White RGBA texture, opaque inside the inscribed disc, transparent outside.
constexpr int kDiscPx = 64;
std::vector<std::uint8_t> disc_texture_rgba() {
  std::vector<std::uint8_t> rgba(kDiscPx * kDiscPx * 4, 255);
  for (int y = 0; y < kDiscPx; ++y)
    for (int x = 0; x < kDiscPx; ++x) {
      const double dx = (x + 0.5) / kDiscPx - 0.5, dy = (y + 0.5) / kDiscPx - 0.5;
      rgba[(y * kDiscPx + x) * 4 + 3] = dx * dx + dy * dy <= 0.25 ? 255 : 0;
    }
  return rgba;
}

// Owns one OSMesa context; destroyed on every exit path.
class Context {
 public:
  Context() : ctx_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr)) {
    AIMBOT_CHECK(ctx_ != nullptr, "OSMesaCreateContextExt failed");
  }
  ~Context() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);  // leave nothing current
    OSMesaDestroyContext(ctx_);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  OSMesaContext get() const { return ctx_; }

 private:
  OSMesaContext ctx_;
};

}  // namespace

RgbImage render_points(const std::vector<Eigen::Vector3f>& points_m,
                       const std::vector<std::array<std::uint8_t, 3>>& colours, const RenderView& view,
                       float point_size_px) {
  if (points_m.size() != colours.size())
    throw InputError("render_points: " + std::to_string(points_m.size()) + " points but " +
                     std::to_string(colours.size()) + " colours");
  if (!(point_size_px > 0) || !std::isfinite(point_size_px))
    throw InputError("render_points: point_size_px must be positive (got " + std::to_string(point_size_px) + ")");
  check_view(view);
  const int w = view.width_px, h = view.height_px;
  const Eigen::Matrix3d R = camera_rows(view);

  // Near and far planes hug the points in front, for the depth buffer's precision.
  double nearest_m = INFINITY, farthest_m = 0;
  for (const Eigen::Vector3f& p : points_m) {
    if (!p.allFinite()) throw InputError("render_points: a point is not finite");
    const double depth_m = -R.row(2).dot(p.cast<double>() - view.eye_m);
    if (depth_m > 0) nearest_m = std::min(nearest_m, depth_m), farthest_m = std::max(farthest_m, depth_m);
  }
  const double far_m = farthest_m > 0 ? farthest_m * 1.01 + 1e-3 : 1.0;
  const double near_m = farthest_m > 0 ? std::max(nearest_m * 0.99, far_m * 1e-5) : 0.1;

  // A fresh context on every call, destroyed on return: simple and safe (no
  // GL state survives between calls); it costs ~5-10 ms a call.
  Context context;
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (w > max_w || h > max_h)
    throw InputError("render_points: view size " + std::to_string(w) + "x" + std::to_string(h) +
                     " exceeds OSMesa's maximum " + std::to_string(max_w) + "x" + std::to_string(max_h));
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  AIMBOT_CHECK(OSMesaMakeCurrent(context.get(), rgba.data(), GL_UNSIGNED_BYTE, w, h), "OSMesaMakeCurrent failed");

  glViewport(0, 0, w, h);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  // Round splats: point sprites textured with a disc (alpha 1 inside, 0
  // outside) and the alpha test, so a pixel is drawn iff its centre is in the
  // disc; no blending, so the depth test stays order-independent.
  // (GL_POINT_SMOOTH does the same but is 2-3 times slower in llvmpipe.)
  const std::vector<std::uint8_t> disc = disc_texture_rgba();
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kDiscPx, kDiscPx, 0, GL_RGBA, GL_UNSIGNED_BYTE, disc.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);  // colour from the points, alpha from the disc
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_POINT_SPRITE);
  glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glPointSize(point_size_px);

  const Eigen::Matrix4d P = perspective(view.vfov_deg, static_cast<double>(w) / h, near_m, far_m);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.topLeftCorner<3, 3>() = R;
  V.topRightCorner<3, 1>() = -R * view.eye_m;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(P.data());  // Eigen is column-major, as GL wants
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(V.data());

  if (!points_m.empty()) {
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float) && sizeof(colours[0]) == 3);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    constexpr std::size_t kBatch = std::size_t{1} << 20;  // GLsizei is an int
    for (std::size_t first = 0; first < points_m.size(); first += kBatch) {
      const auto n = static_cast<GLsizei>(std::min(kBatch, points_m.size() - first));
      glVertexPointer(3, GL_FLOAT, 0, points_m[first].data());
      glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours[first].data());
      glDrawArrays(GL_POINTS, 0, n);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glFinish();
  const GLenum gl_error = glGetError();
  AIMBOT_CHECK(gl_error == GL_NO_ERROR, "GL error " + std::to_string(gl_error));

  // OSMesa's rows are bottom-up; ours are top-down, without alpha.
  RgbImage image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3)};
  for (int row = 0; row < h; ++row) {
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(h - 1 - row) * w * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(row) * w * 3;
    for (int col = 0; col < w; ++col, src += 4, dst += 3) dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
  }
  return image;
}

std::array<std::uint8_t, 3> error_colour(double error_m, double max_error_m) {
  if (!(max_error_m > 0) || !std::isfinite(max_error_m))
    throw InputError("error_colour: max_error_m must be positive and finite (got " + std::to_string(max_error_m) + ")");
  if (std::isnan(error_m)) return {128, 128, 128};
  static constexpr std::array<std::array<double, 3>, 5> kStops{
      {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
  const double t = std::clamp(error_m / max_error_m, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), kStops.size() - 2);
  const double a = t - static_cast<double>(i);
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround((1 - a) * kStops[i][c] + a * kStops[i + 1][c]));
  return rgb;
}

std::vector<RenderView> views_around(const Eigen::Vector3d& box_min_m, const Eigen::Vector3d& box_max_m, int count,
                                     double elevation_deg, int width_px, int height_px) {
  if (count < 1) throw InputError("views_around: count must be >= 1 (got " + std::to_string(count) + ")");
  if (!box_min_m.allFinite() || !box_max_m.allFinite() || (box_max_m - box_min_m).minCoeff() < 0 ||
      !((box_max_m - box_min_m).norm() > 0))
    throw InputError("views_around: the box needs finite min <= max on every axis and a positive size");
  if (!(std::abs(elevation_deg) < 90))
    throw InputError("views_around: elevation_deg must be in (-90, 90) (got " + std::to_string(elevation_deg) + ")");
  if (width_px <= 0 || height_px <= 0) throw InputError("views_around: image size must be positive");

  const Eigen::Vector3d centre = (box_min_m + box_max_m) / 2.0;
  const Eigen::Vector3d half = (box_max_m - box_min_m) / 2.0;
  std::vector<RenderView> views;
  for (int k = 0; k < count; ++k) {
    RenderView v;
    v.width_px = width_px, v.height_px = height_px;
    const double az = 2.0 * kPi * k / count, el = deg_to_rad(elevation_deg);
    const Eigen::Vector3d from_centre(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
    v.target_m = centre;
    v.eye_m = centre + from_centre;  // unit distance, only to get the orientation
    const Eigen::Matrix3d R = camera_rows(v);
    // Corner c at camera distance d has depth d + z and must satisfy
    // |x| <= tx (d + z), |y| <= ty (d + z): d >= max(|x|/tx, |y|/ty) - z.
    const double ty = 0.9 * std::tan(deg_to_rad(v.vfov_deg) / 2.0);
    const double tx = ty * width_px / height_px;
    const double clearance_m = 0.01 * 2.0 * half.norm();  // degenerate boxes: no corner at the eye
    double distance_m = 0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(), (c & 4 ? 1 : -1) * half.z());
      const Eigen::Vector3d q = R * corner;  // right, up, backward
      const double z = -q.z();
      distance_m = std::max({distance_m, std::max(std::abs(q.x()) / tx, std::abs(q.y()) / ty) - z, clearance_m - z});
    }
    v.eye_m = centre + from_centre * distance_m;
    views.push_back(v);
  }
  return views;
}

void write_png(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw input_error(path, "", "malformed image (" + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + ", " + std::to_string(image.rgb.size()) + " bytes)");
  io::write_file_atomic(path, io::encode_png(io::PngPixels{image.width, image.height, 3, 8, false, image.rgb.data(), 0}));
}

}  // namespace aimbot::eval
