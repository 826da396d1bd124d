#!/usr/bin/env bash
# The Debian package, end to end (issue 14), on this machine:
#   cpack -G DEB in the build tree; its Depends (from dpkg-shlibdeps) must name the shared
#   libraries the binary links; apt-get install ./mountwise_*.deb; the installed /usr/bin/mountwise
#   designs and checks the shipped example and takes one screenshot under xvfb-run
#   (tests/install/check_installed.sh /usr); the MIME database knows *.device.json; then the package
#   is removed again and nothing of it is left in /usr.
#   scripts/test_deb.sh [BUILD_DIR]   (default build; it must be built already)
set -euo pipefail
cd "$(dirname "$0")/.."
B="${1:-build}"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
start=$(date +%s)
rm -rf "$B/package"
cpack --config "$B/CPackConfig.cmake" -G DEB -B "$B/package" >"$B/cpack.log" 2>&1 ||
  { cat "$B/cpack.log"; exit 1; }
deb=$(ls "$B"/package/mountwise_*.deb)
echo "built $deb ($(du -k "$deb" | cut -f1) KiB)"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# Every shared library the binary links directly (NEEDED) must come from a package it depends on.
deps=$(tr ',|' '\n\n' <<<"$depends" | sed 's/(.*//; s/ //g')
missing=0
for soname in $(objdump -p "$B/app/mountwise" | awk '$1 == "NEEDED" {print $2}'); do
  lib=$(ldd "$B/app/mountwise" | awk -v s="$soname" '$1 == s {print $3}')
  pkg=$(dpkg -S "$(readlink -f "$lib")" 2>/dev/null | head -1 | cut -d: -f1) || pkg=""
  [ -n "$pkg" ] || pkg=$(dpkg -S "$lib" 2>/dev/null | head -1 | cut -d: -f1) || pkg=""
  if [ -z "$pkg" ]; then echo "FAIL: no package owns $soname ($lib)"; missing=1; continue; fi
  if grep -qxF "$pkg" <<<"$deps"; then echo "ok   $soname: $pkg"; else echo "FAIL: $soname ($pkg) is not in Depends"; missing=1; fi
done
[ "$missing" = 0 ] || exit 1
contents=$(dpkg-deb -c "$deb")
for path in ./usr/bin/mountwise ./usr/share/mountwise/devices/example-n8.device.json \
  ./usr/share/applications/mountwise.desktop ./usr/share/mime/packages/mountwise.xml \
  ./usr/share/icons/hicolor/scalable/apps/mountwise.svg ./usr/share/doc/mountwise/README.md; do
  grep -q " $path\$" <<<"$contents" || { echo "FAIL: $path is not in the package"; exit 1; }
done

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get install -y "$(readlink -f "$deb")" >"$B/apt-install.log" 2>&1 || { cat "$B/apt-install.log"; exit 1; }
status=0
MW_SHARED_DIR="$PWD/../shared" bash tests/install/check_installed.sh /usr || status=$?
# The package's MIME types were registered by shared-mime-info's trigger.
if [ -f /usr/share/mime/application/x-mountwise-device.xml ]; then
  echo "ok   MIME database: application/x-mountwise-device"
else
  echo "FAIL MIME database has no application/x-mountwise-device"; status=1
fi
$SUDO apt-get remove -y --purge mountwise >"$B/apt-remove.log" 2>&1 || { cat "$B/apt-remove.log"; status=1; }
if [ -e /usr/bin/mountwise ] || [ -e /usr/share/mountwise ] || [ -e /usr/share/mime/application/x-mountwise-device.xml ]; then
  echo "FAIL: files left after apt-get remove"; status=1
fi
echo "deb test: $(($(date +%s) - start)) s, status $status"
exit "$status"
