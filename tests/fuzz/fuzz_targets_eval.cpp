// eval's SLAM relations reader as a fuzz target (see fuzz_targets.hpp). Its
// own file so the libFuzzer executables of the io targets need not build eval.
#include <cmath>

#include "aimbot/eval/slam_benchmark.hpp"
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"

namespace aimbot::fuzz {

void fuzz_relations(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch("input.relations", data, size);
  check_contract("relations", [&] {
    for (const eval::SlamRelation& r : eval::read_slam_relations(path))
      expect(std::isfinite(r.t1_s) && std::isfinite(r.t2_s) && std::isfinite(r.delta.x_m) && std::isfinite(r.delta.y_m) &&
                 std::isfinite(r.delta.yaw_rad),
             "relations", "every field is finite");
  });
}

}  // namespace aimbot::fuzz
