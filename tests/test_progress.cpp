// The run's progress display: what a line says, and how often each style
// writes (a terminal rewrites one line; a log gets a line per change).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "progress.hpp"

namespace aimbot::tools {
namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Progress, LineNamesPhaseCountsAndBothClocks) {
  ProgressState s{"tour", 3, 7, "stops", 125.0, 61.4};
  EXPECT_EQ(ProgressDisplay::format(s), "[tour] 3/7 stops  sim 2:05  wall 1:01");
  s = {"explore", 4, 0, "frontier goals", 5.0, 1.0};
  EXPECT_EQ(ProgressDisplay::format(s), "[explore] 4 frontier goals  sim 0:05  wall 0:01");
}

TEST(Progress, PlainStyleWritesOnPhaseChangeAndEveryPeriodOfSimTime) {
  std::FILE* f = std::tmpfile();
  ProgressDisplay d(f, ProgressDisplay::Style::kPlain, 30.0);
  // 100 s of exploring with a new goal every second, then 20 s of touring.
  for (int i = 0; i <= 1200; ++i) d.update({i < 1000 ? "explore" : "tour", i / 10, 0, "goals", i * 0.1, i * 0.01});
  d.finish();
  const std::string out = read_all(f);
  // explore at t=0, 30, 60, 90 (not at every goal); tour at t=100.
  EXPECT_EQ(count(out, "\n"), 5) << out;
  EXPECT_EQ(count(out, "[tour]"), 1) << out;
  EXPECT_EQ(count(out, "\r"), 0);
  std::fclose(f);
}

TEST(Progress, TerminalStyleRewritesOneLineAndEndsIt) {
  std::FILE* f = std::tmpfile();
  ProgressDisplay d(f, ProgressDisplay::Style::kTerminal);
  for (int i = 0; i < 100; ++i) d.update({"survey", 0, 0, "", i * 0.1, i * 0.1});
  d.finish();
  const std::string out = read_all(f);
  EXPECT_EQ(count(out, "\n"), 1) << "one line, ended once";
  EXPECT_GE(count(out, "\r"), 30);  // ~every 0.25 s of the 10 s shown
  EXPECT_LE(count(out, "\r"), 45);
  std::fclose(f);
}

TEST(Progress, QuietWritesNothing) {
  std::FILE* f = std::tmpfile();
  ProgressDisplay d(f, ProgressDisplay::detect(f, true));
  d.update({"tour", 1, 2, "stops", 1.0, 1.0});
  d.finish();
  EXPECT_TRUE(read_all(f).empty());
  std::fclose(f);
}

TEST(Progress, AFileIsNotATerminal) {
  std::FILE* f = std::tmpfile();
  EXPECT_EQ(ProgressDisplay::detect(f, false), ProgressDisplay::Style::kPlain);
  std::fclose(f);
}

}  // namespace
}  // namespace aimbot::tools
