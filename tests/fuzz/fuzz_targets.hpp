// Fuzz targets (issue 14 part 4): one function per parser of the project,
// each feeding arbitrary bytes to the real parser, as a file where the parser
// reads files. Two drivers call them: the in-project mutation fuzzer
// (mutation_fuzzer.cpp, the `test_fuzz` GoogleTest binary, any compiler) and
// libFuzzer (libfuzzer_main.cpp, clang only).
//
// The contract every target checks: the parser either succeeds or throws
// aimbot::InputError (bad input is a one-line user error, hal/error.hpp). The
// two driver targets have their protocol's own refusal instead: the CoLa-A
// telegram parser throws hal::real::TelegramError, the 3DM-GX1 decoder
// returns nullopt. Anything else is a defect: another exception (LogicError,
// std::bad_alloc, a yaml-cpp or filesystem exception), or a result that
// breaks what the parser's header promises (a non-finite point, a map whose
// cell count is not width * height, ...). A defect goes to the defect
// handler (fuzz_support.hpp), which by default prints
// "fuzz target NAME: defect: WHAT" and calls abort(), so libFuzzer reports a
// crash; the mutation fuzzer installs one that throws FuzzDefect instead, so
// it can save the input and go on. Crashes and hangs are the drivers' to catch.
//
// Inputs by target (how bytes become a file where the parser needs one):
//   scenario       scenarios/input.yaml in a scratch folder beside worlds/ and
//                  robot/ (symlinks into the source tree), so the shipped
//                  scenarios' relative paths resolve; tools::load_scenario.
//   sdf            world/input.sdf beside meshes/ and textures/ (symlinks to
//                  worlds/); sim::load_world, then every visual's mesh.
//   urdf           hal::load_robot_description.
//   obj            sim::load_obj at scale 1.
//   texture        sim::load_texture (PNG through OpenCV), every whole chunk's
//                  CRC recomputed first so mutations get past libpng's check.
//   map            YAML, then optionally kMapImageMarker and the image bytes,
//                  written as map.yaml + map.pgm (a small valid PGM when the
//                  marker is absent); io::read_map.
//   ply, pcd       io::read_cloud on input.ply / input.pcd.
//   carmen         io::read_carmen_log (gzip'ed when the bytes are).
//   bag            io::read_rosbag_log.
//   tum            io::read_tum.
//   relations      eval::read_slam_relations.
//   scan_folder    first line = a file name, the rest = its bytes, alone in a
//                  folder; io::parse_scan_file_name on the name and
//                  io::read_scan_folder on the folder.
//   stanford_conf  io::read_stanford_conf.
//   checked_yaml   io::CheckedYaml::load_file, then one key of every kind
//                  (see the target) and reject_unknown_keys.
//   cola_a         the bytes through the CoLa-A Framer, each telegram and the
//                  whole input (without STX/ETX) through parse_scan_telegram
//                  and to_laser_scan.
//   gx1            the first 23 bytes as a 0x31 reply (zero-padded); a 24th
//                  byte that is odd asks the target to fix the checksum, so
//                  mutations reach the decoding past it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace aimbot::fuzz {

using Target = void (*)(const std::uint8_t* data, std::size_t size);

// Separates the YAML from the image in a `map` input.
inline constexpr char kMapImageMarker[] = "\n#%PGM\n";  // a YAML comment line

// tests/fuzz/fuzz_targets_tools.cpp (aimbot_tools)
void fuzz_scenario(const std::uint8_t* data, std::size_t size);
// tests/fuzz/fuzz_targets_sim.cpp (aimbot_sim, aimbot_hal)
void fuzz_sdf(const std::uint8_t* data, std::size_t size);
void fuzz_urdf(const std::uint8_t* data, std::size_t size);
void fuzz_obj(const std::uint8_t* data, std::size_t size);
void fuzz_texture(const std::uint8_t* data, std::size_t size);
// tests/fuzz/fuzz_targets_io.cpp (aimbot_io)
void fuzz_map(const std::uint8_t* data, std::size_t size);
void fuzz_ply(const std::uint8_t* data, std::size_t size);
void fuzz_pcd(const std::uint8_t* data, std::size_t size);
void fuzz_carmen(const std::uint8_t* data, std::size_t size);
void fuzz_bag(const std::uint8_t* data, std::size_t size);
void fuzz_tum(const std::uint8_t* data, std::size_t size);
void fuzz_scan_folder(const std::uint8_t* data, std::size_t size);
void fuzz_stanford_conf(const std::uint8_t* data, std::size_t size);
void fuzz_checked_yaml(const std::uint8_t* data, std::size_t size);
// tests/fuzz/fuzz_targets_eval.cpp (aimbot_eval)
void fuzz_relations(const std::uint8_t* data, std::size_t size);
// tests/fuzz/fuzz_targets_drivers.cpp (aimbot_hal_real)
void fuzz_cola_a(const std::uint8_t* data, std::size_t size);
void fuzz_gx1(const std::uint8_t* data, std::size_t size);

}  // namespace aimbot::fuzz
