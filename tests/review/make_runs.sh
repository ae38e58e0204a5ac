#!/usr/bin/env bash
# The runs the browser tests review (tests/review/review_test.mjs): the thesis' avoidance and the
# re-planned one, small frames; the first again without frames, and with a frame file removed.
set -euo pipefail
aeroform="$1" scenes="$2" out="$3"
rm -rf "$out" && mkdir -p "$out"
small=(-q --set view.width_px=480 --set view.height_px=270 --set time.frame_interval_steps=50)
"$aeroform" run "$scenes/k1_avoid_linear.toml" -o "$out/a" "${small[@]}"
"$aeroform" run "$scenes/k1_avoid_replan.toml" -o "$out/b" "${small[@]}"
"$aeroform" review "$out/a" "$out/b" -o "$out/compare.html" -q
"$aeroform" run "$scenes/k1_avoid_linear.toml" -o "$out/noframes" --no-render "${small[@]}"
"$aeroform" review "$out/noframes" -q
cp -r "$out/a" "$out/gap"
rm "$out/gap/frames/frame_000005.png"
"$aeroform" review "$out/gap" -q
