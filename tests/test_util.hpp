// Helpers for tests: temporary folders and tiny SDF worlds written on the fly.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace aimbot::test {

// The real public data (../shared/data), through its one setting:
// AIMBOT_DATA_DIR, else the build's default. Tests skip when files are absent.
inline std::filesystem::path data_dir() {
  const char* env = std::getenv("AIMBOT_DATA_DIR");
#ifdef AIMBOT_DATA_DIR_DEFAULT
  return env ? env : AIMBOT_DATA_DIR_DEFAULT;
#else
  return env ? env : "../shared/data";
#endif
}

inline std::string temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "aimbot_tests" /
                                  (std::string(info->test_suite_name()) + "." + info->name()) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline std::string write_file(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

// One static box model (visual + collision) as SDF text.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string sdf_box(const std::string& name, double x, double y, double z, double sx, double sy, double sz,
                           double yaw = 0.0, const std::string& extra_material = "") {
  std::ostringstream s;
  s << "<model name='" << name << "'><static>true</static><pose>" << x << " " << y << " " << z << " 0 0 " << yaw
    << "</pose><link name='link'>"
    << "<visual name='visual'><geometry><box><size>" << sx << " " << sy << " " << sz << "</size></box></geometry>"
    << "<material><diffuse>0.8 0.2 0.2 1</diffuse>" << extra_material << "</material></visual>"
    << "<collision name='collision'><geometry><box><size>" << sx << " " << sy << " " << sz
    << "</size></box></geometry></collision></link></model>\n";
  return s.str();
}

inline std::string sdf_world(const std::string& models) {
  return "<?xml version='1.0'?>\n<sdf version='1.8'><world name='test'>\n" + models + "</world></sdf>\n";
}

// A closed 10 x 8 m room (inner walls at x = 0, 10 and y = 0, 8), walls 0.2 m
// thick and 2.5 m high, with a floor.
inline std::string room_models() {
  return sdf_box("floor", 5, 4, -0.05, 12, 10, 0.1) + sdf_box("wall_w", -0.1, 4, 1.25, 0.2, 8.4, 2.5) +
         sdf_box("wall_e", 10.1, 4, 1.25, 0.2, 8.4, 2.5) + sdf_box("wall_s", 5, -0.1, 1.25, 10.4, 0.2, 2.5) +
         sdf_box("wall_n", 5, 8.1, 1.25, 10.4, 0.2, 2.5);
}

}  // namespace aimbot::test
