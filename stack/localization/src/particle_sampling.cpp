#include "particle_sampling.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_set>

namespace aimbot::stack::amcl_detail {
namespace {

constexpr int kKeyBits = 21;
constexpr std::int64_t kKeyOffset = std::int64_t{1} << (kKeyBits - 1);
constexpr std::uint64_t kKeyMask = (std::uint64_t{1} << kKeyBits) - 1;

std::uint32_t bit_reverse(std::uint32_t v, int bits) {
  std::uint32_t r = 0;
  for (int i = 0; i < bits; ++i, v >>= 1) r = (r << 1) | (v & 1u);
  return r;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index as root: order-independent
  }
};

}  // namespace

std::uint64_t Bins::key(std::int64_t ix, std::int64_t iy, std::int64_t iyaw) const {
  return ((static_cast<std::uint64_t>(ix + kKeyOffset) & kKeyMask) << (2 * kKeyBits)) |
         ((static_cast<std::uint64_t>(iy + kKeyOffset) & kKeyMask) << kKeyBits) |
         (static_cast<std::uint64_t>(iyaw) & kKeyMask);
}

std::uint64_t Bins::key(const hal::Pose2& p) const {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x_m / xy_m));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y_m / xy_m));
  auto iyaw = static_cast<std::int64_t>(std::floor((wrap_angle(p.yaw_rad) + M_PI) * yaw_count / (2.0 * M_PI)));
  iyaw = std::clamp<std::int64_t>(iyaw, 0, yaw_count - 1);
  return key(ix, iy, iyaw);
}

void Bins::unpack(std::uint64_t k, std::int64_t& ix, std::int64_t& iy, std::int64_t& iyaw) const {
  ix = static_cast<std::int64_t>((k >> (2 * kKeyBits)) & kKeyMask) - kKeyOffset;
  iy = static_cast<std::int64_t>((k >> kKeyBits) & kKeyMask) - kKeyOffset;
  iyaw = static_cast<std::int64_t>(k & kKeyMask);
}

double upper_normal_quantile(double delta) {
  const double t = std::sqrt(-2.0 * std::log(delta));
  const double num = 2.515517 + 0.802853 * t + 0.010328 * t * t;
  const double den = 1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t * t * t;
  return t - num / den;
}

double kld_particle_bound(int k, double epsilon, double z) {
  if (k <= 1) return 0.0;  // one bin: nothing to bound, min_particles rules
  const double a = 2.0 / (9.0 * (k - 1));
  const double b = 1.0 - a + std::sqrt(a) * z;
  return (k - 1) / (2.0 * epsilon) * b * b * b;  // Fox 2003, eq. 13 (Wilson-Hilferty)
}

namespace {
double ess_of(const std::vector<double>& log_prior, const std::vector<double>& log_lik, double lambda) {
  double m = -HUGE_VAL;
  for (std::size_t i = 0; i < log_prior.size(); ++i) m = std::max(m, log_prior[i] + lambda * log_lik[i]);
  double s1 = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < log_prior.size(); ++i) {
    const double w = std::exp(log_prior[i] + lambda * log_lik[i] - m);
    s1 += w;
    s2 += w * w;
  }
  return s1 * s1 / s2;
}
}  // namespace

double tempering_exponent(const std::vector<double>& log_prior, const std::vector<double>& log_lik, double min_ess) {
  if (min_ess <= 0.0 || ess_of(log_prior, log_lik, 1.0) >= min_ess) return 1.0;
  double lo = 0.0, hi = 1.0;  // ESS(lo) >= min_ess > ESS(hi)
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ess_of(log_prior, log_lik, mid) >= min_ess ? lo : hi) = mid;
  }
  return lo;
}

std::vector<Particle> kld_resample(const std::vector<Particle>& cloud, double inject_fraction, const KldSettings& kld,
                                   ParticleRng& rng, const std::function<hal::Pose2()>& random_pose) {
  std::vector<double> cdf(cloud.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) cdf[i] = sum += cloud[i].weight;
  // KLD-sampling needs a sample at a time without knowing the final count,
  // while a low-variance comb needs the count. So the comb has max_particles
  // teeth and is walked in bit-reversed order: every prefix of that order is
  // spread evenly over [0, 1), i.e. itself (close to) a low-variance comb.
  const auto teeth = static_cast<std::uint32_t>(kld.max_particles);
  int bits = 0;
  while ((std::uint32_t{1} << bits) < teeth) ++bits;
  const double offset = rng.uniform();
  std::uint32_t next_tooth = 0;
  std::unordered_set<std::uint64_t> occupied;  // only counted: iteration order never matters
  std::vector<Particle> out;
  out.reserve(static_cast<std::size_t>(kld.max_particles));
  int bins_hit = 0;
  while (static_cast<int>(out.size()) < kld.max_particles) {
    hal::Pose2 pose;
    if (inject_fraction > 0.0 && rng.uniform() < inject_fraction) {
      pose = random_pose();
    } else {
      std::uint32_t j = 0;
      do j = bit_reverse(next_tooth++, bits); while (j >= teeth);
      const double u = (offset + j) / teeth * sum;
      const auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
      pose = cloud[std::min<std::size_t>(static_cast<std::size_t>(it - cdf.begin()), cloud.size() - 1)].T_map_base;
    }
    out.push_back({pose, 0.0});
    if (occupied.insert(kld.bins.key(pose)).second) ++bins_hit;
    const auto n = static_cast<double>(out.size());
    if (n >= kld.min_particles && n >= kld_particle_bound(bins_hit, kld.epsilon, kld.z)) break;
  }
  for (Particle& p : out) p.weight = 1.0 / static_cast<double>(out.size());
  return out;
}

ClusterEstimate best_cluster(const std::vector<Particle>& cloud, const Bins& bins) {
  std::vector<std::uint64_t> keys(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) keys[i] = bins.key(cloud[i].T_map_base);
  std::vector<std::uint64_t> unique = keys;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  auto index_of = [&](std::uint64_t k) {
    const auto it = std::lower_bound(unique.begin(), unique.end(), k);
    return it != unique.end() && *it == k ? static_cast<int>(it - unique.begin()) : -1;
  };
  // Sorted keys and binary search instead of a hash map: the clusters (and so
  // the estimate) do not depend on a standard library's hashing.
  UnionFind sets(static_cast<int>(unique.size()));
  for (std::size_t b = 0; b < unique.size(); ++b) {
    std::int64_t ix, iy, iyaw;
    bins.unpack(unique[b], ix, iy, iyaw);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dyaw = -1; dyaw <= 1; ++dyaw) {
          // Half the 26 offsets suffice: joining is symmetric.
          if (dx * 9 + dy * 3 + dyaw <= 0) continue;
          const std::int64_t yaw = (iyaw + dyaw + bins.yaw_count) % bins.yaw_count;
          const int other = index_of(bins.key(ix + dx, iy + dy, yaw));
          if (other >= 0) sets.join(static_cast<int>(b), other);
        }
  }
  std::vector<int> cluster(cloud.size());
  std::vector<double> weight(unique.size(), 0.0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cluster[i] = sets.find(index_of(keys[i]));
    weight[static_cast<std::size_t>(cluster[i])] += cloud[i].weight;
  }
  const int best = static_cast<int>(std::max_element(weight.begin(), weight.end()) - weight.begin());
  ClusterEstimate e;
  e.weight = weight[static_cast<std::size_t>(best)];
  if (!(e.weight > 0.0)) return e;
  double sx = 0, sy = 0, sc = 0, ss = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cluster[i] != best) continue;
    const double w = cloud[i].weight;
    sx += w * cloud[i].T_map_base.x_m;
    sy += w * cloud[i].T_map_base.y_m;
    sc += w * std::cos(cloud[i].T_map_base.yaw_rad);
    ss += w * std::sin(cloud[i].T_map_base.yaw_rad);
  }
  e.mean = {sx / e.weight, sy / e.weight, std::atan2(ss, sc)};  // circular mean of yaw
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cluster[i] != best) continue;
    const Eigen::Vector3d d(cloud[i].T_map_base.x_m - e.mean.x_m, cloud[i].T_map_base.y_m - e.mean.y_m,
                            wrap_angle(cloud[i].T_map_base.yaw_rad - e.mean.yaw_rad));
    cov += cloud[i].weight * d * d.transpose();
  }
  e.covariance = cov / e.weight;
  return e;
}

}  // namespace aimbot::stack::amcl_detail
