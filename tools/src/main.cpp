// `aimbot`, the command users run (issue 15, start-up). It answers
// `--version`, `--help` and `COMMAND --help`, and runs `register` with our
// own methods, in this process, which links only the cloud readers and the
// registration library without PCL: the dynamic loader maps the C and C++
// runtimes only, not the simulator's, PCL's, OpenCV's and DDS's libraries. Every other command, and
// `register --method gicp`, is handed to `aimbot-full` next to this program
// by exec (same arguments, same process id, same exit status), so a user
// still has one command. Exit status as cli.hpp.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include "cli.hpp"
#include "register_command.hpp"

namespace {

namespace fs = std::filesystem;

// Replaces this process by the full program. Why exec and not dlopen of a
// plug-in: our libraries are static and built as position-independent
// executables' code, which cannot go into a shared object without building
// everything again with -fPIC; exec needs nothing of the kind, and the full
// program's start-up then costs what it always did, no more.
[[noreturn]] void run_full_program(char** argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path full = (ec ? fs::path(argv[0]) : self).parent_path() / "aimbot-full";
  ::execv(full.c_str(), argv);
  std::fprintf(stderr, "aimbot: internal error: cannot start %s: %s\n", full.c_str(), std::strerror(errno));
  std::exit(3);
}

}  // namespace

int main(int argc, char** argv) {
  if (const std::optional<int> answered = aimbot::tools::answer_without_work(argc, argv, AIMBOT_VERSION)) return *answered;
  const std::string cmd = argv[1];
  if (cmd == "register") {
    return aimbot::tools::run_guarded([&]() -> int {
      const aimbot::tools::RegisterCommandOptions o = aimbot::tools::parse_register_args(argc, argv);
      if (o.method == "gicp") run_full_program(argv);  // PCL's GICP lives there
      return aimbot::tools::register_command(o);
    });
  }
  run_full_program(argv);
}
