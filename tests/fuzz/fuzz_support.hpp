// What every fuzz target shares: a per-process scratch folder for the files
// path-based parsers read, the contract check (success or the parser's own
// refusal, anything else a defect), the defect handler both drivers use, and
// what "a pose" means in the readers' headers (postcondition helpers).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::fuzz {

// Thrown by the mutation fuzzer's defect handler. Deliberately not a
// std::exception, so no parser's catch (const std::exception&) swallows it.
struct FuzzDefect {
  std::string target;
  std::string what;
};

// Called with the target's name and what went wrong. It must not return:
// abort or throw.
using DefectHandler = void (*)(const char* target, const std::string& what);

// The default prints "fuzz target TARGET: defect: WHAT" to stderr and aborts.
// Returns the previous handler.
DefectHandler set_defect_handler(DefectHandler handler);
[[noreturn]] void defect(const char* target, const std::string& what);

// A postcondition of the parser's header: a defect naming `what` unless `ok`.
inline void expect(bool ok, const char* target, const char* what) {
  if (!ok) defect(target, std::string("postcondition failed: ") + what);
}

// Finite, R^T R = I and det R = +1 to float-file precision, |t| <= max_m.
inline bool is_rigid(const Eigen::Isometry3d& T, double max_m) {
  if (!T.matrix().allFinite() || !(T.translation().norm() <= max_m)) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && std::abs(R.determinant() - 1.0) < 1e-6;
}

// Finite, |x|, |y| <= max_m.
inline bool is_planar_pose(const hal::Pose2& p, double max_m) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad) && std::abs(p.x_m) <= max_m &&
         std::abs(p.y_m) <= max_m;
}

// The exception's dynamic type (demangled) and message, on one line.
std::string describe(const std::exception& e);

// How many parses check_contract saw end in success or in the parser's
// refusal, so a driver can tell whether its inputs get past the first check.
struct ContractStats {
  std::size_t accepted = 0;
  std::size_t refused = 0;
};
ContractStats& contract_stats();

// No refusal besides InputError (check_contract's default).
struct NoOtherRefusal {};

// Runs parse(); InputError (and `Allowed`, a parser's own documented refusal)
// is a pass, every other exception a defect. FuzzDefect from the
// postconditions checked inside parse() passes through.
template <class Allowed = NoOtherRefusal, class F>
void check_contract(const char* target, F&& parse) {
  try {
    parse();
    ++contract_stats().accepted;
  } catch (const FuzzDefect&) {
    throw;
  } catch (const InputError&) {
    ++contract_stats().refused;
  } catch (const Allowed&) {
    ++contract_stats().refused;
  } catch (const std::exception& e) {
    defect(target, "unexpected exception " + describe(e));
  } catch (...) {
    defect(target, "unexpected exception of a type not derived from std::exception");
  }
}

// This process's scratch folder (created on first use, removed at normal
// exit): /tmp/aimbot_fuzz_<pid>, or under $TMPDIR.
const std::string& scratch_dir();

// Writes the bytes to scratch_dir()/relative_path (creating its folder) and
// returns the full path. Throws LogicError when the scratch file cannot be
// written: a broken test machine, not a parser defect.
std::string write_scratch(const std::string& relative_path, const void* data, std::size_t size);

// scratch_dir()/link -> AIMBOT_SOURCE_DIR/target, made once.
void link_source(const std::string& link, const std::string& target_in_source);

}  // namespace aimbot::fuzz
