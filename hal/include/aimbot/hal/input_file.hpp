// Opening an input file the user named, so that a bad path is a one-line
// InputError (exit status 2) and never a hang, a crash or an internal error:
// an empty name, a missing file, a folder, a FIFO (which would block), a
// device such as /dev/zero (which never ends), a symlink loop or an over-long
// name are refused before anything is opened.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "aimbot/hal/error.hpp"

namespace aimbot {

// Throws InputError "PATH: WHAT ..." unless `path` names a regular file (after
// following symlinks). Returns its size in bytes.
inline std::uintmax_t require_regular_file(const std::string& path, const std::string& what = "file") {
  if (path.empty()) throw InputError("an empty file name was given as the " + what);
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec && st.type() != std::filesystem::file_type::not_found)
    throw input_error(path, "", what + " cannot be opened: " + ec.message());
  if (st.type() == std::filesystem::file_type::not_found) throw input_error(path, "", what + " not found");
  if (st.type() != std::filesystem::file_type::regular)
    throw input_error(path, "", what + " is not a regular file (a folder, device or pipe)");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw input_error(path, "", what + " cannot be opened: " + ec.message());
  return bytes;
}

// The whole file as bytes; refuses a file over `max_bytes` (a protection
// against reading gigabytes into memory for a file that should be small).
inline std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what = "file") {
  const std::uintmax_t bytes = require_regular_file(path, what);
  if (bytes > max_bytes)
    throw input_error(path, "", what + " is " + std::to_string(bytes) + " bytes, more than the " +
                                    std::to_string(max_bytes) + " accepted");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, "", what + " cannot be read");
  // Into a string of the size just measured, then whatever the file grew by
  // since: one read and no copy, where a stream buffer doubles and copies.
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in) {
    std::ostringstream rest;
    rest << in.rdbuf();
    text += rest.str();
    if (text.size() > max_bytes)
      throw input_error(path, "", what + " grew beyond the " + std::to_string(max_bytes) + " bytes accepted while it was read");
  }
  return text;
}

}  // namespace aimbot
