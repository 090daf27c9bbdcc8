// Generated seeds: a few small inputs per format, valid ones (so mutations
// start deep inside the parser) and the variants a reader branches on (ASCII
// and binary, with and without normals or colour, each map mode, a stream of
// telegrams with junk between them). The binary clouds come from the
// project's own writers, so the seeds are what the robot writes.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "aimbot/io/cloud_io.hpp"
#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"
#include "seeds.hpp"

namespace aimbot::fuzz {
namespace {

hal::PointCloud small_cloud(bool normals, bool colours) {
  hal::PointCloud c;
  for (int i = 0; i < 5; ++i) {
    c.points.emplace_back(0.1f * i, -0.2f * i, 1.0f + 0.05f * i);
    if (normals) c.normals.emplace_back(0.0f, 0.0f, 1.0f);
    if (colours) c.colors.emplace_back(static_cast<std::uint8_t>(40 * i), 128, 255);
  }
  return c;
}

template <class Write>
std::string written(const std::string& name, Write&& write) {
  const std::string path = scratch_dir() + "/seed_" + name;
  write(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Isometry3d camera_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(4.0, 3.0, 1.2));
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()));
  return T;
}

std::string binary_pcd(bool normals) {
  return written(normals ? "n.pcd" : "c.pcd", [&](const std::string& p) { io::write_pcd(p, small_cloud(normals, true), camera_pose()); });
}

std::string hex(unsigned v) {
  char s[16];
  std::snprintf(s, sizeof s, "%X", v);
  return s;
}

// An LMS100 measurement telegram body as the driver's tests build it.
std::string telegram(unsigned counter, int beams, bool rssi) {
  std::string t = "sSN LMDscandata 1 1 89A27F 0 0 2E0 " + hex(counter) +
                  " 5E8F1C 5E9C8A 0 0 0 0 0 1388 168 0 1 DIST1 3F800000 00000000 FFF92230 1388 " + hex(static_cast<unsigned>(beams));
  // += piecewise: GCC 12 warns falsely (-Wrestrict) on " " + std::string.
  for (int i = 0; i < beams; ++i) {
    t += ' ';
    t += hex(static_cast<unsigned>(i % 7 == 0 ? 0 : 500 + 10 * i));
  }
  if (rssi) {
    t += " 1 RSSI1 3F800000 00000000 FFF92230 1388 " + hex(static_cast<unsigned>(beams));
    for (int i = 0; i < beams; ++i) {
      t += ' ';
      t += hex(static_cast<unsigned>(i * 9 % 256));
    }
  } else {
    t += " 0";
  }
  return t + " 0 0 0 0 0";
}

// A 3DM-GX1 0x31 reply with a correct checksum, then the flag byte (fuzz_gx1).
std::string gx1_reply(const std::int16_t (&words)[10], std::uint8_t flag) {
  std::string r(1, '\x31');
  std::uint16_t sum = 0x31;
  for (int i = 0; i < 10; ++i) {
    const auto w = static_cast<std::uint16_t>(words[i]);
    r += static_cast<char>(w >> 8);
    r += static_cast<char>(w & 0xff);
    sum = static_cast<std::uint16_t>(sum + w);
  }
  r += static_cast<char>(sum >> 8);
  r += static_cast<char>(sum & 0xff);
  return r + static_cast<char>(flag);
}

std::map<std::string, std::vector<std::string>> make_seeds() {
  std::map<std::string, std::vector<std::string>> s;
  const std::string marker = kMapImageMarker;
  const std::string yaml = "image: map.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const std::string p5 = std::string("P5\n4 3\n255\n") + std::string("\x00\xfe\xcd\x00\xfe\xfe\xcd\x00\x10\x80\xf0\xff", 12);
  const std::string p2 = "P2\n# written by hand\n3 2\n15\n0 15 7\n15 0 3\n";
  const std::string p5_16 = std::string("P5 2 2 1000\n") + std::string("\x00\x00\x03\xe8\x01\xf4\x00\x10", 8);
  const std::string raw_yaml =
      "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 1.57]\nnegate: 1\noccupied_thresh: 0.9\nfree_thresh: 0.1\nmode: raw\n";
  s["map"] = {yaml + marker + p5, yaml + "mode: scale\n" + marker + p2, raw_yaml + marker + p5_16,
              yaml + "mode: trinary\n" + marker + p2, yaml};

  s["ply"] = {written("a.ply", [](const std::string& p) { io::write_ply(p, small_cloud(true, true)); }),
              written("b.ply", [](const std::string& p) { io::write_ply(p, small_cloud(false, false)); }),
              "ply\nformat ascii 1.0\ncomment hand-written\nelement camera 1\nproperty float f\nelement vertex 3\n"
              "property float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
              "property uchar blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0.5\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 nan 0 0 255\n3 0 1 2\n",
              "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\n"
              "property float ny\nproperty float nz\nend_header\n1 2 3 0 0 1\n4 5 6 0 1 0\n"};

  s["pcd"] = {binary_pcd(true), binary_pcd(false),
              "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3 4.2108e+06\nnan nan nan 0\n0.5 0.25 -1 1.1e-38\n",
              "VERSION .7\nFIELDS x y z normal_x normal_y normal_z hist\nSIZE 8 8 8 4 4 4 2\nTYPE F F F F F F U\nCOUNT 1 1 1 1 1 1 3\n"
              "WIDTH 2\nHEIGHT 1\nDATA ascii\n1 1 1 0 0 1 1 2 3\n2 2 2 1 0 0 4 5 6\n"};

  const std::string flaser = "FLASER 5 1.00 2.50 81.91 0.75 3.20 0.10 0.20 0.05 0.10 0.20 0.05 1146.123456 nohost 0.001\n";
  s["carmen"] = {"# CARMEN log\nPARAM robot_front_laser_max 81.9 nohost 0.0\nODOM 0.0 0.0 0.0 0.0 0.0 0.0 1146.100000 nohost 0.0\n" + flaser +
                     "ODOM 0.1 0.2 0.05 0.3 0.1 0.0 1146.200000 nohost 0.1\n\nFLASER 3 1 2 3 0.2 0.3 0.1 0.2 0.3 0.1 1146.3 nohost 0.2\n",
                 flaser};

  s["tum"] = {"# timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n1.1 0.1 0.0 0.0 0 0 0.0499792 0.99875\n"
              "1.2,0.2,0.01,0,0,0,0.0998334,0.995004\n\t1.3 0.3 0.02 0.001 0.001 0.002 0.149438 0.988771\n"};

  s["relations"] = {"# t1 t2 x y z roll pitch yaw\n976052857.599 976052857.998 0.1 0.001 0 0 0 0.01\n"
                    "976052857.998 976052858.398 0.12 -0.002 0 0 0 -0.02\n976052858.398 976052858.798 0.0 0.0 0 0 0 1.5707\n"};

  s["scan_folder"] = {"pc_20261213T152310.250000Z.pcd\n" + binary_pcd(false), "pc_19700101T000000.000000Z_1.pcd\n" + binary_pcd(true)};

  s["stanford_conf"] = {"camera -0.0172 -0.0936 -0.734 -0.0461723 0.970603 -0.235889 0.0124573\nbmesh bun000.ply 0 0 0 0 0 0 1\n"
                        "bmesh bun045.ply -0.0520211 -0.000383981 -0.0109223 0.00548449 -0.294635 -0.0038555 0.955586\n"};

  s["checked_yaml"] = {"name: fuzz\nx: 1.5\ni: 3\nc: 12\nb: true\nmode: b\np: [[1, 2], [3.5, -4]]\ns: [a, \"b c\"]\nsub: {y: 2}\n"
                       "items:\n  - {k: v}\n  - k: w\n",
                       "x: -1e4\ni: -1000\nb: false\nsub:\n  y: 10\n"};

  const std::string stx(1, '\x02'), etx(1, '\x03');  // CoLa-A framing
  s["cola_a"] = {telegram(0x2E4, 10, false), telegram(7, 6, true),
                 "junk" + stx + "sRA STlms 7 0 8 00:00:00 8 00:00:00 0" + etx + stx + telegram(1, 4, false) + etx + "\r\n" + stx +
                     telegram(2, 4, true) + etx};

  s["gx1"] = {gx1_reply({100, -200, 16384, 0, 0, -8192, 5, -5, 12, 0}, 0),
              gx1_reply({32767, -32768, -1, 32767, -32768, 1, 0, 0, 0, 0}, 1)};
  return s;
}

}  // namespace

std::vector<std::string> generated_seeds(const std::string& target) {
  static const std::map<std::string, std::vector<std::string>> seeds = make_seeds();
  const auto it = seeds.find(target);
  return it == seeds.end() ? std::vector<std::string>{} : it->second;
}

}  // namespace aimbot::fuzz
