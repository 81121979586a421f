#!/usr/bin/env bash
# The 1,024 × 1,024 rows of the large-maps page, made from the shared Moving AI maps (no
# shared map is that large):
# - random512-20-0 tiled 2 × 2 (the map's rows side by side, then those rows twice: 4 × its
#   corners, the same clutter), corner to corner;
# - Boston_0_256 with every cell drawn as 4 × 4 cells (a street map at 1,024², its corners
#   as many as the 256² map's, its corridors 4 × as wide), bucket 94's first scenario.
# Each is planned on one thread, then planned again with its exact front (`--reference`),
# each run stopped after LIMIT seconds (wall; default 900). Prints one markdown row per
# map: routes, the plan's hypervolume ratio against the exact front, plan CPU s, the exact
# front's CPU s (the second run's less the first's; ">LIMIT" when stopped), plan peak MB.
# Usage: scripts/maps-1024.sh [TESTDATA] [LIMIT]   (needs the release binary)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
data="${1:-../shared/testdata}"
limit="${2:-900}"
export RAYON_NUM_THREADS=1
mkdir -p target/maps-1024
tiled=target/maps-1024/random512-20-0-x2.map
awk 'NR == 2 { print "height 1024"; next }
     NR == 3 { print "width 1024"; next }
     NR <= 4 { print; next }
     { row[NR] = $0 $0; print row[NR] }
     END { for (i = 5; i <= NR; i++) print row[i] }' "$data/movingai/random512-20-0.map" > "$tiled"
upscaled=target/maps-1024/Boston_0_256-x4.map
awk 'NR == 2 { print "height 1024"; next }
     NR == 3 { print "width 1024"; next }
     NR <= 4 { print; next }
     { wide = ""; for (i = 1; i <= length($0); i++) { c = substr($0, i, 1); wide = wide c c c c }
       for (k = 0; k < 4; k++) print wide }' "$data/movingai/Boston_0_256.map" > "$upscaled"
timing="$(mktemp)"
trap 'rm -f "$timing" "$timing.out"' EXIT
run() { # prints "CPU-seconds peak-MB" of the command, or "> limit" when it was stopped
  if /usr/bin/time -o "$timing" -f "%U %S %M" timeout -s KILL "$limit" "$@" > "$timing.out" 2>/dev/null; then
    awk '{printf "%.1f %.0f", $1 + $2, $3 / 1024}' "$timing"
  else
    echo ">$limit -"
  fi
}
row() { # name map start goal
  local name=$1 map=$2 start=$3 goal=$4
  local plan routes both ratio ref_s
  plan=$(run "$bin" plan "$map" --start "$start" --goal "$goal" --threads 1)
  routes=$(grep -oE '[0-9]+ routes,' "$timing.out" | head -1 | grep -oE '[0-9]+' || echo "-")
  read -r plan_s plan_mb <<<"$plan"
  # The plan again with its exact front: the front's CPU time is the difference.
  both=$(run "$bin" plan "$map" --start "$start" --goal "$goal" --threads 1 --reference)
  if [[ $both == ">"* ]]; then
    ratio=-
    ref_s=">$limit"
  else
    ratio=$(grep '^reference:' "$timing.out" | sed -E 's/.*hypervolume ratio ([0-9.]+).*/\1/')
    ref_s=$(awk -v a="${both% *}" -v b="$plan_s" 'BEGIN { printf "%.1f", a - b }')
  fi
  echo "| $name, ($start) → ($goal) | $routes | $ratio | $plan_s | $ref_s | $plan_mb |"
}
echo "| map | routes | hypervolume ratio | plan CPU s | reference CPU s | plan peak MB |"
echo "|---|---|---|---|---|---|"
row "random512-20-0 tiled 2 × 2" "$tiled" 2.5,2.5 1021.5,1021.5
# Bucket 94's first scenario, (188, 1) → (12, 231), at the centres of its 4 × 4 blocks.
row "Boston_0_256 drawn 4 × 4 per cell" "$upscaled" 754,1018 50,98
