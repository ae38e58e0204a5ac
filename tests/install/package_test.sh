#!/usr/bin/env bash
# The Debian packages: `cpack -G DEB` makes aeroform_<version>_amd64.deb and aeroform-dev_...; the
# runtime package's Depends name the package of every shared library the program links; and on a
# fresh Debian 12 (debootstrap, minbase) `apt-get install ./aeroform_*.deb` installs it and
# `aeroform run /usr/share/aeroform/scenes/demo.toml` renders the demo.
# usage: package_test.sh BUILD_DIR VERSION            (exit 77: skipped, not root or no debootstrap)
set -euo pipefail
build=$(realpath "$1")
version="$2"
work=$(mktemp -d /tmp/aeroform_package.XXXXXX)
trap 'umount -R "$work/fresh/proc" 2>/dev/null || true; rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -B "$work/pkg" >/dev/null
deb="$work/pkg/aeroform_${version}_amd64.deb"
dev="$work/pkg/aeroform-dev_${version}_amd64.deb"
test -f "$deb" && test -f "$dev"
files=$(dpkg-deb -c "$deb")
dev_files=$(dpkg-deb -c "$dev")
for f in usr/bin/aeroform usr/share/aeroform/fonts/DejaVuSans.ttf usr/share/aeroform/fonts/LICENSE.DejaVu \
         usr/share/aeroform/gost2004/gost2004_table2_lower_band.csv usr/share/aeroform/scenes/demo.toml \
         usr/share/doc/aeroform/README.md usr/share/doc/aeroform/LICENSE usr/share/doc/aeroform/models.md; do
  grep -q " ./$f$" <<<"$files" || { echo "FAIL: $deb has no /$f"; exit 1; }
done
grep -q " ./usr/lib/cmake/aeroform/aeroformConfig.cmake$" <<<"$dev_files" || { echo "FAIL: no CMake package in $dev"; exit 1; }

# every library the program needs directly comes from a package that Depends names
depends=$(dpkg-deb -f "$deb" Depends)
dpkg -x "$deb" "$work/root"
exe="$work/root/usr/bin/aeroform"
for soname in $(readelf -d "$exe" | sed -n "s/.*(NEEDED).*\[\(.*\)\]/\1/p"); do
  # "libX.so.1 => /path (...)", or for the loader (NEEDED where thread_local needs __tls_get_addr) "/path (...)"
  path=$(ldd "$exe" | awk -v s="$soname" '$1 == s { print $3 } substr($1, length($1) - length(s)) == "/" s { print $1 }')
  owner=$(dpkg -S "$path" 2>/dev/null || dpkg -S "$(realpath "$path")" 2>/dev/null || dpkg -S "${path#/usr}" 2>/dev/null)
  pkg=${owner%%:*}
  if ! tr ',' '\n' <<<"$depends" | awk '{ print $1 }' | grep -Fxq "$pkg"; then
    echo "FAIL: $soname ($pkg) is not in Depends: $depends"
    exit 1
  fi
done
echo "Depends: $depends"

if [ "$(id -u)" -ne 0 ] || ! command -v debootstrap >/dev/null || ! unshare -m true 2>/dev/null; then
  echo "skipped: the fresh-system install needs root, unshare and debootstrap"
  exit 77
fi
# The network steps are bounded, so a stalled mirror ends as a skip that says so instead of the
# ctest timeout; failures that are the package's (unmet Depends, a broken install) still fail. The
# host's apt cache serves the .debs it already holds (debootstrap and apt check their hashes).
cache=/var/cache/apt/archives
stage() { echo "[$(date +%T)] $*"; }
unreachable() { echo "skipped: the Debian archive could not be reached ($1); the package itself was not tested"; exit 77; }
stage "debootstrap bookworm (minbase)"
rc=0
timeout -k 10 360 debootstrap --variant=minbase --cache-dir="$cache" bookworm "$work/fresh" \
  >"$work/debootstrap.log" 2>&1 || rc=$?
if [ "$rc" -ne 0 ]; then
  tail -5 "$work/debootstrap.log"
  [ "$rc" -eq 124 ] && unreachable "debootstrap took over 360 s"
  grep -Eq "Failed getting release|Couldn't download|Temporary failure|Could not resolve|Connection" \
    "$work/debootstrap.log" && unreachable "debootstrap could not download"
  exit 1
fi
cp /etc/resolv.conf "$work/fresh/etc/resolv.conf"
cp "$deb" "$work/fresh/tmp/"
# the Python module, with what the package recommends (python3, numpy), on the fresh system
cat >"$work/fresh/tmp/import_test.py" <<'PY'
import aeroform
result = aeroform.run(aeroform.load_scene("/usr/share/aeroform/scenes/demo.toml"))
assert result.status == "complete", result.summary
print("python3 imports aeroform", aeroform.__version__, "from", aeroform.__file__, ":",
      len(result.telemetry["t_s"]), "telemetry rows")
PY
export work version cache
stage "apt-get install the package and its Depends"
rc=0
unshare -m bash -euo pipefail -c '
  mount -t proc proc "$work/fresh/proc"
  mount --bind "$cache" "$work/fresh/var/cache/apt/archives"
  chroot "$work/fresh" bash -euo pipefail -c "
    apt() { timeout -k 10 300 apt-get -o Acquire::Retries=3 -o Acquire::http::Timeout=30 \"\$@\"; }
    apt update -qq >/tmp/apt.log 2>&1 || { tail -5 /tmp/apt.log; exit 75; }
    rc=0; DEBIAN_FRONTEND=noninteractive apt install -y -qq --download-only /tmp/aeroform_${version}_amd64.deb \
      >>/tmp/apt.log 2>&1 || rc=\$?
    if [ \$rc -ne 0 ]; then
      tail -5 /tmp/apt.log
      if [ \$rc -eq 124 ] || grep -Eq \"Failed to fetch|Unable to fetch|Temporary failure|Could not resolve\" /tmp/apt.log; then exit 75; fi
      exit 1
    fi
    DEBIAN_FRONTEND=noninteractive apt install -y -qq /tmp/aeroform_${version}_amd64.deb >>/tmp/apt.log 2>&1 ||
      { tail -5 /tmp/apt.log; exit 1; }
    echo \"[\$(date +%T)] aeroform run the demo\"
    cd /tmp
    aeroform run /usr/share/aeroform/scenes/demo.toml -o /tmp/demo -q
    test \$(ls /tmp/demo/frames | wc -l) -gt 500
    grep -q \"\\\"status\\\": \\\"complete\\\"\" /tmp/demo/summary.json
    grep \"gl_backend\" /tmp/demo/summary.json
    if [ -d /usr/lib/python3/dist-packages/aeroform ]; then python3 /tmp/import_test.py; fi
  "
' || rc=$?
[ "$rc" -eq 75 ] && unreachable "apt-get could not download within 300 s"
[ "$rc" -eq 0 ] || exit "$rc"
stage "done"
echo "the package installed on a fresh Debian 12 and rendered the demo"
