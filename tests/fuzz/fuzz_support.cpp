#include "fuzz_support.hpp"

#include <cxxabi.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <typeinfo>

namespace aimbot::fuzz {
namespace {

namespace fs = std::filesystem;

void abort_on_defect(const char* target, const std::string& what) {
  std::fprintf(stderr, "fuzz target %s: defect: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

DefectHandler g_handler = abort_on_defect;

void remove_scratch() {
  std::error_code ec;
  fs::remove_all(scratch_dir(), ec);
}

}  // namespace

DefectHandler set_defect_handler(DefectHandler handler) {
  const DefectHandler old = g_handler;
  g_handler = handler;
  return old;
}

void defect(const char* target, const std::string& what) {
  g_handler(target, what);
  std::abort();  // a handler that returned broke its contract
}

ContractStats& contract_stats() {
  static ContractStats stats;
  return stats;
}

std::string describe(const std::exception& e) {
  int status = 0;
  const char* mangled = typeid(e).name();
  const std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(mangled, nullptr, nullptr, &status), std::free);
  std::string what = e.what();
  for (char& c : what)
    if (c == '\n' || c == '\r') c = ' ';
  return std::string(status == 0 && name ? name.get() : mangled) + ": " + what;
}

const std::string& scratch_dir() {
  // A function-local static: libFuzzer calls the targets before any test
  // fixture could set this up, and once per process is what we want. Never
  // destroyed: remove_scratch() runs at exit, after static destructors
  // registered later than it.
  static const std::string& dir = *new std::string([] {
    const char* tmp = std::getenv("TMPDIR");
    const fs::path d = fs::path(tmp && *tmp ? tmp : "/tmp") / ("aimbot_fuzz_" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(d, ec);
    fs::create_directories(d, ec);
    AIMBOT_CHECK(!ec, "cannot create the fuzz scratch folder " + d.string() + ": " + ec.message());
    std::atexit(remove_scratch);
    return d.string();
  }());
  return dir;
}

std::string write_scratch(const std::string& relative_path, const void* data, std::size_t size) {
  const fs::path path = fs::path(scratch_dir()) / relative_path;
  // POSIX calls, not a stream: this runs once per input, up to millions of
  // times under libFuzzer.
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ENOENT) {
    fs::create_directories(path.parent_path());
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  AIMBOT_CHECK(fd >= 0, "cannot write " + path.string() + ": " + std::strerror(errno));
  const auto* p = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  AIMBOT_CHECK(done == size, "short write to " + path.string());
  return path.string();
}

void link_source(const std::string& link, const std::string& target_in_source) {
  const fs::path l = fs::path(scratch_dir()) / link;
  std::error_code ec;
  if (fs::is_symlink(l, ec)) return;
  fs::create_directories(l.parent_path());
  fs::create_symlink(fs::path(AIMBOT_SOURCE_DIR) / target_in_source, l, ec);
  AIMBOT_CHECK(!ec, "cannot link " + l.string() + ": " + ec.message());
}

}  // namespace aimbot::fuzz
