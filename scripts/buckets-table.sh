#!/usr/bin/env bash
# The bucket-range table of the large-maps page: for each shared Moving AI map, five of
# the buckets its scenario file holds, spread evenly from the lowest to the highest
# (`imoabc scen`, the first scenario of each, one thread, CPU seconds), with the peak
# memory of each run (/usr/bin/time).
# Usage: scripts/buckets-table.sh [TESTDATA]   (default ../shared/testdata; needs the
# release binary: cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
data="${1:-../shared/testdata}"
export RAYON_NUM_THREADS=1
timing="$(mktemp)"
trap 'rm -f "$timing"' EXIT
echo "| map | bucket | routes | shortest / octile | shortest / exact − 1 | hypervolume ratio | plan CPU s | reference CPU s | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for name in maze512-2-0 random512-20-0 lak303d 32room_000 Boston_0_256; do
  scen="$data/movingai/$name.map.scen"
  mapfile -t buckets < <(awk 'NR > 1 { print $1 }' "$scen" | sort -n | uniq)
  n=${#buckets[@]}
  for k in 0 1 2 3 4; do
    bucket=${buckets[$(( (n - 1) * k / 4 ))]}
    out=$(/usr/bin/time -o "$timing" -f "PEAK %M" "$bin" scen "$scen" --buckets "$bucket" 2>/dev/null)
    row=$(echo "$out" | grep -E "^\| $bucket \|")
    peak=$(grep PEAK "$timing" | awk '{printf "%.0f", $2 / 1024}')
    echo "$row" | awk -F'|' -v n="$name" -v p="$peak" '{printf "| %s |%s|%s|%s|%s|%s|%s|%s| %s |\n", n, $2, $4, $5, $6, $7, $8, $9, p}'
  done
done
