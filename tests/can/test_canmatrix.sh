#!/usr/bin/env bash
# Third-party DBC tool check: canmatrix (Debian python3-canmatrix) loads both
# product DBCs and the Motorola fixture, agrees with our parser on every
# signal definition, and decodes a candump log packed by our generated C code
# into the same raw and physical values.  Skips (77) without canmatrix.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
cd "$ROOT" || exit 1
bin=$BUILD/host/bin/can_test_logdemo
[ -x "$bin" ] || { echo "missing $bin (make BOARD=host all)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" "$tmp/frames.log" "$tmp/values.txt" 0x1234 || exit 1
/usr/bin/python3 tests/can/canmatrix_check.py "$tmp/frames.log" "$tmp/values.txt" \
    engio=can_dbc/pssm_engine_io.dbc acft=can_dbc/pssm_aircraft.dbc \
    gold=tests/unit/can/fixtures/golden.dbc 2> >(grep -v "is not supported" >&2)
