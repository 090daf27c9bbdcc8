# Fuzzing (issue 14 part 4): a fuzz target for every parser
# (fuzz_targets.hpp); the in-project mutation fuzzer `test_fuzz` (any
# compiler), which CTest runs short by default (AIMBOT_FUZZ_RUNS=200 per
# target) and long under the `benchmark` label (20000); and, with clang and
# -DAIMBOT_LIBFUZZER=ON, one libFuzzer executable per target, fuzz_<target>.

# What every target shares: scratch files, the contract check.
add_library(aimbot_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(aimbot_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(aimbot_fuzz_support PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(aimbot_fuzz_support PUBLIC aimbot_hal)
aimbot_warnings(aimbot_fuzz_support)

# The targets in groups by the library they fuzz, so that a libFuzzer
# executable builds only what its parser needs (fuzz_pcd: hal and io).
set(AIMBOT_FUZZ_GROUPS io eval sim tools drivers)
set(AIMBOT_FUZZ_LIBS_io aimbot_io)
set(AIMBOT_FUZZ_TARGETS_io map ply pcd carmen bag tum scan_folder stanford_conf checked_yaml)
set(AIMBOT_FUZZ_LIBS_eval aimbot_eval)
set(AIMBOT_FUZZ_TARGETS_eval relations)
set(AIMBOT_FUZZ_LIBS_sim aimbot_sim)
set(AIMBOT_FUZZ_TARGETS_sim sdf urdf obj texture)
set(AIMBOT_FUZZ_LIBS_tools aimbot_tools)
set(AIMBOT_FUZZ_TARGETS_tools scenario)
set(AIMBOT_FUZZ_LIBS_drivers aimbot_hal_real)
set(AIMBOT_FUZZ_TARGETS_drivers cola_a gx1)
foreach(group ${AIMBOT_FUZZ_GROUPS})
  add_library(aimbot_fuzz_${group} STATIC fuzz_targets_${group}.cpp)
  target_link_libraries(aimbot_fuzz_${group} PUBLIC aimbot_fuzz_support ${AIMBOT_FUZZ_LIBS_${group}})
  aimbot_warnings(aimbot_fuzz_${group})
endforeach()

# The mutation fuzzer: one test per target, discovered like every suite.
add_executable(test_fuzz mutation_fuzzer.cpp mutator.cpp seeds.cpp seeds_generated.cpp)
foreach(group ${AIMBOT_FUZZ_GROUPS})
  target_link_libraries(test_fuzz PRIVATE aimbot_fuzz_${group})
endforeach()
target_link_libraries(test_fuzz PRIVATE GTest::gtest)
target_compile_definitions(test_fuzz PRIVATE
  AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AIMBOT_FUZZ_FAILURES_DEFAULT="${CMAKE_BINARY_DIR}/fuzz_failures")
aimbot_warnings(test_fuzz)
math(EXPR aimbot_fuzz_timeout "600 * ${AIMBOT_TEST_TIMEOUT_FACTOR}")
gtest_discover_tests(test_fuzz DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${aimbot_fuzz_timeout})
# The long run: the same binary, 100 times the mutations (about half an hour
# on one core, most of it in libsdformat, some 60 ms per world).
add_test(NAME benchmark.fuzz COMMAND test_fuzz)
set_tests_properties(benchmark.fuzz PROPERTIES LABELS benchmark TIMEOUT 14400 ENVIRONMENT "AIMBOT_FUZZ_RUNS=20000")

option(AIMBOT_LIBFUZZER "Build one libFuzzer executable per fuzz target (clang only)" OFF)
if(AIMBOT_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AIMBOT_LIBFUZZER=ON needs clang (CC=clang CXX=clang++, Debian's clang and libclang-rt-14-dev); "
                        "the compiler is ${CMAKE_CXX_COMPILER_ID}. test_fuzz needs neither.")
  endif()
  # aimbot_warnings() passes GCC's -Wno-error=maybe-uninitialized, which
  # clang does not know (an error with -Werror): every target of ours built
  # so far ignores unknown warning options in this build.
  function(aimbot_targets_below dir out)
    get_property(found DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(sub ${subdirs})
      aimbot_targets_below(${sub} below)
      list(APPEND found ${below})
    endforeach()
    set(${out} ${found} PARENT_SCOPE)
  endfunction()
  aimbot_targets_below(${CMAKE_SOURCE_DIR} ours)
  foreach(t ${ours})
    get_target_property(type ${t} TYPE)
    if(type MATCHES "LIBRARY|EXECUTABLE" AND NOT type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${t} PRIVATE -Wno-unknown-warning-option)
    endif()
  endforeach()
  # Our parsers' libraries get libFuzzer's coverage instrumentation and the
  # sanitizers (UB is a crash, not a message), so libFuzzer sees their
  # branches and ASan their overflows; whatever links them gets the
  # sanitizer runtimes. Third-party parsers (yaml-cpp, libsdformat, ...) are
  # Debian's, uninstrumented: their bugs show as crashes only.
  set(AIMBOT_SANITIZERS address,undefined)
  set(instrumented aimbot_hal aimbot_io aimbot_eval aimbot_sim aimbot_hal_real aimbot_tools aimbot_fuzz_support)
  foreach(group ${AIMBOT_FUZZ_GROUPS})
    list(APPEND instrumented aimbot_fuzz_${group})
  endforeach()
  foreach(lib ${instrumented})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${AIMBOT_SANITIZERS} -fno-sanitize-recover=undefined
                                          -fno-omit-frame-pointer -g)
    target_link_options(${lib} INTERFACE -fsanitize=${AIMBOT_SANITIZERS})
  endforeach()
  foreach(group ${AIMBOT_FUZZ_GROUPS})
    foreach(t ${AIMBOT_FUZZ_TARGETS_${group}})
      add_executable(fuzz_${t} libfuzzer_main.cpp)
      target_compile_definitions(fuzz_${t} PRIVATE AIMBOT_FUZZ_TARGET=fuzz_${t})
      target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,${AIMBOT_SANITIZERS} -g)
      target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,${AIMBOT_SANITIZERS})
      target_link_libraries(fuzz_${t} PRIVATE aimbot_fuzz_${group})
      aimbot_warnings(fuzz_${t})
      target_compile_options(fuzz_${t} PRIVATE -Wno-unknown-warning-option)
    endforeach()
  endforeach()
endif()
