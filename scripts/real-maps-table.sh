#!/usr/bin/env bash
# The real-maps table of the README: for each map, start and goal, seeds 1-5 of
# `imoabc plan` (default settings) against `imoabc reference`, both on one thread
# (RAYON_NUM_THREADS=1, so wall time is CPU time). Prints one markdown row per map:
# median routes, shortest over exact shortest, hypervolume ratio, plan and reference time.
# Usage: scripts/real-maps-table.sh [SEEDS]   (needs the release binary: cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
seeds="${1:-5}"
export RAYON_NUM_THREADS=1
rows=(
  "maps/real/rooms.png 6.5,6.5 113.5,113.5 187.054"
  "maps/real/warehouse.png 6.5,6.5 153.5,93.5 1051.882"
  "maps/real/maze.png 4.5,4.5 95.5,95.5 364.953"
  "maps/real/narrow-maze.png 1.5,1.5 119.5,59.5 1120.000"
  "maps/real/office.yaml -7.975,-2.975 47.025,42.025 89.017"
  "maps/movingai/random-32-32-20.map 2.5,1.5 31.5,31.5 -"
  "maps/movingai/Boston_0_256.map 125.5,254.5 26.5,22.5 376.41125488"
)
echo "| map | routes | shortest / exact − 1 | shortest / octile | hypervolume ratio | plan s | reference s |"
echo "|---|---|---|---|---|---|---|"
for row in "${rows[@]}"; do
  read -r map start goal octile <<<"$row"
  ref_s=$( { /usr/bin/time -f "%U %S" "$bin" reference "$map" --start "$start" --goal "$goal" >/dev/null; } 2>&1 | tail -1 | awk '{print $1 + $2}')
  out=""
  for seed in $(seq 1 "$seeds"); do
    t=$( { /usr/bin/time -f "TIME %U %S" "$bin" plan "$map" --start "$start" --goal "$goal" --seed "$seed" --reference > /tmp/imoabc-plan-$$.txt; } 2>&1 | grep TIME | awk '{print $2 + $3}')
    line=$(grep '^reference:' /tmp/imoabc-plan-$$.txt)
    routes=$(grep -oE '[0-9]+ routes,' /tmp/imoabc-plan-$$.txt | head -1 | grep -oE '[0-9]+')
    out+="$routes $(echo "$line" | sed -E 's/.*shortest ([0-9.]+) \(ours ([0-9.]+).*ratio ([0-9.NaN]+),.*/\1 \2 \3/') $t"$'\n'
  done
  # The plan's own time includes its --reference comparison: subtract one reference time.
  printf '%s' "$out" | python3 -c "
import sys, statistics as st
rows = [l.split() for l in sys.stdin if l.strip()]
routes = st.median(float(r[0]) for r in rows)
gap = st.median(float(r[2]) / float(r[1]) - 1 for r in rows)
hv = st.median(float(r[3]) for r in rows)
t = st.median(float(r[4]) for r in rows) - $ref_s
octile = '$octile'
best = st.median(float(r[2]) for r in rows)
oct = '-' if octile == '-' else f'{best / float(octile):.4f}'
print(f'| \`$map\` | {routes:.0f} | {100 * gap:+.3f} % | {oct} | {hv:.3f} | {max(t, 0):.3f} | {$ref_s:.3f} |')
"
done
rm -f /tmp/imoabc-plan-$$.txt
