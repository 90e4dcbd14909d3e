#!/usr/bin/env bash
# docs/can_messages.md is the generator's Markdown output for the committed
# DBC files, and generation is deterministic (two runs, byte-identical).
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$ROOT" || exit 1
GEN="/usr/bin/python3 can_dbc/dbcgen.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
$GEN markdown can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc >"$tmp/md" || exit 1
if ! cmp -s "$tmp/md" docs/can_messages.md; then
    echo "FAIL: docs/can_messages.md is stale; regenerate with"
    echo "  $GEN markdown can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc > docs/can_messages.md"
    diff "$tmp/md" docs/can_messages.md | head -20
    fail=1
fi
$GEN gen --out "$tmp/a" can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc || exit 1
$GEN gen --out "$tmp/b" can_dbc/pssm_aircraft.dbc can_dbc/pssm_engine_io.dbc || exit 1
if ! diff -r "$tmp/a" "$tmp/b" >/dev/null; then
    echo "FAIL: generated code depends on the order of the DBC arguments"
    fail=1
fi
$GEN gen --out "$tmp/c" can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc || exit 1
diff -r "$tmp/a" "$tmp/c" >/dev/null || { echo "FAIL: generation not deterministic"; fail=1; }
if grep -rqiE "20[0-9][0-9]-[01][0-9]-[0-3][0-9]|[0-2][0-9]:[0-5][0-9]:[0-5][0-9]" "$tmp/a"; then
    echo "FAIL: generated code contains a date or time"
    fail=1
fi
exit $fail
