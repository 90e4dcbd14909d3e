#!/usr/bin/env bash
# Closed loop on real SocketCAN: both DECU images (board x86_box, static)
# and the rig on vcan0/vcan1 (engine buses) and vcan2 (aircraft bus),
# data/scenarios/fig6.cfg in lockstep for FRAMES frames (default 16800 = the whole 120 s:
# engine 1 starts, idles, slams to max reheat, shuts down and runs down;
# engine 2 starts and slams between idle and max dry: the same scenario and
# the same physical checks as test_rig_uxbus), with can-utils `candump -L` capturing all three buses.  Runs
# natively where the kernel has vcan, else inside the VM (tests/vm/run-in-vm.sh).
# Checks: the physical behaviour (check_closed_loop.py), candump's log and the
# rig's log (SYNC/ACK pairs in order, timestamps never backwards) hold the
# same frames per bus and id.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
export PSSM_ROOT=$ROOT PSSM_BUILD=$BUILD
FRAMES=${FRAMES:-16800}
export FRAMES
if [ "${PSSM_SKIP_VM:-0}" = 1 ] && ! "$ROOT/tests/vm/have-native-vcan.sh" >/dev/null 2>&1; then
    echo "skipped: PSSM_SKIP_VM=1 and no native vcan"
    exit 77
fi
OUT=$BUILD/artifacts/rig_vcan
rm -rf "$OUT"
mkdir -p "$OUT"
t0=$(date +%s%3N)
"$ROOT/tests/vm/run-in-vm.sh" --native-if-possible --vcan 3 --timeout 900 --out "$OUT" -- \
    "$ROOT/tests/rig/rig_vcan_inner.sh"
rc=$?
t1=$(date +%s%3N)
echo "inner run exit $rc in $((t1 - t0)) ms ($(cat "$OUT/mode" 2>/dev/null || echo '?'))"
for f in rig.txt decu1.txt decu2.txt; do
    [ -f "$OUT/$f" ] && { echo "--- $f"; tail -8 "$OUT/$f"; }
done
[ "$rc" -eq 0 ] || { echo "FAIL: inner run"; exit 1; }
if grep -q "DECU_CTL frames 0$" "$OUT/rig.txt"; then
    echo "skipped: the DECU image sends no DECU_CTL (foundation image without the control laws of issue 13)"
    exit 77
fi
set -e
/usr/bin/python3 "$ROOT/tests/rig/check_closed_loop.py" "$OUT" --frames "$FRAMES" --sched "$ROOT/data/engines/ej200_class_sched.cfg"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface vcan0 --iface vcan1 \
    --min-lines $((FRAMES * 10)) "$OUT/candump.log"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface vcan0 --iface vcan1 --monotonic "$OUT/rig.log"
/usr/bin/python3 "$ROOT/tests/rig/compare_canlogs.py" "$OUT/candump.log" "$OUT/rig.log"
echo "PASS closed loop over SocketCAN vcan ($(cat "$OUT/mode")): $FRAMES frames x 2 engines, $((t1 - t0)) ms"
