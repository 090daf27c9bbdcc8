// Seeded BSP building generator; see world_generator.hpp for the contract.
//
// Coordinates: BSP regions are kept in wall-centre-line coordinates (the outer
// walls' centre lines are at -t/2 and width + t/2), so every split is a single
// number and a room's free interior is its region shrunk by t/2 on each side.
#include "aimbot/sim/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace aimbot::sim {
namespace {

constexpr double kDoorMargin_m = 0.3;       // door edge to any wall meeting the cut wall
constexpr double kKeepOutAlong_m = 0.35;    // furniture-free strip beside a door
constexpr double kKeepOutDepth_m = 1.0;     // furniture-free depth in front of a door
constexpr double kFurnitureGap_m = 0.02;    // furniture to wall
constexpr double kFurnitureSpacing_m = 0.05;
constexpr double kCorridorProbability = 0.5;
constexpr int kSplitAttempts = 24;
constexpr int kPlaceAttempts = 20;

struct Rgb { double r, g, b; };

// std::mt19937_64's output sequence is fixed by the standard; the
// <random> distributions are not, so reals and integers are derived here.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // Inclusive bounds; the modulo bias (< 2^-58 here) is irrelevant.
  int uniform_int(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

struct Region {
  double x0, y0, x1, y1;  // wall centre lines
  bool splittable = true, corridor = false;
};

struct Door {
  bool wall_along_x;
  double line;    // the cut wall's centre line (y if along x, else x)
  double centre;  // position along the wall
};

struct Wall {
  bool along_x;
  double line, from, to;  // solid extent along the wall, before door cuts
  std::vector<double> door_centres;
  Rgb rgb;
};

struct Piece {  // one piece of furniture; `box` is its footprint
  bool cylinder;
  GeneratedRect box;
  double height_m;
  Rgb rgb;
};

bool near(double a, double b) { return std::fabs(a - b) < 1e-9; }

bool overlaps(const GeneratedRect& a, const GeneratedRect& b, double pad) {
  return a.x_min_m < b.x_max_m + pad && b.x_min_m < a.x_max_m + pad && a.y_min_m < b.y_max_m + pad &&
         b.y_min_m < a.y_max_m + pad;
}

// Locale-independent fixed 3-decimal formatting via integer arithmetic.
std::string num(double v) {
  long long milli = std::llround(v * 1000.0);
  std::string sign = milli < 0 ? "-" : "";
  milli = std::llabs(milli);
  std::string frac = std::to_string(milli % 1000);
  frac.insert(0, 3 - frac.size(), '0');
  return sign + std::to_string(milli / 1000) + "." + frac;
}

std::string rgb_text(const Rgb& c) { return num(c.r) + " " + num(c.g) + " " + num(c.b) + " 1"; }

void check_params(const WorldGeneratorParams& p) {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  const char* bad = nullptr;
  if (!in(p.width_m, 3.0, 200.0) || !in(p.depth_m, 3.0, 200.0)) bad = "width_m and depth_m must be in [3, 200]";
  if (p.min_rooms < 1 || p.max_rooms < p.min_rooms || p.max_rooms > 64) bad = "need 1 <= min_rooms <= max_rooms <= 64";
  if (!in(p.wall_height_m, 1e-3, 10.0)) bad = "wall_height_m must be in (0, 10]";
  if (!in(p.wall_thickness_m, 0.02, 0.5)) bad = "wall_thickness_m must be in [0.02, 0.5]";
  if (!in(p.door_width_m, 0.6, 2.5)) bad = "door_width_m must be in [0.6, 2.5]";
  if (p.furniture_per_room < 0 || p.furniture_per_room > 20) bad = "furniture_per_room must be in [0, 20]";
  if (bad != nullptr) throw std::invalid_argument(std::string("world generator: ") + bad);
}

class Builder {
 public:
  Builder(const WorldGeneratorParams& p, std::uint64_t seed)
      : p_(p), rng_(seed), t_(p.wall_thickness_m), min_side_(std::max(2.4, p.door_width_m + 1.2)) {}

  GeneratedWorld build(std::uint64_t seed) {
    const double W = p_.width_m, D = p_.depth_m;
    const Rgb shell{0.82, 0.82, 0.78};
    walls_.push_back({true, -t_ / 2, -t_, W + t_, {}, shell});
    walls_.push_back({true, D + t_ / 2, -t_, W + t_, {}, shell});
    walls_.push_back({false, -t_ / 2, 0.0, D, {}, shell});
    walls_.push_back({false, W + t_ / 2, 0.0, D, {}, shell});
    leaves_.push_back({-t_ / 2, -t_ / 2, W + t_ / 2, D + t_ / 2});

    const int target = rng_.uniform_int(p_.min_rooms, p_.max_rooms);
    // The corridor draw happens for every seed so later draws do not shift
    // depending on whether a corridor would fit.
    const bool want_corridor = rng_.chance(kCorridorProbability);
    if (target >= 3 && want_corridor) add_corridor();
    while (static_cast<int>(leaves_.size()) < target) {
      int best = -1;
      double best_area = -1.0;
      for (int i = 0; i < static_cast<int>(leaves_.size()); ++i) {
        const Region& r = leaves_[i];
        const double area = (r.x1 - r.x0) * (r.y1 - r.y0);
        if (r.splittable && area > best_area) best = i, best_area = area;
      }
      if (best < 0) break;  // footprint full: fewer rooms than asked for
      Region a{}, b{};
      if (split(leaves_[best], a, b)) {
        leaves_[best] = a;
        leaves_.push_back(b);
      } else {
        leaves_[best].splittable = false;
      }
    }
    if (corridor_wall_a_ >= 0) add_corridor_doors();
    for (const Region& r : leaves_)
      if (!r.corridor) furnish(free_rect(r));
    return finish(seed);
  }

 private:
  GeneratedRect free_rect(const Region& r) const { return {r.x0 + t_ / 2, r.y0 + t_ / 2, r.x1 - t_ / 2, r.y1 - t_ / 2}; }

  Rgb pastel() { return {rng_.uniform(0.70, 0.95), rng_.uniform(0.70, 0.95), rng_.uniform(0.70, 0.95)}; }

  Rgb bold() {
    static constexpr Rgb kPalette[] = {{0.85, 0.15, 0.15}, {0.15, 0.35, 0.85}, {0.15, 0.70, 0.25},
                                       {0.95, 0.80, 0.10}, {0.60, 0.20, 0.70}, {0.95, 0.50, 0.10},
                                       {0.10, 0.70, 0.75}, {0.85, 0.25, 0.60}, {0.55, 0.35, 0.20}};
    const Rgb& c = kPalette[rng_.uniform_int(0, 8)];
    const double k = rng_.uniform(0.85, 1.0);  // shade variation within a hue
    return {c.r * k, c.g * k, c.b * k};
  }

  // Adds a wall whose single door is centred uniformly along its free span,
  // kDoorMargin_m clear of the walls at both ends.
  void add_wall_with_door(bool along_x, double line, double from, double to) {
    const double half = p_.door_width_m / 2 + kDoorMargin_m;
    const double centre = rng_.uniform(from + half, to - half);
    walls_.push_back({along_x, line, from, to, {centre}, pastel()});
    doors_.push_back({along_x, line, centre});
  }

  // A new wall at `s`, perpendicular to the region's boundary walls on lines
  // line_a and line_b, must not land in (or beside) a door on those walls.
  bool blocks_door(bool new_wall_along_x, double s, double line_a, double line_b) const {
    const double clearance = p_.door_width_m / 2 + t_ / 2 + kDoorMargin_m;
    for (const Door& d : doors_) {
      if (d.wall_along_x == new_wall_along_x) continue;  // parallel walls never meet
      if ((near(d.line, line_a) || near(d.line, line_b)) && std::fabs(d.centre - s) < clearance) return true;
    }
    return false;
  }

  bool split(const Region& r, Region& a, Region& b) {
    const double w = r.x1 - r.x0, h = r.y1 - r.y0;
    const bool can_cut_x = w - 2 * t_ >= 2 * min_side_;  // vertical wall, along y
    const bool can_cut_y = h - 2 * t_ >= 2 * min_side_;
    const bool cut_x_first = w > 1.25 * h ? true : h > 1.25 * w ? false : rng_.chance(0.5);
    for (int pass = 0; pass < 2; ++pass) {
      const bool cut_x = (pass == 0) == cut_x_first;
      if (cut_x ? !can_cut_x : !can_cut_y) continue;
      const double lo = (cut_x ? r.x0 : r.y0) + t_ + min_side_;
      const double hi = (cut_x ? r.x1 : r.y1) - t_ - min_side_;
      for (int attempt = 0; attempt < kSplitAttempts; ++attempt) {
        const double s = rng_.uniform(lo, hi);
        if (cut_x) {
          if (blocks_door(false, s, r.y0, r.y1)) continue;
          add_wall_with_door(false, s, r.y0 + t_ / 2, r.y1 - t_ / 2);
          a = {r.x0, r.y0, s, r.y1};
          b = {s, r.y0, r.x1, r.y1};
        } else {
          if (blocks_door(true, s, r.x0, r.x1)) continue;
          add_wall_with_door(true, s, r.x0 + t_ / 2, r.x1 - t_ / 2);
          a = {r.x0, r.y0, r.x1, s};
          b = {r.x0, s, r.x1, r.y1};
        }
        return true;
      }
    }
    return false;
  }

  // Corridor along the longer axis: two full-length walls, doors added later.
  void add_corridor() {
    const Region root = leaves_.front();
    corridor_along_x_ = p_.width_m >= p_.depth_m;
    const double width_m = rng_.uniform(1.6, 2.2);
    const double lo_edge = corridor_along_x_ ? root.y0 : root.x0;
    const double hi_edge = corridor_along_x_ ? root.y1 : root.x1;
    const double half = width_m / 2 + t_ / 2;  // corridor centre to wall centre line
    const double lo = lo_edge + t_ + min_side_ + half;
    const double hi = hi_edge - t_ - min_side_ - half;
    if (lo > hi) return;  // not deep enough for a room on each side
    const double c = rng_.uniform(lo, hi);
    const double la = c - half, lb = c + half;
    // Corridor walls run between the outer walls' inner faces.
    const double length = corridor_along_x_ ? p_.width_m : p_.depth_m;
    const Rgb rgb = pastel();
    corridor_wall_a_ = static_cast<int>(walls_.size());
    walls_.push_back({corridor_along_x_, la, 0.0, length, {}, rgb});
    walls_.push_back({corridor_along_x_, lb, 0.0, length, {}, rgb});
    leaves_.clear();
    if (corridor_along_x_) {
      leaves_.push_back({root.x0, root.y0, root.x1, la});
      leaves_.push_back({root.x0, la, root.x1, lb, false, true});
      leaves_.push_back({root.x0, lb, root.x1, root.y1});
    } else {
      leaves_.push_back({root.x0, root.y0, la, root.y1});
      leaves_.push_back({la, root.y0, lb, root.y1, false, true});
      leaves_.push_back({lb, root.y0, root.x1, root.y1});
    }
  }

  // One door from every room that borders the corridor, clear of the room's
  // side walls (which already exist, so no later split can block it).
  void add_corridor_doors() {
    const double half = p_.door_width_m / 2 + kDoorMargin_m;
    for (const Region& r : leaves_) {
      if (r.corridor) continue;
      const GeneratedRect f = free_rect(r);
      const double from = corridor_along_x_ ? f.x_min_m : f.y_min_m;
      const double to = corridor_along_x_ ? f.x_max_m : f.y_max_m;
      for (int k = 0; k < 2; ++k) {
        Wall& wall = walls_[corridor_wall_a_ + k];
        const double edge = corridor_along_x_ ? (k == 0 ? r.y1 : r.y0) : (k == 0 ? r.x1 : r.x0);
        if (!near(edge, wall.line)) continue;
        const double centre = rng_.uniform(from + half, to - half);
        wall.door_centres.push_back(centre);
        doors_.push_back({corridor_along_x_, wall.line, centre});
      }
    }
  }

  GeneratedRect keep_out(const Door& d) const {
    const double along = p_.door_width_m / 2 + kKeepOutAlong_m, across = t_ / 2 + kKeepOutDepth_m;
    if (d.wall_along_x) return {d.centre - along, d.line - across, d.centre + along, d.line + across};
    return {d.line - across, d.centre - along, d.line + across, d.centre + along};
  }

  // Pieces stand against a wall of room `f`; each is retried a few times and
  // skipped if it would crowd a door or another piece.
  void furnish(const GeneratedRect& f) {
    for (int k = 0; k < p_.furniture_per_room; ++k) {
      for (int attempt = 0; attempt < kPlaceAttempts; ++attempt) {
        const int side = rng_.uniform_int(0, 3);  // 0 south, 1 north, 2 west, 3 east
        const bool cylinder = rng_.chance(0.35);
        const bool along_x = side < 2;
        const double span = along_x ? f.x_max_m - f.x_min_m : f.y_max_m - f.y_min_m;
        double length = 0.0, depth = 0.0, height = 0.0;
        if (cylinder) {
          depth = length = 2.0 * rng_.uniform(0.15, 0.27);
          height = rng_.uniform(0.4, 1.2);
        } else {
          length = rng_.uniform(0.6, std::min(1.8, span - 2 * kFurnitureGap_m));
          depth = rng_.uniform(0.35, 0.55);
          height = rng_.uniform(0.4, 2.0);
        }
        const double lo = (along_x ? f.x_min_m : f.y_min_m) + kFurnitureGap_m + length / 2;
        const double hi = (along_x ? f.x_max_m : f.y_max_m) - kFurnitureGap_m - length / 2;
        const double pos = rng_.uniform(lo, hi);
        double cx = pos, cy = pos;
        if (side == 0) cy = f.y_min_m + kFurnitureGap_m + depth / 2;
        if (side == 1) cy = f.y_max_m - kFurnitureGap_m - depth / 2;
        if (side == 2) cx = f.x_min_m + kFurnitureGap_m + depth / 2;
        if (side == 3) cx = f.x_max_m - kFurnitureGap_m - depth / 2;
        const double sx = along_x ? length : depth, sy = along_x ? depth : length;
        const GeneratedRect box{cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2};
        const Rgb rgb = bold();
        bool free = true;
        for (const Door& d : doors_) free = free && !overlaps(box, keep_out(d), 0.0);
        for (const Piece& q : pieces_) free = free && !overlaps(box, q.box, kFurnitureSpacing_m);
        if (!free) continue;
        pieces_.push_back({cylinder, box, height, rgb});
        break;
      }
    }
  }

  void model(std::string& out, const std::string& name, double x, double y, double z, const std::string& geometry,
             const Rgb& rgb) const {
    out += "    <model name=\"" + name + "\"><static>true</static><pose>" + num(x) + " " + num(y) + " " + num(z) +
           " 0 0 0</pose>\n      <link name=\"link\">\n";
    out += "        <collision name=\"collision\"><geometry>" + geometry + "</geometry></collision>\n";
    out += "        <visual name=\"visual\"><geometry>" + geometry + "</geometry><material><diffuse>" + rgb_text(rgb) +
           "</diffuse></material></visual>\n      </link>\n    </model>\n";
  }

  static std::string box(double sx, double sy, double sz) {
    return "<box><size>" + num(sx) + " " + num(sy) + " " + num(sz) + "</size></box>";
  }

  GeneratedWorld finish(std::uint64_t seed) const {
    GeneratedWorld g;
    double best_area = -1.0;
    for (const Region& r : leaves_) {
      const GeneratedRect f = free_rect(r);
      g.rooms.push_back({f, r.corridor});
      const double area = (f.x_max_m - f.x_min_m) * (f.y_max_m - f.y_min_m);
      if (!r.corridor && area > best_area) {
        best_area = area;
        g.start_x_m = (f.x_min_m + f.x_max_m) / 2;
        g.start_y_m = (f.y_min_m + f.y_max_m) / 2;
      }
    }
    for (const Door& d : doors_) {
      g.doors.push_back(d.wall_along_x ? GeneratedDoor{d.centre, d.line, true} : GeneratedDoor{d.line, d.centre, false});
    }
    for (const Piece& q : pieces_) g.furniture_m.push_back(q.box);
    std::string& s = g.sdf;
    const double H = p_.wall_height_m;
    s += "<?xml version=\"1.0\"?>\n<!--\n  Generated by aimbot::sim::generate_world_sdf, seed " + std::to_string(seed) +
         ".\n  Inner size " + num(p_.width_m) + " x " + num(p_.depth_m) + " m (x in [0, width], y in [0, depth]), walls " +
         num(t_) + " m thick, " + num(H) + " m high, no ceiling.\n  Rooms (free interior):\n";
    for (std::size_t i = 0; i < g.rooms.size(); ++i) {
      const GeneratedRect& f = g.rooms[i].free_m;
      s += "    " + std::string(g.rooms[i].is_corridor ? "corridor " : "room ") + std::to_string(i) + ": x [" +
           num(f.x_min_m) + ", " + num(f.x_max_m) + "] y [" + num(f.y_min_m) + ", " + num(f.y_max_m) + "]\n";
    }
    s += "  Doors: " + std::to_string(g.doors.size()) + " openings, " + num(p_.door_width_m) + " m wide.\n";
    s += "  Suggested start pose: x = " + num(g.start_x_m) + ", y = " + num(g.start_y_m) +
         ", yaw = 0 (centre of the largest room).\n-->\n";
    s += "<sdf version=\"1.8\">\n  <world name=\"generated_" + std::to_string(seed) + "\">\n";
    model(s, "floor", p_.width_m / 2, p_.depth_m / 2, -0.05,
          box(p_.width_m + 2 * t_, p_.depth_m + 2 * t_, 0.1), {0.55, 0.55, 0.52});
    for (std::size_t n = 0; n < walls_.size(); ++n) {
      // Cut the wall at its door openings: solid pieces are [edges[2k], edges[2k + 1]].
      const Wall& w = walls_[n];
      std::vector<double> cuts = w.door_centres, edges{w.from};
      std::sort(cuts.begin(), cuts.end());
      for (double c : cuts) edges.insert(edges.end(), {c - p_.door_width_m / 2, c + p_.door_width_m / 2});
      edges.push_back(w.to);
      for (std::size_t k = 0; k + 1 < edges.size(); k += 2) {
        const double mid = (edges[k] + edges[k + 1]) / 2, len = edges[k + 1] - edges[k];
        if (len < 1e-3) continue;
        const std::string name = "wall_" + std::to_string(n) + "_" + std::to_string(k / 2);
        if (w.along_x) model(s, name, mid, w.line, H / 2, box(len, t_, H), w.rgb);
        else model(s, name, w.line, mid, H / 2, box(t_, len, H), w.rgb);
      }
    }
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      const Piece& q = pieces_[i];
      const double cx = (q.box.x_min_m + q.box.x_max_m) / 2, cy = (q.box.y_min_m + q.box.y_max_m) / 2;
      const double sx = q.box.x_max_m - q.box.x_min_m, sy = q.box.y_max_m - q.box.y_min_m;
      const std::string geometry = q.cylinder ? "<cylinder><radius>" + num(sx / 2) + "</radius><length>" +
                                                    num(q.height_m) + "</length></cylinder>"
                                              : box(sx, sy, q.height_m);
      model(s, "furniture_" + std::to_string(i), cx, cy, q.height_m / 2, geometry, q.rgb);
    }
    s += "  </world>\n</sdf>\n";
    return g;
  }

  const WorldGeneratorParams& p_;
  Rng rng_;
  double t_;
  double min_side_;
  std::vector<Region> leaves_;
  std::vector<Door> doors_;
  std::vector<Wall> walls_;
  std::vector<Piece> pieces_;
  int corridor_wall_a_ = -1;
  bool corridor_along_x_ = true;
};

}  // namespace

GeneratedWorld generate_world(const WorldGeneratorParams& params, std::uint64_t seed) {
  check_params(params);
  return Builder(params, seed).build(seed);
}

std::string generate_world_sdf(const WorldGeneratorParams& params, std::uint64_t seed) {
  return generate_world(params, seed).sdf;
}

}  // namespace aimbot::sim
