#!/usr/bin/env bash
# Builds the book (docs/book, into target/book) and tests its code blocks, with mdbook
# installed under target/tools at the pinned version if it is not there yet.
set -euo pipefail
cd "$(dirname "$0")/.."

MDBOOK_VERSION=0.5.4
tools="${CARGO_TARGET_DIR:-target}/tools"
mdbook="$tools/bin/mdbook"
if ! "$mdbook" --version 2>/dev/null | grep -qx "mdbook v$MDBOOK_VERSION"; then
    echo "== cargo install mdbook $MDBOOK_VERSION (into $tools)"
    cargo install mdbook --version "$MDBOOK_VERSION" --locked --no-default-features \
        --features search --root "$tools" --quiet
fi
echo "== mdbook build docs/book"
"$mdbook" build docs/book
echo "== mdbook test docs/book"
"$mdbook" test docs/book
