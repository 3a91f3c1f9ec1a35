#!/bin/sh
# CI (issue 22, points 3 and 4): stages the plugin (package_plugin.sh), compiles the staged core as one translation
# unit with only the staged include folders, for Linux (g++) and for Windows (MinGW-w64), and builds the `unity`
# preset (the core and the pawn's stand-in check, each module one unit). Exit status: non-zero if any part fails.
# Usage: sh Tools/Terramechanics/plugin_checks.sh    (works in build/plugin and build-unity)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/ci_packages.sh"
need_packages cmake g++ nlohmann-json3-dev libfmt-dev libcli11-dev g++-mingw-w64-x86-64-posix
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)

work=$root/build/plugin
sh "$here/package_plugin.sh" "$work"
core=$work/Acres/Source/AcresCore
json=$work/Acres/Source/ThirdParty/NlohmannJson/include
# The unity file lists every staged core source, the platform files first (the Windows API header before the
# model's code is the harder order), as UnrealBuildTool's unity build would put them in one unit.
unity=$work/AcresCoreUnity.cpp
{
  echo "// Every source of the staged AcresCore module in one translation unit (plugin_checks.sh)."
  find "$core/Private/Platform" -name '*.cpp' | LC_ALL=C sort | sed 's/.*/#include "&"/'
  find "$core/Private" -maxdepth 1 -name '*.cpp' | LC_ALL=C sort | sed 's/.*/#include "&"/'
} > "$unity"
flags="-std=c++20 -O0 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror"
includes="-I$core/Public -I$core/Private -isystem $json"
# shellcheck disable=SC2086
g++ $flags $includes -MD -MF "$work/linux.d" -c "$unity" -o "$work/linux.o" > "$work/linux.log" 2>&1 &
linux=$!
# shellcheck disable=SC2086
x86_64-w64-mingw32-g++-posix $flags $includes -c "$unity" -o "$work/windows.o" > "$work/windows.log" 2>&1 &
windows=$!
failed=0
check() { # check NAME PID: the status of one compile
  if wait "$2"; then
    echo "plugin_checks.sh: the staged core compiles as one unit for $1"
  else
    cat "$work/$1.log"
    echo "plugin_checks.sh: the staged core does NOT compile as one unit for $1" >&2
    failed=1
  fi
}
check linux "$linux"
check windows "$windows"
# The Linux compile read nlohmann-json from the staged copy, not from the system's /usr/include.
if [ -f "$work/linux.d" ]; then
  if grep -q "/usr/include/nlohmann" "$work/linux.d" || ! grep -q "$json/nlohmann/json.hpp" "$work/linux.d"; then
    echo "plugin_checks.sh: the Linux compile did not take nlohmann/json.hpp from $json" >&2
    failed=1
  fi
fi
[ "$failed" = 0 ]

cmake --preset unity > /dev/null
cmake --build --preset unity --parallel "$jobs"
echo "plugin_checks.sh: the unity preset built AcresCore and AcresPawnSyntax"
