// 2-opt and Or-opt on open paths, and the planner's ordering.
#include <algorithm>
#include <limits>

#include "aimbot/stack/planning/tour.hpp"

namespace aimbot::stack::planning {
namespace {

constexpr double kGain = 1e-9;  // a move must gain more than this (no cycling on ties)

// Reverse o[i..j]; the open ends have no edge to pay for.
bool two_opt_pass(const DistanceMatrix& d, Order& o, int first) {
  const int n = static_cast<int>(o.size());
  bool improved = false;
  for (int i = first; i < n - 1; ++i)
    for (int j = i + 1; j < n; ++j) {
      double delta = 0.0;
      if (i > 0) delta += d[o[i - 1]][o[j]] - d[o[i - 1]][o[i]];
      if (j < n - 1) delta += d[o[i]][o[j + 1]] - d[o[j]][o[j + 1]];
      if (delta < -kGain) {
        std::reverse(o.begin() + i, o.begin() + j + 1);
        improved = true;
      }
    }
  return improved;
}

// Move a segment of 1..3 goals (optionally reversed) elsewhere in the path.
bool or_opt_pass(const DistanceMatrix& d, Order& o, int first) {
  const int n = static_cast<int>(o.size());
  bool improved = false;
  for (int len = 1; len <= 3; ++len)
    for (int i = first; i + len <= n; ++i) {
      const int s0 = o[i], s1 = o[i + len - 1];
      const int prev = i > 0 ? o[i - 1] : -1, next = i + len < n ? o[i + len] : -1;
      double removed = 0.0;
      if (prev >= 0) removed += d[prev][s0];
      if (next >= 0) removed += d[s1][next];
      if (prev >= 0 && next >= 0) removed -= d[prev][next];
      double best = -kGain;
      int best_p = -2;
      bool best_rev = false;
      // Insert between o[p] and o[p+1] (p = -1: at the front, p = n-1: at the back).
      for (int p = first - 1; p < n; ++p) {
        if (p >= i - 1 && p <= i + len - 1) continue;
        const int a = p >= 0 ? o[p] : -1, b = p + 1 < n ? o[p + 1] : -1;
        for (int rev = 0; rev < 2; ++rev) {
          const int h = rev ? s1 : s0, t = rev ? s0 : s1;
          double added = 0.0;
          if (a >= 0) added += d[a][h];
          if (b >= 0) added += d[t][b];
          if (a >= 0 && b >= 0) added -= d[a][b];
          if (added - removed < best) best = added - removed, best_p = p, best_rev = rev;
        }
      }
      if (best_p == -2) continue;
      Order seg(o.begin() + i, o.begin() + i + len);
      if (best_rev) std::reverse(seg.begin(), seg.end());
      Order rest;
      rest.reserve(o.size());
      for (int k = 0; k < n; ++k) {
        if (k < i || k >= i + len) rest.push_back(o[k]);
      }
      // best_p indexes the old path; find where o[best_p] sits in `rest`.
      const int pos = best_p < 0 ? 0 : static_cast<int>(std::find(rest.begin(), rest.end(), o[best_p]) - rest.begin()) + 1;
      rest.insert(rest.begin() + pos, seg.begin(), seg.end());
      o = std::move(rest);
      improved = true;
    }
  return improved;
}

}  // namespace

Order improve_path(const DistanceMatrix& d, Order o, int start) {
  if (o.size() < 3) {
    // Two goals: with a free start either direction is the same length.
    return o;
  }
  const int first = start >= 0 ? 1 : 0;  // a fixed start stays first
  const double before = path_length(d, o);
  Order in = o;
  for (int round = 0; round < 1000; ++round) {
    bool improved = two_opt_pass(d, o, first);
    improved = or_opt_pass(d, o, first) || improved;
    if (!improved) break;
  }
  // Every applied move gains, so this holds; kept as a guard against rounding.
  return path_length(d, o) <= before ? o : in;
}

Order best_path(const DistanceMatrix& d, int start) {
  if (static_cast<int>(d.size()) <= kExactMaxGoals) return exact_path(d, start);
  return local_search_path(d, start);
}

Order local_search_path(const DistanceMatrix& d, int start) {
  const int n = static_cast<int>(d.size());
  if (n < 3) return n ? dgsp(d, start) : Order{};
  std::vector<Order> seeds;
  seeds.push_back(brute_force_dgsp(d, start));
  seeds.push_back(mst_walk(d, start));
  if (start < 0) {
    // DGSP from spread-out starts (all of them up to 200 goals).
    const int step = std::max(1, n / 200);
    for (int s = 0; s < n; s += step) seeds.push_back(dgsp(d, s));
  }
  Order best;
  double best_len = std::numeric_limits<double>::infinity();
  for (Order& seed : seeds) {
    Order o = improve_path(d, std::move(seed), start);
    const double len = path_length(d, o);
    if (len < best_len) best_len = len, best = std::move(o);
  }
  return best;
}

}  // namespace aimbot::stack::planning
