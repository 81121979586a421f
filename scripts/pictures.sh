#!/usr/bin/env bash
# Draws every picture of the docs with the release binary, each from its own command, or
# checks that the committed pictures draw what their commands draw now.
#
#   scripts/pictures.sh           redraw the pictures into $pictures (below)
#   scripts/pictures.sh --check   redraw them into a temporary folder and compare each with
#                                 the committed one; exit 1 naming every stale picture and
#                                 the command that draws it (CI runs this, .ci/run)
#
# The pictures: the README's first command (plan-map1.png), map 1 with three objectives
# and a minimum turn radius (plan-map1-smooth.png), the Boston plan against the exact front
# (plan-boston.png), one `reproduce paths` comparison (paths-map4-case2.png) and the UF3
# box plot and median-IGD fronts of `reproduce uf` at the budget below (uf-boxplot-uf3.png,
# uf-fronts-uf3.png). About 30 s on 2 cores after the build.
#
# Every PNG that imoabc writes carries, in text chunks, the SHA-256 of the data it draws
# (the routes, points and values plotted, the map's obstacles, the titles: `imoabc:data`),
# a summary of that data (`imoabc:summary`) and the command that drew it
# (`imoabc:command`); `scripts/png-text.py FILE` prints them. The check compares the data
# hashes, not the pixels: a picture is stale when its command now draws other data. Each
# command runs in a scratch folder (where `maps` leads to the repository's maps) and writes
# under out/, so the command a picture carries is the command to type. Every command is
# deterministic: fixed seeds, and the same data on any number of threads.
set -euo pipefail
cd "$(dirname "$0")/.."

# The folder the pictures live in, relative to the repository.
pictures=docs/book/src/pictures
# The UF pictures' budget per algorithm: uf_runs runs (seeds 1, 2, ...) of uf_evaluations
# evaluations each. (The paper's 20 runs of 500,000 are `imoabc reproduce uf`'s defaults,
# about 10 minutes for UF3 alone on 2 cores: too long for CI.)
uf_runs=10
uf_evaluations=100000

check=false
case "${1:-}" in
    "") ;;
    --check) check=true ;;
    *)
        echo "usage: scripts/pictures.sh [--check]" >&2
        exit 2
        ;;
esac

cargo build --release --locked --bin imoabc
bin="$(cd "${CARGO_TARGET_DIR:-target}" && pwd)/release/imoabc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ln -s "$PWD/maps" "$work/maps"

# Each picture and the file its command draws under the scratch folder.
drawn=(
    "plan-map1.png out/plan.png"
    "plan-map1-smooth.png out/plan-map1-smooth.png"
    "plan-boston.png out/plan-boston.png"
    "paths-map4-case2.png out/paths/paper/map4-case2.png"
    "uf-boxplot-uf3.png out/uf/boxplot-uf3.png"
    "uf-fronts-uf3.png out/uf/fronts-uf3.png"
)

started=$SECONDS
(
    cd "$work"
    # The README's first command, as printed there.
    "$bin" plan --json out/plan.json --svg out/plan.svg --png out/plan.png
    "$bin" plan --objectives length,safety,smoothness --min-turn-radius 3 \
        --png out/plan-map1-smooth.png
    # Boston_0_256, the first scenario of bucket 93, against the exact reference front.
    "$bin" plan maps/movingai/Boston_0_256.map --start 21.5,27.5 --goal 240.5,247.5 \
        --reference --png out/plan-boston.png
    # The pictures of `reproduce paths` are seed 1 of each algorithm whatever --runs says:
    # one run and no reference columns draw them without the tables' hour.
    "$bin" reproduce paths --runs 1 --presets paper --reference-levels 0
    # Table 2's UF3 column at the budget above.
    "$bin" reproduce uf --problems uf3 --runs "$uf_runs" --evaluations "$uf_evaluations"
) >"$work/commands.log" || {
    cat "$work/commands.log"
    echo "scripts/pictures.sh: a picture's command failed (its output is above)" >&2
    exit 1
}
echo "drew ${#drawn[@]} pictures in $((SECONDS - started)) s"

text() { python3 scripts/png-text.py --key "$1" "$2" || true; }

if ! $check; then
    for entry in "${drawn[@]}"; do
        read -r name file <<<"$entry"
        cp "$work/$file" "$pictures/$name"
        echo "wrote $pictures/$name: $(text imoabc:summary "$pictures/$name")"
    done
    exit 0
fi

stale=0
for entry in "${drawn[@]}"; do
    read -r name file <<<"$entry"
    committed="$pictures/$name"
    new="$work/$file"
    now="$(text imoabc:data "$new")"
    if [[ -z "$now" ]]; then
        echo "scripts/pictures.sh: $new carries no imoabc:data chunk" >&2
        exit 1
    fi
    if [[ ! -f "$committed" ]]; then
        echo "MISSING $committed: its command draws $(text imoabc:summary "$new")"
        echo "    command: $(text imoabc:command "$new")"
        stale=$((stale + 1))
    elif [[ "$(text imoabc:data "$committed")" != "$now" ]]; then
        was="$(text imoabc:data "$committed")"
        echo "STALE $committed"
        if [[ -n "$was" ]]; then
            echo "    committed: $(text imoabc:summary "$committed") (data $was)"
        else
            echo "    committed: no imoabc:data chunk (drawn before pictures said what they draw)"
        fi
        echo "    now:       $(text imoabc:summary "$new") (data $now)"
        echo "    command:   $(text imoabc:command "$new")"
        stale=$((stale + 1))
    else
        echo "ok    $committed: $(text imoabc:summary "$new")"
    fi
done
# A picture that no command here draws cannot be checked.
for committed in "$pictures"/*.png; do
    [[ -e "$committed" ]] || continue
    known=false
    for entry in "${drawn[@]}"; do
        [[ "$pictures/${entry%% *}" == "$committed" ]] && known=true
    done
    if ! $known; then
        echo "UNKNOWN $committed: scripts/pictures.sh has no command that draws it"
        stale=$((stale + 1))
    fi
done
if ((stale > 0)); then
    echo "scripts/pictures.sh --check: $stale pictures in $pictures/ are stale, missing or drawn by no command here; redraw them with scripts/pictures.sh and commit them" >&2
    exit 1
fi
echo "scripts/pictures.sh --check: every picture in $pictures/ draws what its command draws"
