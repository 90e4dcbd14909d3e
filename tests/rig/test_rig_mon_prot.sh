#!/usr/bin/env bash
# Closed-loop protection tests of issue 14 (DECU monitoring, MEVT lane),
# UNIX-socket bus, lockstep, one engine per run (tests/rig/mon_lib.sh):
#   hot_start   start_fuel_rich (x8, rich light-off) at 0.5 s, ground start at 1 s, SLS:
#               impending hot start, start aborted, 30 s dry motoring
#   os_n1       mmv_runaway (metering valve driven hard open) at 1 s, 3000 m Mach 0.6, PLA 75:
#               N1 overspeed, HP shut-off valve closed
#   os_n2       hpc_flow -0.3 ramped in 0.2..1.7 s, mmv_runaway at 2 s, 8000 m Mach 0.8, PLA 40:
#               N2 overspeed first (the fouled HPC makes the HP spool lead), HP cock closed
#   ot_flight   mmv_slow x0.05 at 0.9 s, cooling_loss x0.01 at 1 s, 10000 ft Mach 1.0, max
#               reheat: over-temperature (the TBT limiter cannot move the slow valve, the
#               actuator check holds it): reheat cancelled, fuel limit reduced; stage 2 in
#               flight a warning only
#   ot_ground   the same at SLS, PLA 75, mmv_slow x0.02: stage 2 on the ground: shut-down
#   fc_step     instructor `set fc` steps through the socket (3000 m M0.6 -> 8000 m M0.4 at
#               frame 280, back at 700), PLA 40: no flame-out, no surge, no igniters; then the
#               flameout malfunction at 8 s: still detected and relit
# tests/rig/check_mon_prot.py checks detection time, the DECU's action in the plant
# trace, the DECUn_WARN bit and the fault record read back.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/rig_mon_prot
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
. tests/rig/mon_lib.sh
for b in rig decu pssm-ctl mon_client; do
    [ -x "$BIN/$b" ] || { echo "FAIL: $BIN/$b not built (make BOARD=x86_uxbus)"; exit 1; }
done
run() { # name dur alt mach initial pla events malfs
    local n=$1
    shift
    mon_scen "$OUT/$n.cfg" "$n" "$@"
    mon_run "$OUT/$n.cfg" "$OUT/$n"
}
START='{ t_s = 1.0; master = true; start = true; pla_deg = 20.0; }'
run hot_start 45 0 0.0 windmill 0 "$START" '{ t_s = 0.5; name = "start_fuel_rich"; args = "factor=8"; }'
run os_n1 4 3000 0.6 running 75 '' '{ t_s = 1.0; name = "mmv_runaway"; }'
run os_n2 5 8000 0.8 running 40 '' \
    '{ t_s = 0.2; name = "hpc_flow"; args = "delta=-0.3"; ramp_s = 1.5; }, { t_s = 2.0; name = "mmv_runaway"; }'
run ot_flight 6 3048 1.0 running 110 '' \
    '{ t_s = 0.9; name = "mmv_slow"; args = "factor=0.05"; }, { t_s = 1.0; name = "cooling_loss"; args = "factor=0.01"; }'
run ot_ground 5 0 0.0 running 75 '' \
    '{ t_s = 0.9; name = "mmv_slow"; args = "factor=0.02"; }, { t_s = 1.0; name = "cooling_loss"; args = "factor=0.01"; }'

# fc_step: the rig held at frame 0 with the instructor socket, the steps
# queued for known frames (docs/instructor.md), then released
n=fc_step
o=$OUT/$n
mkdir -p "$o"
mon_scen "$OUT/$n.cfg" "$n" 10 3000 0.6 running 40 '' '{ t_s = 8.0; name = "flameout"; }'
export PSSM_UXBUS_NAMESPACE="rigprot$$$RANDOM"
SD=$(mktemp -d /tmp/pssm-prot.XXXXXX)
S=$SD/rig.sock
"$BIN/decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 100 --watchdog 20000 >"$o/decu1.txt" 2>&1 &
D1=$!
"$BIN/rig" --scenario "$OUT/$n.cfg" --engine-bus e1 --aircraft-bus ac --out "$o" --quiet \
    --ctl "$S" --ctl-hold >"$o/rig.txt" 2>&1 &
R=$!
trap 'kill $R $D1 2>/dev/null; rm -rf "$SD"' EXIT
up=0
for _ in $(seq 1 250); do
    [ -S "$S" ] && "$BIN/pssm-ctl" -s "$S" -t 2000 ping >/dev/null 2>&1 && { up=1; break; }
    sleep 0.02
done
[ "$up" = 1 ] || echo "the rig's socket $S did not come up" >>"$o/ctl.txt"
{
    "$BIN/pssm-ctl" -s "$S" at 280 set fc 8000 0.4
    "$BIN/pssm-ctl" -s "$S" at 700 set fc 3000 0.6
    "$BIN/pssm-ctl" -s "$S" start
} >>"$o/ctl.txt" 2>&1
rc=0
wait $R || rc=$?
echo "$rc" >"$o/rig_rc"
"$BIN/mon_client" --engine-bus e1 --read >"$o/faults.txt" 2>&1 || echo "read failed" >>"$o/faults.txt"
kill -TERM $D1 2>/dev/null || true
wait $D1 2>/dev/null || true
rm -rf "$SD"
trap - EXIT

/usr/bin/python3 tests/rig/check_mon_prot.py "$OUT" || exit 1
echo "PASS closed-loop protections"
