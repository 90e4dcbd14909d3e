#!/usr/bin/env bash
# Bus-load budget: each bus at most 40 % of 1 Mbit/s with worst-case bit
# stuffing (dbcgen.py busload exits 1 above the limit).  Also checks that the
# check itself fails on an overloaded bus (a fixture at a 5 % limit).
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$ROOT" || exit 1
GEN="/usr/bin/python3 can_dbc/dbcgen.py"
fail=0
$GEN busload --limit 40 can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc || fail=1
# The limit must bite: the engine I/O bus is above 5 %.
if $GEN busload --limit 5 can_dbc/pssm_engine_io.dbc >/dev/null 2>&1; then
    echo "FAIL: busload accepted the engine I/O bus at a 5 % limit"
    fail=1
fi
# Known answer: the good fixture carries one 8-byte frame at 140 Hz and one
# 2-byte frame at 70 Hz: 135 * 140 + 75 * 70 = 24150 bit/s = 2.415 %.
out=$($GEN busload tests/can/fixtures/good.dbc)
if ! grep -q "| good | 2 | 24150 | 2.42 % | 40 % |" <<<"$out"; then
    echo "FAIL: fixture bus load, got:"
    echo "$out"
    fail=1
fi
exit $fail
