// The one place a backend is chosen (the scenario's `backend:` key, or
// --backend): the simulator for `sim`, a recorded log for `replay`, the
// robot's devices through their drivers for `real` (hal/real). The runner hands `backend->interfaces()` to the
// robot program and advances `backend`; ground truth is reachable only
// through `sim`, which the robot program never sees.
#pragma once

#include <memory>

#include <atomic>

#include "aimbot/hal/backend.hpp"
#include "aimbot/hal/real/real_backend.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "aimbot/sim/simulator.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

struct BackendHandle {
  std::unique_ptr<hal::Backend> backend;
  sim::Simulator* sim = nullptr;          // set for the sim backend (evaluation only)
  hal::ReplayBackend* replay = nullptr;   // set for the replay backend
  hal::real::RealBackend* real = nullptr; // set for the real backend
  std::unique_ptr<sim::World> world;      // kept alive for the simulator
};

// Throws InputError for a backend that cannot be built (a bad world or log).
// `start` (sim) replaces the scenario's start pose (a resumed run).
// Set by SIGINT or SIGTERM once install_stop_signals() ran: the real
// backend then ends the run at its next period (the base stopped, the
// results written) instead of dying mid-write.
std::atomic<bool>& stop_requested();
void install_stop_signals();

BackendHandle make_backend(const Scenario& scenario, const hal::RobotDescription& robot, std::uint64_t seed,
                           const hal::Pose2* start = nullptr);

}  // namespace aimbot::tools
