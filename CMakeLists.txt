cmake_minimum_required(VERSION 3.25)
project(aimbot VERSION 0.12.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(embree 3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CycloneDDS 0.10 REQUIRED)  # hal/dds: ROS 2 over DDS

# Warnings as errors on our code only (third-party headers come in as SYSTEM).
# GCC 12 reports false -Wmaybe-uninitialized inside Eigen's inlined SSE
# kernels at -O2 (GCC bug 105593 family); it stays a warning, not an error.
function(aimbot_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-error=maybe-uninitialized)
endfunction()

# AddressSanitizer + UndefinedBehaviorSanitizer on every target of ours
# (tools/test_sanitizers.sh; issue 14 part 4). Debian's libraries (PCL,
# OpenCV, Embree, Bullet, rosbag, Cyclone DDS, ...) are not instrumented:
# only their crashes and leaks show. UB stops the process, it is not a
# message among the test output.
option(AIMBOT_SANITIZE "Build with -fsanitize=address,undefined (GCC's libasan and libubsan)" OFF)
if(AIMBOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
set(AIMBOT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real public data (tests skip when absent)")

add_subdirectory(hal)
add_subdirectory(io)
add_subdirectory(hal/replay)
add_subdirectory(hal/real)
add_subdirectory(hal/dds)
add_subdirectory(sim)
add_subdirectory(sim/devices)
add_subdirectory(eval)
add_subdirectory(stack)
add_subdirectory(tools)
option(AIMBOT_BUILD_TESTS "Build tests and benchmarks" ON)
if(AIMBOT_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
