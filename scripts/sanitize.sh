#!/usr/bin/env bash
# Builds Opal with AddressSanitizer and UndefinedBehaviorSanitizer and runs the whole test suite
# under them: any report fails its test (halt on error). Leak detection is off, since Mesa and Qt
# keep allocations alive to the end on purpose. The build takes about a quarter of an hour on two
# cores, so CI does not run it yet; docs/reliability.md has the last run's result.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset sanitize -j2
