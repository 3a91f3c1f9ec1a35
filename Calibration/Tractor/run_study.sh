#!/bin/sh
# Re-runs the soil-weather study of this folder: builds the tools and writes soil_weather_results.md, its CSV and
# its plots here. About ten seconds after the build.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
sh Tools/Terramechanics/build.sh >/dev/null
Tools/Terramechanics/terramechanics calibrate --out Calibration/Tractor
