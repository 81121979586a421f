#!/usr/bin/env bash
# The "what each step contributes" table of docs/book/src/concepts/planner.md: the mean
# hypervolume ratio to the exact front of `imoabc plan --reference` on maps 2 and 4, both
# cases, seeds 1-3, for each patience (1: the guides, one cycle and the finishing steps;
# 10: the default; 20; 0: every iteration).
# Usage: scripts/planner-steps.sh   (needs the release binary: cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/imoabc
for patience in 1 10 20 0; do
  ratios=()
  for map in 2 4; do
    for ends in "0,0 100,100" "0,100 100,0"; do
      read -r start goal <<< "$ends"
      for seed in 1 2 3; do
        ratios+=("$("$bin" plan "maps/map$map.bmp" --start "$start" --goal "$goal" \
          --patience "$patience" --reference --seed "$seed" 2>&1 |
          sed -n 's/.*hypervolume ratio \([0-9.]*\).*/\1/p')")
      done
    done
  done
  printf '%s\n' "${ratios[@]}" |
    awk -v p="$patience" '{ s += $1; n++ } END { printf "patience %s: %.4f over %d runs\n", p, s / n, n }'
done
