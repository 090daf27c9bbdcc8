// Readers must refuse a path that is not a regular file before opening it
// (hal/input_file.hpp): a FIFO would block in open, /dev/zero never ends, a
// folder, a symlink loop or an over-long name must not escape as a
// filesystem_error. These helpers make each kind and check the refusal is a
// one-line InputError naming the path, and quick.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"

namespace aimbot::test {

// The message of the InputError `read()` throws ("" if none; any other
// exception is a test failure). Fails unless it comes within max_seconds.
// If `fifo` names a FIFO, a watchdog opens its write end after 5 s, so a
// reader stuck in open or read on it returns and the test fails, not hangs.
inline std::string quick_input_error(const std::function<void()>& read, const std::string& fifo = "",
                                     double max_seconds = 2.0) {
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!done && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::error_code ec;
    if (done || fifo.empty() || !std::filesystem::is_fifo(fifo, ec)) return;
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  });
  const auto t0 = std::chrono::steady_clock::now();
  std::string msg;
  try {
    read();
  } catch (const InputError& e) {
    msg = e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
  done = true;
  watchdog.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, max_seconds) << "took " << seconds << " s: " << msg;
  return msg;
}

// {kind, path} for each non-regular path named `name` (e.g. "x.pcd") under
// `dir` (emptied first): a FIFO, a symlink to /dev/zero, a folder, a symlink
// loop, a name over NAME_MAX.
inline std::vector<std::pair<std::string, std::string>> make_non_regular_paths(const std::string& dir,
                                                                               const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  fs::remove_all(d);
  for (const char* sub : {"fifo", "zero", "folder", "loop"}) fs::create_directories(d / sub);
  const std::string fifo = (d / "fifo" / name).string(), zero = (d / "zero" / name).string();
  const std::string folder = (d / "folder" / name).string(), loop = (d / "loop" / name).string();
  EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << fifo;
  fs::create_symlink("/dev/zero", zero);
  fs::create_directories(folder);
  fs::create_symlink(loop, loop);
  return {{"FIFO", fifo}, {"/dev/zero", zero}, {"folder", folder}, {"symlink loop", loop},
          {"long name", (d / (std::string(300, 'a') + name)).string()}};
}

// Every non-regular `name` under `dir` given to read(path) is a quick,
// one-line InputError naming the path.
inline void expect_non_regular_refused(const std::string& dir, const std::string& name,
                                       const std::function<void(const std::string&)>& read) {
  for (const auto& [kind, path] : make_non_regular_paths(dir, name)) {
    const std::string msg = quick_input_error([&] { read(path); }, path);
    EXPECT_NE(msg.find(path), std::string::npos) << kind << " not refused with its name: '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace aimbot::test
