#include "map_prep.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace aimbot::stack::global_planner {
namespace {

constexpr double kFar = 1e20;  // "no lethal cell" in squared cells
// A bridge may exceed twice the clearance by this factor (plus two cells)
// and still count as walls on opposite sides (see passage_centre).
constexpr double kBridgeSlack = 1.1;

// Connected components of valid cells, 4-neighbour, labelled in index order
// (breadth-first), so labels are a pure function of the map.
std::int32_t label_components(const GridModel& grid, std::vector<std::int32_t>& label) {
  const auto& f = grid.frame();
  label.assign(f.size(), MapPrep::kNoComponent);
  std::vector<std::uint32_t> queue;
  std::int32_t count = 0;
  for (std::size_t seed = 0; seed < f.size(); ++seed) {
    if (label[seed] != MapPrep::kNoComponent || !grid.index_valid(seed)) continue;
    queue.assign(1, static_cast<std::uint32_t>(seed));
    label[seed] = count;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int col = static_cast<int>(queue[q] % f.width), row = static_cast<int>(queue[q] / f.width);
      const int nb[4][2] = {{col + 1, row}, {col - 1, row}, {col, row + 1}, {col, row - 1}};
      for (const auto& n : nb) {
        if (!f.contains(n[0], n[1])) continue;
        const std::size_t j = f.index(n[0], n[1]);
        if (label[j] != MapPrep::kNoComponent || !grid.index_valid(j)) continue;
        label[j] = count;
        queue.push_back(static_cast<std::uint32_t>(j));
      }
    }
    ++count;
  }
  return count;
}

// One 1D squared distance transform of a sampled function (lower envelope of
// parabolas): Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled
// Functions", Theory of Computing 8 (2012). Exact, O(n).
void edt_1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kFar;
  z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s > z[k] || k == 0) break;
      --k;
    }
    if (s <= z[k]) s = z[k];  // only reachable for k == 0 with an envelope at -inf
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

// Distance from every cell centre to the nearest centre of a cell where
// obstacle(i) holds, metres (infinite when there is none).
template <class Obstacle>
std::vector<float> clearance_to(const GridModel& grid, Obstacle&& obstacle) {
  const auto& f = grid.frame();
  if (f.size() == 0) return {};
  const int w = f.width, h = f.height, n = std::max(w, h);
  std::vector<double> sq(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) sq[i] = obstacle(i) ? 0.0 : kFar;
  std::vector<double> in(n), out(n), z(n + 1);
  std::vector<int> v(n);
  for (int col = 0; col < w; ++col) {
    for (int row = 0; row < h; ++row) in[row] = sq[f.index(col, row)];
    edt_1d(in.data(), h, out.data(), v.data(), z.data());
    for (int row = 0; row < h; ++row) sq[f.index(col, row)] = out[row];
  }
  for (int row = 0; row < h; ++row) {
    std::copy_n(sq.begin() + static_cast<std::ptrdiff_t>(f.index(0, row)), w, in.begin());
    edt_1d(in.data(), w, out.data(), v.data(), z.data());
    std::copy_n(out.begin(), w, sq.begin() + static_cast<std::ptrdiff_t>(f.index(0, row)));
  }
  std::vector<float> clearance(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    clearance[i] = sq[i] >= kFar * 0.5 ? std::numeric_limits<float>::infinity()
                                       : static_cast<float>(std::sqrt(sq[i]) * f.resolution_m);
  return clearance;
}

// Narrow-passage centres on the workspace medial axis. A cell qualifies
// when its clearance is a local maximum across some direction (one side
// strictly lower: cells along a straight wall's parallel do not count) and
// the "bridge" across it in that direction, from lethal cell to lethal cell,
// is little longer than twice its clearance: walls on opposite sides. The
// second test is the bridge test of Hsu, Jiang, Reif & Sun, "The Bridge Test
// for Sampling Narrow Passages with Probabilistic Roadmap Planners" (ICRA
// 2003), run on the grid; it drops the medial-axis branches into concave
// corners, whose walls meet at an angle. The ridge itself is the medial axis
// of Wilmarth, Amato & Stiller, "MAPRM: A Probabilistic Roadmap Planner with
// Sampling on the Medial Axis of the Free Space" (ICRA 1999), taken in the
// workspace as in Holleman & Kavraki (ICRA 2000).
bool passage_centre(const costmap::GridFrame& f, const std::vector<float>& d, int col, int row) {
  const float c = d[f.index(col, row)];
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  const auto steps_to_lethal = [&](int dc, int dr) {
    const int limit = static_cast<int>(3.0f * c / static_cast<float>(f.resolution_m)) + 2;
    for (int k = 1, cc = col + dc, rr = row + dr; k <= limit; ++k, cc += dc, rr += dr) {
      if (!f.contains(cc, rr)) return -1;
      if (d[f.index(cc, rr)] == 0.0f) return k;
    }
    return -1;
  };
  for (const auto& dir : dirs) {
    const int c1 = col + dir[0], r1 = row + dir[1], c2 = col - dir[0], r2 = row - dir[1];
    const float a = f.contains(c1, r1) ? d[f.index(c1, r1)] : -1.0f;
    const float b = f.contains(c2, r2) ? d[f.index(c2, r2)] : -1.0f;
    if (!(c >= a && c >= b && (c > a || c > b))) continue;
    const int n1 = steps_to_lethal(dir[0], dir[1]), n2 = steps_to_lethal(-dir[0], -dir[1]);
    if (n1 < 0 || n2 < 0) continue;
    const double bridge_m = (n1 + n2) * std::hypot(dir[0], dir[1]) * f.resolution_m;
    if (bridge_m <= kBridgeSlack * 2.0 * c + 2.0 * f.resolution_m) return true;
  }
  return false;
}

// Cells grouped by component (counting sort: ascending index within each).
void group(const std::vector<std::int32_t>& label, std::int32_t count, const std::vector<std::uint8_t>& keep,
           std::vector<std::uint32_t>& cells, std::vector<std::uint32_t>& begin) {
  begin.assign(static_cast<std::size_t>(count) + 1, 0);
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0 && keep[i]) ++begin[label[i] + 1];
  for (std::int32_t k = 0; k < count; ++k) begin[k + 1] += begin[k];
  cells.resize(begin[count]);
  std::vector<std::uint32_t> next(begin.begin(), begin.end() - 1);
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0 && keep[i]) cells[next[label[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace

MapPrep prepare_map(const GridModel& grid) {
  MapPrep p;
  const auto& f = grid.frame();
  const std::int32_t count = label_components(grid, p.label);
  p.clearance_m = clearance_to(grid, [&](std::size_t i) { return grid.cells()[i] == costmap::kLethalObstacle; });
  // The medial axis of the valid cells themselves: in a SLAM map unknown
  // cells bound the free space as often as walls do.
  const std::vector<float> room = clearance_to(grid, [&](std::size_t i) { return p.label[i] < 0; });
  std::vector<std::uint8_t> all(f.size(), 1), ridge(f.size(), 0);
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(col, row);
      if (p.label[i] >= 0) ridge[i] = passage_centre(f, room, col, row);
    }
  group(p.label, count, all, p.cells, p.begin);
  group(p.label, count, ridge, p.medial, p.medial_begin);
  // Weights 1 / clearance: a sample sees about its clearance along the
  // passage, so this spaces samples evenly in units of what they cover.
  p.medial_cdf.resize(p.medial.size());
  double sum = 0.0;
  for (std::size_t j = 0; j < p.medial.size(); ++j) {
    sum += 1.0 / std::max(double(room[p.medial[j]]), f.resolution_m);
    p.medial_cdf[j] = sum;
  }
  return p;
}

const MapPrep& PrepCache::get(const GridModel& grid, bool allow_unknown) {
  const auto& f = grid.frame();
  const bool same = prep_ && allow_unknown == allow_unknown_ && f.width == frame_.width && f.height == frame_.height &&
                    f.resolution_m == frame_.resolution_m && f.origin_m == frame_.origin_m &&
                    cells_.size() == grid.cells().size() &&
                    std::memcmp(cells_.data(), grid.cells().data(), cells_.size()) == 0;
  if (!same) {
    prep_ = std::make_unique<MapPrep>(prepare_map(grid));
    prep_->generation = ++generations_;
    frame_ = f;
    allow_unknown_ = allow_unknown;
    cells_ = grid.cells();
  }
  return *prep_;
}

double path_clearance_m(const GridModel& grid, const MapPrep& prep, const std::vector<Eigen::Vector2d>& path_m) {
  double best = std::numeric_limits<double>::infinity();
  const auto visit = [&](int col, int row, double) {
    if (grid.frame().contains(col, row)) best = std::min(best, double(prep.clearance_m[grid.index(col, row)]));
    return true;
  };
  if (path_m.size() == 1) grid.walk(path_m[0], path_m[0], visit);
  for (std::size_t i = 1; i < path_m.size(); ++i) grid.walk(path_m[i - 1], path_m[i], visit);
  return best;
}

}  // namespace aimbot::stack::global_planner
