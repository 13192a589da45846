#!/usr/bin/env bash
# Fuzzes the scan importer (one libFuzzer target per format: STL, PLY, OBJ, OFF), the session
# loader and its mesh reader, and the material parameter files, each for a bounded time, under
# ASan and UBSan.
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 60; CI runs a short smoke)
# Seeds are patches of the bundled scans and, where ../shared/data/scans is, of the shared ones.
# The corpus grows in build/sanitize/corpus/ from run to run. A crash stops with the input saved
# in build/sanitize/crashes/TARGET/: add it to tests/importer/regressions/ (the importer tests
# read every file there) and fix it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

bash scripts/setup-debian.sh --fuzz
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize --target opal-fuzz-import-stl opal-fuzz-import-ply opal-fuzz-import-obj \
  opal-fuzz-import-off opal-fuzz-params opal-fuzz-session opal-fuzz-session-mesh opal-fuzz-seeds
build=build/sanitize

scans=(resources/samples/*.ply resources/samples/*.obj)
if [ -d ../shared/data/scans ]; then
  for scan in ../shared/data/scans/*.{stl,ply,obj}; do [ -f "$scan" ] && scans+=("$scan"); done
fi
rm -rf "$build/seeds"
"$build/bin/opal-fuzz-seeds" "$build/seeds" "${scans[@]}"
mkdir -p "$build/seeds/params"
printf '{"enamel": {"sigma_s": [0.6, 1.05, 1.86], "g": 0.96, "t_max": 1.8}, "saliva": {"eta": 1.33}, "p_t": 0.5}' \
  >"$build/seeds/params/paper.json"
printf '{"dentine": {"sigma_a": 0.04, "eta": 1.54, "scattering": "paper"}, "saliva": false, "roughness_exponent": 1.3}' \
  >"$build/seeds/params/dentine.json"
# The regression inputs are seeds too, so that what once crashed is tried again first.
for format in stl ply obj off; do
  for kept in tests/importer/regressions/*."$format"; do
    [ -f "$kept" ] && cp "$kept" "$build/seeds/$format/"
  done
done

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
report="$build/fuzz-report.md"
echo "| target | seconds | executions | corpus | crashes |" >"$report"
echo "|---|---|---|---|---|" >>"$report"
# The session fuzzer's JSON refers to the seed session's meshes; they move out of its seeds (only
# the JSON is fuzzed) to where the fuzzer copies them from.
mv "$build/seeds/session/seed.opal-meshes" "$build/seeds/meshes-of-the-seed-session"
export OPAL_FUZZ_SESSION_MESHES="$PWD/$build/seeds/meshes-of-the-seed-session"
for target in import-stl import-ply import-obj import-off params session session-mesh; do
  seeds="$build/seeds/${target#import-}"
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="$build/fuzz-$target.log"
  echo "fuzz: opal-fuzz-$target for $seconds s"
  if ! "$build/bin/opal-fuzz-$target" "$corpus" "$seeds" -max_total_time="$seconds" -max_len=65536 \
       -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$crashes/" >"$log" 2>&1; then
    status=1
    echo "fuzz: opal-fuzz-$target FOUND A CRASH (log: $log, input: $crashes/)"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5 || true
  fi
  runs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" | tail -1 || echo "?")
  echo "| opal-fuzz-$target | $seconds | ${runs:-?} | $(ls "$corpus" | wc -l) | $(ls "$crashes" | wc -l) |" >>"$report"
done
cat "$report"
exit $status
