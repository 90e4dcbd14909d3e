#!/usr/bin/env bash
# `make run`: the main job.  Builds the DECU image and the rig, starts one
# DECU box per engine and the rig, runs a lockstep session and leaves every
# output of the run under out/<run-id>/ (candump-format CAN log, rig and DECU
# reports, summary).
#
# Bus transport: SocketCAN (vcan0/vcan1) when this kernel has it, else the
# UNIX-socket bus (board x86_uxbus), which needs no kernel support.
# Environment: FRAMES (minor frames, default 8400 = 60 s simulated),
# PSSM_RUN_BOARD to force x86_box or x86_uxbus.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
FRAMES=${FRAMES:-8400}
if [ -n "${PSSM_RUN_BOARD:-}" ]; then
    BOARD=$PSSM_RUN_BOARD
elif tests/vm/have-native-vcan.sh >/dev/null 2>&1; then
    BOARD=x86_box
else
    BOARD=x86_uxbus
fi
make -s -j"$(nproc)" BOARD="$BOARD" all
BIN=$ROOT/build/$BOARD/bin
RUN_ID=$(date -u +%Y%m%dT%H%M%SZ)
OUT=$ROOT/out/$RUN_ID
mkdir -p "$OUT"
if [ "$BOARD" = x86_box ]; then
    E1=vcan0 E2=vcan1
else
    export PSSM_UXBUS_NAMESPACE="run$$"
    E1=eng1 E2=eng2
fi
echo "PSSM main job: board $BOARD, buses $E1 $E2, $FRAMES minor frames, output $OUT"
"$BIN/decu" --engine-bus "$E1" --engine 1 --clock lockstep >"$OUT/decu1.txt" 2>&1 &
D1=$!
"$BIN/decu" --engine-bus "$E2" --engine 2 --clock lockstep >"$OUT/decu2.txt" 2>&1 &
D2=$!
trap 'kill $D1 $D2 2>/dev/null || true' EXIT
rc=0
"$BIN/rig" --engine-bus "$E1" --engine-bus "$E2" --frames "$FRAMES" \
    --log "$OUT/can.log" --out "$OUT" | tee "$OUT/rig.txt" || rc=$?
kill -TERM $D1 $D2 2>/dev/null || true
wait $D1 $D2 2>/dev/null || true
trap - EXIT
gnuplot -e "out='$OUT'" sim_host/plot_run.gp || rc=1
{
    echo "run $RUN_ID board $BOARD frames $FRAMES rig-exit $rc"
    echo "candump log: $OUT/can.log ($(wc -l <"$OUT/can.log") frames)"
    echo "trace: $OUT/trace.csv; plots: $OUT/speed_loop.png $OUT/round_trip.png"
} | tee "$OUT/summary.txt"
exit $rc
