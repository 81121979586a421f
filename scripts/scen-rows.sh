#!/usr/bin/env bash
# Rows of the large-maps tables: for each BUCKET, `imoabc scen` on the first scenario of
# that bucket of the shared Moving AI map NAME (one thread, CPU seconds), with the peak
# memory of the run (/usr/bin/time). Used by scripts/large-maps-table.sh and
# scripts/buckets-table.sh, which print the header.
# Usage: scripts/scen-rows.sh TESTDATA NAME BUCKET...   (needs the release binary)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
data="$1"
name="$2"
shift 2
export RAYON_NUM_THREADS=1
timing="$(mktemp)"
trap 'rm -f "$timing"' EXIT
for bucket in "$@"; do
  out=$(/usr/bin/time -o "$timing" -f "PEAK %M" "$bin" scen "$data/movingai/$name.map.scen" --buckets "$bucket" 2>/dev/null)
  row=$(echo "$out" | grep -E "^\| $bucket \|")
  peak=$(grep PEAK "$timing" | awk '{printf "%.0f", $2 / 1024}')
  echo "$row" | awk -F'|' -v n="$name" -v p="$peak" '{printf "| %s |%s|%s|%s|%s|%s|%s|%s| %s |\n", n, $2, $4, $5, $6, $7, $8, $9, p}'
done
