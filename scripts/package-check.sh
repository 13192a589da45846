#!/usr/bin/env bash
# Makes the packages from a build tree and uses them as their users would:
#  - a clinic installs opal_*.deb, runs the installed opal and opal-render on the bundled sample;
#  - a plugin developer installs opal-dev_*.deb, builds the example effect plugin
#    (examples/stains) out of tree against the installed SDK, runs its tests, and has the
#    installed opal and opal-render load it;
#  - the relocatable .tar.gz runs from wherever it is unpacked, and its SDK builds the example
#    there, as does an SDK installed with cmake --install --prefix anywhere.
# Then it removes the packages again. Needs root (or sudo) to install; asks nothing.
#   bash scripts/package-check.sh [BUILD_DIR]     (default: build/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build/ci}")
if [ "$(id -u)" -ne 0 ]; then exec sudo --preserve-env=DEBIAN_FRONTEND bash "$0" "$@"; fi
export DEBIAN_FRONTEND=noninteractive
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24" env QT_QPA_PLATFORM=xcb "$@"; }
step() { echo "package-check: $*"; }

work=$(mktemp -d /tmp/opal-package-check.XXXXXX)
remove_packages() {
  apt-get remove -y -q opal-dev opal >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap remove_packages EXIT

step "making the packages in $build"
(cd "$build" && rm -f opal*.deb opal-*.tar.gz && cpack -G "DEB;TGZ" >/dev/null)
deb=$(ls "$build"/opal_*.deb)
dev=$(ls "$build"/opal-dev_*.deb)
tarball=$(ls "$build"/opal-*-Linux.tar.gz)

step "installing $(basename "$deb") and $(basename "$dev")"
apt-get install -y -q --no-install-recommends "$deb" "$dev" >/dev/null
test -x /usr/bin/opal && test -x /usr/bin/opal-render

step "the installed opal and opal-render, as a clinic runs them"
opal --version | grep -q "^opal "
xvfb opal-render -o "$work/sample.png" --size 320x240 >/dev/null
test -s "$work/sample.png"
xvfb opal /usr/share/opal/samples/incisor_upper_central_lowpoly.obj --screenshot "$work/window.png" >/dev/null
test -s "$work/window.png"
opal-render --list-plugins | grep -q "loaded  render-pass  org.opal.pass.tooth-shading .*/usr/lib/opal/plugins/"
grep -q "MimeType=model/stl;model/obj;model/x-ply;" /usr/share/applications/org.opal.Opal.desktop
test -f /usr/share/icons/hicolor/scalable/apps/org.opal.Opal.svg

step "building the example plugin from the installed guide, against the installed SDK"
test -f /usr/share/doc/opal-dev/plugins.md
cp -r /usr/share/doc/opal-dev/examples/stains "$work/stains-source"
cmake -S "$work/stains-source" -B "$work/stains" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/stains" >/dev/null
xvfb ctest --test-dir "$work/stains" --output-on-failure -j2 | tail -3

step "the installed opal and opal-render load it"
OPAL_PLUGIN_PATH="$work/stains" opal-render --list-plugins | grep -q "loaded  render-pass  org.opal.example.stains"
OPAL_PLUGIN_PATH="$work/stains" xvfb opal-render --set stains.severity=1 --set stains.margin=0.35 \
  -o "$work/stained.png" --size 320x240 >/dev/null
OPAL_PLUGIN_PATH="$work/stains" xvfb opal --screenshot "$work/stained-window.png" 2>"$work/opal.err" >/dev/null
if grep -q "failed to load" "$work/opal.err"; then cat "$work/opal.err"; exit 1; fi
# Installed where Opal looks, as a clinic would get it.
cmake --install "$work/stains" --prefix /usr >/dev/null
opal-render --list-plugins | grep -q "loaded  render-pass  org.opal.example.stains .*/usr/lib/opal/plugins/opal-stains.so"
rm /usr/lib/opal/plugins/opal-stains.so

step "removing the packages"
apt-get remove -y -q opal-dev opal >/dev/null
test ! -e /usr/bin/opal && test ! -e /usr/lib/opal/plugins/opal-pass-layers.so && test ! -e /usr/include/opal

step "the relocatable tarball, unpacked anywhere"
mkdir -p "$work/unpacked"
tar -xzf "$tarball" -C "$work/unpacked"
root=$(ls -d "$work"/unpacked/opal-*)
"$root/bin/opal-render" --list-plugins | grep -q "loaded  scan-importer  org.opal.importer.openmesh .*$root/lib/opal/plugins/"
xvfb "$root/bin/opal-render" -o "$work/tarball.png" --size 160x120 >/dev/null
test -s "$work/tarball.png"

# The SDK is relocatable too: OpalConfig.cmake derives its paths from where it lies, not from
# /usr (Qt's package files, found from it, set the prefix variable to Qt's own).
step "the SDK outside /usr: from the unpacked tarball, and from cmake --install --prefix"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
for prefix in "$root" "$work/prefix"; do
  example="$work/stains-$(basename "$prefix")"
  cmake -S examples/stains -B "$example" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  grep -q "^Opal_DIR:PATH=$prefix/lib/cmake/Opal$" "$example/CMakeCache.txt"
  cmake --build "$example" >/dev/null
  cmake --install "$example" --prefix "$prefix" >/dev/null
  "$prefix/bin/opal-render" --list-plugins | grep -q "loaded  render-pass  org.opal.example.stains .*$prefix/lib/opal/plugins/opal-stains.so"
done
step "passed"
