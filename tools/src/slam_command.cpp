#include "slam_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <nlohmann/json.hpp>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/stack/graph_slam.hpp"
#include "aimbot/stack/mapping_pipeline.hpp"

namespace aimbot::tools {
namespace {

// The process's resident and peak resident memory (MB) from /proc (Linux);
// 0 where unavailable. Read after the first scan, every 1000 scans and after
// the last, so how memory grows with the log is measured, not guessed from
// the peak alone.
double proc_status_mb(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0.0;
  char line[256];
  double kb = 0.0;
  const std::size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, n) == 0) kb = std::atof(line + n);
  std::fclose(f);
  return kb / 1024.0;
}

}  // namespace

int slam_command(const SlamCommandOptions& o) {
  // Options first: a typo must not cost a minute of log reading.
  if (o.front_end != "graph" && o.front_end != "pipeline")
    throw InputError("command line: --front-end must be 'graph' or 'pipeline'");
  io::make_output_dir(o.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  hal::ReplayBackend replay = hal::ReplayBackend::open(o.log_path);
  const hal::RobotInterfaces robot = replay.interfaces();
  // A robot's own recording (hal/recorder.hpp) has wheel ticks and mounts
  // this command does not know: the robot program replays it.
  if (!robot.laser || !robot.odometry)
    throw input_error(o.log_path, "", "a robot recording (no integrated odometry): replay it with `aimbot run` on a scenario with backend: replay");
  const auto t1 = std::chrono::steady_clock::now();

  // The benchmark logs give the laser's pose as the robot's: mount at origin.
  const hal::Pose2 T_base_laser{};
  stack::GraphSlamOptions options;
  options.loop_closure = o.loop_closure;
  options.global_loop_closure = o.global_loop_closure;
  std::unique_ptr<stack::GraphSlam> graph;
  std::unique_ptr<stack::MappingPipeline> pipeline;
  if (o.front_end == "pipeline") {
    stack::MappingPipelineOptions po;
    po.use_odometry = o.use_odometry;
    po.use_imu = false;  // the logs have none
    po.slam.loop_closure = o.loop_closure;
    pipeline = std::make_unique<stack::MappingPipeline>(T_base_laser, po);
  } else {
    graph = std::make_unique<stack::GraphSlam>(options);
  }
  // The stack sees the log only through the replay backend's HAL roles.
  // Each scan's processing is timed: the robot program runs this live, so
  // the worst scan matters as much as the total.
  std::vector<double> scan_ms;
  nlohmann::ordered_json rss_by_scans = nlohmann::ordered_json::array();
  while (replay.advance()) {
    const std::optional<hal::LaserScan> scan = robot.laser->take_scan();
    if (!scan) continue;
    const std::optional<hal::Pose2> odom = o.use_odometry ? robot.odometry->pose() : std::nullopt;
    const auto s0 = std::chrono::steady_clock::now();
    if (pipeline) {
      if (odom) pipeline->add_odometry(*odom, robot.clock->now());
      pipeline->add_scan(*scan);
    } else {
      graph->add_scan(*scan, T_base_laser, odom);
    }
    scan_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count());
    if (scan_ms.size() == 1 || scan_ms.size() % 1000 == 0) rss_by_scans.push_back({scan_ms.size(), proc_status_mb("VmRSS:")});
  }
  if (scan_ms.size() % 1000 != 0) rss_by_scans.push_back({scan_ms.size(), proc_status_mb("VmRSS:")});
  const auto t_finish = std::chrono::steady_clock::now();
  if (pipeline) pipeline->finish();
  else graph->finish();
  const stack::GraphSlam& slam = pipeline ? pipeline->slam() : *graph;
  const auto t2 = std::chrono::steady_clock::now();

  const auto& st = slam.stats();
  // A log with no scan the SLAM could use (empty, one-beam scans, all ranges
  // NaN) has no map to write: that is the log's fault, said as such.
  const std::vector<hal::StampedPose> trajectory = slam.trajectory();
  const hal::OccupancyGrid map = slam.map();
  if (trajectory.empty() || map.width == 0 || map.height == 0)
    throw input_error(o.log_path, "", "no usable laser scan (" + std::to_string(st.scans) + " scans read, " +
                                          std::to_string(st.skipped_scans) + " skipped): nothing to map");
  io::write_tum(o.out_dir + "/trajectory.tum", trajectory);
  io::write_map(map, o.out_dir + "/map.yaml");
  const double mapped_m2 = static_cast<double>(std::count_if(map.cells.begin(), map.cells.end(), [](auto c) { return c >= 0; })) *
                           map.resolution_m * map.resolution_m;
  std::vector<double> sorted_ms = scan_ms;
  std::sort(sorted_ms.begin(), sorted_ms.end());
  const auto quantile_ms = [&](double q) {
    return sorted_ms.empty() ? 0.0 : sorted_ms[std::min(sorted_ms.size() - 1, static_cast<std::size_t>(q * sorted_ms.size()))];
  };
  const std::size_t worst_scan = static_cast<std::size_t>(std::max_element(scan_ms.begin(), scan_ms.end()) - scan_ms.begin());
  const double read_s = std::chrono::duration<double>(t1 - t0).count();
  const double slam_s = std::chrono::duration<double>(t2 - t1).count();
  const double span_s = replay.span_s();
  const nlohmann::ordered_json timing = {
      {"log", o.log_path}, {"scans", st.scans}, {"skipped_scans", st.skipped_scans}, {"keyframes", st.keyframes},
      {"submaps", st.submaps}, {"local_fallbacks", st.local_fallbacks}, {"loop_searches", st.loop_searches},
      {"loop_closures", st.loop_closures}, {"global_searches", st.global_searches}, {"global_matches", st.global_matches},
      {"global_closures", st.global_closures}, {"global_search_s", st.global_search_s}, {"optimizations", st.optimizations}, {"optimize_iterations", st.optimize_iterations},
      {"lost_events", st.lost_events}, {"lost_scans", st.lost_scans}, {"relocalizations", st.relocalizations},
      {"relocalize_s", st.relocalize_s},
      {"scan_graph_edges", st.scan_graph.sequential_edges + st.scan_graph.loop_edges},
      {"scan_graph_loop_edges", st.scan_graph.loop_edges}, {"scan_graph_rejected", st.scan_graph.rejected},
      {"scan_graph_unmatched", st.scan_graph.unmatched}, {"scan_graph_s", st.scan_graph.seconds},
      {"field_build_s", st.field_build_s}, {"local_match_s", st.local_match_s}, {"loop_search_s", st.loop_search_s},
      {"optimize_s", st.optimize_s}, {"submap_mb", static_cast<double>(slam.submap_bytes()) / 1048576.0}, {"read_s", read_s},
      {"slam_s", slam_s}, {"finish_s", std::chrono::duration<double>(t2 - t_finish).count()}, {"log_span_s", span_s},
      {"real_time_factor", slam_s > 0 ? span_s / slam_s : 0.0}, {"scan_ms_median", quantile_ms(0.5)},
      {"scan_ms_p99", quantile_ms(0.99)}, {"scan_ms_max", sorted_ms.empty() ? 0.0 : sorted_ms.back()},
      {"worst_scan_index", worst_scan}, {"mapped_area_m2", mapped_m2}, {"rss_mb_at_scans", rss_by_scans},
      {"peak_rss_mb", proc_status_mb("VmHWM:")}};
  // nlohmann escapes a `"` in the log's path; invalid UTF-8 becomes U+FFFD.
  const std::string json = timing.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  io::write_file_atomic(o.out_dir + "/timing.json", json + "\n");
  std::printf("%s\n", json.c_str());
  return 0;
}

}  // namespace aimbot::tools
