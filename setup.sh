#!/usr/bin/env bash
# dodgebench setup: installs every system dependency from Debian 12 packages, then configures and
# builds the project. Idempotent: when everything is installed and built it only runs an
# incremental build (a few seconds).
#
#   ./setup.sh              install dependencies (if missing), configure and build (Release)
#   ./setup.sh --deps-only  only install dependencies
#   ./setup.sh --preset debug   build another CMake preset (see CMakePresets.json)
#
# Works as root or through sudo. Never touches anything outside apt and ./build*.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

preset=release
deps_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --deps-only) deps_only=1 ;;
    --preset) preset="${2:?--preset needs a name}"; shift ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

# Build tools and the seven libraries (Bullet, FCL, Eigen, LibTorch, assimp, Ceres, GoogleTest),
# plus yaml-cpp and Google Benchmark. Keep this list the single source of truth.
packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libbullet-dev libfcl-dev libassimp-dev libceres-dev
  libtorch-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  echo "setup.sh: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#packages[@]} Debian packages present"
fi

[ "$deps_only" -eq 1 ] && exit 0

jobs=$(nproc)
if [ ! -f "build/$preset/CMakeCache.txt" ] && [ ! -f "build/CMakeCache.txt" -o "$preset" != release ]; then
  cmake --preset "$preset"
fi
cmake --build --preset "$preset" -j "$jobs"
