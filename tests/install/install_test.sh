#!/usr/bin/env bash
# An installed aeroform works with the source and build trees out of reach: `cmake --install` to a
# temporary prefix, then, in a private mount namespace with both trees hidden under empty tmpfs
# mounts, run the demo from another folder, look up the density (the GOST tables), and configure,
# build and run a consumer project against the prefix with find_package(aeroform 0.2).
# usage: install_test.sh SOURCE_DIR BUILD_DIR        (exit 77: skipped, not root)
set -euo pipefail
src=$(realpath "$1")
build=$(realpath "$2")
if [ "$(id -u)" -ne 0 ] || ! unshare -m true 2>/dev/null; then
  echo "skipped: hiding the source tree needs root (unshare -m)"
  exit 77
fi
work=$(mktemp -d /tmp/aeroform_install.XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" --strip >/dev/null
cp -r "$src/tests/install/consumer" "$work/consumer"
# what the build tree's program computes, to compare the installed program and the consumer with
"$build/render/cli/aeroform" run "$src/scenes/demo.toml" --no-render -q -o "$work/expected"
export src build work prefix

unshare -m bash -euo pipefail -c '
  mount -t tmpfs none "$src"
  case "$build/" in "$src"/*) ;; *) mount -t tmpfs none "$build" ;; esac
  if [ -e "$src/README.md" ]; then echo "FAIL: the source tree is still visible"; exit 1; fi
  mkdir "$work/elsewhere" && cd "$work/elsewhere"

  "$prefix/bin/aeroform" --version >"$work/version.txt"; grep -q "^aeroform 0\.2\.0$" "$work/version.txt"
  "$prefix/bin/aeroform" run "$prefix/share/aeroform/scenes/demo.toml" -q
  test "$(ls out/demo/frames | wc -l)" -gt 500
  test -s out/demo/contact_sheet.png
  grep -q "\"status\": \"complete\"" out/demo/summary.json
  cmp out/demo/telemetry.csv "$work/expected/telemetry.csv"
  "$prefix/bin/aeroform" density --altitude-km 340 --model gost2004 >"$work/density.json"; grep -q "\"rho_kg_m3\"" "$work/density.json"

  cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build "$work/consumer/build" >/dev/null
  got=$("$work/consumer/build/fly" "$prefix/share/aeroform/scenes/demo.toml")
  want=$(sed -n "/\"final_relative_state\"/,/]/p" "$work/expected/summary.json" | sed "1d;\$d" | tr -d " ," | paste -sd,)
  if [ "$got" != "$want" ]; then echo "FAIL: the consumer ended at $got, the program at $want"; exit 1; fi
  echo "installed aeroform ran from $PWD with the source hidden; the consumer ended at $got"

  # the installed Python module, when it was built: the same telemetry, and a frame (the fonts)
  if [ -d "$prefix/lib/python3/dist-packages/aeroform" ]; then
    PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import aeroform, numpy
scene = aeroform.load_scene(\"$prefix/share/aeroform/scenes/demo.toml\")
result = aeroform.run(scene, out=\"py\")
assert result.summary[\"status\"] == \"complete\"
assert aeroform._aeroform.assets_dir().startswith(\"$prefix/\"), aeroform._aeroform.assets_dir()
sim = aeroform.Simulation(scene, render=True)
assert sim.frame().std() > 0
print(\"installed Python module:\", aeroform.__file__)
"
    cmp py/telemetry.csv "$work/expected/telemetry.csv"
  fi
'
