// Resuming a killed mission run (`aimbot run SCENARIO --out DIR --resume`):
// the robot's and the judge's checkpoints in DIR/checkpoint that belong
// together, and the judge's state to record beside each new robot one.
#pragma once

#include <optional>
#include <string>

#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "mission_timeline.hpp"
#include "observer.hpp"
#include "run_checkpoint.hpp"
#include "scan_session.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

struct Resume {
  stack::robot::RobotCheckpoint robot;
  JudgeCheckpoint judge;
};

inline std::string checkpoint_dir(const std::string& out_dir) { return out_dir + "/checkpoint"; }

// The matching pair; nullopt when DIR has none yet (the run was killed
// before its tour began: the mission starts again). Scans the robot saved
// after the checkpoint (their shots are taken again) are moved, not lost,
// to DIR/scans_after_checkpoint. InputError for a checkpoint of another
// scenario, world or seed, or a malformed one.
std::optional<Resume> load_resume(const Scenario& sc, std::uint64_t seed, const std::string& out_dir);

// What the judge knows now, under the robot's newest checkpoint's sequence.
JudgeCheckpoint judge_state(const Scenario& sc, std::uint64_t seed, const sim::Simulator& sim, const stack::robot::RobotProgram& program,
                            const Observer& obs, const MissionTimeline& timeline, const ScanScoring* scoring,
                            const JudgeCheckpoint* resumed, double wall_s);

}  // namespace aimbot::tools
