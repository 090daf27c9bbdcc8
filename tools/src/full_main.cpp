// `aimbot-full`: every command of `aimbot`, for the commands the small
// `aimbot` process hands on (main.cpp; cli.hpp says which). It links the whole
// system, so its start-up is the dynamic loader's work on every library
// behind it; users run `aimbot`, which starts this only when needed. Exit
// status as cli.hpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/printable.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/world_generator.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "emulate_command.hpp"
#include "compare_pose_command.hpp"
#include "plan_command.hpp"
#include "reconstruct_command.hpp"
#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/eval/report.hpp"
#include "register_command.hpp"
#include "run_scenario.hpp"
#include "slam_command.hpp"
#include "slam_eval_command.hpp"
#include "sweep_command.hpp"

namespace {

using aimbot::InputError;
using aimbot::tools::Args;
using aimbot::tools::parse_args;
namespace fs = std::filesystem;

// Bounds of a pose on the command line (see Args::bounded).
constexpr double kMaxPositionM = 1e6;
constexpr double kMaxAngleDeg = 3600.0;

std::uint64_t parse_seed(const Args& a) {
  const double s = a.number("--seed", 1);
  if (s < 0 || s != std::floor(s) || s > 9.0e15) throw InputError("command line: --seed must be a whole number >= 0");
  return static_cast<std::uint64_t>(s);
}

int cmd_run(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2,
                            {{"--out", 1}, {"--seed", 1}, {"--quiet", 0}, {"--world", 1}, {"--start", 3}, {"--resume", 0}, {"--backend", 1}, {"--devices", 1}, {"--record", 0}, {"--ros2-domain", 1}});
  if (a.positional.size() != 1) throw InputError("command line: run takes one SCENARIO.yaml");
  aimbot::tools::Scenario sc = aimbot::tools::load_scenario(a.positional[0]);
  // The same scenario on another backend: `--backend real --devices ROBOT.yaml`.
  if (a.flag("--backend")) {
    const std::string name = a.need("--backend");
    if (!aimbot::hal::parse_backend(name, &sc.backend)) throw InputError("command line: --backend: unknown backend '" + name + "' (sim, replay, real)");
    if (sc.backend == aimbot::hal::BackendKind::kReplay) throw InputError("command line: --backend replay: give the log in the scenario (backend: replay, log: FILE)");
    aimbot::tools::check_backend_fits(sc);
  }
  if (a.flag("--devices")) {
    if (sc.backend != aimbot::hal::BackendKind::kReal) throw InputError("command line: --devices goes with the real backend (--backend real)");
    sc.devices = aimbot::hal::real::load_real_devices(a.need("--devices"));
  }
  // Another world for the same task (a sweep over generated worlds): its
  // start pose comes with it.
  if (a.flag("--world") != nullptr) {
    const auto* start = a.flag("--start");
    if (!start) throw InputError("command line: --world needs --start X Y YAW_DEG");
    sc.world_path = a.need("--world");
    sc.start = {Args::bounded((*start)[0], "--start X", kMaxPositionM), Args::bounded((*start)[1], "--start Y", kMaxPositionM),
                Args::bounded((*start)[2], "--start YAW_DEG", kMaxAngleDeg) * M_PI / 180.0};
  } else if (a.flag("--start")) {
    throw InputError("command line: --start goes with --world");
  }
  // On a ROS 2 network (ros2_link.hpp), as the scenario's `ros2:` block with enabled: true.
  if (a.flag("--ros2-domain")) {
    const double d = a.number("--ros2-domain", 0);
    if (d != std::floor(d) || d < 0 || d > 232) throw InputError("command line: --ros2-domain must be a whole number from 0 to 232");
    aimbot::tools::enable_ros2(sc, static_cast<int>(d));
  }
  aimbot::tools::RunOptions opt;
  opt.out_dir = a.need("--out");
  if (a.flag("--seed")) opt.seed = parse_seed(a);
  opt.quiet = a.flag("--quiet") != nullptr;
  opt.resume = a.flag("--resume") != nullptr;
  opt.record = a.flag("--record") != nullptr;
  const auto report = aimbot::tools::run_scenario(sc, opt);
  std::printf("scenario %s: %s\n", sc.name.c_str(), report.passed() ? "PASSED" : "FAILED");
  for (const auto& [k, v] : report.metrics) std::printf("  %-24s %.6g\n", k.c_str(), v);
  for (const auto& c : report.criteria)
    std::printf("  [%s] %s %s %g (value %g)\n", c.passed ? "pass" : "FAIL", c.metric.c_str(), c.op.c_str(), c.threshold, c.value);
  std::printf("report: %s\n", (fs::path(opt.out_dir) / "report.html").string().c_str());
  return report.passed() ? 0 : 1;
}

int cmd_sweep(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--seeds", 1}, {"--worlds", 1}, {"--jobs", 1}});
  if (a.positional.size() != 1) throw InputError("command line: sweep takes one SCENARIO.yaml");
  aimbot::tools::SweepOptions o;
  o.scenario_path = a.positional[0];
  o.out_dir = a.need("--out");
  if (a.flag("--seeds")) o.seeds = aimbot::tools::parse_number_list(a.need("--seeds"), "--seeds");
  if (a.flag("--worlds")) o.worlds = aimbot::tools::parse_number_list(a.need("--worlds"), "--worlds");
  const double jobs = a.number("--jobs", 1);
  if (jobs != std::floor(jobs)) throw InputError("command line: --jobs must be a whole number");
  o.jobs = static_cast<int>(std::clamp(jobs, 0.0, 1000.0));
  o.exe = fs::read_symlink("/proc/self/exe").string();
  return aimbot::tools::sweep_command(o);
}

int cmd_sense(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--pose", 3}, {"--out", 1}, {"--pan", 1}, {"--tilt", 1}, {"--seed", 1}});
  if (a.positional.size() != 1) throw InputError("command line: sense takes one WORLD.sdf");
  const auto* pose = a.flag("--pose");
  if (!pose) throw InputError("command line: missing --pose X Y YAW_DEG");
  aimbot::tools::SenseOptions o;
  o.world_path = a.positional[0];
  o.out_dir = a.need("--out");
  o.x_m = Args::bounded((*pose)[0], "--pose X", kMaxPositionM);
  o.y_m = Args::bounded((*pose)[1], "--pose Y", kMaxPositionM);
  o.yaw_deg = Args::bounded((*pose)[2], "--pose YAW_DEG", kMaxAngleDeg);
  o.pan_deg = a.flag("--pan") ? Args::bounded(a.need("--pan"), "--pan", kMaxAngleDeg) : 0.0;
  o.tilt_deg = a.flag("--tilt") ? Args::bounded(a.need("--tilt"), "--tilt", kMaxAngleDeg) : 0.0;
  o.seed = parse_seed(a);
  aimbot::tools::sense(o);
  return 0;
}

int cmd_slam(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--no-odometry", 0}, {"--no-loop-closure", 0}, {"--no-global-loops", 0}, {"--front-end", 1}});
  if (a.positional.size() != 1) throw InputError("command line: slam takes one LOG (ROS 1 bag or CARMEN log)");
  aimbot::tools::SlamCommandOptions o;
  o.log_path = a.positional[0];
  o.out_dir = a.need("--out");
  o.use_odometry = a.flag("--no-odometry") == nullptr;
  o.loop_closure = a.flag("--no-loop-closure") == nullptr;
  o.global_loop_closure = a.flag("--no-global-loops") == nullptr;
  if (a.flag("--front-end")) o.front_end = a.need("--front-end");
  return aimbot::tools::slam_command(o);
}

int cmd_slam_eval(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--min-span-s", 1}, {"--max-span-s", 1}});
  if (a.positional.size() != 2) throw InputError("command line: slam-eval takes TRAJECTORY.tum RELATIONS");
  aimbot::tools::SlamEvalSpan span;
  if (a.flag("--min-span-s")) span.min_s = Args::bounded(a.need("--min-span-s"), "--min-span-s", 1e9);
  if (a.flag("--max-span-s")) span.max_s = Args::bounded(a.need("--max-span-s"), "--max-span-s", 1e9);
  if (span.min_s < 0.0 || span.max_s < span.min_s)
    throw InputError("command line: want 0 <= --min-span-s <= --max-span-s (seconds between a relation's stamps)");
  return aimbot::tools::slam_eval_command(a.positional[0], a.positional[1], span);
}

int cmd_reconstruct(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--config", 1}, {"--method", 1}, {"--target", 1}, {"--no-refine", 0}, {"--no-colour", 0}});
  if (a.positional.size() != 1) throw InputError("command line: reconstruct takes one SCANS_DIR");
  aimbot::tools::ReconstructCommandOptions o;
  o.scans_dir = a.positional[0];
  o.out_dir = a.need("--out");
  if (a.flag("--config")) o.config_path = a.need("--config");
  if (a.flag("--method")) o.method = a.need("--method");
  if (a.flag("--target")) o.target = a.need("--target");
  o.no_refine = a.flag("--no-refine") != nullptr;
  o.no_colour = a.flag("--no-colour") != nullptr;
  return aimbot::tools::reconstruct_command(o);
}

int cmd_plan(int argc, char** argv) {
  const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--config", 1}, {"--start", 2}});
  if (a.positional.size() != 1) throw InputError("command line: plan takes one MAP.yaml");
  aimbot::tools::PlanCommandOptions o;
  o.map_path = a.positional[0];
  o.out_dir = a.need("--out");
  if (a.flag("--config")) o.config_path = a.need("--config");
  if (const auto* s = a.flag("--start")) o.start_m = Eigen::Vector2d(Args::parse((*s)[0], "--start"), Args::parse((*s)[1], "--start"));
  return aimbot::tools::plan_command(o);
}

int cmd_world(int argc, char** argv) {
  if (argc < 3) throw InputError("command line: world needs 'export' or 'generate'");
  const std::string sub = argv[2];
  if (sub == "export") {
    const Args a = parse_args(argc, argv, 3, {{"--out", 1}, {"--resolution", 1}, {"--spacing", 1}});
    if (a.positional.size() != 1) throw InputError("command line: world export takes one WORLD.sdf");
    const double res = a.number("--resolution", 0.05), spacing = a.number("--spacing", 0.02);
    if (!(res >= 0.005 && res <= 1.0)) throw InputError("command line: --resolution must be in [0.005, 1] m");
    if (!(spacing >= 0.002 && spacing <= 1.0)) throw InputError("command line: --spacing must be in [0.002, 1] m");
    aimbot::tools::export_world(a.positional[0], a.need("--out"), res, spacing);
    return 0;
  }
  if (sub == "generate") {
    const Args a = parse_args(argc, argv, 3, {{"--out", 1}, {"--seed", 1}});
    const std::string out = a.need("--out");
    const std::string sdf = aimbot::sim::generate_world_sdf(aimbot::sim::WorldGeneratorParams{}, parse_seed(a));
    aimbot::io::write_file_atomic(out, sdf);  // a full disk is an error, not "wrote"
    std::printf("wrote %s\n", out.c_str());
    return 0;
  }
  throw InputError("command line: unknown world subcommand '" + sub + "'");
}

}  // namespace

int main(int argc, char** argv) {
  if (const std::optional<int> answered = aimbot::tools::answer_without_work(argc, argv, AIMBOT_VERSION)) return *answered;
  const std::string cmd = argv[1];
  return aimbot::tools::run_guarded([&]() -> int {
    if (cmd == "run") return cmd_run(argc, argv);
    if (cmd == "sweep") return cmd_sweep(argc, argv);
    if (cmd == "emulate") {
      const Args a = parse_args(argc, argv, 2, {{"--out", 1}, {"--quiet", 0}});
      if (a.positional.size() != 1) throw InputError("command line: emulate takes one SCENARIO.yaml");
      return aimbot::tools::emulate_command(a.positional[0], a.need("--out"), a.flag("--quiet") != nullptr);
    }
    if (cmd == "sense") return cmd_sense(argc, argv);
    if (cmd == "world") return cmd_world(argc, argv);
    if (cmd == "slam") return cmd_slam(argc, argv);
    if (cmd == "slam-eval") return cmd_slam_eval(argc, argv);
    if (cmd == "plan") return cmd_plan(argc, argv);
    if (cmd == "reconstruct") return cmd_reconstruct(argc, argv);
    if (cmd == "register") return aimbot::tools::register_command(aimbot::tools::parse_register_args(argc, argv));
    if (cmd == "report") {
      if (argc != 3) throw InputError("command line: report takes one RUN_DIR");
      const std::string dir = argv[2];
      const aimbot::eval::SavedMetrics saved = aimbot::eval::read_metrics_json(dir + "/metrics.json");
      aimbot::eval::write_report_html(dir + "/report.html", saved.report, saved.images, "AIMBot scenario: " + saved.report.scenario);
      std::printf("report: %s/report.html\n", dir.c_str());
      return saved.report.passed() ? 0 : 1;
    }
    if (cmd == "compare-pose") {
      if (argc != 3) throw InputError("command line: compare-pose takes one SCENARIO.yaml");
      return aimbot::tools::compare_pose_command(argv[2]);
    }
    std::fprintf(stderr, "aimbot: error: unknown command '%s' (see aimbot --help)\n", cmd.c_str());
    return 2;
  });
}
