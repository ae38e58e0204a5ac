#!/usr/bin/env bash
# Seed corpora of the study and command-line fuzzers, written to DIR/study and DIR/cli:
# each shipped study with its base as one input (STUDY\0BASE, base renamed base.toml), a study that
# is its own base, a two-study cycle, a small sweep; and command lines of every subcommand, one
# argument per line, against the cli fuzzer's scratch files (s.toml, st.toml, a.png, b.png).
# usage: tests/fuzz/seeds.sh DIR
set -euo pipefail
out="$1"
scenes="$(cd "$(dirname "$0")/../../scenes" && pwd)"
mkdir -p "$out/study" "$out/cli"
for f in "$scenes"/*.toml; do
  grep -q '^kind = "study"' "$f" || continue
  base=$(sed -n 's/^base = "\(.*\)"/\1/p' "$f")
  { sed "s|^base = \".*\"|base = \"base.toml\"|" "$f"; printf '\0'; cat "$scenes/$base"; } >"$out/study/$(basename "$f")"
done
study='kind = "study"\n[study]\nbase = "%s"\nparameter = "time.step_s"\nvalues = [1, 2]\ncollect = ["steps_done"]\n'
printf "$study" study.toml >"$out/study/self"
{ printf "$study" base.toml; printf '\0'; printf "$study" study.toml; } >"$out/study/cycle"
{ printf "$study" base.toml; printf '\0[time]\nduration_s = 50\n'; } >"$out/study/small"
i=0
while IFS= read -r line; do
  i=$((i + 1))
  printf -- "$line" >"$out/cli/seed$i"
done <<'LINES'
run\ns.toml\n--no-render
run\ns.toml\n-q
run\ns.toml\n--frames\n0:2\n-q
run\ns.toml\n--set\nphysics.altitude_km=355\n--no-render
run\ns.toml\n--resume\n-o\nr
run\nst.toml\n--shard\n0/2\n-o\nsh
run\nst.toml\n--jobs\n2
check\nst.toml
check\ns.toml\n--set\ncontroller.type=fixed
compare\na.png\nb.png\n--tolerance\n3\n--diff\nd.png
compare\na.png\na.png
density\n--altitude-km\n340\n--lat-deg\n51.7
density\n--ecef-m\n6718137,0,0\n--kpp\n3
density\n--eci-m\n6718137,0,0\n--model\nexponential\n--scale-height-km\n40
merge\nsh\n-o\nm
schema
--version
LINES
