#!/usr/bin/env bash
# Script test: the statically linked x86_uxbus hal_selftest, two processes on
# one uxbus bus natively (no VM): the listener must log, in candump format,
# exactly the 5 frames the sender sent, and the sender's counters must show
# 5 frames out and none lost.  Exit 0 pass, 1 fail.
set -u
root=${PSSM_ROOT:-$(cd "$(dirname "$0")/../../.." && pwd)}
build=${PSSM_BUILD:-$root/build}
bin=$build/x86_uxbus/bin/hal_selftest
[ -x "$bin" ] || { echo "FAIL: $bin not built"; exit 1; }
if readelf -l "$bin" | grep -q 'INTERP'; then
    echo "FAIL: $bin is not statically linked (it has a program interpreter)"
    exit 1
fi
out=$(mktemp -d "${TMPDIR:-/tmp}/pssm-uxbus-static.XXXXXX") || exit 1
trap 'rm -rf "$out"' EXIT
export PSSM_UXBUS_NAMESPACE="static-test-$$"
"$bin" ecu1 0 1500 >"$out/listen.txt" 2>&1 &
lpid=$!
sleep 0.5
"$bin" ecu1 5 100 >"$out/send.txt" 2>&1 || { echo "FAIL: sender"; cat "$out/send.txt"; exit 1; }
wait "$lpid" || { echo "FAIL: listener exit $?"; cat "$out/listen.txt"; exit 1; }
fail=0
got=$(grep -c ' ecu1 7E0#' "$out/listen.txt")
for i in 0 1 2 3 4; do
    grep -q " ecu1 7E0#0000000$i\$" "$out/listen.txt" || { echo "FAIL: frame $i missing"; fail=1; }
done
[ "$got" -eq 5 ] || { echo "FAIL: listener logged $got frames, want 5"; fail=1; }
grep -q '^# state 1 tx 5 tx_dropped 0 tx_peer_drops 0 ' "$out/send.txt" || { echo "FAIL: sender counters"; fail=1; }
grep -q ' rx 5 rx_overflow 0 ' "$out/listen.txt" || { echo "FAIL: listener counters"; fail=1; }
if [ "$fail" -ne 0 ]; then
    cat "$out/send.txt" "$out/listen.txt"
    exit 1
fi
echo "PASS: static x86_uxbus hal_selftest, 5 frames between two processes"
