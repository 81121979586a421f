#!/usr/bin/env bash
# The large-maps table of the docs: the top-bucket scenario of each shared Moving AI map
# of 194-512 cells a side (`imoabc scen`, one thread, CPU seconds; peak memory of the whole
# run by /usr/bin/time), then both ROS office maps with their default start and goal.
# Usage: scripts/large-maps-table.sh [TESTDATA]   (default ../shared/testdata; needs the
# release binary: cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
data="${1:-../shared/testdata}"
export RAYON_NUM_THREADS=1
echo "| map | bucket | routes | shortest / octile | shortest / exact − 1 | hypervolume ratio | plan CPU s | reference CPU s | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for spec in "maze512-2-0 1108" "random512-20-0 178" "lak303d 105" "32room_000 190" "Boston_0_256 94"; do
  read -r name bucket <<<"$spec"
  scripts/scen-rows.sh "$data" "$name" "$bucket"
done
for yaml in turtlebot3_map_office.local.yaml turtlebot3_map_office_raw.local.yaml; do
  out=$(/usr/bin/time -o /tmp/imoabc-time-$$ -f "TIME %U %S PEAK %M" "$bin" plan "$data/ros/$yaml" --reference 2>/dev/null)
  out+=$'\n'$(cat /tmp/imoabc-time-$$)
  routes=$(echo "$out" | grep -oE '[0-9]+ routes,' | head -1 | grep -oE '[0-9]+')
  ratio=$(echo "$out" | grep '^reference:' | sed -E 's/.*hypervolume ratio ([0-9.]+).*/\1/')
  gap=$(echo "$out" | grep '^reference:' | sed -E 's/.*\(ours [0-9.]+, ([-+0-9.]+ %)\).*/\1/')
  t=$(echo "$out" | grep TIME | awk '{printf "%.2f", $2 + $3}')
  peak=$(echo "$out" | grep TIME | awk '{printf "%.0f", $5 / 1024}')
  echo "| ros/$yaml (default start, goal) | - | $routes | - | $gap | $ratio | $t (with the reference) | - | $peak |"
done
rm -f /tmp/imoabc-time-$$
