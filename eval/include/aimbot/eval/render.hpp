// Off-screen rendering of coloured point clouds for the report (OSMesa:
// software GL, no display, no GPU). No OSMesa or GL types here: they are an
// implementation detail of render_osmesa.cpp. Frames: world, metres.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aimbot::eval {

// A pinhole camera at eye_m looking at target_m; `up` (world frame, need not
// be unit nor orthogonal to the viewing direction) becomes the image's up.
// vfov_deg is the vertical field of view; the horizontal one follows from the
// aspect ratio (square pixels). Image right is forward x up.
struct RenderView {
  Eigen::Vector3d eye_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_m = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double vfov_deg = 50.0;
  int width_px = 640, height_px = 480;
};

// Row-major, row 0 at the top, 3 bytes (R, G, B) a pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// Draws each point as a round splat point_size_px across (clamped to GL's
// maximum, 255 px in llvmpipe): a pixel takes the point's colour iff its
// centre lies within the disc. Hard-edged, so the depth test is exact: nearer
// splats hide farther ones whatever the order. White background. colours: one RGB (0-255) per point. Points behind
// the camera are not drawn; near and far planes are fitted to the points.
// A point projects to pixel (col, row) = (cx + f*x/z - 0.5, cy - f*y/z - 0.5)
// with cx = width/2, cy = height/2, f = (height/2) / tan(vfov/2) and x, y, z
// its right, up and forward coordinates in the camera (pixel centres at +0.5).
// Throws InputError when colours and points differ in size, the view's size or
// vfov_deg (0, 180) is out of range, the size exceeds OSMesa's maximum, eye_m
// equals target_m, up is parallel to the viewing direction, point_size_px is
// not positive, or a point or view coordinate is not finite; LogicError if
// OSMesa cannot make or bind a context. Makes no GL context current on return.
RgbImage render_points(const std::vector<Eigen::Vector3f>& points_m,
                       const std::vector<std::array<std::uint8_t, 3>>& colours, const RenderView& view,
                       float point_size_px = 2.0f);

// Heat-map colour of an error, linear in t = clamp(error_m / max_error_m, 0, 1)
// between the stops blue (0,0,255) at t=0, cyan (0,255,255) at 0.25, green
// (0,255,0) at 0.5, yellow (255,255,0) at 0.75 and red (255,0,0) at 1. The red
// channel never decreases with the error; negative errors are blue. A NaN
// error is grey (128,128,128). Throws InputError unless max_error_m > 0 and finite.
std::array<std::uint8_t, 3> error_colour(double error_m, double max_error_m);

// `count` views of an axis-aligned box (e.g. a room's bounding box), all
// looking at its centre from azimuths 360*k/count degrees (k = 0..count-1,
// counter-clockwise from +x: view 0 looks from +x towards -x), down at
// elevation_deg (negative looks up), z up, default vfov. Each camera is as
// close as it can be with all 8 corners inside the central 90% of the image,
// so the box fills it (and every corner at least 1% of the box's diagonal in
// front of it, which only matters for a degenerate, flat or thin box). Throws InputError unless count >= 1, min <= max on every
// axis with a positive diagonal, |elevation_deg| < 90 and the size is positive.
std::vector<RenderView> views_around(const Eigen::Vector3d& box_min_m, const Eigen::Vector3d& box_max_m, int count,
                                     double elevation_deg = 35.0, int width_px = 640, int height_px = 480);

// Writes the image as an 8-bit RGB PNG (via temporary file + rename).
// Throws InputError naming `path` when the image is malformed (size not
// positive or rgb.size() != width*height*3) or the file cannot be written.
void write_png(const RgbImage& image, const std::string& path);

}  // namespace aimbot::eval
