#!/usr/bin/env bash
# dodgebench setup: installs every system dependency from Debian 12 packages, configures and
# builds the project, then optionally runs something. Idempotent: when everything is installed
# and built it only checks the packages and runs an incremental build (seconds).
#
#   ./setup.sh               install missing dependencies, configure, build (Release, ./build)
#   ./setup.sh demo          ... then run the main job (`dodgebench run`: the built-in policies
#                            on the dodgedrone-medium test suite, about half a minute on 2 cores)
#   ./setup.sh test          ... then run the whole test suite (ctest)
#   ./setup.sh --deps-only   only install dependencies
#   ./setup.sh --preset debug [test]   the ASan/UBSan build in ./build-debug instead
#
# Works as root or through sudo; touches nothing outside apt and the build folders.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

preset=release
action=build
deps_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --deps-only) deps_only=1 ;;
    --preset) preset="${2:?--preset needs a name (release or debug)}"; shift ;;
    demo|test) action="$1" ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
case "$preset" in
  release) build_dir=build ;;
  debug) build_dir=build-debug ;;
  *) echo "setup.sh: unknown preset '$preset' (release or debug)" >&2; exit 2 ;;
esac

# Build tools and the libraries: Bullet, FCL, Eigen, LibTorch, assimp, Ceres, GoogleTest, plus
# yaml-cpp, CLI11 and Google Benchmark; for `dodgebench report`'s tests and PNG charts, Chromium
# and matplotlib; for the user guide's example policies (docs/guide/examples/, test
# Docs.GuideExamples), Debian's PyTorch for Python, the same version (1.13) as libtorch-dev;
# for the Python module (python/), pybind11, NumPy and pytest; for runs and training over many
# processes (mpirun), OpenMPI.
# This list is the single source of truth.
packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libbullet-dev libfcl-dev libassimp-dev libceres-dev zlib1g-dev
  libtorch-dev libopenblas0-pthread libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium python3-matplotlib python3-torch
  python3-dev python3-pybind11 python3-numpy python3-pytest
  openmpi-bin libopenmpi-dev
)
# `dodgebench report` bundles its browser code with npm (web/); Node.js may already come from
# elsewhere (NodeSource's nodejs carries its own npm), so Debian's are installed only if absent.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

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
# The report's JavaScript libraries (three.js, Observable Plot, d3, esbuild, playwright-core),
# pinned by web/package-lock.json; fetched again only when the lock file changed.
lock_sum=$(sha256sum web/package-lock.json | cut -d' ' -f1)
if [ "$(cat web/node_modules/.dodgebench-lock 2>/dev/null)" != "$lock_sum" ]; then
  echo "setup.sh: npm ci in web/"
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > web/node_modules/.dodgebench-lock
fi
[ "$deps_only" -eq 1 ] && exit 0

[ -f "$build_dir/CMakeCache.txt" ] || cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
echo "setup.sh: the Python module: PYTHONPATH=$PWD/$build_dir/python /usr/bin/python3 -c 'import dodgebench'"

case "$action" in
  demo)
    echo
    echo "\$ dodgebench run --out $build_dir/demo-run"
    rm -rf "$build_dir/demo-run"
    "$build_dir/bin/dodgebench" run --out "$build_dir/demo-run"
    ;;
  test)
    ctest --preset "$preset"
    ;;
esac
