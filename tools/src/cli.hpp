// What both of the `aimbot` command's programs share (issue 15, start-up):
// the command-line parser, the usage text and the exit-status convention.
// `aimbot` (main.cpp) is the process a user starts; it runs the commands
// whose libraries are light (`--version`, `--help`, `register`) itself and
// hands every other command to `aimbot-full` (full_main.cpp), next to it,
// which links the simulator, the robot program, PCL, OMPL, OpenCV and DDS.
//
// Exit status: 0 success, 1 a result refused or a criterion failed, 2 bad
// input (one line on stderr naming the file and key), 3 an internal error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aimbot::tools {

// Parsed flags and positional arguments of one command.
struct Args {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::vector<std::string>>> flags;

  // The values of `name` (nullptr when absent).
  const std::vector<std::string>* flag(const std::string& name) const;
  // The first value of `name`; throws InputError "missing NAME" when absent.
  std::string need(const std::string& name) const;
  // `name`'s value as a finite number, `fallback` when absent.
  double number(const std::string& name, double fallback) const;
  // A position or angle a robot in a building can have: a finite number
  // within +-limit, else InputError naming `name`.
  static double bounded(const std::string& s, const std::string& name, double limit);
  // A whole string as a finite number, else InputError naming `name`.
  static double parse(const std::string& s, const std::string& name);
};

// argv[first..]: each `--flag` in `known` takes its fixed number of values;
// an unknown `--flag` or a missing value is an InputError; anything else is
// positional.
Args parse_args(int argc, char** argv, int first, const std::vector<std::pair<std::string, int>>& known);

// Every command's usage lines ("usage:\n  aimbot run ...").
const char* usage_text();
// `command`'s usage lines with the "usage:" header, or "" for an unknown command.
std::string command_usage(const std::string& command);
// What both programs answer before any work: no command (exit 2), `--help`,
// `--version` (printed as `aimbot VERSION`) and `COMMAND --help` (exit 0).
// Empty when the command line asks for a command's work.
std::optional<int> answer_without_work(int argc, char** argv, const char* version);

// Runs `body` and maps what escapes it to the exit status: InputError and a
// filesystem_error (a path the system refuses) are bad input, 2; any other
// exception an internal error, 3; each as one line on stderr.
int run_guarded(const std::function<int()>& body);

}  // namespace aimbot::tools
