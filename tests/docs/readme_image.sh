#!/usr/bin/env bash
# The README's picture is what the program draws of the demo's frame 300, within the snapshot
# comparison (docs/snapshots.md); .ci/update-readme-image refreshes it.
# usage: readme_image.sh PROGRAM SOURCE_DIR
set -euo pipefail
bin=$1
cd "$2"
out=$(mktemp -d /tmp/aeroform-image-test.XXXXXX)
trap 'rm -rf "$out"' EXIT
"$bin" run scenes/demo.toml -q -o "$out/demo" --frames 300:301
if ! "$bin" compare docs/images/demo_frame_300.png "$out/demo/frames/frame_000300.png"; then
  echo "docs/images/demo_frame_300.png is not the demo's frame 300 as drawn now: run .ci/update-readme-image and look at it"
  exit 1
fi
