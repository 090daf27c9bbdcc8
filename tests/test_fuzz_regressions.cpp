// Issue 14, part 2: each defect the fuzzer found, kept as a regression input
// run through the `aimbot` command. The contract: bad input is one line on
// stderr naming the file and the key, exit status 2, and nothing else (no
// crash, hang, internal error, or "wrote" over nothing).
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using aimbot::test::expect_one_line_error;
using aimbot::test::run_cli;
using aimbot::test::write_file;

std::string room_sdf(const std::string& dir) {
  return write_file(dir + "/room.sdf", aimbot::test::sdf_world(aimbot::test::room_models()));
}

// Defect 2: finite but absurd poses reached Embree, which aborts the process.
TEST(FuzzRegressions, AbsurdPosesAreRefusedBeforeTheRayTracer) {
  const std::string dir = aimbot::test::temp_dir("pose");
  const std::string world = room_sdf(dir);
  expect_one_line_error(run_cli("sense " + world + " --pose 1e20 0 0 --out " + dir + "/s", dir), {"--pose X", "1e20"});
  expect_one_line_error(run_cli("sense " + world + " --pose 1 1 1e300 --out " + dir + "/s", dir), {"--pose YAW_DEG"});
  expect_one_line_error(run_cli("sense " + world + " --pose 1 1 0 --pan 1e300 --out " + dir + "/s", dir), {"--pan"});
  write_file(dir + "/far.sdf", aimbot::test::sdf_world(aimbot::test::sdf_box("far", -1e308, 0, 0, 1, 1, 1)));
  expect_one_line_error(run_cli("sense " + dir + "/far.sdf --pose 1 1 0 --out " + dir + "/s", dir), {"far.sdf", "far/link/visual/pose"});
  write_file(dir + "/huge.sdf", aimbot::test::sdf_world(aimbot::test::sdf_box("huge", 0, 0, 0, 1e39, 1, 1)));
  expect_one_line_error(run_cli("sense " + dir + "/huge.sdf --pose 1 1 0 --out " + dir + "/s", dir), {"huge.sdf", "box/size"});
}

// Defect 3: filesystem errors were internal errors (exit 3).
TEST(FuzzRegressions, BadOutputFoldersAreUserErrors) {
  const std::string dir = aimbot::test::temp_dir("out");
  const std::string world = room_sdf(dir);
  const std::string file = write_file(dir + "/a_file", "x");
  fs::create_symlink(dir + "/loop_b", dir + "/loop_a");
  fs::create_symlink(dir + "/loop_a", dir + "/loop_b");
  const std::string sense = "sense " + world + " --pose 1 1 0 --out ";
  expect_one_line_error(run_cli(sense + file, dir), {"--out", "a_file", "not a folder"});
  expect_one_line_error(run_cli(sense + file + "/below", dir), {"--out", "a_file/below"});
  expect_one_line_error(run_cli(sense + "''", dir), {"--out", "empty"});
  expect_one_line_error(run_cli(sense + dir + "/loop_a", dir), {"--out", "loop_a"});
  expect_one_line_error(run_cli("world export " + world + " --out " + file, dir), {"--out", "a_file"});
  write_file(dir + "/r.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\n");
  expect_one_line_error(run_cli("run " + dir + "/r.yaml --out " + file, dir), {"--out", "a_file"});
  expect_one_line_error(run_cli("slam " + dir + "/no.clf --out " + file, dir), {"--out", "a_file"});
  // Input paths: a symlink loop and a folder.
  expect_one_line_error(run_cli("run " + dir + "/loop_a --out " + dir + "/o", dir), {"loop_a"});
  expect_one_line_error(run_cli(sense.substr(0, 6) + dir + "/loop_a --pose 1 1 0 --out " + dir + "/s", dir), {"loop_a"});
  expect_one_line_error(run_cli("run " + dir + " --out " + dir + "/o", dir), {"not a regular file"});
}

// Defect 4: a key that is a list or a map was a yaml-cpp bad conversion.
TEST(FuzzRegressions, ListAndMapKeysAreNamed) {
  const std::string dir = aimbot::test::temp_dir("keys");
  room_sdf(dir);
  write_file(dir + "/list.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\n[a, b]: 1\n");
  expect_one_line_error(run_cli("run " + dir + "/list.yaml --out " + dir + "/o", dir), {"list.yaml", "line 3", "plain name"});
  write_file(dir + "/nested.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1, {k: v}: 2}\n");
  expect_one_line_error(run_cli("run " + dir + "/nested.yaml --out " + dir + "/o", dir), {"nested.yaml", "start", "plain name"});
}

// Defect 5: invalid UTF-8 in a name failed only when the JSON was written,
// after the whole simulation. Control characters are not echoed raw.
TEST(FuzzRegressions, InvalidTextIsRefusedAtReadingAndNeverEchoedRaw) {
  const std::string dir = aimbot::test::temp_dir("utf8");
  room_sdf(dir);
  write_file(dir + "/u.yaml", "name: \"bad\xff\xfe\"\nworld: room.sdf\nstart: {x_m: 1, y_m: 1}\n");
  expect_one_line_error(run_cli("run " + dir + "/u.yaml --out " + dir + "/o", dir), {"u.yaml", "name", "UTF-8"});
  write_file(dir + "/ctl.yaml", "world: room.sdf\nstart: {x_m: 1, y_m: 1}\n\"a\x1b[2Jb\": 1\n");
  const auto r = run_cli("run " + dir + "/ctl.yaml --out " + dir + "/o", dir);
  expect_one_line_error(r, {"ctl.yaml", "a\\x1B[2Jb", "unknown key"});
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "a raw escape character reached the terminal";
}

// Defect 6: a log with no usable scan was "check failed: empty grid" (exit 3).
TEST(FuzzRegressions, SlamOnALogWithoutUsableScansSaysSo) {
  const std::string dir = aimbot::test::temp_dir("slam");
  write_file(dir + "/empty.clf", "");
  expect_one_line_error(run_cli("slam " + dir + "/empty.clf --out " + dir + "/o", dir), {"empty.clf", "no usable laser scan"});
  write_file(dir + "/nan.clf", "FLASER 3 nan nan nan 0 0 0 0 0 0 1.0 host 1.0\n"
                               "FLASER 3 nan nan nan 0.1 0 0 0.1 0 0 2.0 host 2.0\n");
  const auto r = run_cli("slam " + dir + "/nan.clf --out " + dir + "/o", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/o/map.yaml"));
}

// Defect 8: a FIFO blocked at open; /dev/zero was read for ever.
TEST(FuzzRegressions, PipesAndDevicesAreNotReadAsFiles) {
  const std::string dir = aimbot::test::temp_dir("fifo");
  ASSERT_EQ(::mkfifo((dir + "/pipe.yaml").c_str(), 0600), 0);
  expect_one_line_error(run_cli("run " + dir + "/pipe.yaml --out " + dir + "/o", dir), {"pipe.yaml", "not a regular file"});
  expect_one_line_error(run_cli("sense /dev/zero --pose 1 1 0 --out " + dir + "/s", dir), {"/dev/zero", "not a regular file"});
  expect_one_line_error(run_cli("slam /dev/zero --out " + dir + "/o", dir), {"/dev/zero"});
}

// Defect 9: slam-eval exited 0 with null metrics; timing.json was invalid
// JSON for a log path with a quote in it.
TEST(FuzzRegressions, NothingMeasuredIsNotASuccessAndPathsAreEscaped) {
  const std::string dir = aimbot::test::temp_dir("eval");
  write_file(dir + "/same.tum", "1.0 0 0 0 0 0 0 1\n1.0 1 0 0 0 0 0 1\n");
  write_file(dir + "/r.txt", "1.0 2.0 1 0 0 0 0 0\n");
  expect_one_line_error(run_cli("slam-eval " + dir + "/same.tum " + dir + "/r.txt", dir), {"same.tum", "share the stamp"});
  write_file(dir + "/t.tum", "5.0 0 0 0 0 0 0 1\n6.0 1 0 0 0 0 0 1\n");
  const auto none = run_cli("slam-eval " + dir + "/t.tum " + dir + "/r.txt", dir);
  EXPECT_EQ(none.status, 1) << none.err;
  EXPECT_NE(none.err.find("none of the 1 relations"), std::string::npos) << none.err;

  std::string scans;  // a short straight run in a corridor, 181 beams
  for (int k = 0; k < 6; ++k) {
    scans += "FLASER 181";
    for (int i = 0; i < 181; ++i) scans += " 2.0";
    const std::string x = std::to_string(0.05 * k);
    scans += " " + x + " 0 0 " + x + " 0 0 " + std::to_string(k) + ".0 host " + std::to_string(k) + ".0\n";
  }
  const std::string quoted = dir + "/a\"b.clf";
  write_file(quoted, scans);
  const auto r = run_cli("slam '" + quoted + "' --out " + dir + "/o", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json timing = nlohmann::json::parse(aimbot::test::slurp(dir + "/o/timing.json"));
  EXPECT_EQ(timing.at("log").get<std::string>(), quoted);
}

// Defect 10: `world generate --out /dev/full` said "wrote" over nothing.
TEST(FuzzRegressions, AFullDiskIsAnErrorNotAWrite) {
  const std::string dir = aimbot::test::temp_dir("full");
  const auto r = run_cli("world generate --seed 3 --out /dev/full", dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  // A real short write: a file-size limit of 8 blocks, its signal ignored so
  // write() fails with EFBIG as on a full disk. No output and no .tmp remain.
  const std::string out = dir + "/w.sdf";
  const int rc = std::system(("sh -c \"trap '' XFSZ; ulimit -f 8; " + std::string(AIMBOT_EXE) + " world generate --seed 3 --out " + out +
                              " > " + dir + "/o.txt 2> " + dir + "/e.txt\"").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2) << aimbot::test::slurp(dir + "/e.txt");
  EXPECT_NE(aimbot::test::slurp(dir + "/e.txt").find("write failed"), std::string::npos) << aimbot::test::slurp(dir + "/e.txt");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".tmp"));
}

// Defect 11: URDF, SDF and PNG errors took several lines.
TEST(FuzzRegressions, ParserErrorsAreOneLine) {
  const std::string dir = aimbot::test::temp_dir("lines");
  write_file(dir + "/bad.urdf", "<robot name='r'><link name='a'/><joint name='j' type='fixed'><parent link='a'/></joint></robot>");
  room_sdf(dir);
  write_file(dir + "/r.yaml", "world: room.sdf\nrobot: bad.urdf\nstart: {x_m: 1, y_m: 1}\n");
  expect_one_line_error(run_cli("run " + dir + "/r.yaml --out " + dir + "/o", dir), {"bad.urdf"});
  write_file(dir + "/broken.sdf", "<sdf version='1.8'><world name='w'><model name='m'><pose>1 2</pose></model></world></sdf>");
  expect_one_line_error(run_cli("sense " + dir + "/broken.sdf --pose 1 1 0 --out " + dir + "/s", dir), {"broken.sdf"});
  write_file(dir + "/tex.png", "\x89PNG\r\n\x1a\n truncated");
  const std::string textured = aimbot::test::sdf_box("t", 5, 4, 1, 1, 1, 1, 0,
                                                     "<pbr><metal><albedo_map>tex.png</albedo_map></metal></pbr>");
  write_file(dir + "/tex.sdf", aimbot::test::sdf_world(aimbot::test::room_models() + textured));
  expect_one_line_error(run_cli("sense " + dir + "/tex.sdf --pose 1 1 0 --out " + dir + "/s", dir), {"tex.png"});
}

}  // namespace

namespace {

// Issue 14 part 5: the output disk fills up during a run (a file-size limit
// stands in for it). The run stops with the write error, exit non-zero;
// it claims no result and leaves no partial file.
TEST(FaultsSurvived, AFullDiskStopsTheRunWithTheErrorAndLeavesNoPartialFile) {
  const std::string dir = aimbot::test::temp_dir("disk");
  room_sdf(dir);
  write_file(dir + "/scan.yaml", "name: full_disk\nworld: room.sdf\nduration_s: 60\nstart: {x_m: 2, y_m: 2, yaw_deg: 0}\n"
                                 "sensors:\n  camera: {rate_hz: 0}\nstack:\n  scans: {save: every_frame}\nscripted_drive: {speed_mps: 0.3}\n"
                                 "scripted_stops:\n  settle_s: 0.3\n  stops:\n"
                                 "    - {x_m: 8, y_m: 6, yaw_deg: 0, shots: [[0, 0], [45, 0], [90, 0]]}\n");
  // A scan is a few MB; a 2 MB limit lets the small files through and
  // stops the first scan mid-write.
  const std::string out = dir + "/run";
  const int rc = std::system(("sh -c \"trap '' XFSZ; ulimit -f 4096; " + std::string(AIMBOT_EXE) + " run " + dir +
                              "/scan.yaml --out " + out + " --quiet > " + dir + "/o.txt 2> " + dir + "/e.txt\"").c_str());
  const std::string err = aimbot::test::slurp(dir + "/e.txt");
  EXPECT_EQ(WEXITSTATUS(rc), 2) << err;
  EXPECT_NE(err.find("write failed"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out + "/metrics.json")) << "no result is claimed";
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
}

}  // namespace
