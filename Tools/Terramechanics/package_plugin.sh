#!/bin/sh
# Stages the drop-in Unreal plugin at DIR/Acres (Docs/Engine.md, "Install"):
#   Acres.uplugin
#   Config/DefaultInput.ini             the pawn's axis mappings (AcresThrottle, AcresBrake, AcresSteer)
#   Source/Acres                        the pawn module (glue only)
#   Source/AcresCore                    the engine-free core (Public, Private, Module, AcresCore.Build.cs)
#   Source/ThirdParty/NlohmannJson      NlohmannJson.Build.cs, include/nlohmann/ (json.hpp and the headers it
#                                       includes, copied from the installed nlohmann-json3-dev) and LICENSE.txt
#                                       (the package's copyright file: the MIT/Expat licence)
#   Content/Simulation                  tractor.json, polaris.json, soil_library.json, ACRE/ with its .u8 grids
# Usage: sh Tools/Terramechanics/package_plugin.sh DIR    (DIR/Acres is replaced; DIR is created)
# NLOHMANN_JSON_DIR (default /usr/include/nlohmann) and NLOHMANN_JSON_COPYRIGHT name other copies of the package.
set -eu
if [ $# -ne 1 ] || [ -z "$1" ]; then
  echo "usage: sh Tools/Terramechanics/package_plugin.sh DIR   (stages DIR/Acres)" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd -P)
json=${NLOHMANN_JSON_DIR:-/usr/include/nlohmann}
licence=${NLOHMANN_JSON_COPYRIGHT:-/usr/share/doc/nlohmann-json3-dev/copyright}
for f in "$json/json.hpp" "$licence"; do
  if [ ! -f "$f" ]; then
    echo "package_plugin.sh: $f not found: install nlohmann-json3-dev (apt-get install nlohmann-json3-dev)" >&2
    exit 1
  fi
done
mkdir -p -- "$1"
out=$(cd -- "$1" && pwd -P)/Acres
case "$out" in
  "$root"/Acres) echo "package_plugin.sh: DIR must not be the repository root (it would replace Acres/)" >&2; exit 2 ;;
esac
rm -rf -- "$out"
mkdir -p "$out/Config" "$out/Source/AcresCore" "$out/Source/ThirdParty/NlohmannJson/include" "$out/Content/Simulation/ACRE"

cp "$root/Acres/Acres.uplugin" "$out/"
cp "$root/Acres/Config/DefaultInput.ini" "$out/Config/"
cp -R "$root/Acres/Source/Acres" "$out/Source/"
for part in Public Private Module AcresCore.Build.cs; do
  cp -R "$root/Acres/Source/AcresCore/$part" "$out/Source/AcresCore/"
done
cp "$root/Acres/Source/ThirdParty/NlohmannJson/NlohmannJson.Build.cs" "$out/Source/ThirdParty/NlohmannJson/"
cp -R "$json" "$out/Source/ThirdParty/NlohmannJson/include/"
cp "$licence" "$out/Source/ThirdParty/NlohmannJson/LICENSE.txt"

sim="$root/Content/Simulation"
cp "$sim/tractor.json" "$sim/polaris.json" "$sim/soil_library.json" "$out/Content/Simulation/"
cp "$sim/ACRE/"*.json "$sim/ACRE/"*.u8 "$sim/ACRE/README.md" "$out/Content/Simulation/ACRE/"

# A staged plugin holds no build-system file of this repository and nothing outside the list above.
for f in "$out/Config/DefaultInput.ini" "$out/Content/Simulation/ACRE/surfaces.u8" "$out/Content/Simulation/ACRE/soil_units.u8" \
         "$out/Source/ThirdParty/NlohmannJson/include/nlohmann/json.hpp"; do
  [ -s "$f" ] || { echo "package_plugin.sh: $f is missing or empty" >&2; exit 1; }
done
echo "package_plugin.sh: staged $out ($(find "$out" -type f | wc -l | tr -d ' ') files)"
