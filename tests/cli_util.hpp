// Running the `aimbot` command from tests (AIMBOT_EXE is the built binary)
// and checking the bad-input contract: exit status 2, one line on stderr
// naming the file and the key or line.
#pragma once

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace aimbot::test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CliRun run_cli(const std::string& args, const std::string& dir) {
  const std::string cmd = std::string(AIMBOT_EXE) + " " + args + " > " + dir + "/stdout.txt 2> " + dir + "/stderr.txt";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir + "/stdout.txt"), slurp(dir + "/stderr.txt")};
}

inline void expect_one_line_error(const CliRun& r, std::initializer_list<std::string> needles) {
  EXPECT_EQ(r.status, 2) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << "'" << n << "' not in: " << r.err;
}

}  // namespace aimbot::test
