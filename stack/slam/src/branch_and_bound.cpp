#include "aimbot/stack/branch_and_bound.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "aimbot/stack/pose_graph.hpp"
#include "cell_floor.hpp"

namespace aimbot::stack {

PrecomputedField::PrecomputedField(const SubmapField& fine, int levels) : resolution_m_(fine.resolution_m()) {
  levels = std::max(1, levels);
  if (fine.width() <= 0 || fine.height() <= 0 ||
      static_cast<long long>(fine.width()) * static_cast<long long>(fine.height()) > kMaxCells)
    return;
  // The field row by row (accumulate_row skips absent tiles), quantized;
  // then only the box of non-zero cells is kept: the field is 0 over most of
  // a submap's swept area, and the levels are dense.
  const std::size_t fw = static_cast<std::size_t>(fine.width());
  std::vector<std::uint8_t> q(fw * static_cast<std::size_t>(fine.height()), 0);
  std::vector<float> row(fw);
  int bx0 = INT_MAX, by0 = INT_MAX, bx1 = INT_MIN, by1 = INT_MIN;
  for (int y = 0; y < fine.height(); ++y) {
    std::fill(row.begin(), row.end(), 0.0f);
    fine.accumulate_row(fine.x0(), fine.y0() + y, fine.width(), row.data());
    for (int x = 0; x < fine.width(); ++x) {
      const auto v = static_cast<std::uint8_t>(std::lround(std::clamp(row[static_cast<std::size_t>(x)], 0.0f, 1.0f) * 255.0f));
      if (v == 0) continue;
      q[static_cast<std::size_t>(y) * fw + static_cast<std::size_t>(x)] = v;
      bx0 = std::min(bx0, x), bx1 = std::max(bx1, x), by0 = std::min(by0, y), by1 = std::max(by1, y);
    }
  }
  if (bx1 < bx0) return;
  // Level h at cell c bounds cells c .. c + 2^h - 1: cells up to 2^h - 1
  // before the box still see into it.
  const int pad = (1 << (levels - 1)) - 1;
  x0_ = fine.x0() + bx0 - pad, y0_ = fine.y0() + by0 - pad;
  width_ = bx1 - bx0 + 1 + pad, height_ = by1 - by0 + 1 + pad;
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  grids_.assign(static_cast<std::size_t>(levels), std::vector<std::uint8_t>(w * h, 0));
  for (int y = by0; y <= by1; ++y)
    std::copy_n(&q[static_cast<std::size_t>(y) * fw + static_cast<std::size_t>(bx0)], bx1 - bx0 + 1,
                &grids_[0][static_cast<std::size_t>(y - by0 + pad) * w + static_cast<std::size_t>(pad)]);
  // Level l from level l-1: the max of cells c and c + 2^(l-1), first along
  // x, then along y (two reads per cell and level; beyond the edge, 0).
  std::vector<std::uint8_t> rows(w * h);
  for (std::size_t l = 1; l < grids_.size(); ++l) {
    const std::size_t s = std::size_t{1} << (l - 1);
    const std::uint8_t* prev = grids_[l - 1].data();
    for (std::size_t y = 0; y < h; ++y) {
      const std::uint8_t* in = prev + y * w;
      std::uint8_t* out = rows.data() + y * w;
      const std::size_t split = w > s ? w - s : 0;
      for (std::size_t x = 0; x < split; ++x) out[x] = std::max(in[x], in[x + s]);
      std::copy(in + split, in + w, out + split);
    }
    std::uint8_t* cur = grids_[l].data();
    const std::size_t split = h > s ? h - s : 0;
    for (std::size_t y = 0; y < split; ++y)
      for (std::size_t x = 0; x < w; ++x) cur[y * w + x] = std::max(rows[y * w + x], rows[(y + s) * w + x]);
    std::copy(rows.begin() + static_cast<std::ptrdiff_t>(split * w), rows.end(), grids_[l].begin() + static_cast<std::ptrdiff_t>(split * w));
  }
}

std::size_t PrecomputedField::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& g : grids_) bytes += g.capacity();
  return bytes;
}

namespace {

struct Cell {
  int x, y, weight;  // weight: points in the cell
};

struct Candidate {
  int rotation, kx, ky;  // offsets from the window's centre, in steps and cells
  int level;
  long long score;       // sum of weight x quantized likelihood
};

class Search {
 public:
  Search(const PrecomputedField& f, const std::vector<std::vector<Cell>>& cells, int n, long long floor_score)
      : f_(f), cells_(cells), n_(n), best_(floor_score) {}

  void run(std::vector<Candidate> top) {
    sort_best_first(top);
    expand(top);
  }
  bool found() const { return found_; }
  const Candidate& best() const { return best_candidate_; }
  long long best_score() const { return best_; }
  std::size_t scored() const { return scored_; }

  Candidate scored_candidate(int rotation, int kx, int ky, int level) {
    long long sum = 0;
    for (const Cell& c : cells_[static_cast<std::size_t>(rotation)]) sum += c.weight * f_.at(level, c.x + kx, c.y + ky);
    ++scored_;
    return {rotation, kx, ky, level, sum};
  }

 private:
  static void sort_best_first(std::vector<Candidate>& c) {
    std::sort(c.begin(), c.end(), [](const Candidate& l, const Candidate& r) { return l.score > r.score; });
  }
  // Depth first, best child first: good leaves early make the bound prune
  // most of the tree (Hess et al. 2016, Algorithm 3).
  void expand(const std::vector<Candidate>& candidates) {
    for (const Candidate& c : candidates) {
      if (c.score <= best_) return;  // sorted: no later one beats it either
      if (c.level == 0) {
        best_ = c.score, best_candidate_ = c, found_ = true;
        continue;
      }
      const int half = 1 << (c.level - 1);
      std::vector<Candidate> children;
      children.reserve(4);
      for (int dy = 0; dy <= half; dy += half)
        for (int dx = 0; dx <= half; dx += half)
          if (c.kx + dx <= n_ && c.ky + dy <= n_) children.push_back(scored_candidate(c.rotation, c.kx + dx, c.ky + dy, c.level - 1));
      sort_best_first(children);
      expand(children);
    }
  }

  const PrecomputedField& f_;
  const std::vector<std::vector<Cell>>& cells_;
  int n_;
  long long best_;
  bool found_ = false;
  Candidate best_candidate_{};
  std::size_t scored_ = 0;
};

}  // namespace

BranchAndBoundResult branch_and_bound(const PrecomputedField& field, const std::vector<Eigen::Vector2d>& points,
                                      const hal::Pose2& centre, const SearchWindow& window, double min_score) {
  BranchAndBoundResult out;
  out.pose = centre;
  if (points.empty() || field.levels() == 0 || !(window.angular_step_rad > 0.0)) return out;
  const double inv_res = 1.0 / field.resolution_m();
  // Whole steps covering the window (a ratio that is whole up to rounding,
  // 1.0 m / 5 cm, is not one step more).
  const auto steps_in = [](double ratio, int cap) { return std::clamp(static_cast<int>(std::ceil(ratio - 1e-9)), 0, cap); };
  const int n = steps_in(window.linear_m * inv_res, 1 << 20);
  const int steps = steps_in(window.angular_rad / window.angular_step_rad, 1 << 16);
  // Per rotation, the points' cells with the window's centre translation;
  // offsets then move them by whole cells. Points come in bearing order, so
  // points sharing a cell are neighbours and merge into one weighted read.
  std::vector<std::vector<Cell>> cells(static_cast<std::size_t>(2 * steps + 1));
  for (int a = -steps; a <= steps; ++a) {
    const double th = centre.yaw_rad + a * window.angular_step_rad;
    const double c = std::cos(th), s = std::sin(th);
    std::vector<Cell>& out_cells = cells[static_cast<std::size_t>(a + steps)];
    out_cells.reserve(points.size());
    for (const Eigen::Vector2d& p : points) {
      const int cx = slam_detail::cell_floor((c * p.x() - s * p.y() + centre.x_m) * inv_res);
      const int cy = slam_detail::cell_floor((s * p.x() + c * p.y() + centre.y_m) * inv_res);
      if (!out_cells.empty() && out_cells.back().x == cx && out_cells.back().y == cy) ++out_cells.back().weight;
      else out_cells.push_back({cx, cy, 1});
    }
  }
  const double max_sum = 255.0 * static_cast<double>(points.size());
  // Leaves must score above this: min_score, as a sum, less one.
  const long long floor_score = static_cast<long long>(std::ceil(std::clamp(min_score, 0.0, 1.0) * max_sum)) - 1;
  Search search(field, cells, n, floor_score);
  const int top = field.levels() - 1;
  std::vector<Candidate> roots;
  for (int a = 0; a <= 2 * steps; ++a)
    for (int ky = -n; ky <= n; ky += 1 << top)
      for (int kx = -n; kx <= n; kx += 1 << top) roots.push_back(search.scored_candidate(a, kx, ky, top));
  search.run(std::move(roots));
  out.scored = search.scored();
  if (!search.found()) return out;
  const Candidate& b = search.best();
  out.found = true;
  out.pose = {centre.x_m + b.kx * field.resolution_m(), centre.y_m + b.ky * field.resolution_m(),
              wrap_angle(centre.yaw_rad + (b.rotation - steps) * window.angular_step_rad)};
  out.score = static_cast<double>(b.score) / max_sum;
  return out;
}

}  // namespace aimbot::stack
