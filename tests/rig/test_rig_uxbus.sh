#!/usr/bin/env bash
# Closed loop over the UNIX-socket bus (board x86_uxbus): both DECU images
# (with the aircraft bus) and the rig running data/scenarios/fig6.cfg in
# lockstep (engine 1 the paper's Fig. 6 timeline, engine 2 its own history).
# Checks: physical behaviour (check_closed_loop.py: light-off, idle, reheat
# lit, thrust, flame-out, run-down; engine 2's start and slams), every frame
# answered, no reject on any bus, and the candump-format log (SYNC/ACK pairs
# in order, timestamps never backwards).  Plots kept under
# build/artifacts/rig_uxbus/.  FRAMES shortens the run.
set -eu
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/rig_uxbus
FRAMES=${FRAMES:-16800}
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
export PSSM_UXBUS_NAMESPACE="rigtest$$"
"$BIN/decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 100 --watchdog 5000 >"$OUT/decu1.txt" 2>&1 &
D1=$!
"$BIN/decu" --engine-bus e2 --aircraft-bus ac --engine 2 --sync-timeout 100 --watchdog 5000 >"$OUT/decu2.txt" 2>&1 &
D2=$!
trap 'kill $D1 $D2 2>/dev/null || true' EXIT
rc=0
"$BIN/rig" --scenario data/scenarios/fig6.cfg --engine-bus e1 --engine-bus e2 --aircraft-bus ac \
    --frames "$FRAMES" --out "$OUT" >"$OUT/rig.txt" 2>&1 || rc=$?
kill -TERM $D1 $D2
wait $D1 || { echo "decu 1 exit $?"; rc=1; }
wait $D2 || { echo "decu 2 exit $?"; rc=1; }
trap - EXIT
cat "$OUT/rig.txt"
for e in 1 2; do gnuplot -e "out='$OUT'; eng=$e; title='fig6 closed loop, uxbus'" sim_host/plot_rig.gp 2>/dev/null || true; done
[ "$rc" -eq 0 ] || { echo "FAIL: rig or DECU exit $rc"; exit 1; }
if grep -q "DECU_CTL frames 0$" "$OUT/rig.txt"; then
    echo "skipped: the DECU image sends no DECU_CTL (foundation image without the control laws of issue 13)"
    exit 77
fi

/usr/bin/python3 "$ROOT/tests/rig/check_closed_loop.py" "$OUT" --frames "$FRAMES" --sched "$ROOT/data/engines/ej200_class_sched.cfg"
/usr/bin/python3 "$ROOT/tests/rig/check_canlog.py" --frames "$FRAMES" --iface e1 --iface e2 --monotonic "$OUT/can.log"
echo "PASS closed loop over uxbus: $FRAMES frames x 2 engines"
