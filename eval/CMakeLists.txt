# eval: trajectory metrics, pass/fail criteria, metrics.json and the HTML/PNG
# report. The only place ground truth meets estimates.
# OSMesa (software GL, no display) renders point clouds for the report; only
# render_osmesa.cpp sees it. GLOBAL: consumers of the static library link it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
add_library(aimbot_eval
  src/trajectory_metrics.cpp
  src/metrics_report.cpp
  src/report.cpp
  src/plot.cpp
  src/slam_benchmark.cpp
  src/map_metrics.cpp
  src/model_metrics.cpp
  src/localization_metrics.cpp
  src/surface_visibility.cpp
  src/navigation_metrics.cpp
  src/plan_coverage.cpp
  src/rooms.cpp
  src/render_osmesa.cpp
)
target_include_directories(aimbot_eval PUBLIC include)
target_link_libraries(aimbot_eval
  PUBLIC aimbot_io
  PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc PkgConfig::OSMESA
)
aimbot_warnings(aimbot_eval)
