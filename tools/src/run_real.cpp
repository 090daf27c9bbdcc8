#include "run_real.hpp"

#include <cstdio>
#include <optional>

#include "aimbot/hal/recorder.hpp"

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/stack/exploration/explorer.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "progress.hpp"
#include "ros2_link.hpp"
#include "run_outputs.hpp"

namespace aimbot::tools {
namespace {

using WallClock = std::chrono::steady_clock;

// What the robot knows of how its task went: no truth is needed for these.
void score_task(const stack::robot::RobotProgram& program, bool completed, eval::MetricsReport& r, std::string& summary) {
  r.set("task_completed", completed ? 1.0 : 0.0);
  const stack::robot::Mission* m = program.mission();
  if (!m) return;
  r.set("mission_completed", m->phase() == stack::robot::MissionPhase::kDone ? 1.0 : 0.0);
  const stack::robot::ExplorationRecord e = m->exploration();
  r.set("exploration_stopped_by_budget", e.status == stack::exploration::ExplorationStatus::kTimeBudget ? 1.0 : 0.0);
  r.set("frontiers_left_unexplored", static_cast<double>(e.left_unexplored.size()));
  r.set("frontier_goals_issued", static_cast<double>(e.goals_issued.size()));
  if (e.started_s >= 0.0 && e.ended_s >= e.started_s) r.set("exploration_time_s", e.ended_s - e.started_s);
  summary += std::string("mission: ") + stack::robot::to_string(m->phase()) + "\n";
  if (!m->failure().empty()) summary += "failure: " + m->failure() + "\n";
  summary += std::string("exploration: ") + stack::exploration::to_string(e.status) + ": " + e.stop_reason + "\n";
}

}  // namespace

eval::MetricsReport run_real(const Scenario& sc, const RunOptions& opt, const hal::RobotDescription& robot, BackendHandle& h,
                             WallClock::time_point wall_start) {
  stack::robot::RobotConfig cfg = sc.robot;
  cfg.scans.folder = opt.out_dir + "/scans";
  hal::real::RealBackend& real = *h.real;
  std::optional<hal::Recorder> recorder;
  if (opt.record) recorder.emplace(opt.out_dir + "/robot.bag", real.interfaces());
  stack::robot::RobotProgram program(recorder ? recorder->interfaces() : real.interfaces(), robot, cfg);
  ProgressDisplay progress(stderr, ProgressDisplay::detect(stderr, opt.quiet));
  const double t0_s = real.now();
  const std::unique_ptr<Ros2Link> ros2 = Ros2Link::start(sc, robot, Ros2Link::wall_offset_s(t0_s));  // monotonic clock to ROS time
  double shown_s = -1.0;
  bool done = false;
  while (true) {
    if (sc.mission.enabled && !program.mission()) program.start_mission(sc.mission.options);
    if (sc.mission.enabled) done = program.mission()->finished();
    if (done || real.now() - t0_s > sc.duration_s) break;
    if (!real.advance()) break;  // SIGINT or SIGTERM
    program.tick();
    if (ros2) ros2->tick(program, real.now());
    if (progress.shown() && real.now() - shown_s >= 0.25) {
      shown_s = real.now();
      ProgressState ps = describe_progress(program, nullptr);
      ps.sim_s = real.now() - t0_s;  // the robot's time is the wall's
      ps.wall_s = ps.sim_s;
      progress.update(ps);
    }
  }
  progress.finish();
  if (hal::DriveBase* drive = real.interfaces().drive) drive->command({});
  program.finish();
  if (recorder) recorder->close();  // InputError when the bag could not be written

  RunRecord rec;
  rec.name = sc.name;
  rec.out_dir = opt.out_dir;
  rec.sim_time_s = real.now() - t0_s;
  rec.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  rec.task_completed = done;
  eval::MetricsReport report;
  report.scenario = rec.name;
  report.set("run_wall_s", rec.wall_s);
  score_own_slam(rec, program, report);
  report.set("mission_time_s", rec.sim_time_s);
  report.set("stopped_by_signal", stop_requested() ? 1.0 : 0.0);
  std::string summary;
  score_task(program, done, report, summary);
  for (const auto& [name, value] : real.health()) report.set(name, value);
  for (const std::string& e : real.errors()) summary += "device " + e + "\n";
  io::write_file_atomic(opt.out_dir + "/task.txt", summary);
  // The scenario's criteria need the truth (its judge applies them); the
  // robot passes when its task ended as it should, on its own.
  Scenario own = sc;
  own.criteria = {{"task_completed", "==", 1.0}};
  if (sc.mission.enabled) own.criteria.push_back({"mission_completed", "==", 1.0});
  return finish_report(own, rec, report);
}

}  // namespace aimbot::tools
