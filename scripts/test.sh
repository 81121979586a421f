#!/usr/bin/env bash
# Runs every test of the project: the Rust workspace, then the Python bindings, which it
# builds as a wheel and installs into its own virtualenv (pinned tools from
# crates/pyimoabc/requirements-test.txt). Needs only the Rust and Python toolchains.
set -euo pipefail
cd "$(dirname "$0")/.."

# Property tests draw from a fixed seed here, so CI cannot flake; random seeds and long runs
# are scripts/proptest-long.sh.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261215}"

echo "== Rust: cargo test --workspace (proptest seed $PROPTEST_RNG_SEED)"
cargo test --workspace --locked

echo "== Python: build and install the pyimoabc wheel into a fresh virtualenv"
venv="${IMOABC_TEST_VENV:-target/venv-test}"
python3 -m venv --clear "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet -r crates/pyimoabc/requirements-test.txt
"$venv/bin/python" -m pip install --quiet ./crates/pyimoabc

echo "== Python: pytest (the CLI comparison uses the release binary built here)"
cargo build --release --locked --bin imoabc
IMOABC_CLI="$(cd "${CARGO_TARGET_DIR:-target}" && pwd)/release/imoabc" "$venv/bin/python" -m pytest -q crates/pyimoabc/tests
