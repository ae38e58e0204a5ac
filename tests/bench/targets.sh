#!/bin/bash
# The current figures measured in one run, on this machine, as the markdown table of
# docs/performance.md ("Current figures"), each with its target and the command that measures it
# alone. A benchmark, not a test: the machine is shared, so run it on an idle one and compare
# figures of one run only. About 12 minutes with RUNS=3 on the 2-core CI machine.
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

echo "current figures at $(git rev-parse --short HEAD 2> /dev/null || echo '(no git)'), $(date -u '+%Y-%m-%d %H:%M UTC'), best of $runs" >&2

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
def met(ok): return "met" if ok else "**not met**"
def row(figure, measured, target, ok, command):
    command = command.replace("|", "\\|")  # a pipe inside a table's cell
    print(f"| {figure} | {measured} | {target}: {met(ok)} | `{command}` |")
print("| figure | measured | target | command |")
print("|---|---|---|---|")
row("frames per second, end to end at 1280×720", f"{scenes} scenes, the slowest `{slowest}` {slowest_fps:.1f}; the demo {demo_fps:.1f}",
    "120, the demo 150", slowest_fps >= 120 and demo_fps >= 150, "aeroform run scenes/S.toml -q -o o")
row("the LQR step above the plain step, no I/O", f"{above_us:.2f} µs ({lqr_us:.2f} against {plain_us:.2f} µs a step)",
    "1 µs", above_us <= 1.0, "aeroform_bench --benchmark_filter='SceneOrbit/lqr$|OrbitNoIo/turning_plates$'")
row("the same with telemetry, 20 orbits", f"{above_io_us:.2f} µs ({lqr_s:.3f} s against {held_s:.3f} s, {twenty_steps:.0f} steps)",
    "1 µs", above_io_us <= 1.0, "aeroform run scenes/k2_lqr_reconfiguration.toml -q --no-render -o o --set time.duration_orbits=20 [--set controller.type=none]")
row("an orbit of the perturbed LQR", f"{perturbed_ms:.1f} ms", "100 ms", perturbed_ms <= 100,
    "aeroform_bench --benchmark_filter='PerturbedOrbit/lqr$'")
row("the same with its linear twin", f"{twin_ms:.1f} ms, {100 * (twin_ms / perturbed_ms - 1):+.1f} %", "+10 %",
    twin_ms <= 1.1 * perturbed_ms, "aeroform_bench --benchmark_filter='PerturbedOrbit/lqr_with_twin$'")
row("the 1000-sample perturbed Monte Carlo, 2 jobs", f"{mc_s:.0f} s", "300 s", mc_s <= 300,
    "aeroform run scenes/k2_perturbed_monte_carlo.toml -q -o o --jobs 2")
row("a study from one job to two", f"{one:.2f} s → {two:.2f} s (×{one / two:.2f})", "×1.8", one / two >= 1.8,
    "aeroform run scenes/k2_lqr_smooth_monte_carlo.toml -q -o o --jobs J")
row("the demo's frame after 1, 10, 50 orbits: draw / compose",
    ", ".join(f"{history[2 * k]:.2f} / {history[2 * k + 1]:.2f} ms" for k in range(3)),
    "drawing within 30 % of one orbit's", max(history[0::2]) <= 1.3 * history[0],
    "aeroform_render_bench --benchmark_filter='BM_FrameAtHistory/.*/kept:1'")
PYTHON
