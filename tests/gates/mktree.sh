#!/usr/bin/env bash
# mktree.sh DEST: a miniature PSSM tree for the gate tests: the fixture tree
# (tests/gates/fixtures/tree), the real Makefile, board fragments,
# .clang-format and gate machinery, as a fresh git repository.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
dest=$1
mkdir -p "$dest"
cp -r "$src/tests/gates/fixtures/tree/." "$dest/"
rm -f "$dest/README.md"
cp "$src/Makefile" "$src/.clang-format" "$dest/"
for b in "$src"/boards/*/; do
    b=$(basename "$b")
    mkdir -p "$dest/boards/$b"
    cp "$src/boards/$b/board.mk" "$dest/boards/$b/"
done
mkdir -p "$dest/tests/gates" "$dest/docs"
cp "$src"/tests/gates/*.py "$src"/tests/gates/*.txt "$src"/tests/gates/*.yaml "$src/tests/gates/module.mk" "$dest/tests/gates/"
cp "$src/docs/contributing.md" "$dest/docs/" 2>/dev/null || true
(cd "$dest" && git init -q && git add -A)
