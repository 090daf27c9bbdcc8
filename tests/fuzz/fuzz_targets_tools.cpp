// The scenario loader as a fuzz target (see fuzz_targets.hpp). Its own file:
// it needs aimbot_tools, and with it the whole stack.
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"
#include "scenario.hpp"

namespace aimbot::fuzz {

void fuzz_scenario(const std::uint8_t* data, std::size_t size) {
  // The shipped scenarios name ../worlds/X.sdf (and some ../robot/...).
  link_source("worlds", "worlds");
  link_source("robot", "robot");
  const std::string path = write_scratch("scenarios/input.yaml", data, size);
  check_contract("scenario", [&] { tools::load_scenario(path); });
}

}  // namespace aimbot::fuzz
