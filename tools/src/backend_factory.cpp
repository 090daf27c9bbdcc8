#include "backend_factory.hpp"

#include <csignal>

#include "aimbot/hal/error.hpp"

namespace aimbot::tools {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_stop_signal(int) { g_stop = true; }

}  // namespace

std::atomic<bool>& stop_requested() { return g_stop; }

void install_stop_signals() {
  struct sigaction a {};
  a.sa_handler = on_stop_signal;
  sigemptyset(&a.sa_mask);
  sigaction(SIGINT, &a, nullptr);
  sigaction(SIGTERM, &a, nullptr);
}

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
    case hal::BackendKind::kReal: {
      if (!sc.devices) throw input_error(sc.path, "backend", "real needs its devices: a `devices:` block, `devices_file:` or --devices FILE");
      install_stop_signals();
      auto r = std::make_unique<hal::real::RealBackend>(*sc.devices, robot, &g_stop);
      h.real = r.get();
      h.backend = std::move(r);
      break;
    }
  }
  return h;
}

}  // namespace aimbot::tools
