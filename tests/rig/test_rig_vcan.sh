#!/usr/bin/env bash
# Rig test on real SocketCAN: the DECU image (board x86_box, static) and the
# rig as separate processes on vcan0/vcan1, 20,000 lockstep minor frames per
# engine, with can-utils `candump -L` capturing both buses.  Runs natively
# where the kernel has vcan, else inside the VM (tests/vm/run-in-vm.sh).
# (The HAL contract suite on SocketCAN is tests/unit/hal/test_hal_socketcan_vm.sh.)
# Checks: the rig saw every answer in time with the right content, the
# candump log holds 20,000 SYNC/ACK pairs per bus in order, and candump's log
# and the rig's own log hold the same frames.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
export PSSM_ROOT=$ROOT PSSM_BUILD=$BUILD
FRAMES=${FRAMES:-20000}
export FRAMES
if [ "${PSSM_SKIP_VM:-0}" = 1 ] && ! "$ROOT/tests/vm/have-native-vcan.sh" >/dev/null 2>&1; then
    echo "skipped: PSSM_SKIP_VM=1 and no native vcan"
    exit 77
fi
OUT=$BUILD/artifacts/rig_vcan
rm -rf "$OUT"
mkdir -p "$OUT"
t0=$(date +%s%3N)
"$ROOT/tests/vm/run-in-vm.sh" --native-if-possible --vcan 2 --timeout 900 --out "$OUT" -- \
    "$ROOT/tests/rig/rig_vcan_inner.sh"
rc=$?
t1=$(date +%s%3N)
echo "inner run exit $rc in $((t1 - t0)) ms ($(cat "$OUT/mode" 2>/dev/null || echo '?'))"
for f in rig.txt decu1.txt decu2.txt; do
    [ -f "$OUT/$f" ] && { echo "--- $f"; tail -6 "$OUT/$f"; }
done
[ "$rc" -eq 0 ] || { echo "FAIL: inner run"; exit 1; }
set -e
grep -q "engine 1 (vcan0): acks $FRAMES lost 0 late 0 wrong 0; tm frames $FRAMES mismatches 0; rejected 0" "$OUT/rig.txt"
grep -q "engine 2 (vcan1): acks $FRAMES lost 0 late 0 wrong 0; tm frames $FRAMES mismatches 0; rejected 0" "$OUT/rig.txt"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface vcan0 --iface vcan1 \
    --min-lines $((FRAMES * 8)) "$OUT/candump.log"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface vcan0 --iface vcan1 "$OUT/rig.log"
/usr/bin/python3 "$ROOT/tests/rig/compare_canlogs.py" "$OUT/candump.log" "$OUT/rig.log"
echo "PASS rig over SocketCAN vcan ($(cat "$OUT/mode")): $FRAMES frames x 2 engines, $((t1 - t0)) ms"
