// ExplorationOptions from YAML (a mission's `exploration:` block), every key
// checked; errors name the file and key.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/exploration/explorer.hpp"

namespace aimbot::stack::exploration {

// Keys: the fields of ExplorationOptions, same names.
void read_exploration_options(const io::CheckedYaml& y, ExplorationOptions& o);

}  // namespace aimbot::stack::exploration
