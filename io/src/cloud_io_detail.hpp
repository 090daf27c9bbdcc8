// Internals shared by the PLY and PCD readers: a record layout (one entry per
// scalar property) and the step that turns decoded records into a
// hal::PointCloud, dropping non-finite points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/cloud_io.hpp"

namespace aimbot::io::detail {

// One scalar in a record. kind: 'F' float, 'U' unsigned, 'I' signed (PCD letters).
struct Scalar {
  std::string name;
  char kind = 'F';
  int size_bytes = 4;
  std::size_t offset_bytes = 0;  // within the binary record
};

// Decodes one little-endian scalar at `p`; rgb fields need the raw bits, so
// they go through raw_u32 instead.
inline double decode(const unsigned char* p, const Scalar& s) {
  switch (s.kind) {
    case 'F':
      if (s.size_bytes == 4) { float f; std::memcpy(&f, p, 4); return f; }
      { double d; std::memcpy(&d, p, 8); return d; }
    case 'U':
      if (s.size_bytes == 1) return p[0];
      if (s.size_bytes == 2) { std::uint16_t u; std::memcpy(&u, p, 2); return u; }
      if (s.size_bytes == 4) { std::uint32_t u; std::memcpy(&u, p, 4); return u; }
      { std::uint64_t u; std::memcpy(&u, p, 8); return static_cast<double>(u); }
    default:
      if (s.size_bytes == 1) { std::int8_t i; std::memcpy(&i, p, 1); return i; }
      if (s.size_bytes == 2) { std::int16_t i; std::memcpy(&i, p, 2); return i; }
      if (s.size_bytes == 4) { std::int32_t i; std::memcpy(&i, p, 4); return i; }
      { std::int64_t i; std::memcpy(&i, p, 8); return static_cast<double>(i); }
  }
}

// Refuses (InputError "FILE: WHERE: ...") more than kMaxCloudPoints points.
inline void check_point_ceiling(std::uint64_t count, const std::string& file, const std::string& where) {
  if (count > kMaxCloudPoints)
    throw input_error(file, where, std::to_string(count) + " points is more than the " + std::to_string(kMaxCloudPoints) +
                                       " accepted");
}

// Refuses `count` records (`noun`: "points", "records") that the `bytes_left`
// bytes of data cannot hold, before anything is allocated for them: binary
// records take `unit` bytes each; ASCII ones hold `unit` values of at least 2
// bytes each ("0 "; the file's last value needs no separator, hence + 1).
// Division, not multiplication, so no header count can overflow the test.
inline void check_fits(std::uint64_t count, std::uint64_t unit, bool binary, std::uint64_t bytes_left,
                       const std::string& file, const std::string& where, const std::string& noun) {
  if (count == 0 || unit == 0) return;
  const std::uint64_t per_record = binary ? unit : 2 * unit;
  const std::uint64_t budget = binary ? bytes_left : bytes_left + 1;
  if (count <= budget / per_record) return;
  throw input_error(file, where,
                    std::to_string(count) + " " + noun + " of " +
                        (binary ? std::to_string(unit) + " bytes" : std::to_string(unit) + " values (2+ bytes each)") +
                        " need more than the " + std::to_string(bytes_left) +
                        " bytes left in the file (truncated or corrupt)");
}

// Where each role lives in a record (index into the Scalar list, -1 = absent).
struct Roles {
  int x = -1, y = -1, z = -1;
  int nx = -1, ny = -1, nz = -1;
  int r = -1, g = -1, b = -1;  // separate channels (PLY)
  int rgb = -1;                // packed 0x00RRGGBB (PCD, float or uint32 bits)
};

// Finds roles by name; throws InputError naming `file` and `where` when x y z are missing.
Roles find_roles(const std::vector<Scalar>& fields, const std::string& file, const std::string& where);

// Appends one decoded record (values[i] for fields[i]; packed rgb as its bits
// in rgb_bits) to `out`, or counts it as dropped when a coordinate or normal is
// not finite.
void append_point(const Roles& roles, const std::vector<double>& values, std::uint32_t rgb_bits, CloudFile& out);

CloudFile read_ply(const std::string& path, const std::string& bytes);
CloudFile read_pcd(const std::string& path, const std::string& bytes);

}  // namespace aimbot::io::detail
