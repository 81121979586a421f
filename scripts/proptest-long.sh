#!/usr/bin/env bash
# The long property-test campaign (not part of CI): every proptest property with
# PROPTEST_CASES cases (default 100,000) and a fresh random seed per run, in release mode.
# Usage: scripts/proptest-long.sh [CASES]. The planner property runs PLANNER_CASES cases
# (default 2,000: each case is a whole plan). A failure prints the seed and the shrunk case;
# proptest also stores it under proptest-regressions/ (commit it: it is replayed first).
set -euo pipefail
cd "$(dirname "$0")/.."
export PROPTEST_CASES="${1:-${PROPTEST_CASES:-100000}}"
unset PROPTEST_RNG_SEED
run() {
    echo "== $* ($PROPTEST_CASES cases)"
    /usr/bin/time -f "   %e s wall, %U s user" cargo test --release --locked -q "$@"
}
run -p imoabc-geometry --test cross_check -- random_maps scaled_and_shifted
run -p imoabc-core --lib -- pareto::
run -p imoabc-core --test indicators_props
run -p imoabc --test roadmap
# Each case of the planner property plans a route: fewer cases (PLANNER_CASES, default 2,000).
PROPTEST_CASES="${PLANNER_CASES:-2000}" run -p imoabc --test winding_routes -- random_maps
