#include "aimbot/stack/planning/tour.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int first_vertex(int start) { return start >= 0 ? start : 0; }

// Prim's tree from `root`; returns (order of addition, parent of each vertex).
std::pair<Order, std::vector<int>> prim(const DistanceMatrix& d, int root) {
  const int n = static_cast<int>(d.size());
  std::vector<double> key(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  Order order;
  key[static_cast<std::size_t>(root)] = 0.0;
  for (int step = 0; step < n; ++step) {
    int u = -1;
    for (int v = 0; v < n; ++v)
      if (!in[v] && (u < 0 || key[v] < key[u])) u = v;
    in[u] = 1;
    order.push_back(u);
    for (int v = 0; v < n; ++v)
      if (!in[v] && d[u][v] < key[v]) key[v] = d[u][v], parent[v] = u;
  }
  return {order, parent};
}

}  // namespace

double path_length(const DistanceMatrix& d, const Order& o) {
  double s = 0.0;
  for (std::size_t i = 1; i < o.size(); ++i) s += d[o[i - 1]][o[i]];
  return s;
}

Order prim_order(const DistanceMatrix& d, int start) {
  if (d.empty()) return {};
  return prim(d, first_vertex(start)).first;
}

Order mst_walk(const DistanceMatrix& d, int start) {
  if (d.empty()) return {};
  const int root = first_vertex(start);
  const auto [added, parent] = prim(d, root);
  const int n = static_cast<int>(d.size());
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    if (parent[v] >= 0) children[parent[v]].push_back(v);
  for (int v = 0; v < n; ++v)
    std::sort(children[v].begin(), children[v].end(), [&](int a, int b) { return d[v][a] < d[v][b]; });
  Order order;
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    order.push_back(v);
    for (auto it = children[v].rbegin(); it != children[v].rend(); ++it) stack.push_back(*it);
  }
  return order;
}

Order dgsp(const DistanceMatrix& d, int start) {
  const int n = static_cast<int>(d.size());
  if (n == 0) return {};
  std::vector<char> open(static_cast<std::size_t>(n), 1);
  // nn[b]: distance from b to its nearest other unvisited vertex, kept up to
  // date as vertices are visited (recomputed only for those that lost theirs).
  std::vector<double> nn(static_cast<std::size_t>(n), kInf);
  std::vector<int> nn_of(static_cast<std::size_t>(n), -1);
  auto refresh = [&](int b) {
    nn[b] = kInf, nn_of[b] = -1;
    for (int c = 0; c < n; ++c)
      if (open[c] && c != b && d[b][c] < nn[b]) nn[b] = d[b][c], nn_of[b] = c;
  };
  int a = first_vertex(start);
  open[a] = 0;
  for (int b = 0; b < n; ++b) if (open[b]) refresh(b);
  Order order{a};
  for (int step = 1; step < n; ++step) {
    int must = -1, nearest = -1;
    for (int b = 0; b < n; ++b) {
      if (!open[b]) continue;
      if (nearest < 0 || d[a][b] < d[a][nearest]) nearest = b;
      // A is b's nearest among A and the unvisited: the edge must be taken.
      if (d[a][b] <= nn[b] && (must < 0 || d[a][b] < d[a][must])) must = b;
    }
    const int next = must >= 0 ? must : nearest;
    open[next] = 0;
    order.push_back(next);
    for (int b = 0; b < n; ++b)
      if (open[b] && nn_of[b] == next) refresh(b);
    a = next;
  }
  return order;
}

Order brute_force_dgsp(const DistanceMatrix& d, int start) {
  const int n = static_cast<int>(d.size());
  if (start >= 0 || n == 0) return dgsp(d, start);
  Order best;
  double best_len = kInf;
  for (int s = 0; s < n; ++s) {
    Order o = dgsp(d, s);
    const double len = path_length(d, o);
    if (best.empty() || len < best_len) best_len = len, best = std::move(o);
  }
  return best;
}

Order exact_path(const DistanceMatrix& d, int start) {
  const int n = static_cast<int>(d.size());
  AIMBOT_CHECK(n <= kExactMaxGoals, "exact_path takes at most 13 goals");
  if (n <= 1) return n ? Order{0} : Order{};
  const std::uint32_t full = (1u << n) - 1;
  // dp[mask * n + j]: shortest path through `mask` ending at j (Held-Karp).
  std::vector<double> dp(static_cast<std::size_t>(full + 1) * n, kInf);
  std::vector<std::int8_t> from(dp.size(), -1);
  for (int j = 0; j < n; ++j)
    if (start < 0 || j == start) dp[(1u << j) * n + j] = 0.0;
  for (std::uint32_t mask = 1; mask <= full; ++mask)
    for (int j = 0; j < n; ++j) {
      const double here = dp[mask * n + j];
      if (!(mask >> j & 1) || here == kInf) continue;
      for (int k = 0; k < n; ++k) {
        if (mask >> k & 1) continue;
        const std::size_t to = static_cast<std::size_t>(mask | 1u << k) * n + k;
        if (here + d[j][k] < dp[to]) dp[to] = here + d[j][k], from[to] = static_cast<std::int8_t>(j);
      }
    }
  int end = 0;
  for (int j = 1; j < n; ++j)
    if (dp[full * n + j] < dp[full * n + end]) end = j;
  Order order;
  std::uint32_t mask = full;
  for (int j = end; j >= 0;) {
    order.push_back(j);
    const int prev = from[mask * n + j];
    mask &= ~(1u << j);
    j = prev;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace aimbot::stack::planning
