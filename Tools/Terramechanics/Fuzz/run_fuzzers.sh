#!/bin/sh
# Runs every libFuzzer target for SECONDS each (default 10) from the seeds: the shipped content files, the small
# seeds beside this script (deep nesting, huge dimensions; the farm-state target recomputes the checksum of every
# input, so crafted saves reach the content checks) and the inputs a fuzzer once failed on (seeds/surface_polygons: regressions, run
# first). The working corpora grow in build-fuzz/corpus/ between runs.
#   cmake --preset fuzz && cmake --build --preset fuzz && sh Tools/Terramechanics/Fuzz/run_fuzzers.sh 600
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
bin=${ACRES_FUZZ_BUILD:-$root/build-fuzz}/Tools/Terramechanics
seconds=${1:-10}
corpus=${ACRES_FUZZ_BUILD:-$root/build-fuzz}/corpus
seed() { mkdir -p "$corpus/$1"; shift; for f in "$@"; do cp "$f" "$corpus/$(basename "$(dirname "$f")")_$(basename "$f")" 2>/dev/null || true; done; }
mkdir -p "$corpus"
for t in config soil_library surface_polygons u8_grid farm_state sweep_spec shard_header route model; do mkdir -p "$corpus/$t"; done
cp "$root/Content/Simulation/tractor.json" "$root/Content/Simulation/polaris.json" "$corpus/config/"
cp "$here/seeds/config/"* "$corpus/config/" # deep nesting, a duplicate key, a NUL and garbage after the value
cp "$root/Content/Simulation/soil_library.json" "$corpus/soil_library/"
cp "$root/Content/Simulation/ACRE/surface_polygons.json" "$corpus/surface_polygons/"
cp "$here/seeds/surface_polygons/"* "$corpus/surface_polygons/" # inputs the fuzzer once failed on (regressions)
cp "$here/seeds/u8_grid/"* "$corpus/u8_grid/"
cp "$here/seeds/farm_state/"* "$corpus/farm_state/"
cp "$root/Calibration/Sweeps/example_spec.json" "$here/seeds/sweep_spec/"* "$corpus/sweep_spec/"
cp "$here/seeds/shard_header/"* "$corpus/shard_header/"
cp "$root/Content/Simulation/Routes/"*.csv "$here/seeds/route/"* "$corpus/route/"
status=0
for t in config soil_library surface_polygons u8_grid farm_state sweep_spec shard_header route model; do
  echo "== fuzz_$t: $seconds s"
  # Dictionaries: the JSON tokens and key names, or the binary magics and sizes at their limits (dicts/).
  case $t in u8_grid|farm_state) dict="$here/dicts/binary.dict" ;; route) dict="$here/dicts/route.dict" ;; *) dict="$here/dicts/json.dict" ;; esac
  if ! "$bin/fuzz_$t" -max_total_time="$seconds" -max_len=200000 -rss_limit_mb=4096 -print_final_stats=1 \
      -dict="$dict" \
      -artifact_prefix="$corpus/crash_${t}_" "$corpus/$t" > "$corpus/fuzz_$t.log" 2>&1; then
    echo "fuzz_$t FAILED:"; tail -n 40 "$corpus/fuzz_$t.log"; status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$corpus/fuzz_$t.log" | tr '\n' ' '; echo
  fi
done
exit $status
