// ReconstructionOptions from YAML (a scenario's `reconstruction:` block or
// the file given to `aimbot reconstruct --config`), every key checked.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/reconstruction.hpp"

namespace aimbot::stack {

// Reads the keys it knows into `o` (others are left to the caller's
// reject_unknown_keys()). Throws InputError naming the file and key.
void read_reconstruction_options(const io::CheckedYaml& y, ReconstructionOptions& o);

}  // namespace aimbot::stack
