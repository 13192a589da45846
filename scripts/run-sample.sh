#!/usr/bin/env bash
# Installs what Opal needs, builds it (release preset) and opens the bundled sample: in a window
# where there is a display, otherwise rendered headless to a PNG whose path it prints.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-debian.sh
cmake --preset release >/dev/null
cmake --build --preset release

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/release/bin/opal "$@"
fi
output="${OPAL_SAMPLE_OUTPUT:-$PWD/build/release/opal-sample.png}"
echo "No display: rendering the sample headless."
QT_QPA_PLATFORM=xcb xvfb-run -a build/release/bin/opal-render "$@" -o "$output"
