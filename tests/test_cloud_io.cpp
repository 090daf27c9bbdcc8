// Point-cloud files: PLY/PCD round trips, the simulator's PCD layout,
// non-finite points dropped and counted, and malformed files rejected with
// one message naming the file and the header key or line; the fuzzer's
// cases (header counts claiming gigabytes, endless skips, non-regular files,
// non-finite viewpoints) refused quickly.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "aimbot/io/stanford_conf.hpp"
#include "aimbot/io/tum.hpp"
#include "non_regular_files.hpp"
#include "test_util.hpp"

namespace {

using aimbot::hal::PointCloud;
using aimbot::io::read_cloud;

PointCloud sample_cloud(bool colours, bool normals) {
  PointCloud c;
  for (int i = 0; i < 50; ++i) {
    c.points.emplace_back(0.01f * i, -0.5f + 0.02f * i, 1.0f + 0.001f * i * i);
    if (colours) c.colors.emplace_back(static_cast<std::uint8_t>(5 * i), static_cast<std::uint8_t>(255 - 3 * i), 7);
    if (normals) c.normals.push_back(Eigen::Vector3f(1.0f, 0.1f * i, -0.2f).normalized());
  }
  return c;
}

void expect_same(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.colors.size(), b.colors.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]);  // float stored bit for bit
    if (a.has_colors()) { EXPECT_EQ(a.colors[i], b.colors[i]); }
    if (a.has_normals()) { EXPECT_LT((a.normals[i] - b.normals[i]).norm(), 1e-6f); }
  }
}

// The error message of reading `path`, or "" when it reads fine.
std::string read_error(const std::string& path) {
  try {
    read_cloud(path);
  } catch (const aimbot::InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& path, std::initializer_list<std::string> needles) {
  const std::string msg = read_error(path);
  ASSERT_FALSE(msg.empty()) << path << " was accepted";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
}

TEST(CloudIo, PcdRoundTripKeepsColoursNormalsAndViewpoint) {
  const std::string dir = aimbot::test::temp_dir("pcd");
  const PointCloud c = sample_cloud(true, true);
  const Eigen::Isometry3d vp = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0.5).normalized());
  aimbot::io::write_pcd(dir + "/c.pcd", c, vp);
  const auto f = read_cloud(dir + "/c.pcd");
  expect_same(c, f.cloud);
  EXPECT_TRUE(f.has_viewpoint);
  EXPECT_TRUE(f.viewpoint.isApprox(vp, 1e-8));
  EXPECT_EQ(f.dropped_non_finite, 0u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.pcd.tmp"));
}

TEST(CloudIo, PlyBinaryRoundTripAndAsciiWithFaces) {
  const std::string dir = aimbot::test::temp_dir("ply");
  for (const bool col : {false, true})
    for (const bool nor : {false, true}) {
      const PointCloud c = sample_cloud(col, nor);
      aimbot::io::write_ply(dir + "/c.ply", c);
      expect_same(c, read_cloud(dir + "/c.ply").cloud);
    }
  aimbot::test::write_file(dir + "/a.PLY",
                           "ply\nformat ascii 1.0\ncomment hand made\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0 255 0 0\n1 0 0 0 255 0\nnan 1 0 0 0 255\n3 0 1 2\n");
  const auto f = read_cloud(dir + "/a.PLY");
  ASSERT_EQ(f.cloud.size(), 2u);
  EXPECT_EQ(f.dropped_non_finite, 1u);
  EXPECT_EQ(f.cloud.colors[1], aimbot::hal::Rgb8(0, 255, 0));
}

TEST(CloudIo, ReadsTheSimulatorsBinaryPcdLayout) {
  // The exact header tools/src/frame_io.cpp writes: x y z rgb(U), VIEWPOINT.
  const std::string dir = aimbot::test::temp_dir("frame");
  struct P { float x, y, z; std::uint32_t rgb; };
  const P pts[3] = {{0.1f, 0.2f, 1.5f, 0x00FF8040u}, {NAN, 0.0f, 0.0f, 0u}, {-0.3f, 0.0f, 2.0f, 0x00010203u}};
  std::string bytes =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\n"
      "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 4 3 1.2 0.5 -0.5 0.5 -0.5\nPOINTS 3\nDATA binary\n";
  bytes.append(reinterpret_cast<const char*>(pts), sizeof pts);
  std::ofstream(dir + "/cloud.pcd", std::ios::binary) << bytes;
  const auto f = read_cloud(dir + "/cloud.pcd");
  ASSERT_EQ(f.cloud.size(), 2u);
  EXPECT_EQ(f.dropped_non_finite, 1u);
  EXPECT_EQ(f.cloud.colors[0], aimbot::hal::Rgb8(0xFF, 0x80, 0x40));
  EXPECT_EQ(f.cloud.colors[1], aimbot::hal::Rgb8(1, 2, 3));
  EXPECT_TRUE(f.has_viewpoint);
  EXPECT_TRUE(f.viewpoint.translation().isApprox(Eigen::Vector3d(4, 3, 1.2)));
  EXPECT_TRUE(Eigen::Quaterniond(f.viewpoint.linear()).isApprox(Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5), 1e-12) ||
              Eigen::Quaterniond(f.viewpoint.linear()).isApprox(Eigen::Quaterniond(-0.5, 0.5, -0.5, 0.5), 1e-12));
}

TEST(CloudIo, AsciiPcdWithPackedFloatRgbAndAllNan) {
  const std::string dir = aimbot::test::temp_dir("ascii");
  float packed;
  const std::uint32_t bits = 0x00102030u;
  std::memcpy(&packed, &bits, 4);
  char line[128];
  std::snprintf(line, sizeof line, "1 2 3 %.9g\n", packed);
  aimbot::test::write_file(dir + "/a.pcd", std::string("VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                                                       "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n") + line + "nan nan nan 0\n");
  const auto f = read_cloud(dir + "/a.pcd");
  ASSERT_EQ(f.cloud.size(), 1u);
  EXPECT_EQ(f.cloud.colors[0], aimbot::hal::Rgb8(0x10, 0x20, 0x30));
  EXPECT_FALSE(f.has_viewpoint);
  aimbot::test::write_file(dir + "/nan.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                                             "nan nan nan\nnan 0 inf\n");
  const auto n = read_cloud(dir + "/nan.pcd");
  EXPECT_TRUE(n.cloud.empty());
  EXPECT_EQ(n.dropped_non_finite, 2u);
}

TEST(CloudIo, MalformedFilesNameFileAndKeyOrLine) {
  const std::string d = aimbot::test::temp_dir("bad");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  using aimbot::test::write_file;
  expect_error(write_file(d + "/size.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"SIZE", "2 values for 3"});
  expect_error(write_file(d + "/type.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"TYPE", "Q"});
  expect_error(write_file(d + "/key.pcd", head + "WIDTH 1\nCOLOUR 3\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"COLOUR", "line 7"});
  expect_error(write_file(d + "/width.pcd", head + "WIDTH one\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"WIDTH", "line 6"});
  expect_error(write_file(d + "/pts.pcd", head + "WIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n"), {"POINTS"});
  expect_error(write_file(d + "/comp.pcd", head + "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n"), {"DATA", "binary_compressed"});
  expect_error(write_file(d + "/nodata.pcd", head + "WIDTH 1\nPOINTS 1\n"), {"DATA"});
  expect_error(write_file(d + "/noxyz.pcd", "FIELDS x y rgb\nSIZE 4 4 4\nTYPE F F U\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"FIELDS", "x, y and z"});
  // Blank lines pad the next two past the byte-count check (2 bytes a value), to reach the per-line checks.
  expect_error(write_file(d + "/vals.pcd", head + "WIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n1 2\n\n\n"), {"line 10", "2 values"});
  expect_error(write_file(d + "/num.pcd", head + "WIDTH 1\nPOINTS 1\nDATA ascii\n1 zwei 3\n"), {"line 9", "zwei"});
  expect_error(write_file(d + "/short.pcd", head + "WIDTH 3\nPOINTS 3\nDATA ascii\n1 2 3\n" + std::string(12, '\n')), {"truncated", "1 of 3"});
  expect_error(write_file(d + "/trunc.pcd", head + "WIDTH 2\nPOINTS 2\nDATA binary\n0123456789"), {"DATA binary", "truncated"});
  expect_error(write_file(d + "/vp.pcd", head + "WIDTH 1\nVIEWPOINT 0 0 0 1\nPOINTS 1\nDATA ascii\n1 2 3\n"), {"VIEWPOINT", "7 values"});
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  expect_error(write_file(d + "/magic.ply", "plx\n"), {"line 1", "not a PLY"});
  expect_error(write_file(d + "/fmt.ply", "ply\nformat binary_big_endian 1.0\nend_header\n"), {"format", "binary_big_endian"});
  expect_error(write_file(d + "/end.ply", ply), {"end_header", "missing"});
  expect_error(write_file(d + "/type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n"), {"property (line 4)", "real"});
  expect_error(write_file(d + "/kw.ply", "ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n"), {"line 3", "elemnt"});
  expect_error(write_file(d + "/tr.ply", ply + "end_header\n" + std::string(12, '\0')), {"element vertex", "truncated"});
  expect_error(write_file(d + "/few.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                          "property float z\nend_header\n1 2   \n"), {"line 8", "want 3 numbers"});
  expect_error(write_file(d + "/novert.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"), {"element vertex", "missing"});
  expect_error(write_file(d + "/c.xyz", "1 2 3\n"), {"extension"});
  expect_error(d + "/missing.pcd", {"not found"});
}

TEST(CloudIo, ReadsTheRealBunnyFiles) {
  const auto reg = aimbot::test::data_dir() / "registration";
  if (!std::filesystem::exists(reg / "bun000.ply") || !std::filesystem::exists(reg / "bun0.pcd"))
    GTEST_SKIP() << "no bunny data in " << reg << " (set AIMBOT_DATA_DIR)";
  const auto ply = read_cloud((reg / "bun000.ply").string());
  EXPECT_EQ(ply.cloud.size() + ply.dropped_non_finite, 40256u);
  const auto pcd = read_cloud((reg / "bun0.pcd").string());
  EXPECT_EQ(pcd.cloud.size(), 397u);
  EXPECT_TRUE(pcd.cloud.has_normals());
  EXPECT_FALSE(pcd.has_viewpoint);  // VIEWPOINT 0 0 0 1 0 0 0
}

// A few header bytes must not make the reader allocate (or loop) for what
// they claim: every count is checked against the ceiling and the file first.
TEST(CloudIo, HeaderCountsAreCheckedBeforeAllocating) {
  const std::string d = aimbot::test::temp_dir("counts");
  using aimbot::test::write_file;
  const std::string xyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  const std::string one_point(12, '\0');
  expect_error(write_file(d + "/p.pcd", xyz + "WIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\nDATA binary\n" + one_point), {"POINTS", "200000000"});
  expect_error(write_file(d + "/w.pcd", xyz + "WIDTH 2000000000\nHEIGHT 1\nDATA binary\n" + one_point), {"WIDTH * HEIGHT"});
  expect_error(write_file(d + "/wh.pcd", xyz + "WIDTH 4294967296\nHEIGHT 4294967296\nPOINTS 0\nDATA binary\n"), {"WIDTH * HEIGHT"});
  expect_error(write_file(d + "/neg.pcd", xyz + "WIDTH 1\nPOINTS -5\nDATA ascii\n1 2 3\n"), {"POINTS", "negative"});
  expect_error(write_file(d + "/pb.pcd", xyz + "WIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA binary\n" + one_point), {"POINTS (DATA binary)", "truncated"});
  expect_error(write_file(d + "/pa.pcd", xyz + "WIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA ascii\n1 2 3\n"), {"POINTS (DATA ascii)", "truncated"});
  expect_error(write_file(d + "/c.pcd", xyz + "COUNT 1 1 1000000000\nWIDTH 1\nPOINTS 1\nDATA binary\n" + one_point), {"COUNT", "'z'", "1000000000"});
  expect_error(write_file(d + "/cs.pcd", "FIELDS x y z a b\nSIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 60000 60000\nWIDTH 0\nPOINTS 0\nDATA binary\n"), {"COUNT", "120003"});
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex ";
  const std::string props = "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + one_point;
  for (const char* n : {"4294967295", "18446744073709551615"})
    expect_error(write_file(d + "/v" + std::string(n).substr(0, 3) + ".ply", ply + n + props), {"element vertex", n});
  expect_error(write_file(d + "/v64.ply", ply + "18446744073709551616" + props), {"element vertex (line 3)", "below 2^64"});
  expect_error(write_file(d + "/vb.ply", ply + "100000000" + props), {"element vertex", "truncated"});
  expect_error(write_file(d + "/va.ply", "ply\nformat ascii 1.0\nelement vertex 100000000" + props.substr(0, props.size() - 12) + "1 2 3\n"),
               {"element vertex", "truncated"});
}

TEST(CloudIo, PlyElementsBeforeVertexAreSkippedWithinTheFile) {
  const std::string d = aimbot::test::temp_dir("skip");
  using aimbot::test::write_file;
  const std::string vertex = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  // Skipping works: one face line, then the vertex.
  const auto ok = read_cloud(write_file(d + "/ok.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int i\n" + vertex + "3 0 1 2\n1 2 3\n"));
  ASSERT_EQ(ok.cloud.size(), 1u);
  EXPECT_EQ(ok.cloud.points[0], Eigen::Vector3f(1, 2, 3));
  // 9.2e18 ASCII records looped for ever; in binary, count * 4 bytes wrapped
  // round and the vertices were read 4 bytes early.
  expect_error(write_file(d + "/a.ply", "ply\nformat ascii 1.0\nelement face 9200000000000000000\nproperty int i\n" + vertex + "1 2 3\n"),
               {"element face", "9200000000000000000"});
  expect_error(write_file(d + "/b.ply", "ply\nformat binary_little_endian 1.0\nelement face 4611686018427387903\nproperty int i\n" +
                                            vertex + std::string(16, '\0')), {"element face", "truncated"});
  expect_error(write_file(d + "/c.ply", "ply\nformat binary_little_endian 1.0\nelement face 2\nproperty int i\n" + vertex +
                                            std::string(16, '\0')), {"element vertex", "truncated"});
  expect_error(write_file(d + "/t.ply", "ply\nformat ascii 1.0\nelement face 3\nproperty int i\n" + vertex + "7\n"),
               {"element face", "truncated"});
}

TEST(CloudIo, ViewpointMustBeAFinitePoseNanPointsAreDropped) {
  const std::string d = aimbot::test::temp_dir("vp");
  const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nVIEWPOINT ";
  const std::string tail = "\nPOINTS 1\nDATA ascii\n1 2 3\n";
  const std::pair<const char*, const char*> bad[] = {
      {"nan 0 0 1 0 0 0", "tx is not finite"},    {"0 0 0 1 inf 0 0", "qx is not finite"},
      {"1e308 0 0 1 0 0 0", "beyond 1000 km"},    {"0 2e6 0 1 0 0 0", "beyond 1000 km"},
      {"0 0 0 0 0 0 0", "quaternion norm"},       {"0 0 0 1 1 0 0", "quaternion norm"},
      {"0 0 0 1e999 0 0 0", "qw is not finite"}};
  int k = 0;
  for (const auto& [vp, what] : bad)
    expect_error(aimbot::test::write_file(d + "/" + std::to_string(k++) + ".pcd", head + vp + tail), {"VIEWPOINT (line 5)", what});
  // Within 1% of unit norm: normalised.
  const auto f = read_cloud(aimbot::test::write_file(d + "/near.pcd", head + "1 2 3 0 0 0 1.005" + tail));
  EXPECT_TRUE(f.has_viewpoint);
  EXPECT_NEAR(Eigen::Quaterniond(f.viewpoint.linear()).norm(), 1.0, 1e-12);
  // A NaN point is "no return" (organised clouds), dropped and counted, not an error.
  const float nan_point[3] = {NAN, NAN, NAN};
  std::string bytes = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n";
  bytes.append(reinterpret_cast<const char*>(nan_point), sizeof nan_point);
  const auto n = read_cloud(aimbot::test::write_file(d + "/nan.pcd", bytes));
  EXPECT_TRUE(n.cloud.empty());
  EXPECT_EQ(n.dropped_non_finite, 1u);
}

TEST(CloudIo, NonRegularFilesAreRefusedQuickly) {
  const std::string d = aimbot::test::temp_dir("nonregular");
  for (const char* name : {"x.pcd", "x.ply"})
    aimbot::test::expect_non_regular_refused(d + "/" + name, name, [](const std::string& p) { read_cloud(p); });
  aimbot::test::expect_non_regular_refused(d + "/conf", "bun.conf", [](const std::string& p) { aimbot::io::read_stanford_conf(p); });
  EXPECT_TRUE(aimbot::io::read_stanford_conf(d + "/missing.conf").empty());  // documented: missing = no poses
  // A scan folder: a FIFO under a scan's name is refused, not skipped; a
  // folder path that is a symlink loop is an InputError, not a filesystem_error.
  const std::string scans = aimbot::test::temp_dir("scans");
  aimbot::io::write_scan(scans, 1767225600.5, sample_cloud(true, false), Eigen::Isometry3d::Identity());
  const std::string fifo = scans + "/pc_20260101T000001.000000Z.pcd";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string msg = aimbot::test::quick_input_error([&] { aimbot::io::read_scan_folder(scans); }, fifo);
  EXPECT_NE(msg.find(fifo), std::string::npos) << msg;
  std::filesystem::create_symlink(d + "/loop", d + "/loop");
  EXPECT_NE(aimbot::test::quick_input_error([&] { aimbot::io::read_scan_folder(d + "/loop"); }).find(d + "/loop"), std::string::npos);
}

}  // namespace

TEST(CloudIo, NonFiniteValuesAreNeverWritten) {
  const std::string dir = aimbot::test::temp_dir("nonfinite");
  PointCloud c = sample_cloud(true, true);
  c.points[7].y() = std::nanf("");
  EXPECT_THROW(aimbot::io::write_ply(dir + "/a.ply", c), aimbot::LogicError);
  EXPECT_THROW(aimbot::io::write_pcd(dir + "/a.pcd", c), aimbot::LogicError);
  c = sample_cloud(true, true);
  c.normals[3].z() = INFINITY;
  EXPECT_THROW(aimbot::io::write_ply(dir + "/a.ply", c), aimbot::LogicError);
  Eigen::Isometry3d vp = Eigen::Isometry3d::Identity();
  vp.translation().x() = std::nan("");
  EXPECT_THROW(aimbot::io::write_pcd(dir + "/a.pcd", sample_cloud(true, true), vp), aimbot::LogicError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.pcd"));
}

TEST(CloudIo, AScanPosesFileReplacesTheViewpointsOfTheScansItNames) {
  const std::string dir = aimbot::test::temp_dir("scan_poses");
  Eigen::Isometry3d live = Eigen::Isometry3d::Identity();
  live.translation() = Eigen::Vector3d(1.0, 2.0, 1.1);
  const double t0 = 1767225600.25, t1 = 1767225601.5;
  aimbot::io::write_scan(dir, t0, sample_cloud(true, false), live);
  aimbot::io::write_scan(dir, t1, sample_cloud(true, false), live);
  // A better pose for the second scan only (and one for no scan at all).
  aimbot::hal::StampedPose better;
  better.stamp = t1;
  better.T = Eigen::Translation3d(1.02, 1.97, 1.1) * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ());
  aimbot::hal::StampedPose stray = better;
  stray.stamp = t1 + 3.0;
  aimbot::io::write_tum(dir + "/" + aimbot::io::kScanPosesFile, {better, stray});
  const auto scans = aimbot::io::read_scan_folder(dir);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_FALSE(scans[0].pose_from_poses_file);
  EXPECT_TRUE(scans[0].T_world_camera.isApprox(live, 1e-9));
  EXPECT_TRUE(scans[1].pose_from_poses_file);
  EXPECT_TRUE(scans[1].T_world_camera.isApprox(better.T, 1e-8));
  // A malformed poses file is the reader's one-line error naming it.
  aimbot::test::write_file(dir + "/" + aimbot::io::kScanPosesFile, "1767225601.5 1 2\n");
  try {
    aimbot::io::read_scan_folder(dir);
    ADD_FAILURE() << "a malformed scan_poses.tum was accepted";
  } catch (const aimbot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(aimbot::io::kScanPosesFile), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}
