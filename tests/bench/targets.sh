#!/bin/bash
# Issue 21's targets measured in one run, on this machine, as a markdown table (docs/performance.md,
# "Issue 21's targets"). A benchmark, not a test: the machine is shared, so run it on an idle one
# and compare figures of one run only. About 12 minutes with RUNS=3 on the 2-core CI machine.
#
#   tests/bench/targets.sh [BUILD_DIR]        (default: build; RUNS=3: the best of three;
#                                             SCENES='scenes/demo.toml ...': only those for the fps)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${RUNS:-1}
aeroform=$build/render/cli/aeroform
bench=$build/tests/bench/aeroform_bench
render_bench=$build/tests/bench/aeroform_render_bench
for program in "$aeroform" "$bench" "$render_bench"; do
  [[ -x $program ]] || { echo "targets.sh: $program is not built (cmake --build $build)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# the wall time of a command, in seconds
seconds() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null
  t1=$(date +%s.%N)
  python3 -c "print($t1 - $t0)"
}
best() { python3 -c "import sys; print(min(float(a) for a in sys.argv[1:]))" "$@"; }
# a Google Benchmark's counter, or with real_time its best time in ms over the repetitions
bench_value() {  # file name key
  python3 -c '
import json, sys
path, name, key = sys.argv[1:]
runs = [r for r in json.load(open(path))["benchmarks"] if r["name"] == name and r.get("run_type") == "iteration"]
scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
print(min(r["real_time"] * scale[r["time_unit"]] for r in runs) if key == "real_time" else runs[0][key])
' "$@"
}

echo "Issue 21's targets at $(git rev-parse --short HEAD), $(date -u '+%Y-%m-%d %H:%M UTC'), best of $runs" >&2

# 1. every scene that draws frames, end to end at its 1280x720: frames ÷ wall time
fps_rows=()
for scene in ${SCENES:-scenes/*.toml}; do
  name=$(basename "$scene" .toml)
  grep -q '^\[study\]' "$scene" && continue  # a study draws its chart, not frames
  times=()
  frames=0
  for ((r = 0; r < runs; ++r)); do
    rm -rf "$work/run"
    times+=("$(seconds "$aeroform" run "$scene" -q -o "$work/run")")
    frames=$(find "$work/run/frames" -name '*.png' 2> /dev/null | wc -l)
  done
  if ((frames < 10)); then
    echo "  $name: $frames frames, left out" >&2
    continue
  fi
  fps=$(python3 -c "print(f'{$frames / $(best "${times[@]}"):.1f}')")
  echo "  $name: $frames frames, $fps fps" >&2
  fps_rows+=("$name $fps")
done
read -r slowest slowest_fps < <(printf '%s\n' "${fps_rows[@]}" | sort -k2 -n | head -1)
demo_fps=$(printf '%s\n' "${fps_rows[@]}" | awk '$1 == "demo" {print $2}')

# 2. the loop without I/O: the LQR step against the scripted plates' step, the perturbed orbit
"$bench" --benchmark_filter='SceneOrbit/lqr$|OrbitNoIo/turning_plates$|PerturbedOrbit/lqr$|PerturbedOrbit/lqr_with_twin$' \
  --benchmark_repetitions="$runs" --benchmark_out="$work/loop.json" --benchmark_out_format=json > /dev/null 2>&1
lqr_ms=$(bench_value "$work/loop.json" SceneOrbit/lqr real_time)
lqr_steps=$(bench_value "$work/loop.json" SceneOrbit/lqr steps)
plain_ms=$(bench_value "$work/loop.json" OrbitNoIo/turning_plates real_time)
plain_steps=$(bench_value "$work/loop.json" OrbitNoIo/turning_plates steps)
perturbed_ms=$(bench_value "$work/loop.json" PerturbedOrbit/lqr real_time)
twin_ms=$(bench_value "$work/loop.json" PerturbedOrbit/lqr_with_twin real_time)
echo "  the loop: done" >&2

# 3. the same with telemetry: 20 orbits of the LQR scene, and of it with its plates held, each into
# a new folder (replacing the last run's 106 MB telemetry.csv costs the kernel time of its own)
twenty=(run scenes/k2_lqr_reconfiguration.toml -q --no-render --set time.duration_orbits=20)
lqr_t=()
held_t=()
for ((r = 0; r < runs; ++r)); do
  rm -rf "$work/twenty" "$work/held"
  lqr_t+=("$(seconds "$aeroform" "${twenty[@]}" -o "$work/twenty")")
  held_t+=("$(seconds "$aeroform" "${twenty[@]}" -o "$work/held" --set controller.type=none)")
done
twenty_steps=$(($(wc -l < "$work/twenty/telemetry.csv") - 1))
echo "  20 orbits with telemetry: done" >&2

# 4. the 1000-sample perturbed Monte Carlo on two cores; a study from one job to two
mc_s=$(seconds "$aeroform" run scenes/k2_perturbed_monte_carlo.toml -q -o "$work/mc" --jobs 2)
one=$(seconds "$aeroform" run scenes/k2_lqr_smooth_monte_carlo.toml -q -o "$work/s1" --jobs 1)
two=$(seconds "$aeroform" run scenes/k2_lqr_smooth_monte_carlo.toml -q -o "$work/s2" --jobs 2)
echo "  studies: done" >&2

# 5. the demo's frame against the history's length
"$render_bench" --benchmark_filter='BM_FrameAtHistory/.*/kept:1' --benchmark_out="$work/history.json" \
  --benchmark_out_format=json > /dev/null 2>&1
history=()
for orbits in 1 10 50; do
  name="BM_FrameAtHistory/orbits:$orbits/kept:1"
  history+=("$(bench_value "$work/history.json" "$name" draw_ms)" "$(bench_value "$work/history.json" "$name" compose_ms)")
done

python3 - "$slowest" "$slowest_fps" "$demo_fps" "${#fps_rows[@]}" "$lqr_ms" "$lqr_steps" "$plain_ms" "$plain_steps" \
  "$(best "${lqr_t[@]}")" "$(best "${held_t[@]}")" "$twenty_steps" "$perturbed_ms" "$twin_ms" "$mc_s" "$one" "$two" \
  "${history[@]}" << 'PYTHON'
import sys
a = sys.argv[1:]
slowest, scenes = a[0], a[3]
(slowest_fps, demo_fps, _, lqr_ms, lqr_steps, plain_ms, plain_steps, lqr_s, held_s, twenty_steps, perturbed_ms,
 twin_ms, mc_s, one, two) = map(float, a[1:16])
history = list(map(float, a[16:22]))
lqr_us, plain_us = lqr_ms * 1e3 / lqr_steps, plain_ms * 1e3 / plain_steps
above_us = lqr_us - plain_us
above_io_us = (lqr_s - held_s) * 1e6 / twenty_steps
def met(ok): return "yes" if ok else "**no**"
print("| target | measured | met |")
print("|---|---|---|")
print(f"| every scene at 120 fps, the demo at 150 | {scenes} scenes, the slowest `{slowest}` at {slowest_fps:.1f}; "
      f"the demo at {demo_fps:.1f} | {met(slowest_fps >= 120 and demo_fps >= 150)} |")
print(f"| the LQR step within 1 µs of the plain step | without I/O {above_us:.2f} µs above (`SceneOrbit/lqr` "
      f"{lqr_us:.2f} µs a step, `OrbitNoIo/turning_plates` {plain_us:.2f} µs); with telemetry {above_io_us:.2f} µs "
      f"above ({lqr_s:.3f} s against {held_s:.3f} s for {twenty_steps:.0f} steps) "
      f"| {met(above_us <= 1.0)} without I/O; {met(above_io_us <= 1.0)} with telemetry |")
print(f"| the perturbed LQR at 100 ms an orbit | {perturbed_ms:.1f} ms (`PerturbedOrbit/lqr`) | {met(perturbed_ms <= 100)} |")
print(f"| the linear twin adds 10 % or less | {twin_ms:.1f} ms, {100 * (twin_ms / perturbed_ms - 1):+.1f} % "
      f"| {met(twin_ms <= 1.1 * perturbed_ms)} |")
print(f"| the 1000-sample perturbed Monte Carlo in 5 minutes | {mc_s:.0f} s on 2 jobs | {met(mc_s <= 300)} |")
print(f"| a study 1.8× from one job to two | `k2_lqr_smooth_monte_carlo` {one:.2f} s → {two:.2f} s (×{one / two:.2f}) "
      f"| {met(one / two >= 1.8)} |")
print("| the demo's frame flat against the history | draw / compose after 1, 10, 50 orbits: "
      + ", ".join(f"{history[2 * k]:.2f} / {history[2 * k + 1]:.2f} ms" for k in range(3))
      + f" | drawing {met(max(history[0::2]) <= 1.3 * history[0])} (within 30 % of one orbit's) |")
PYTHON
