#include "sweep_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/sim/world_generator.hpp"
#include "child_process.hpp"
#include "scenario.hpp"

extern char** environ;

namespace aimbot::tools {
namespace fs = std::filesystem;

std::vector<std::uint64_t> parse_number_list(const std::string& text, const std::string& flag) {
  const auto bad = [&] { return InputError("command line: " + flag + ": expected numbers like 1-20 or 1,4,9-12: '" + text + "'"); };
  const auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 15 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) throw bad();
    return static_cast<std::uint64_t>(std::stoull(s));
  };
  std::vector<std::uint64_t> out;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto dash = part.find('-');
    const std::uint64_t a = number(part.substr(0, dash)), b = dash == std::string::npos ? a : number(part.substr(dash + 1));
    if (b < a || b - a >= 10000 || out.size() + (b - a) >= 10000) throw bad();
    for (std::uint64_t n = a; n <= b; ++n) out.push_back(n);
  }
  if (out.empty() || text.back() == ',') throw bad();
  return out;
}

namespace {

struct Job {
  SweepRun run;
  std::vector<std::string> args;
  std::chrono::steady_clock::time_point started;
};

// The child writes its standard output and error to the run's log.
pid_t spawn(const Job& job) { return spawn_logged(job.args, job.run.log, "sweep"); }

std::vector<Job> make_jobs(const SweepOptions& o) {
  std::vector<Job> jobs;
  const std::vector<std::uint64_t> worlds = o.worlds.empty() ? std::vector<std::uint64_t>{0} : o.worlds;
  for (const std::uint64_t w : worlds) {
    std::vector<std::string> world_args;
    std::string prefix;
    if (!o.worlds.empty()) {
      const sim::GeneratedWorld g = sim::generate_world(sim::WorldGeneratorParams{}, w);
      const std::string sdf = o.out_dir + "/world_" + std::to_string(w) + ".sdf";
      io::write_file_atomic(sdf, g.sdf);
      world_args = {"--world", sdf, "--start", std::to_string(g.start_x_m), std::to_string(g.start_y_m),
                    std::to_string(g.start_yaw_rad * 180.0 / M_PI)};
      prefix = "world " + std::to_string(w);
    }
    const std::vector<std::optional<std::uint64_t>> seeds = o.seeds.empty()
        ? std::vector<std::optional<std::uint64_t>>{std::nullopt}
        : std::vector<std::optional<std::uint64_t>>(o.seeds.begin(), o.seeds.end());
    for (const auto& s : seeds) {
      Job j;
      const std::string seed = s ? "seed " + std::to_string(*s) : "";
      j.run.label = prefix.empty() ? (s ? seed : "scenario seed") : prefix + (s ? " " + seed : "");
      std::string name = j.run.label;
      std::replace(name.begin(), name.end(), ' ', '_');
      j.run.dir = o.out_dir + "/" + name;
      j.run.log = j.run.dir + ".log";
      j.args = {o.exe, "run", o.scenario_path, "--out", j.run.dir, "--quiet"};
      if (s) j.args.insert(j.args.end(), {"--seed", std::to_string(*s)});
      j.args.insert(j.args.end(), world_args.begin(), world_args.end());
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

void finish_run(SweepRun& run, int wait_status) {
  run.exit_status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  try {
    run.report = eval::read_metrics_json(run.dir + "/metrics.json").report;
    run.has_metrics = true;
  } catch (const std::exception&) {
    run.has_metrics = false;  // a run that died before scoring: its log says why
  }
}

void write_csv(const std::string& path, const std::vector<SweepRun>& runs) {
  std::vector<std::string> names;
  for (const auto& r : runs)
    for (const auto& [k, v] : r.report.metrics)
      if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
  std::ostringstream f;
  f << "run,exit_status,passed";
  for (const auto& n : names) f << ',' << n;
  f << '\n';
  for (const auto& r : runs) {
    f << r.label << ',' << r.exit_status << ',' << (r.passed() ? 1 : 0);
    for (const auto& n : names) {
      f << ',';
      if (const auto v = r.report.get(n)) f << *v;
    }
    f << '\n';
  }
  io::write_file_atomic(path, f.str());
}

}  // namespace

int sweep_command(const SweepOptions& o) {
  const Scenario sc = load_scenario(o.scenario_path);  // bad input stops here, before any run
  if (o.jobs < 1 || o.jobs > 64) throw InputError("command line: --jobs must be in [1, 64]");
  io::make_output_dir(o.out_dir);
  std::vector<Job> jobs = make_jobs(o);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  std::printf("sweep %s: %zu runs, %d at a time, in %s\n", sc.name.c_str(), jobs.size(), o.jobs, o.out_dir.c_str());
  std::fflush(stdout);
  while (done < jobs.size()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < o.jobs) {
      jobs[next].started = std::chrono::steady_clock::now();
      running[spawn(jobs[next])] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("sweep: waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    Job& j = jobs[it->second];
    running.erase(it);
    finish_run(j.run, status);
    ++done;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - j.started).count();
    std::printf("  [%zu/%zu] %s: %s (exit %d, %.0f s wall)\n", done, jobs.size(), j.run.label.c_str(), j.run.passed() ? "passed" : "FAILED",
                j.run.exit_status, wall_s);
    std::fflush(stdout);
  }
  std::vector<SweepRun> runs;
  for (auto& j : jobs) runs.push_back(std::move(j.run));
  const std::string summary = summarize_sweep(sc.name, runs);
  std::fputs(summary.c_str(), stdout);
  io::write_file_atomic(o.out_dir + "/sweep.txt", summary);
  write_csv(o.out_dir + "/sweep.csv", runs);
  return std::all_of(runs.begin(), runs.end(), [](const SweepRun& r) { return r.passed(); }) ? 0 : 1;
}

}  // namespace aimbot::tools
