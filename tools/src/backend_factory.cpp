#include "backend_factory.hpp"

#include "aimbot/hal/error.hpp"

namespace aimbot::tools {

BackendHandle make_backend(const Scenario& sc, const hal::RobotDescription& robot, std::uint64_t seed, const hal::Pose2* start) {
  BackendHandle h;
  switch (sc.backend) {
    case hal::BackendKind::kSim: {
      sim::SimConfig config = sc.sim;
      config.seed = seed;
      h.world = std::make_unique<sim::World>(sim::load_world(sc.world_path));
      auto s = std::make_unique<sim::Simulator>(*h.world, robot, config, start ? *start : sc.start, sc.obstacles);
      h.sim = s.get();
      h.backend = std::move(s);
      break;
    }
    case hal::BackendKind::kReplay: {
      auto r = std::make_unique<hal::ReplayBackend>(hal::ReplayBackend::open(sc.log_path));
      h.replay = r.get();
      h.backend = std::move(r);
      break;
    }
    case hal::BackendKind::kReal:
      throw input_error(sc.path, "backend", "the real robot's drivers are not built yet (issue 13)");
  }
  return h;
}

}  // namespace aimbot::tools
