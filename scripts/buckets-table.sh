#!/usr/bin/env bash
# The bucket-range table of the large-maps page: for each shared Moving AI map, five of
# the buckets its scenario file holds, spread evenly from the lowest to the highest
# (`imoabc scen`, the first scenario of each, one thread, CPU seconds), with the peak
# memory of each run (/usr/bin/time).
# Usage: scripts/buckets-table.sh [TESTDATA]   (default ../shared/testdata; needs the
# release binary: cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
data="${1:-../shared/testdata}"
echo "| map | bucket | routes | shortest / octile | shortest / exact − 1 | hypervolume ratio | plan CPU s | reference CPU s | peak MB |"
echo "|---|---|---|---|---|---|---|---|---|"
for name in maze512-2-0 random512-20-0 lak303d 32room_000 Boston_0_256; do
  mapfile -t buckets < <(awk 'NR > 1 { print $1 }' "$data/movingai/$name.map.scen" | sort -n | uniq)
  n=${#buckets[@]}
  picked=()
  for k in 0 1 2 3 4; do
    picked+=("${buckets[$(( (n - 1) * k / 4 ))]}")
  done
  scripts/scen-rows.sh "$data" "$name" "${picked[@]}"
done
