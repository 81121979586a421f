#!/usr/bin/env bash
# The 1,024 × 1,024 row of the large-maps page: random512-20-0 tiled 2 × 2 (the shared map's
# rows side by side, then those rows twice; 4 × its corners, the same clutter), planned and
# its exact front computed corner to corner on one thread, each stopped after LIMIT
# seconds (wall; default 900). Prints one markdown row: routes, plan CPU s, reference CPU s
# (">LIMIT" when stopped), plan peak MB.
# Usage: scripts/tiled-1024.sh [TESTDATA] [LIMIT]   (needs the release binary)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
data="${1:-../shared/testdata}"
limit="${2:-900}"
export RAYON_NUM_THREADS=1
map=target/tiled/random512-20-0-x2.map
mkdir -p target/tiled
awk 'NR == 2 { print "height 1024"; next }
     NR == 3 { print "width 1024"; next }
     NR <= 4 { print; next }
     { row[NR] = $0 $0; print row[NR] }
     END { for (i = 5; i <= NR; i++) print row[i] }' "$data/movingai/random512-20-0.map" > "$map"
start=2.5,2.5
goal=1021.5,1021.5
timing="$(mktemp)"
trap 'rm -f "$timing"' EXIT
run() { # prints "CPU-seconds peak-MB" of the command, or "> limit" when it was stopped
  if /usr/bin/time -o "$timing" -f "%U %S %M" timeout -s KILL "$limit" "$@" > "$timing.out" 2>/dev/null; then
    awk '{printf "%.1f %.0f", $1 + $2, $3 / 1024}' "$timing"
  else
    echo ">$limit -"
  fi
}
plan=$(run "$bin" plan "$map" --start "$start" --goal "$goal" --threads 1)
routes=$(grep -oE '[0-9]+ routes,' "$timing.out" | head -1 | grep -oE '[0-9]+' || echo "-")
reference=$(run "$bin" reference "$map" --start "$start" --goal "$goal")
rm -f "$timing.out"
read -r plan_s plan_mb <<<"$plan"
ref_s=${reference% *}
echo "| random512-20-0 tiled 2 × 2 (1,024²), ($start) → ($goal) | $routes | $plan_s | $ref_s | $plan_mb |"
