#!/usr/bin/env bash
# Regenerates every picture of the book (docs/book/src/pictures/) with the release binary: the README's first command
# (docs/book/src/pictures/plan-map1.png), the Boston plan against the exact front (docs/book/src/pictures/plan-boston.png), one
# `reproduce paths` comparison (docs/book/src/pictures/paths-map4-case2.png) and the UF3 box plot and fronts
# of `reproduce uf` (docs/book/src/pictures/uf-boxplot-uf3.png, docs/book/src/pictures/uf-fronts-uf3.png). About 10 minutes on
# 2 cores, nearly all of it the 120 UF3 runs; `--quick` draws the UF pictures from 3 runs
# of 50,000 evaluations instead (for checking the look, not for the docs).
set -euo pipefail
cd "$(dirname "$0")/.."

runs=20
evaluations=500000
if [[ "${1:-}" == "--quick" ]]; then
    runs=3
    evaluations=50000
fi

cargo build --release --locked --bin imoabc
bin="$(cd "${CARGO_TARGET_DIR:-target}" && pwd)/release/imoabc"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# The README's first command, as printed there.
"$bin" plan --json "$out/plan.json" --svg "$out/plan.svg" --png docs/book/src/pictures/plan-map1.png
"$bin" plan --objectives length,safety,smoothness --min-turn-radius 3 --png docs/book/src/pictures/plan-map1-smooth.png
# Boston_0_256, the first scenario of bucket 93, against the exact reference front.
"$bin" plan maps/movingai/Boston_0_256.map --start 21.5,27.5 --goal 240.5,247.5 \
    --reference --png docs/book/src/pictures/plan-boston.png
# The pictures of `reproduce paths` are seed 1 of each algorithm whatever --runs says: one
# run and no reference columns draw them without the tables' hour.
"$bin" reproduce paths --runs 1 --presets paper --reference-levels 0 --out "$out/paths"
cp "$out/paths/paper/map4-case2.png" docs/book/src/pictures/paths-map4-case2.png
# Table 2's UF3 column: 20 runs of 500,000 evaluations per algorithm.
"$bin" reproduce uf --problems uf3 --runs "$runs" --evaluations "$evaluations" --out "$out/uf"
cp "$out/uf/boxplot-uf3.png" docs/book/src/pictures/uf-boxplot-uf3.png
cp "$out/uf/fronts-uf3.png" docs/book/src/pictures/uf-fronts-uf3.png
echo "wrote docs/book/src/pictures/plan-map1.png, docs/book/src/pictures/plan-map1-smooth.png, docs/book/src/pictures/plan-boston.png, docs/book/src/pictures/paths-map4-case2.png, docs/book/src/pictures/uf-boxplot-uf3.png, docs/book/src/pictures/uf-fronts-uf3.png"
