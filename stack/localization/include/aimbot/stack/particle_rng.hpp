// The particle filter's deterministic generator: the project's shared
// xoshiro256** (hal/xoshiro.hpp), so the same seed gives the same particles
// with every standard library.
#pragma once

#include "aimbot/hal/xoshiro.hpp"

namespace aimbot::stack {

using ParticleRng = hal::Xoshiro256;

}  // namespace aimbot::stack
