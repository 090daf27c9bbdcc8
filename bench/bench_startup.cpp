// Start-up against work (issue 15, part 2): what a user waits for when the
// `aimbot` command runs, as a whole process, against what the same command
// costs once it is running.
//  - `aimbot --version` and `aimbot-full --version`: start-up alone, of the
//    small process users start and of the full program it hands most
//    commands to;
//  - `aimbot register bun045 bun000 --voxel 0.005`, the whole process;
//  - the same command in this process (tools::register_command: reading the
//    clouds, the scales, the registration with its judgement, the output
//    file) and the registration alone (the `seconds` the command prints);
//  - their ratios, and peers' start-up where a peer is installed here.
// Wall time (median and minimum of N runs) and the child's CPU time from
// wait4. Wall-clock figures are printed, never a pass criterion; exit 1 only
// when a command fails (a registration refused is a regression).
// Usage: bench_startup AIMBOT_EXE [RUNS]; data from AIMBOT_DATA_DIR.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "register_command.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Timing {
  std::vector<double> wall_ms, cpu_ms;
  int status = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
double minimum(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

// Runs `args` `runs` times, its output to `out_path`; the worst exit status kept.
Timing run_process(const std::vector<std::string>& args, int runs, const std::string& out_path) {
  Timing t;
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (int k = 0; k < runs; ++k) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) {
      posix_spawn_file_actions_destroy(&fa);
      t.status = 127;
      return t;
    }
    int status = 0;
    rusage ru{};
    ::wait4(pid, &status, 0, &ru);
    const auto t1 = std::chrono::steady_clock::now();
    posix_spawn_file_actions_destroy(&fa);
    t.wall_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    t.cpu_ms.push_back((ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-3);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    t.status = std::max(t.status, code);
  }
  return t;
}

void print_row(const char* what, const Timing& t) {
  std::printf("%-44s wall median %8.2f ms  min %8.2f ms   cpu median %8.2f ms   (%zu runs, exit %d)\n", what, median(t.wall_ms),
              minimum(t.wall_ms), median(t.cpu_ms), t.wall_ms.size(), t.status);
}

// The `seconds` line the command prints: its registration, judgement included.
double reported_registration_ms(const std::string& out_path) {
  FILE* f = std::fopen(out_path.c_str(), "r");
  if (!f) return 0.0;
  char line[512];
  double s = 0.0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "seconds %lf", &s) == 1) break;
  std::fclose(f);
  return s * 1e3;
}

// A peer's executable on PATH, or "".
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  for (std::size_t at = 0; at <= p.size();) {
    const std::size_t end = std::min(p.find(':', at), p.size());
    const fs::path candidate = fs::path(p.substr(at, end - at)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    at = end + 1;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: bench_startup AIMBOT_EXE [RUNS]\n", stderr);
    return 2;
  }
  const std::string exe = argv[1];
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
  const std::string full = (fs::path(exe).parent_path() / "aimbot-full").string();
  const char* env = std::getenv("AIMBOT_DATA_DIR");
  const fs::path reg = fs::path(env ? env : AIMBOT_DATA_DIR_DEFAULT) / "registration";
  const fs::path tmp = fs::temp_directory_path() / ("bench_startup_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const std::string log = (tmp / "out.txt").string();
  int status = 0;

  const Timing version = run_process({exe, "--version"}, runs, log);
  print_row("aimbot --version (start-up)", version);
  const Timing full_version = run_process({full, "--version"}, std::max(1, runs / 4), log);
  print_row("aimbot-full --version (the other commands)", full_version);
  status = std::max(version.status, full_version.status);

  const fs::path src = reg / "bun045.ply", dst = reg / "bun000.ply";
  if (!fs::exists(src) || !fs::exists(dst)) {
    std::printf("bunny: SKIPPED (no %s; set AIMBOT_DATA_DIR)\n", src.c_str());
  } else {
    const std::string out = (tmp / "T.txt").string();
    const Timing whole = run_process({exe, "register", src.string(), dst.string(), "--out", out, "--voxel", "0.005"}, runs, log);
    print_row("aimbot register bunny 5 mm (whole process)", whole);
    const double registration_ms = reported_registration_ms(log);
    status = std::max(status, whole.status);

    // The same command in this process: its work without any start-up.
    aimbot::tools::RegisterCommandOptions o;
    o.source_path = src.string();
    o.target_path = dst.string();
    o.out_path = out;
    o.voxel_m = 0.005;
    std::vector<double> in_ms;
    std::fflush(stdout);
    const int saved = ::dup(1);
    const int sink = ::open("/dev/null", O_WRONLY);
    for (int k = 0; k < runs; ++k) {
      ::dup2(sink, 1);
      const auto t0 = std::chrono::steady_clock::now();
      const int rc = aimbot::tools::register_command(o);
      std::fflush(stdout);
      in_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ::dup2(saved, 1);
      status = std::max(status, rc);
    }
    ::close(sink);
    ::close(saved);
    std::printf("%-44s wall median %8.2f ms  min %8.2f ms\n", "the same command in-process (read + register)", median(in_ms), minimum(in_ms));
    std::printf("%-44s %8.2f ms (the command's `seconds`)\n", "registration with its judgement alone", registration_ms);
    std::printf("ratio whole process / in-process command: %.2f (median), %.2f (min)\n", median(whole.wall_ms) / median(in_ms),
                minimum(whole.wall_ms) / minimum(in_ms));
    if (registration_ms > 0)
      std::printf("ratio whole process / registration alone: %.2f (median)\n", median(whole.wall_ms) / registration_ms);
    std::printf("goal: whole process under 50 ms: %s\n", median(whole.wall_ms) < 50.0 ? "met (median)" : "missed (median)");
  }

  // Peers' start-up, where installed (the issue measured small_gicp's, Open3D's
  // and PCL's executables elsewhere).
  int peers = 0;
  for (const auto& [name, arg] : std::vector<std::pair<std::string, std::string>>{
           {"pcl_icp", "-h"}, {"pcl_generalized_icp", "-h"}, {"small_gicp_benchmark", "--help"}, {"open3d", "--help"}}) {
    const std::string path = on_path(name);
    if (path.empty()) continue;
    ++peers;
    print_row((name + " " + arg + " (peer start-up)").c_str(), run_process({path, arg}, std::max(1, runs / 2), log));
  }
  if (peers == 0) std::puts("peers: none installed on this machine (looked for pcl_icp, pcl_generalized_icp, small_gicp_benchmark, open3d on PATH)");
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return status == 0 ? 0 : 1;
}
