// One line of a text table of numbers (TUM trajectories, SLAM relations):
// exactly N finite numbers separated by spaces, tabs (and commas if asked).
// Bad input throws InputError "FILE: WHERE: what", naming the column.
#pragma once

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"

namespace aimbot::io {

// Calls f(line, where) for every line of a text table that is neither blank
// nor a '#' comment; `where` is "line N". Throws InputError "FILE: WHAT not
// found" / "FILE: WHAT is not a regular file ..." before opening (a FIFO
// would block, /dev/zero never end; see hal/input_file.hpp), "FILE: cannot
// open" or "FILE: line N: read error".
template <class F>
void for_each_data_line(const std::string& path, F&& f, const std::string& what = "file") {
  require_regular_file(path, what);
  std::ifstream in(path);
  if (!in) throw input_error(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    f(line, "line " + std::to_string(line_no));
  }
  if (in.bad()) throw input_error(path, "line " + std::to_string(line_no + 1), "read error");
}

// `columns` name the fields for messages; `expected` describes the layout
// ("expected 8 columns (timestamp tx ...)"), completed by ", got N".
template <std::size_t N>
std::array<double, N> parse_numeric_fields(const std::string& line, const std::array<const char*, N>& columns,
                                           const std::string& path, const std::string& where,
                                           const std::string& expected, bool commas_separate) {
  auto separator = [&](char c) { return c == ' ' || c == '\t' || c == '\r' || (commas_separate && c == ','); };
  std::array<std::string_view, N> fields;
  std::size_t n = 0;
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && separator(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !separator(line[i])) ++i;
    if (n < N) fields[n] = std::string_view(line).substr(start, i - start);
    ++n;
  }
  if (n != N) throw input_error(path, where, expected + ", got " + std::to_string(n));
  std::array<double, N> v{};
  for (std::size_t k = 0; k < N; ++k) {
    const std::string_view f = fields[k];
    auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v[k]);
    if (ec != std::errc() || end != f.data() + f.size())
      throw input_error(path, where, std::string(columns[k]) + " is not a number: '" + std::string(f) + "'");
    // from_chars accepts "nan" and "inf"; a table with them is corrupt.
    if (!std::isfinite(v[k])) throw input_error(path, where, std::string(columns[k]) + " is not finite");
  }
  return v;
}

}  // namespace aimbot::io
