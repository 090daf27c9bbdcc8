#!/usr/bin/env bash
# The unit tests and the fuzz corpus under AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer (issue 14 part 4).
# Configures ./build-asan (-DAIMBOT_SANITIZE=ON, RelWithDebInfo at -O1,
# ccache when present), builds the `unit_tests` target only (no benchmarks),
# then runs every CTest test but the `benchmark` and `scenario` labels (the
# scenarios are whole missions, too slow instrumented) and test_fuzz over
# its corpus (seeds and regressions, AIMBOT_FUZZ_RUNS mutations per target).
# A sanitizer report aborts the test it happens in: the test fails and its
# output names the report.
# AIMBOT_JOBS (default 2), AIMBOT_ASAN_TIMEOUT_FACTOR (every test's timeout
# times this, default 3: 600 s becomes 1800 s),
# AIMBOT_FUZZ_RUNS (default 200, as in CI) tune it; extra arguments go to ctest
# (e.g. -R Fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${AIMBOT_JOBS:-2}"
start=$(date +%s)

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DAIMBOT_SANITIZE=ON -DAIMBOT_TEST_TIMEOUT_FACTOR="${AIMBOT_ASAN_TIMEOUT_FACTOR:-3}" ${AIMBOT_DATA_DIR:+-DAIMBOT_DATA_DIR="$AIMBOT_DATA_DIR"} >/dev/null
# detect_leaks: LeakSanitizer at exit; abort_on_error: a report is a crash
# (CTest sees a failed test, not a message). The suppressions name leaks in
# Debian's libraries we cannot fix, one comment each. Set before the build:
# gtest_discover_tests runs each test executable to list its tests.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizer_leaks.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
cmake --build build-asan -j "$JOBS" --target unit_tests
built=$(date +%s)
export AIMBOT_FUZZ_RUNS="${AIMBOT_FUZZ_RUNS:-200}"

# Excluded: OpenNi2Camera.StreamsFramesFromOpenNi2sTestDevice. OpenNI2's
# test driver (libDummyDevice, libopenni2-0 2.2) never stops its stream
# thread: it outlives VideoStream::stop()/destroy() and Device::close(), and
# crashes in the driver some time later (under ASan, at exit, during the leak
# check; uninstrumented too, when one process opens the camera repeatedly:
# --gtest_repeat=20 segfaults). Not our code; tools/test.sh still runs it.
cd build-asan
status=0
ctest -LE "benchmark|scenario" -E "^OpenNi2Camera\.StreamsFramesFromOpenNi2sTestDevice$" -j "$JOBS" --output-on-failure "$@" || status=$?
end=$(date +%s)
echo "test_sanitizers: build $((built - start)) s, tests $((end - built)) s, status $status"
exit "$status"
