#include "aimbot/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "aimbot/hal/error.hpp"

namespace aimbot::io {

namespace fs = std::filesystem;

void write_file_atomic(const std::string& path, const std::string& bytes) {
  if (path.empty()) throw InputError("an empty output file name was given");
  // The rename below would replace a device, pipe or folder by a file (as
  // root, /dev/full itself): only regular files are outputs.
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() != fs::file_type::not_found && st.type() != fs::file_type::regular)
    throw input_error(path, "", ec ? "cannot write: " + ec.message() : "exists and is not a regular file: outputs are written as files");
  const std::string tmp = path + ".tmp";
  // stdio rather than a stream: fwrite, fflush and fclose report a full disk
  // (ENOSPC) with its errno, where a stream's failbit says only that
  // something failed. No fsync: the rename protects against a killed
  // process, which is the failure this program must survive; power loss is
  // the file system's journal's business.
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw input_error(path, "", std::string("cannot write: ") + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    fs::remove(tmp, ec);  // nothing half-written is left behind
    throw input_error(path, "", std::string("write failed: ") + std::strerror(written ? errno : write_errno));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw input_error(path, "", "cannot rename temporary file: " + ec.message());
  }
}

void make_output_dir(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError("command line: " + flag + " names an empty folder");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (st.type() == fs::file_type::not_found || (ec && st.type() == fs::file_type::none)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(flag + " " + dir + ": cannot create the folder: " + ec.message());
  } else if (ec) {
    throw InputError(flag + " " + dir + ": " + ec.message());
  } else if (st.type() != fs::file_type::directory) {
    throw InputError(flag + " " + dir + ": exists and is not a folder");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(flag + " " + dir + ": the folder is not writable: " + std::strerror(errno));
}

}  // namespace aimbot::io
