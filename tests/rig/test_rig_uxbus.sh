#!/usr/bin/env bash
# Rig test, native: the DECU image (board x86_uxbus) and the rig as two
# processes over the UNIX-socket bus, 20,000 lockstep minor frames for two
# engines; zero lost or late answers, every answer's content as specified,
# and a candump-format log whose frames are checked.
set -eu
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/rig_uxbus
FRAMES=${FRAMES:-20000}
rm -rf "$OUT"; mkdir -p "$OUT"
export PSSM_UXBUS_NAMESPACE="rigtest$$"
"$BIN/decu" --engine-bus e1 --engine 1 --sync-timeout 100 --watchdog 2000 >"$OUT/decu1.txt" 2>&1 &
D1=$!
"$BIN/decu" --engine-bus e2 --engine 2 --sync-timeout 100 --watchdog 2000 >"$OUT/decu2.txt" 2>&1 &
D2=$!
trap 'kill $D1 $D2 2>/dev/null || true' EXIT
rc=0
"$BIN/rig" --engine-bus e1 --engine-bus e2 --frames "$FRAMES" --log "$OUT/can.log" >"$OUT/rig.txt" 2>&1 || rc=$?
kill -TERM $D1 $D2
wait $D1 || { echo "decu 1 exit $?"; rc=1; }
wait $D2 || { echo "decu 2 exit $?"; rc=1; }
trap - EXIT
cat "$OUT/rig.txt"
tail -3 "$OUT/decu1.txt"
[ "$rc" -eq 0 ] || { echo "rig failed ($rc)"; exit 1; }
grep -q "engine 1 (e1): acks $FRAMES lost 0 late 0 wrong 0; tm frames $FRAMES mismatches 0; rejected 0" "$OUT/rig.txt"
grep -q "engine 2 (e2): acks $FRAMES lost 0 late 0 wrong 0; tm frames $FRAMES mismatches 0; rejected 0" "$OUT/rig.txt"
grep -q "report: frames $FRAMES overruns 0 skipped 0; sync $FRAMES gaps 0" "$OUT/decu1.txt"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface e1 --iface e2 "$OUT/can.log"
echo "PASS rig over uxbus: $FRAMES frames x 2 engines"
