#!/usr/bin/env bash
# Installs the Debian 12 packages AIMBot needs (only those missing), then
# configures and builds it in ./build (Release, ccache when present).
# AIMBOT_BUILD_TARGETS limits the build to some targets (default: all).
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config ccache
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
  libopencv-dev libosmesa6-dev libembree-dev libbullet-dev libsdformat-dev liburdfdom-dev libtinyxml2-dev libconsole-bridge-dev libtinyobjloader-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-msgs-dev libtf2-msgs-dev zlib1g-dev
  libpcl-dev libompl-dev libnanoflann-dev libopenni2-dev cyclonedds-dev cyclonedds-tools
  libgtest-dev libgmock-dev libbenchmark-dev
)
# The test set-up adds what only the tests need (tools/test.sh: chromium).
read -r -a extra <<< "${AIMBOT_EXTRA_PACKAGES:-}"
PACKAGES+=("${extra[@]}")

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

JOBS="${AIMBOT_JOBS:-$(nproc 2>/dev/null || echo 2)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${AIMBOT_DATA_DIR:+-DAIMBOT_DATA_DIR="$AIMBOT_DATA_DIR"} >/dev/null
# AIMBOT_BUILD_TARGETS: only these (the quickstart builds just the command).
read -r -a targets <<< "${AIMBOT_BUILD_TARGETS:-}"
target_args=()
((${#targets[@]})) && target_args=(--target "${targets[@]}")
cmake --build build -j "$JOBS" "${target_args[@]}"
