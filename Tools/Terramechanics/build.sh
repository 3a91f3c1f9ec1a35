#!/bin/sh
# Configures and builds Acres terramechanics from a clean checkout, then leaves the binaries
#   Tools/Terramechanics/physics_tests, terramechanics and terramechanics_bench
# Usage: sh Tools/Terramechanics/build.sh [extra cmake -D options]
# Missing Debian packages are installed when this runs as root with apt; otherwise they are named.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${ACRES_BUILD_DIR:-$root/build}

# libbullet-dev: drive --engine bullet (BulletHost.h); parallel: the sweep's shards (Docs/Sweeps.md); pybind11 and python3-*: the Python module acres and its tests.
packages="cmake g++ make nlohmann-json3-dev libfmt-dev libgtest-dev libcli11-dev libbenchmark-dev libbullet-dev gnuplot-nox parallel
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-numpy python3-pandas python3-matplotlib
  python3-distributed"
. "$here/ci_packages.sh" # need_packages: installs the missing ones as root with apt, otherwise names them
# shellcheck disable=SC2086
need_packages $packages || { echo "build.sh: cannot go on without them" >&2; exit 1; }

jobs=$(nproc 2>/dev/null || echo 2)
generator=""
command -v ninja >/dev/null 2>&1 && generator="-G Ninja"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -g1: line tables only (stack traces keep files and lines); GCC emits the same machine code as with -g.
  # shellcheck disable=SC2086
  cmake -S "$root" -B "$build" $generator -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "$@"
elif [ $# -gt 0 ]; then
  cmake -S "$root" -B "$build" "$@"
fi
cmake --build "$build" --parallel "$jobs"
for b in physics_tests terramechanics terramechanics_bench; do
  if [ -x "$build/Tools/Terramechanics/$b" ]; then
    ln -sf "$build/Tools/Terramechanics/$b" "$here/$b"
  fi
done
echo "build.sh: built into $build; binaries in Tools/Terramechanics; the Python module in $build/python"
