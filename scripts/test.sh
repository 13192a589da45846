#!/usr/bin/env bash
# Installs what Opal needs, builds it with the CI preset (warnings are errors) and runs the
# whole test suite. GL and GUI tests run on Mesa's llvmpipe under a virtual X server.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-debian.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
# Two cores: two tests at a time. One virtual X server serves them all.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset ci -j2
