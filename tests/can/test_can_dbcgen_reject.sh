#!/usr/bin/env bash
# The generator rejects every broken DBC fixture with exit status 2, the
# expected "file:line: error: text" (first line of each fixture: "// expect:
# LINE: TEXT") and without writing any output; the good fixture and the
# product DBCs pass.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$ROOT" || exit 1
GEN="/usr/bin/python3 can_dbc/dbcgen.py"
FIX=tests/can/fixtures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
n=0

if ! $GEN gen --out "$tmp/good" $FIX/good.dbc; then
    echo "FAIL: good fixture rejected"
    fail=1
fi
if ! $GEN check can_dbc/pssm_engine_io.dbc can_dbc/pssm_aircraft.dbc; then
    echo "FAIL: product DBCs rejected"
    fail=1
fi

for f in $FIX/reject/*.dbc; do
    n=$((n + 1))
    exp=$(head -1 "$f" | sed -n 's|^// expect: ||p')
    line=${exp%%:*}
    text=${exp#*: }
    out=$($GEN gen --out "$tmp/out" "$f" 2>&1)
    rc=$?
    if [ "$rc" -ne 2 ]; then
        echo "FAIL: $f: exit $rc, want 2"
        fail=1
        continue
    fi
    if ! grep -F "$f:$line: error: " <<<"$out" | grep -qF -- "$text"; then
        echo "FAIL: $f: want '$f:$line: error: ...$text...', got:"
        echo "$out" | sed 's/^/    /'
        fail=1
    fi
    if [ -e "$tmp/out" ]; then
        echo "FAIL: $f: output written despite the error"
        rm -rf "$tmp/out"
        fail=1
    fi
done

# Unreadable input and bad usage: clear message, no traceback.
out=$($GEN check "$tmp/nonexistent.dbc" 2>&1)
if [ $? -ne 2 ] || ! grep -q "nonexistent.dbc: error: cannot read" <<<"$out"; then
    echo "FAIL: missing file: $out"
    fail=1
fi
printf '\xff\xfe' >"$tmp/binary.dbc"
out=$($GEN check "$tmp/binary.dbc" 2>&1)
if [ $? -ne 2 ] || grep -q Traceback <<<"$out"; then
    echo "FAIL: binary file: $out"
    fail=1
fi

echo "$n reject fixtures checked"
[ "$n" -ge 30 ] || { echo "FAIL: fixtures missing"; fail=1; }
exit $fail
