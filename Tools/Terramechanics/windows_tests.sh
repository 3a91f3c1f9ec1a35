#!/bin/sh
# CI (issue 22, point 2): builds the `windows` preset (the core and the core's tests that start no CLI, for
# MinGW-w64) and runs physics_tests_windows.exe under Wine with a private WINEPREFIX in the build folder. Prints the
# GoogleTest summary (the whole log when a test fails) and exits with the test binary's status.
# Usage: sh Tools/Terramechanics/windows_tests.sh [GoogleTest options, e.g. --gtest_filter=FileIO.*]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/ci_packages.sh"
need_packages cmake g++-mingw-w64-x86-64-posix wine64 googletest nlohmann-json3-dev
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset windows > /dev/null
cmake --build --preset windows --parallel "$jobs"

build=$root/build-windows
wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
server=$(command -v wineserver || echo /usr/lib/wine/wineserver)
export WINEPREFIX="$build/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
mkdir -p "$WINEPREFIX"
status=0
"$wine" "$build/physics_tests_windows.exe" "$@" > "$build/tests.log" 2>&1 || status=$?
"$server" -k 2>/dev/null || true # the prefix's server started with this run; it ends with it
if [ "$status" = 0 ]; then
  grep -E '^\[==========\]|^\[  PASSED  \]|^\[  FAILED  \]|^  YOU HAVE' "$build/tests.log"
else
  cat "$build/tests.log"
fi
echo "windows_tests.sh: physics_tests_windows.exe under Wine: exit status $status"
exit "$status"
