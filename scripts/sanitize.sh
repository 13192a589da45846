#!/usr/bin/env bash
# Builds Opal with clang's AddressSanitizer and UndefinedBehaviorSanitizer (the same build has the
# fuzz targets of scripts/fuzz.sh) and runs the whole test suite under them, the GL and GUI tests
# too: any report fails its test (halt on error). Leak detection is off, since Mesa and Qt keep
# allocations alive to the end on purpose. CI runs it; docs/reliability.md has the figures.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-debian.sh --fuzz
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
# Five tests build robust dentines of the shared scans (up to 54k triangles) or render them all:
# minutes each under the sanitizers, for code the bundled samples' tests already run there. They
# run in the release pass of CI; here they are left out, to keep CI under 25 minutes.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset sanitize -j2 \
  -E '^(RenderTest\.EverySharedScanRendersFramedAndNotBlank|DentineGuarantees\.RobustDentineOfTheSharedScansStaysInsideAtTheIntendedThickness|DentineGuarantees\.OnAStoneArchThatCrossesItselfTheDentineLeavesOutWhatCrossesWhereItHasNoInside|DentineGuarantees\.AnEditOfAStoneArchWithFacesLeftOutIsUpdatedWhereItReaches|DentineGuarantees\.StrokesOverAnOpenSheetAreUpdatedWhereTheyReach)$'
