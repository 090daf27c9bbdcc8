// The shared command-line pieces (cli.hpp). The usage text lives here, not in
// either program's main, so `aimbot COMMAND --help` answers from the small
// process for every command, including those the full program runs.
#include "cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/printable.hpp"

namespace aimbot::tools {

namespace {

const char* kUsage =
    "usage:\n"
    "  aimbot run SCENARIO.yaml --out DIR [--seed N] [--world WORLD.sdf --start X Y YAW_DEG] [--quiet] [--resume] [--record]\n"
    "                                       [--ros2-domain N]\n"
    "                                       (--resume: a killed mission goes on from DIR's checkpoint;\n"
    "                                        --record: what the robot took and sent, to DIR/robot.bag;\n"
    "                                        --ros2-domain: scan, odom, tf, map on ROS 2 in DDS domain N)\n"
    "  aimbot run SCENARIO.yaml --backend real [--devices ROBOT.yaml] --out DIR   (the robot's own devices)\n"
    "  aimbot emulate SCENARIO.yaml --out DIR   (a real-backend scenario on the simulated robot's emulated devices)\n"
    "  aimbot sweep SCENARIO.yaml --out DIR [--seeds 1-20] [--worlds 1-5] [--jobs N]   (worlds: generator seeds)\n"
    "  aimbot report RUN_DIR                (report.html again from RUN_DIR/metrics.json and its images)\n"
    "  aimbot sense WORLD.sdf --pose X Y YAW_DEG --out DIR [--pan DEG] [--tilt DEG] [--seed N]\n"
    "  aimbot world export WORLD.sdf --out DIR [--resolution M] [--spacing M]\n"
    "  aimbot world generate --seed N --out FILE.sdf\n"
    "  aimbot slam LOG.bag|LOG.clf --out DIR [--front-end graph|pipeline] [--no-odometry] [--no-loop-closure] [--no-global-loops]\n"
    "  aimbot slam-eval TRAJECTORY.tum RELATIONS [--min-span-s S] [--max-span-s S]\n"
    "  aimbot compare-pose SCENARIO.yaml\n"
    "  aimbot plan MAP.yaml --out DIR [--config PLAN.yaml] [--start X Y]\n"
    "  aimbot reconstruct SCANS_DIR --out DIR [--config RECON.yaml] [--method fast|color_icp|gicp] [--target model|previous] [--no-refine] [--no-colour]\n"
    "  aimbot register SOURCE.ply|pcd TARGET.ply|pcd --out FILE [--init FILE] [--method fast|color_icp|gicp] [--voxel M] [--max-distance M] [--colour-weight W]\n";

}  // namespace

const std::vector<std::string>* Args::flag(const std::string& name) const {
  for (const auto& f : flags)
    if (f.first == name) return &f.second;
  return nullptr;
}

std::string Args::need(const std::string& name) const {
  const auto* v = flag(name);
  if (!v || v->empty()) throw InputError("command line: missing " + name);
  return v->front();
}

double Args::number(const std::string& name, double fallback) const {
  const auto* v = flag(name);
  if (!v) return fallback;
  return parse((*v)[0], name);
}

// A number beyond `limit` (1e20 m, a yaw of 1e300 degrees) is finite but
// meaningless in single-precision geometry: refused here rather than deep in
// the ray tracer.
double Args::bounded(const std::string& s, const std::string& name, double limit) {
  const double x = parse(s, name);
  if (std::abs(x) > limit)
    throw InputError("command line: " + name + ": " + s + " is beyond +-" + std::to_string(static_cast<long>(limit)));
  return x;
}

double Args::parse(const std::string& s, const std::string& name) {
  try {
    std::size_t used = 0;
    const double x = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(x)) throw std::invalid_argument(s);
    return x;
  } catch (const std::exception&) {
    throw InputError("command line: " + name + ": not a number: '" + s + "'");
  }
}

Args parse_args(int argc, char** argv, int first, const std::vector<std::pair<std::string, int>>& known) {
  Args a;
  for (int i = first; i < argc; ++i) {
    const std::string s = argv[i];
    if (s.rfind("--", 0) == 0) {
      auto it = std::find_if(known.begin(), known.end(), [&](const auto& k) { return k.first == s; });
      if (it == known.end()) throw InputError("command line: unknown option " + s);
      std::vector<std::string> values;
      for (int k = 0; k < it->second; ++k) {
        if (i + 1 >= argc) throw InputError("command line: " + s + " needs " + std::to_string(it->second) + " value(s)");
        values.push_back(argv[++i]);
      }
      a.flags.emplace_back(s, values);
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

const char* usage_text() { return kUsage; }

std::string command_usage(const std::string& command) {
  const std::string usage = kUsage, prefix = "  aimbot " + command + " ";
  std::string lines;
  for (std::size_t at = 0; (at = usage.find(prefix, at)) != std::string::npos; at += prefix.size())
    lines += usage.substr(at, usage.find('\n', at) - at + 1);
  return lines.empty() ? "" : "usage:\n" + lines;
}

int run_guarded(const std::function<int()>& body) {
  namespace fs = std::filesystem;
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "aimbot: error: %s\n", printable(e.what()).c_str());
    return 2;
  } catch (const fs::filesystem_error& e) {
    // A path the user gave that the system refuses (below a file, a symlink
    // loop, no permission, a full disk): bad input, not a defect of ours.
    std::fprintf(stderr, "aimbot: error: %s: %s\n", printable(e.path1().string()).c_str(), printable(e.code().message()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aimbot: internal error: %s\n", printable(e.what()).c_str());
    return 3;
  }
}

std::optional<int> answer_without_work(int argc, char** argv, const char* version) {
  if (argc < 2) {
    std::fputs("aimbot: error: missing command (see aimbot --help)\n", stderr);
    return 2;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(usage_text(), stdout);
    return 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("aimbot %s\n", version);
    return 0;
  }
  // `aimbot COMMAND --help`: that command's usage lines; for what is no
  // command, the caller's own error.
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      const std::string lines = command_usage(argv[1]);
      if (lines.empty()) break;
      std::fputs(lines.c_str(), stdout);
      return 0;
    }
  return std::nullopt;
}

}  // namespace aimbot::tools
