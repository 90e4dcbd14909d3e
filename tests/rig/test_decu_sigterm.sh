#!/usr/bin/env bash
# SIGTERM to a DECU image (x86_uxbus board) must give a clean stop: exit 0
# with its exit report within BOUND_MS, wherever the box is:
#   1. lockstep, waiting for a SIM_SYNC that never comes (no rig), with a long
#      sync timeout (10 s) and the software watchdog armed (20 s; its timer
#      signal also interrupts the wait);
#   2. real-time clock mode, no rig;
#   3. lockstep in the middle of a closed-loop run (3000 m Mach 0.6, PLA 75,
#      600 s scenario): the DECU stops, the rig reports the silent DECU and
#      stops on its own SIGTERM.
# Before the fix the DECU in case 1 slept out its whole sync timeout (the HAL
# restarts ppoll after EINTR): 3.8 s with --sync-timeout 5000, and the rig's
# SIGTERM mid-run waited for the rest of the sync timeout too.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/decu_sigterm
# 2 s: a quiet machine stops in about 50 ms (the wait's 20 ms slices); the
# bound leaves room for a loaded 2-core machine (328 ms seen at load 10) and
# still fails the unfixed box, which sleeps out its 10 s sync timeout.
BOUND_MS=${BOUND_MS:-2000}
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
export PSSM_UXBUS_NAMESPACE="decusig$$"
fail=0
now_ms() { echo $(($(date +%s%N) / 1000000)); }

# stop_and_time NAME PID LOG: SIGTERM, wait, check exit 0 + report + bound.
stop_and_time() {
    local name=$1 pid=$2 log=$3 rc=0 t0 dt
    kill -0 "$pid" 2>/dev/null || { echo "FAIL $name: the DECU was not running"; tail -5 "$log"; fail=1; return; }
    t0=$(now_ms)
    kill -TERM "$pid"
    wait "$pid" || rc=$?
    dt=$(($(now_ms) - t0))
    echo "$name: exit $rc after ${dt} ms"
    [ "$rc" -eq 0 ] || { echo "FAIL $name: exit $rc"; tail -5 "$log"; fail=1; }
    [ "$dt" -le "$BOUND_MS" ] || { echo "FAIL $name: stopped after $dt ms (bound $BOUND_MS ms)"; fail=1; }
    grep -q "report: frames" "$log" || { echo "FAIL $name: no exit report"; fail=1; }
}

"$BIN/decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 10000 --watchdog 20000 \
    >"$OUT/wait.txt" 2>&1 &
d=$!
sleep 0.3
stop_and_time "waiting for SIM_SYNC" $d "$OUT/wait.txt"
grep -q "report: frames 0 " "$OUT/wait.txt" || { echo "FAIL waiting: a frame ran without a rig"; fail=1; }

"$BIN/decu" --engine-bus e1 --engine 1 --clock realtime >"$OUT/realtime.txt" 2>&1 &
d=$!
sleep 0.5
stop_and_time "real-time clock" $d "$OUT/realtime.txt"

. tests/rig/mon_lib.sh
mon_scen "$OUT/long.cfg" long 600 3000 0.6 running 75 '' ''
# (the rig first: it hears the DECU's announcement at its init)
"$BIN/rig" --scenario "$OUT/long.cfg" --engine-bus e1 --aircraft-bus ac --out "$OUT/run" --quiet \
    >"$OUT/run_rig.txt" 2>&1 &
r=$!
sleep 0.2
"$BIN/decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 2000 --watchdog 20000 \
    >"$OUT/run_decu1.txt" 2>&1 &
d=$!
# mid-run: the rig has run frames (its trace grows) and is not at the end
for _ in $(seq 1 100); do
    [ -s "$OUT/run/engine1.csv" ] && [ "$(wc -l <"$OUT/run/engine1.csv")" -gt 1400 ] && break
    sleep 0.05
done
stop_and_time "lockstep mid-run" $d "$OUT/run_decu1.txt"
frames=$(sed -n 's/.*report: frames \([0-9]*\) .*/\1/p' "$OUT/run_decu1.txt" | tail -1)
{ [ -n "$frames" ] && [ "$frames" -gt 0 ] && [ "$frames" -lt $((600 * 140)) ]; } ||
    { echo "FAIL mid-run: DECU report frames '${frames:-?}' (want mid-run, 0 < frames < 84000)"; fail=1; }
t0=$(now_ms)
kill -TERM $r 2>/dev/null
rrc=0
wait $r || rrc=$?
echo "rig after the DECU stopped: SIGTERM, exit $rrc after $(($(now_ms) - t0)) ms; DECU ran $frames frames"
[ "$fail" -eq 0 ] || exit 1
echo "PASS SIGTERM: clean stop with the report within $BOUND_MS ms (waiting, real time, mid-run)"
