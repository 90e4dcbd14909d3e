#!/usr/bin/env bash
# The closed loop with both programs under ASan + UBSan (standard: firmware
# clean under the sanitizers).  Builds the DECU image and the rig of the
# x86_uxbus board with SAN=1 (into $BUILD/x86_uxbus-san/, linked dynamically:
# the sanitizer runtimes cannot link -static), then runs over the UNIX-socket
# bus, lockstep:
#   1. tests/rig/scen/start_slam.cfg (EJ200 class: start from rest, slams
#      idle -> max dry -> idle -> max reheat, 90 s): the physical checks of
#      tests/rig/check_start_slam.py, and the sanitized run must give the same
#      trace and CAN payloads as the plain image and rig (compare_runs.py);
#   2. the hostile-frame run of test_rig_mon_fuzz.sh, shortened (3000 m Mach
#      0.6, PLA 75 -> 40 -> 75, 60 s): two plain mon_client nodes send random
#      and corrupted frames on the engine and aircraft buses plus a burst of
#      300 ENG_TEMPS with random data into the sanitized DECU.
# Fails on any ASan/UBSan/LeakSanitizer report (halt_on_error, own exit codes
# 66/67 so a report cannot pass as a clean exit), on a DECU that does not
# exit 0 with its report after SIGTERM, or on a rig that does not PASS.
# PSSM_SKIP_SAN=1 skips it (as it skips the sanitized unit tests).
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
SBIN=$BUILD/x86_uxbus-san/bin
OUT=$BUILD/artifacts/rig_san
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
if [ "${PSSM_SKIP_SAN:-0}" = 1 ]; then echo "skipped: PSSM_SKIP_SAN=1"; exit 77; fi
t0=$SECONDS
# BUILD as the plain builds name it (relative under the tree, as `make`
# does): the -MMD dependency files name their targets that way, and an
# absolute BUILD would miss them (a stale version record after a commit).
MB=${BUILD#"$ROOT"/}
env -u MAKEFLAGS -u MAKELEVEL -u MFLAGS make -s -j2 BOARD=x86_uxbus SAN=1 BUILD="$MB" \
    "$MB/x86_uxbus-san/bin/decu" "$MB/x86_uxbus-san/bin/rig" >"$OUT/build.txt" 2>&1 ||
    { echo "FAIL: sanitized build (make BOARD=x86_uxbus SAN=1)"; tail -20 "$OUT/build.txt"; exit 1; }
echo "sanitized build $((SECONDS - t0)) s"
# The sanitized rig loads the plain build's guess table (same model code and
# data, same fingerprint; PSSM_GUESS=require refuses anything else): a table
# built in memory instead agrees only within the solver tolerance
# (docs/engine.md "Guess table") and the two runs would not be comparable.
export PSSM_GUESS_DIR=$BUILD/x86_uxbus/gen/guess PSSM_GUESS=require
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1:exitcode=66
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=67
SAN_RE='ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:|SUMMARY: (Address|Undefined|Leak)Sanitizer'
fail=0

# run_pair NAME DECU RIG SCEN [fuzz]: one closed loop, DECU stopped by SIGTERM.
run_pair() {
    local name=$1 decu=$2 rig=$3 scen=$4 fuzz=${5:-} o=$OUT/$1 rc=0 drc=0 f1 f2 r d1
    mkdir -p "$o"
    export PSSM_UXBUS_NAMESPACE="rigsan$$$name"
    # sync timeout 2 s: a timeout (the rig stalled behind a loaded machine)
    # sends DECU1_STATUS with sync_ok 0, a wall-clock frame the comparison
    # with the plain run would see; the rig waits 5 s for the box's
    # announcement, which the box repeats after each timeout
    "$decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 2000 --watchdog 20000 \
        >"$o/decu1.txt" 2>&1 &
    d1=$!
    "$rig" --scenario "$scen" --engine-bus e1 --aircraft-bus ac --out "$o" --quiet >"$o/rig.txt" 2>&1 &
    r=$!
    if [ -n "$fuzz" ]; then
        sleep 0.3
        "$BIN/mon_client" --engine-bus e1 --seed 7 --fuzz-us 150 --fuzz 6000 >"$o/fuzz_e1.txt" 2>&1 &
        f1=$!
        "$BIN/mon_client" --engine-bus ac --seed 9 --fuzz-us 300 --fuzz 3000 >"$o/fuzz_ac.txt" 2>&1 &
        f2=$!
        "$BIN/mon_client" --engine-bus e1 --seed 11 --burst 273 7 300 >"$o/burst.txt" 2>&1
        wait $f1 $f2 2>/dev/null
    fi
    wait $r || rc=$?
    kill -0 $d1 2>/dev/null || { echo "FAIL $name: the DECU died during the run"; fail=1; }
    kill -TERM $d1 2>/dev/null
    wait $d1 || drc=$?
    if grep -Eq "$SAN_RE" "$o/decu1.txt" "$o/rig.txt"; then
        echo "FAIL $name: sanitizer report"
        grep -E -A12 "$SAN_RE" "$o/decu1.txt" "$o/rig.txt" | head -60
        fail=1
    fi
    [ "$rc" -eq 0 ] && grep -q "^rig: PASS" "$o/rig.txt" ||
        { echo "FAIL $name: rig exit $rc"; tail -5 "$o/rig.txt"; fail=1; }
    [ "$drc" -eq 0 ] || { echo "FAIL $name: DECU exit $drc after SIGTERM"; tail -5 "$o/decu1.txt"; fail=1; }
    grep -q "report: frames" "$o/decu1.txt" || { echo "FAIL $name: no DECU report"; fail=1; }
    echo "$name: rig exit $rc, DECU exit $drc, $(sed -n 's/^rig: scenario .*) in \(.*\)$/\1/p' "$o/rig.txt")"
}

run_pair start_slam "$SBIN/decu" "$SBIN/rig" tests/rig/scen/start_slam.cfg
/usr/bin/python3 tests/rig/check_start_slam.py "$OUT/start_slam" data/engines/ej200_class_sched.cfg || fail=1
run_pair start_slam_plain "$BIN/decu" "$BIN/rig" tests/rig/scen/start_slam.cfg
# compared without the version records (DECU_VERSION 0x700, _REV 0x701,
# DECUn_VERSION 0x710/0x711): their build_dirty bit differs when the two
# builds were made at different states of a work tree being edited
for r in start_slam start_slam_plain; do
    mkdir -p "$OUT/cmp/$r"
    cp "$OUT/$r/engine1.csv" "$OUT/cmp/$r/"
    grep -Ev ' (700|701|710|711)#' "$OUT/$r/can.log" >"$OUT/cmp/$r/can.log"
done
/usr/bin/python3 tests/rig/compare_runs.py "$OUT/cmp/start_slam" "$OUT/cmp/start_slam_plain" ||
    { echo "FAIL: the sanitized closed loop differs from the plain one"; fail=1; }

. tests/rig/mon_lib.sh
mon_scen "$OUT/fuzz.cfg" fuzz 60 3000 0.6 running 75 '{ t_s = 15.0; pla_deg = 40.0; }, { t_s = 30.0; pla_deg = 75.0; }' ''
run_pair fuzz "$SBIN/decu" "$SBIN/rig" "$OUT/fuzz.cfg" fuzz
rej=$(sed -n 's/.*engine bus: rx [0-9]* rejected \([0-9]*\);.*/\1/p' "$OUT/fuzz/decu1.txt" | tail -1)
[ -n "$rej" ] && [ "$rej" -gt 0 ] ||
    { echo "FAIL fuzz: no rejected frame on the engine bus (did the fuzz reach the DECU?)"; fail=1; }
cat "$OUT/fuzz/fuzz_e1.txt" "$OUT/fuzz/fuzz_ac.txt" "$OUT/fuzz/burst.txt"
echo "fuzz: engine-bus rejects ${rej:-?}"
echo "total $((SECONDS - t0)) s"
[ "$fail" -eq 0 ] || exit 1
echo "PASS closed loop under ASan + UBSan: no report, same results as the plain build, fuzz survived"
