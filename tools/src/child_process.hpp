// Starting another `aimbot` (or any program) as a child process whose
// standard output and error go to a log file: sweeps run their seeds this
// way, and `emulate` its robot program.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace aimbot::tools {

// args[0] is the program's path. Throws std::runtime_error
// "<who>: cannot start <program>: <reason>".
pid_t spawn_logged(const std::vector<std::string>& args, const std::string& log_path, const std::string& who);

}  // namespace aimbot::tools
