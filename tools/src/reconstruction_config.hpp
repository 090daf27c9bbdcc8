// ReconstructionOptions from YAML (a scenario's `reconstruction:` block or
// the file given to `aimbot reconstruct --config`), every key checked.
#pragma once

#include "aimbot/stack/reconstruction.hpp"
#include "checked_yaml.hpp"

namespace aimbot::tools {

// Reads the keys it knows into `o` (others are left to the caller's
// reject_unknown_keys()). Throws InputError naming the file and key.
void read_reconstruction_options(const CheckedYaml& y, stack::ReconstructionOptions& o);

}  // namespace aimbot::tools
