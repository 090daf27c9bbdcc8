#include "ompl_algorithms.hpp"

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace aimbot::stack::global_planner {
namespace {

namespace og = ompl::geometric;

// OMPL seeds a planner's RNG from its process-wide sequence, so a planner's
// draws would depend on how many RNGs the process made before. These expose
// the protected RNG to re-seed it per query.
class SeededInformedRrtStar final : public og::InformedRRTstar {
 public:
  SeededInformedRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::InformedRRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};
class SeededRrtConnect final : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) { rng_.setLocalSeed(seed); }
};

constexpr struct {
  OmplAlgorithm algorithm;
  const char* name;
} kNames[] = {{OmplAlgorithm::kLazyPrmStar, "lazy_prm_star"}, {OmplAlgorithm::kBitStar, "bit_star"},
              {OmplAlgorithm::kAbitStar, "abit_star"},        {OmplAlgorithm::kInformedRrtStar, "informed_rrt_star"},
              {OmplAlgorithm::kRrtConnect, "rrt_connect"}};

}  // namespace

const char* to_string(OmplAlgorithm algorithm) {
  for (const auto& n : kNames)
    if (n.algorithm == algorithm) return n.name;
  return "?";
}

bool parse_ompl_algorithm(const std::string& name, OmplAlgorithm* out) {
  for (const auto& n : kNames)
    if (name == n.name) {
      *out = n.algorithm;
      return true;
    }
  return false;
}

ob::PlannerPtr make_ompl_algorithm(const OmplTuning& tuning, const ob::SpaceInformationPtr& si, OmplContext& ctx) {
  const std::uint32_t seed = derive_seed(ctx.seed, 1000 + static_cast<std::uint64_t>(tuning.algorithm));
  switch (tuning.algorithm) {
    case OmplAlgorithm::kLazyPrmStar:  // the roadmap planner (ompl_roadmap.hpp), not made here
      return nullptr;
    case OmplAlgorithm::kBitStar:
    case OmplAlgorithm::kAbitStar: {
      // Gammell, Srinivasa & Barfoot, "Batch Informed Trees (BIT*)", ICRA
      // 2015; ABIT*: Strub & Gammell, ICRA 2020.
      std::shared_ptr<og::BITstar> p;
      if (tuning.algorithm == OmplAlgorithm::kAbitStar) p = std::make_shared<og::ABITstar>(si);
      else p = std::make_shared<og::BITstar>(si);
      p->setSamplesPerBatch(tuning.batch_size);
      // Pruning off: in OMPL 1.5 it can prune the goal of the current
      // solution and crash publishing it (ompl/ompl#949, fixed by #1070 after
      // 1.5.2). Informed sampling still keeps new samples in the ellipse.
      p->setPruning(false);
      p->setConsiderApproximateSolutions(false);
      return p;
    }
    case OmplAlgorithm::kInformedRrtStar: {
      // Gammell, Srinivasa & Barfoot, "Informed RRT*", IROS 2014.
      auto p = std::make_shared<SeededInformedRrtStar>(si, seed);
      p->setRange(1.0);
      return p;
    }
    case OmplAlgorithm::kRrtConnect: {
      // Kuffner & LaValle, "RRT-Connect", ICRA 2000 (feasible, then refined).
      auto p = std::make_shared<SeededRrtConnect>(si, seed);
      p->setRange(2.0);
      return p;
    }
  }
  return nullptr;
}

}  // namespace aimbot::stack::global_planner
