#!/usr/bin/env bash
# How much of a frame grows with the triangle count: renders a scan and the same scan with every
# triangle split in four TIMES times (same shape, same pixels), and prints the per-pass medians
# and the ratio of the frame times. Run from the repository root after building the release
# preset; GL needs an X server (xvfb-run -a bash bench/frame-ratio.sh).
#   bench/frame-ratio.sh [SCAN] [TIMES] [FRAMES]
set -euo pipefail
bin=${OPAL_BIN:-build/release/bin}
scan=${1:-resources/samples/molar_lower_with_roots.ply}
times=${2:-2}
frames=${3:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/opal-bench-subdivide" "$scan" "$work/subdivided.ply" "$times" >/dev/null
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
median() {  # FILE KEY: the median of a pass ("layers") or of the frame ("frame")
  python3 - "$1" "$2" <<'PY'
import json, sys
stats = json.load(open(sys.argv[1]))
if sys.argv[2] == "frame":
    print(f"{stats['frame_gpu']['median_ms']:.1f}")
else:
    print(next(f"{p['median_ms']:.1f}" for p in stats['passes_gpu'] if p['pass'] == sys.argv[2]))
PY
}
for which in original subdivided; do
  file=$scan; [ "$which" = subdivided ] && file=$work/subdivided.ply
  "$bin/opal-render" "$file" --frames "$frames" --stats "$work/$which.json" -o "$work/$which.png" >/dev/null 2>&1
  triangles=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['triangles'])" "$work/$which.json")
  echo "$which: $triangles triangles, frame $(median "$work/$which.json" frame) ms" \
       "(layers $(median "$work/$which.json" layers), tooth-shading $(median "$work/$which.json" tooth-shading)," \
       "display $(median "$work/$which.json" display))"
done
python3 -c "import json,sys; a,b=(json.load(open(f))['frame_gpu']['median_ms'] for f in sys.argv[1:]); print(f'ratio {b/a:.2f}')" \
  "$work/original.json" "$work/subdivided.json"
