#!/usr/bin/env bash
# Runs every test of the project: the Rust workspace, then the Python bindings, which it
# builds as a wheel and installs into its own virtualenv (pinned tools from
# crates/pyimoabc/requirements-test.txt). Needs the Rust toolchain (1.86+) and CPython
# 3.11+ (PYTHON=... to choose the interpreter).
set -euo pipefail
cd "$(dirname "$0")/.."

# Property tests draw from a fixed seed here, so CI cannot flake; random seeds and long runs
# are scripts/proptest-long.sh.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261215}"

echo "== Rust: cargo test --workspace (proptest seed $PROPTEST_RNG_SEED)"
cargo test --workspace --locked

# The wheel is abi3-py311 and the pins of requirements-test.txt (numpy 2.4.6, ...) need
# CPython 3.11 or newer: say so now rather than after the Rust tests, in a pip error.
python="${PYTHON:-python3}"
if ! "$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
    echo "scripts/test.sh: $python is $("$python" -c 'import sys; print(sys.version.split()[0])'); the tests need CPython 3.11 or newer (set PYTHON=python3.11)" >&2
    exit 1
fi

echo "== Python: build and install the pyimoabc wheel into a fresh virtualenv"
venv="${IMOABC_TEST_VENV:-target/venv-test}"
"$python" -m venv --clear "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet -r crates/pyimoabc/requirements-test.txt
"$venv/bin/python" -m pip install --quiet ./crates/pyimoabc

echo "== Python: pytest (the CLI comparison uses the release binary built here)"
cargo build --release --locked --bin imoabc
IMOABC_CLI="$(cd "${CARGO_TARGET_DIR:-target}" && pwd)/release/imoabc" "$venv/bin/python" -m pytest -q crates/pyimoabc/tests
