#!/usr/bin/env bash
# The figures in docs/figures are what scripts/docs-figures.sh draws from this build, byte for
# byte (Debian's matplotlib renders the same PNG from the same numbers), and every one is shown
# by a page of docs/ while every figure a page shows is there.
#   usage: docs_figures_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/common.sh"

bash "$src/scripts/docs-figures.sh" --bin "$bin" "$tmp/figures" >"$tmp/log" 2>&1 \
  || fail "scripts/docs-figures.sh: $(tail -20 "$tmp/log")"
(cd "$tmp/figures" && find . -type f | sort) >"$tmp/drawn"
(cd "$src/docs/figures" && find . -type f | sort) >"$tmp/committed"
diff "$tmp/committed" "$tmp/drawn" >"$tmp/diff" \
  || fail "docs/figures holds other files than the script draws (< committed, > drawn): $(cat "$tmp/diff")"
while read -r f; do
  cmp -s "$src/docs/figures/$f" "$tmp/figures/$f" \
    || fail "docs/figures/${f#./} is not what this build draws: run scripts/docs-figures.sh and commit it with the change that moved it"
done <"$tmp/drawn"

grep -oh '](figures/[^)]*)' "$src"/docs/*.md | sed 's/^](\(.*\))$/.\/\1/; s/^\.\/figures/./' | sort -u >"$tmp/shown"
diff "$tmp/drawn" "$tmp/shown" >"$tmp/diff" \
  || fail "figures drawn but not shown (<) or shown but not drawn (>): $(cat "$tmp/diff")"
pass
