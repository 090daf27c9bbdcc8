// map_server / map_saver map files: round trip, pixel conventions, errors;
// the fuzzer's cases (sizes claiming gigabytes, absurd resolutions,
// non-regular files) refused quickly.
#include <gtest/gtest.h>

#include "non_regular_files.hpp"
#include "test_util.hpp"
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/map_io.hpp"

namespace fs = std::filesystem;
using aimbot::InputError;
using aimbot::hal::OccupancyGrid;

namespace {

fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = "aimbot_test_map_io_" + std::string(info->name()) + "_" + std::to_string(::getpid());
  fs::path d = fs::temp_directory_path() / dir;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Message of the InputError thrown by read_map, or "" if none was thrown.
std::string read_map_error(const fs::path& yaml) {
  try {
    aimbot::io::read_map(yaml.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kYamlTail = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

}  // namespace

TEST(MapIo, RoundTripKeepsCellsOriginAndResolution) {
  const fs::path dir = scratch_dir();
  OccupancyGrid g;
  g.width = 7;
  g.height = 5;
  g.resolution_m = 0.05;
  g.origin = {-3.25, 1.5, 0.1};
  g.cells.resize(35);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) g.at(c, r) = static_cast<std::int8_t>((c + 2 * r) % 3 == 0 ? -1 : (c + r) % 2 ? 100 : 0);
  const fs::path yaml = dir / "room.yaml";
  aimbot::io::write_map(g, yaml.string());
  ASSERT_TRUE(fs::exists(dir / "room.pgm"));
  EXPECT_FALSE(fs::exists(dir / "room.yaml.tmp"));
  EXPECT_FALSE(fs::exists(dir / "room.pgm.tmp"));

  const OccupancyGrid back = aimbot::io::read_map(yaml.string());
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_DOUBLE_EQ(back.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(back.origin.x_m, -3.25);
  EXPECT_DOUBLE_EQ(back.origin.y_m, 1.5);
  EXPECT_DOUBLE_EQ(back.origin.yaw_rad, 0.1);
  EXPECT_EQ(back.cells, g.cells);
}

TEST(MapIo, WritesMapSaverPixelsTopRowIsHighestY) {
  const fs::path dir = scratch_dir();
  OccupancyGrid g;
  g.width = 3;
  g.height = 2;
  g.cells = {0, 100, -1,   // row 0 (lowest y): last image row
             65, 40, 25};  // row 1 (highest y): first image row
  aimbot::io::write_map(g, (dir / "m.yaml").string());
  const std::string pgm = read_bytes(dir / "m.pgm");
  ASSERT_GE(pgm.size(), 6u);
  const std::string px = pgm.substr(pgm.size() - 6);
  // map_saver: free (<= 25) 254, occupied (>= 65) 0, anything else 205.
  const std::string expected = {char(0), char(205), char(254), char(254), char(0), char(205)};
  EXPECT_EQ(px, expected);
  EXPECT_EQ(pgm.rfind("P5\n", 0), 0u);
  EXPECT_NE(read_bytes(dir / "m.yaml").find("image: m.pgm\n"), std::string::npos);
}

TEST(MapIo, ReadsAsciiPgmWithMapServerThresholdsAndNegate) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "img");
  // Top image row is grid row 1. 204 -> occ 0.2 (unknown), 100 -> occ 0.61 (unknown).
  write_text(dir / "img" / "a.pgm", "P2\n# comment\n4 2\n255\n0 254 205 204\n255 60 100 # trailing\n 1\n");
  write_text(dir / "a.yaml", std::string("image: img/a.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n") + kYamlTail);
  const OccupancyGrid g = aimbot::io::read_map((dir / "a.yaml").string());
  ASSERT_EQ(g.width, 4);
  ASSERT_EQ(g.height, 2);
  EXPECT_EQ(g.at(0, 1), 100);
  EXPECT_EQ(g.at(1, 1), 0);
  EXPECT_EQ(g.at(2, 1), -1);
  EXPECT_EQ(g.at(3, 1), -1);
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_EQ(g.at(1, 0), 100);
  EXPECT_EQ(g.at(2, 0), -1);
  EXPECT_EQ(g.at(3, 0), 100);

  write_text(dir / "n.yaml",
             "image: img/a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid n = aimbot::io::read_map((dir / "n.yaml").string());
  EXPECT_EQ(n.at(0, 1), 0);    // black means free when negated
  EXPECT_EQ(n.at(1, 1), 100);  // 254 -> 1 -> occupied

  write_text(dir / "s.yaml", std::string("image: img/a.pgm\nmode: scale\nresolution: 0.1\norigin: [0, 0, 0]\n") + kYamlTail);
  const OccupancyGrid s = aimbot::io::read_map((dir / "s.yaml").string());
  // occ(205) = 50/255 = 0.19608 -> 1 + 98 * (0.19608 - 0.196) / 0.454 = 1.0017 -> 1.
  EXPECT_EQ(s.at(2, 1), 1);
  // occ(100) = 155/255 = 0.60784 -> 1 + 98 * 0.41184 / 0.454 = 89.9 -> 89.
  EXPECT_EQ(s.at(2, 0), 89);
}

TEST(MapIo, TruncatedBinaryPgmNamesFileAndPixelData) {
  const fs::path dir = scratch_dir();
  write_text(dir / "t.pgm", "P5\n4 4\n255\n" + std::string(10, char(254)));
  write_text(dir / "t.yaml", std::string("image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n") + kYamlTail);
  const std::string msg = read_map_error(dir / "t.yaml");
  EXPECT_NE(msg.find((dir / "t.pgm").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("pixel data"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
}

TEST(MapIo, TruncatedAsciiPgmNamesLine) {
  const fs::path dir = scratch_dir();
  write_text(dir / "t.pgm", "P2\n3 2\n255\n0 0 0\n0 0\n");
  write_text(dir / "t.yaml", std::string("image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n") + kYamlTail);
  const std::string msg = read_map_error(dir / "t.yaml");
  EXPECT_NE(msg.find("t.pgm: line 6"), std::string::npos) << msg;
}

TEST(MapIo, MissingResolutionNamesFileAndKey) {
  const fs::path dir = scratch_dir();
  write_text(dir / "t.pgm", "P5\n1 1\n255\n\xfe");
  write_text(dir / "r.yaml", std::string("image: t.pgm\norigin: [0, 0, 0]\n") + kYamlTail);
  const std::string msg = read_map_error(dir / "r.yaml");
  EXPECT_NE(msg.find((dir / "r.yaml").string() + ": resolution: missing key"), std::string::npos) << msg;
}

TEST(MapIo, BadValuesNameTheirKey) {
  const fs::path dir = scratch_dir();
  write_text(dir / "t.pgm", "P5\n1 1\n255\n\xfe");
  struct Case {
    std::string yaml, key;
  } cases[] = {
      {"image: t.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n" + std::string(kYamlTail), "resolution"},
      {"image: t.pgm\nresolution: abc\norigin: [0, 0, 0]\n" + std::string(kYamlTail), "resolution"},
      {"image: t.pgm\nresolution: 0.05\norigin: [0, 0]\n" + std::string(kYamlTail), "origin"},
      {"image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n" + std::string(kYamlTail), "mode"},
      {"resolution: 0.05\norigin: [0, 0, 0]\n" + std::string(kYamlTail), "image"},
      {"image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n", "free_thresh"},
      {"image: t.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.1\nfree_thresh: 0.5\n",
       "free_thresh"},
  };
  for (const Case& c : cases) {
    write_text(dir / "b.yaml", c.yaml);
    const std::string msg = read_map_error(dir / "b.yaml");
    EXPECT_NE(msg.find("b.yaml: " + c.key + ":"), std::string::npos) << c.yaml << " -> " << msg;
  }
  write_text(dir / "p.yaml", std::string("image: nothere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n") + kYamlTail);
  EXPECT_NE(read_map_error(dir / "p.yaml").find("nothere.pgm: map image not found"), std::string::npos);
  write_text(dir / "s.yaml", "image: t.pgm\nresolution: [0.05\n");
  EXPECT_NE(read_map_error(dir / "s.yaml").find("s.yaml: line "), std::string::npos);
}

TEST(MapIo, ReadsRealWillowGarageMap) {
  const fs::path data = aimbot::test::data_dir();
  const fs::path yaml = data / "maps" / "willow-2010-02-18-0.10.yaml";
  if (!fs::exists(yaml)) GTEST_SKIP() << "real map not found: " << yaml << " (set AIMBOT_DATA_DIR)";
  const OccupancyGrid g = aimbot::io::read_map(yaml.string());
  EXPECT_EQ(g.width, 566);
  EXPECT_EQ(g.height, 608);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.1);
  int unknown = 0, free = 0, occupied = 0;
  for (auto v : g.cells) (v < 0 ? unknown : v == 0 ? free : occupied)++;
  // Expected counts: map_server's rule applied to the PGM bytes by an
  // independent Python one-liner (occ = (255 - p) / 255 vs 0.65 / 0.196).
  EXPECT_EQ(unknown, 234377);
  EXPECT_EQ(free, 109207);
  EXPECT_EQ(occupied, 544);
}

TEST(MapIo, ImageSizeIsCheckedBeforeAllocating) {
  const fs::path dir = scratch_dir();
  write_text(dir / "m.yaml", std::string("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n") + kYamlTail);
  struct Case {
    std::string pgm, expect;
  } cases[] = {
      {"P5\n65536 65536\n255\n" + std::string(16, '\0'), "m.pgm: line 2: width * height = 65536 * 65536"},
      {"P5\n16384 16384\n255\n" + std::string(16, '\0'), "m.pgm: pixel data: truncated: expected 268435456 bytes, got 16"},
      {"P5\n100 100\n65535\n" + std::string(10000, '\0'), "m.pgm: pixel data: truncated: expected 20000 bytes"},
      {"P2\n16384 16384\n255\n0 0 0 0\n", "m.pgm: pixel data: truncated: 268435456 ASCII pixels need at least"},
  };
  for (const Case& c : cases) {
    write_text(dir / "m.pgm", c.pgm);
    const std::string msg = aimbot::test::quick_input_error([&] { aimbot::io::read_map((dir / "m.yaml").string()); });
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
  }
}

TEST(MapIo, ResolutionAndOriginMustBeSane) {
  const fs::path dir = scratch_dir();
  write_text(dir / "t.pgm", "P5\n1 1\n255\n\xfe");
  for (const char* res : {"1e-9", "0", "1e3", ".nan", ".inf"}) {
    write_text(dir / "r.yaml", "image: t.pgm\nresolution: " + std::string(res) + "\norigin: [0, 0, 0]\n" + kYamlTail);
    EXPECT_NE(read_map_error(dir / "r.yaml").find("r.yaml: resolution: "), std::string::npos) << res;
  }
  write_text(dir / "o.yaml", std::string("image: t.pgm\nresolution: 0.05\norigin: [1e300, 0, 0]\n") + kYamlTail);
  EXPECT_NE(read_map_error(dir / "o.yaml").find("o.yaml: origin: beyond 1000 km"), std::string::npos);
  write_text(dir / "ok.yaml", std::string("image: t.pgm\nresolution: 1e-4\norigin: [-1e6, 1e6, 0]\n") + kYamlTail);
  EXPECT_DOUBLE_EQ(aimbot::io::read_map((dir / "ok.yaml").string()).resolution_m, 1e-4);
}

TEST(MapIo, NonRegularYamlOrImageIsRefusedQuickly) {
  const fs::path dir = scratch_dir();
  aimbot::test::expect_non_regular_refused((dir / "yaml").string(), "m.yaml",
                                           [](const std::string& p) { aimbot::io::read_map(p); });
  // The image the YAML names: each kind under the name the YAML gives.
  for (const auto& [kind, image] : aimbot::test::make_non_regular_paths((dir / "image").string(), "m.pgm")) {
    write_text(dir / "i.yaml", "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\n" + kYamlTail);
    const std::string msg = aimbot::test::quick_input_error([&] { aimbot::io::read_map((dir / "i.yaml").string()); }, image);
    EXPECT_NE(msg.find(image + ": map image "), std::string::npos) << kind << ": " << msg;
  }
}
