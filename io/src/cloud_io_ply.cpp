// PLY reader (ascii 1.0 and binary_little_endian 1.0). Only the `vertex`
// element is read; elements before it are skipped (fixed-size ones in binary).
// Element counts are 64-bit in the header; each is checked against the bytes
// after the header (and the vertex count against kMaxCloudPoints) before it
// drives a loop or an allocation: a header line can claim 2^64 records.
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "aimbot/hal/error.hpp"
#include "cloud_io_detail.hpp"

namespace aimbot::io::detail {
namespace {

// PLY type name -> (kind, size); false when unknown.
bool ply_type(const std::string& t, char& kind, int& size) {
  struct T { const char* a; const char* b; char k; int s; };
  static const T table[] = {{"char", "int8", 'I', 1},    {"uchar", "uint8", 'U', 1},   {"short", "int16", 'I', 2},
                            {"ushort", "uint16", 'U', 2}, {"int", "int32", 'I', 4},     {"uint", "uint32", 'U', 4},
                            {"float", "float32", 'F', 4}, {"double", "float64", 'F', 8}};
  for (const auto& e : table)
    if (t == e.a || t == e.b) { kind = e.k; size = e.s; return true; }
  return false;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\n'; }

// The next number of an ASCII record in [c, end), moving c past it; false
// when there is none. std::from_chars first (locale-free, no copy: strtod was
// most of a bunny command's reading); what it refuses or stops inside (a
// leading '+', hex, a value beyond double's range, which strtod makes inf)
// goes to strtod on a copy of the token, so every value is strtod's, as before.
bool next_number(const char*& c, const char* end, double& out) {
  while (c < end && is_blank(*c)) ++c;
  if (c == end) return false;
  const auto [stop, ec] = std::from_chars(c, end, out);
  if (ec == std::errc() && (stop == end || is_blank(*stop))) {
    c = stop;
    return true;
  }
  const char* token_end = c;
  while (token_end < end && !is_blank(*token_end)) ++token_end;
  const std::string token(c, token_end);
  char* used = nullptr;
  out = std::strtod(token.c_str(), &used);
  if (used == token.c_str()) return false;
  c += used - token.c_str();
  return true;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Scalar> scalars;
  bool has_list = false;
  std::size_t record_bytes = 0;
};

}  // namespace

CloudFile read_ply(const std::string& file, const std::string& bytes) {
  std::size_t pos = 0;
  int line_no = 0;
  // A view into `bytes`, without its end of line.
  auto next_line = [&]() {
    const std::size_t eol = bytes.find('\n', pos);
    std::string_view line = std::string_view(bytes).substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? bytes.size() : eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  };
  if (next_line() != "ply") throw input_error(file, "line 1", "not a PLY file (first line is not 'ply')");
  std::string format;
  std::vector<Element> elements;
  bool ended = false;
  while (pos < bytes.size() && !ended) {
    const std::string line(next_line());
    const std::string where = "line " + std::to_string(line_no);
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string version;
      ss >> format >> version;
      if (format != "ascii" && format != "binary_little_endian")
        throw input_error(file, "format (" + where + ")", "unsupported format '" + format + "'");
    } else if (key == "element") {
      Element e;
      std::string count;
      ss >> e.name >> count;
      const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (e.name.empty() || count.empty() || ec != std::errc() || end != count.data() + count.size())
        throw input_error(file, "element " + e.name + " (" + where + ")",
                          "want 'element NAME COUNT' (COUNT a whole number below 2^64)");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw input_error(file, "property (" + where + ")", "before any element");
      Element& e = elements.back();
      std::string type, name;
      ss >> type;
      char kind;
      int size;
      if (type == "list") {
        std::string ct, it;
        ss >> ct >> it >> name;
        if (!ply_type(ct, kind, size) || !ply_type(it, kind, size) || name.empty())
          throw input_error(file, "property (" + where + ")", "bad list property");
        e.has_list = true;
        continue;
      }
      ss >> name;
      if (!ply_type(type, kind, size) || name.empty())
        throw input_error(file, "property (" + where + ")", "unknown type '" + type + "'");
      e.scalars.push_back({name, kind, size, e.record_bytes});
      e.record_bytes += static_cast<std::size_t>(size);
    } else if (key == "end_header") {
      ended = true;
    } else {
      throw input_error(file, where, "unknown header keyword '" + key + "'");
    }
  }
  if (!ended) throw input_error(file, "end_header", "missing");
  if (format.empty()) throw input_error(file, "format", "missing");
  std::size_t vi = 0;
  while (vi < elements.size() && elements[vi].name != "vertex") ++vi;
  if (vi == elements.size()) throw input_error(file, "element vertex", "missing");
  const Element& v = elements[vi];
  if (v.has_list) throw input_error(file, "element vertex", "list properties in vertices are not supported");
  const Roles roles = find_roles(v.scalars, file, "element vertex");
  const bool binary = format == "binary_little_endian";
  check_point_ceiling(v.count, file, "element vertex");
  // Skip the elements stored before the vertices. Each one's size is checked
  // against what is left of the file first (its count times record size
  // could overflow, and an ASCII count of 9e18 would loop for ever).
  for (std::size_t e = 0; e < vi; ++e) {
    const Element& el = elements[e];
    const std::string where = "element " + el.name;
    if (binary) {
      if (el.has_list) throw input_error(file, where, "list element before vertex in binary PLY is not supported");
      check_fits(el.count, el.record_bytes, true, bytes.size() - pos, file, where, "records");
      pos += static_cast<std::size_t>(el.count * el.record_bytes);  // <= bytes left: no overflow
    } else {
      // A record is a line: one byte at least, even without properties.
      if (el.count > bytes.size() - pos + 1)
        throw input_error(file, where, std::to_string(el.count) + " records need more lines than the " +
                                           std::to_string(bytes.size() - pos) + " bytes left in the file (truncated or corrupt)");
      for (std::uint64_t i = 0; i < el.count; ++i) {
        if (pos >= bytes.size())
          throw input_error(file, where, "truncated: " + std::to_string(i) + " of " + std::to_string(el.count) + " records");
        next_line();
      }
    }
  }
  CloudFile out;
  const std::size_t n = static_cast<std::size_t>(v.count);
  check_fits(n, binary ? v.record_bytes : v.scalars.size(), binary, bytes.size() - pos, file, "element vertex", "vertices");
  out.cloud.points.reserve(n);
  std::vector<double> values(v.scalars.size());
  if (binary) {
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + pos;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t f = 0; f < v.scalars.size(); ++f) values[f] = decode(base + i * v.record_bytes + v.scalars[f].offset_bytes, v.scalars[f]);
      append_point(roles, values, 0, out);
    }
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (pos >= bytes.size()) throw input_error(file, "element vertex", "truncated: " + std::to_string(i) + " of " + std::to_string(n) + " vertices");
    const std::string_view line = next_line();
    const char* c = line.data();
    for (std::size_t f = 0; f < v.scalars.size(); ++f)
      if (!next_number(c, line.data() + line.size(), values[f]))
        throw input_error(file, "line " + std::to_string(line_no), "want " + std::to_string(v.scalars.size()) + " numbers");
    append_point(roles, values, 0, out);
  }
  return out;
}

}  // namespace aimbot::io::detail
