// The fuzzers' inputs by target (names as in fuzz_targets.hpp, e.g. "pcd"):
// the seed corpus the mutations start from, and the regression inputs (every
// defect found so far) that are replayed before any mutation.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace aimbot::fuzz {

struct NamedInput {
  std::string name;   // a path for files, "generated:N" for the generated seeds
  std::string bytes;
};

// Seeds, in this order: the shipped files the target parses (worlds/*.sdf,
// robot/aimbot.urdf, scenarios/**.yaml, worlds/meshes/*.obj,
// worlds/textures/*.png), the committed files in tests/fuzz/corpus/TARGET/
// (binary seeds that cannot be generated without more libraries: small bags,
// a gzip'ed CARMEN log), then generated_seeds(TARGET). Sorted within each
// folder, so the order (and the mutations) never depends on the file system.
std::vector<NamedInput> seed_corpus(const std::string& target);

// Small valid (and a few boundary) inputs written by code: clouds, maps,
// logs, trajectories, relations, telegrams, IMU replies. seeds_generated.cpp.
std::vector<std::string> generated_seeds(const std::string& target);

// tests/fuzz/regressions/TARGET/*, sorted.
std::vector<NamedInput> regression_inputs(const std::string& target);

// Every file of a folder (not recursive), sorted by name; none if it is missing.
std::vector<NamedInput> files_in(const std::string& dir, const std::string& extension = "");

}  // namespace aimbot::fuzz
