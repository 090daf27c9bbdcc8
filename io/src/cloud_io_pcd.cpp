// PCD reader (PCL's format v0.7: header lines VERSION FIELDS SIZE TYPE COUNT
// WIDTH HEIGHT VIEWPOINT POINTS DATA, then ascii or binary records).
// Every count in the header is checked against kMaxCloudPoints / kMaxPcdCount
// and the bytes after the header before anything is allocated for it: a
// header is a few bytes that can claim gigabytes (see cloud_io.hpp).
#include <cmath>
#include <cstring>
#include <sstream>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/checked_pose.hpp"
#include "cloud_io_detail.hpp"

namespace aimbot::io::detail {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::istringstream ss(line);
  std::vector<std::string> out;
  for (std::string w; ss >> w;) out.push_back(w);
  return out;
}

long to_long(const std::string& s, const std::string& file, const std::string& where) {
  try {
    std::size_t used = 0;
    const long v = std::stol(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw input_error(file, where, "not a whole number: '" + s + "'");
}

double to_double(const std::string& s, const std::string& file, const std::string& where) {
  // "nan" is legal in PCD data (an invalid point): strtod reads it.
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw input_error(file, where, "not a number: '" + s + "'");
  return v;
}

struct Header {
  std::vector<std::string> names, types;
  std::vector<long> sizes, counts;
  long width = -1, height = 1, points = -1;
  bool points_given = false;
  std::vector<double> viewpoint;  // tx ty tz qw qx qy qz, each finite
  std::string viewpoint_where;
  std::string data;
  std::size_t data_offset = 0;
  int data_line = 0;
};

Header parse_header(const std::string& file, const std::string& bytes) {
  Header h;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    std::string line = bytes.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? bytes.size() : eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = split(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string key = w[0], where = key + " (line " + std::to_string(line_no) + ")";
    const std::vector<std::string> vals(w.begin() + 1, w.end());
    if (key == "VERSION") continue;
    if (key == "FIELDS") h.names = vals;
    else if (key == "TYPE") h.types = vals;
    else if (key == "SIZE") for (const auto& v : vals) h.sizes.push_back(to_long(v, file, where));
    else if (key == "COUNT") for (const auto& v : vals) h.counts.push_back(to_long(v, file, where));
    else if (key == "WIDTH" && vals.size() == 1) h.width = to_long(vals[0], file, where);
    else if (key == "HEIGHT" && vals.size() == 1) h.height = to_long(vals[0], file, where);
    else if (key == "POINTS" && vals.size() == 1) {
      h.points = to_long(vals[0], file, where);
      h.points_given = true;
    } else if (key == "VIEWPOINT") {
      if (vals.size() != 7) throw input_error(file, where, "needs 7 values (tx ty tz qw qx qy qz)");
      static const char* const kNames[7] = {"tx", "ty", "tz", "qw", "qx", "qy", "qz"};
      h.viewpoint.clear();
      for (std::size_t k = 0; k < 7; ++k) {
        h.viewpoint.push_back(to_double(vals[k], file, where));
        // strtod reads "nan" and "inf" (legal for points, not for a pose).
        if (!std::isfinite(h.viewpoint.back()))
          throw input_error(file, where, std::string(kNames[k]) + " is not finite: '" + vals[k] + "'");
      }
      h.viewpoint_where = where;
    } else if (key == "DATA" && vals.size() == 1) {
      h.data = vals[0];
      h.data_offset = pos;
      h.data_line = line_no;
      if (h.data != "ascii" && h.data != "binary")
        throw input_error(file, where, "unsupported DATA '" + h.data + "' (want ascii or binary)");
      break;
    } else {
      throw input_error(file, where, "unknown header key or wrong number of values");
    }
    if (key == "SIZE" || key == "TYPE" || key == "COUNT" || key == "FIELDS")
      if (vals.empty()) throw input_error(file, where, "no values");
  }
  if (h.data.empty()) throw input_error(file, "DATA", "header has no DATA line");
  const std::size_t n = h.names.size();
  if (n == 0) throw input_error(file, "FIELDS", "missing");
  if (h.counts.empty()) h.counts.assign(n, 1);  // COUNT is optional in PCL
  if (h.sizes.size() != n) throw input_error(file, "SIZE", "has " + std::to_string(h.sizes.size()) + " values for " + std::to_string(n) + " FIELDS");
  if (h.types.size() != n) throw input_error(file, "TYPE", "has " + std::to_string(h.types.size()) + " values for " + std::to_string(n) + " FIELDS");
  if (h.counts.size() != n) throw input_error(file, "COUNT", "has " + std::to_string(h.counts.size()) + " values for " + std::to_string(n) + " FIELDS");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& t = h.types[i];
    const long s = h.sizes[i];
    const bool ok = (t == "F" && (s == 4 || s == 8)) || ((t == "U" || t == "I") && (s == 1 || s == 2 || s == 4 || s == 8));
    if (!ok) throw input_error(file, "TYPE", "field '" + h.names[i] + "': type " + t + " with size " + std::to_string(s));
    if (h.counts[i] < 1) throw input_error(file, "COUNT", "field '" + h.names[i] + "' has count < 1");
    // Each COUNT becomes that many scalars per point below, before any data
    // is read: bounded so "COUNT 1000000000" cannot allocate gigabytes.
    if (h.counts[i] > kMaxPcdCount)
      throw input_error(file, "COUNT", "field '" + h.names[i] + "' has count " + std::to_string(h.counts[i]) +
                                           ", more than the " + std::to_string(kMaxPcdCount) + " accepted");
  }
  long scalars = 0;  // <= n * kMaxPcdCount: no overflow
  for (const long c : h.counts) scalars += c;
  if (scalars > kMaxPcdCount)
    throw input_error(file, "COUNT", std::to_string(scalars) + " values per point in all, more than the " +
                                         std::to_string(kMaxPcdCount) + " accepted");
  if (h.width < 0) throw input_error(file, "WIDTH", "missing or negative");
  if (h.height < 1) throw input_error(file, "HEIGHT", "must be >= 1");
  if (h.points_given) {
    if (h.points < 0) throw input_error(file, "POINTS", "is negative");
    check_point_ceiling(static_cast<std::uint64_t>(h.points), file, "POINTS");
  }
  // Divide before multiplying: WIDTH * HEIGHT can overflow a long.
  const long max_points = static_cast<long>(kMaxCloudPoints);
  if (h.width > max_points / h.height)
    throw input_error(file, "WIDTH * HEIGHT", std::to_string(h.width) + " * " + std::to_string(h.height) +
                                                  " points is more than the " + std::to_string(kMaxCloudPoints) + " accepted");
  if (!h.points_given) h.points = h.width * h.height;
  if (h.points != h.width * h.height) throw input_error(file, "POINTS", "is not WIDTH * HEIGHT");
  return h;
}

}  // namespace

CloudFile read_pcd(const std::string& file, const std::string& bytes) {
  const Header h = parse_header(file, bytes);
  // Flatten COUNT > 1 into scalars; only the first element keeps the name.
  std::vector<Scalar> fields;
  std::size_t record = 0;
  for (std::size_t i = 0; i < h.names.size(); ++i)
    for (long c = 0; c < h.counts[i]; ++c) {
      fields.push_back({c == 0 ? h.names[i] : h.names[i] + "#" + std::to_string(c), h.types[i][0],
                        static_cast<int>(h.sizes[i]), record});
      record += static_cast<std::size_t>(h.sizes[i]);
    }
  const Roles roles = find_roles(fields, file, "FIELDS");
  CloudFile out;
  if (h.viewpoint.size() == 7) {
    const auto& v = h.viewpoint;
    out.viewpoint = checked_pose(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[3], v[4], v[5], v[6]), file,
                                 h.viewpoint_where);
    out.has_viewpoint = !(v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 1 && v[4] == 0 && v[5] == 0 && v[6] == 0);
  }
  const std::size_t n = static_cast<std::size_t>(h.points);
  const bool binary = h.data == "binary";
  check_fits(n, binary ? record : fields.size(), binary, bytes.size() - h.data_offset, file,
             "POINTS (DATA " + h.data + ")", "points");
  out.cloud.points.reserve(n);
  std::vector<double> values(fields.size());
  const bool rgb_float = roles.rgb >= 0 && fields[roles.rgb].kind == 'F';
  if (binary) {
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + h.data_offset;
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char* rec = base + i * record;
      for (std::size_t f = 0; f < fields.size(); ++f) values[f] = decode(rec + fields[f].offset_bytes, fields[f]);
      std::uint32_t bits = 0;
      if (roles.rgb >= 0 && fields[roles.rgb].size_bytes == 4) std::memcpy(&bits, rec + fields[roles.rgb].offset_bytes, 4);
      append_point(roles, values, bits, out);
    }
    return out;
  }
  std::size_t pos = h.data_offset;
  int line_no = h.data_line;
  std::size_t read = 0;
  while (read < n && pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    const std::string line = bytes.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? bytes.size() : eol + 1;
    ++line_no;
    const auto w = split(line);
    if (w.empty()) continue;
    const std::string where = "line " + std::to_string(line_no);
    if (w.size() != fields.size())
      throw input_error(file, where, std::to_string(w.size()) + " values, want " + std::to_string(fields.size()));
    std::uint32_t bits = 0;
    for (std::size_t f = 0; f < fields.size(); ++f) values[f] = to_double(w[f], file, where);
    if (roles.rgb >= 0) {
      if (rgb_float) { const float fv = static_cast<float>(values[roles.rgb]); std::memcpy(&bits, &fv, 4); }
      else {
        // Converting a double outside [0, 2^32) to uint32 is undefined.
        const double packed = values[roles.rgb];
        if (!(packed >= 0.0 && packed <= 4294967295.0))
          throw input_error(file, where, "rgb '" + w[roles.rgb] + "' is not a packed 32-bit colour");
        bits = static_cast<std::uint32_t>(packed);
      }
    }
    append_point(roles, values, bits, out);
    ++read;
  }
  if (read < n) throw input_error(file, "DATA ascii", "truncated: " + std::to_string(read) + " of " + std::to_string(n) + " points");
  return out;
}

}  // namespace aimbot::io::detail
