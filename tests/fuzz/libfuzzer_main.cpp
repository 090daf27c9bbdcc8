// libFuzzer's entry point for one target, chosen at compile time:
// -DAIMBOT_FUZZ_TARGET=fuzz_pcd builds the `fuzz_pcd` executable (see
// tests/fuzz/CMakeLists.txt). A defect aborts (fuzz_support.hpp's default
// handler), which libFuzzer reports as a crash and saves as crash-<sha1>.
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.hpp"

#ifndef AIMBOT_FUZZ_TARGET
#error "define AIMBOT_FUZZ_TARGET to one of the functions of fuzz_targets.hpp"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aimbot::fuzz::AIMBOT_FUZZ_TARGET(data, size);
  return 0;
}
