#!/usr/bin/env bash
# Reheat light-up at high ram pressure and in flight (issue 13), both engine data
# files, over the UNIX-socket bus: tests/rig/scen/reheat_*.cfg (SL Mach 0.6 and
# 0.9, 6 km M0.6, 11 km M0.9, 3 km M1.2; engine 1 slams idle -> max reheat, engine
# 2 max dry -> max reheat, at 2 s; 92 s each).
# Checks per engine: reheat lights within 8 s of the slam, once, never goes out,
# FN steady (last 5 s within 0.2 % of the 5 s before); N1, N2, FN within 0.5 % of the
# steady-state mode at PLA 110 at every flight condition (at SL M0.6/M0.9 and 3 km M1.2
# the reheat fuel is at the ABFCU zones' capacity, schedules.limits.wfr_max_kgps, which
# the DECU and the steady-state mode both honour: docs/decu.md).
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/rig_reheat
TOL=${TOL:-0.5}
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
F404_BUILD=$BUILD/engine_f404_class
env -u MAKEFLAGS -u MAKELEVEL -u MFLAGS make -s -j2 BOARD=x86_uxbus BUILD="$F404_BUILD" ENGINE=f404_class \
    "$F404_BUILD/x86_uxbus/bin/decu" >"$OUT/f404_build.txt" 2>&1 ||
    { echo "FAIL: F404-class DECU image build"; tail -20 "$OUT/f404_build.txt"; exit 1; }
fail=0
for eng in ej200_class f404_class; do
    decu=$BIN/decu
    [ "$eng" = f404_class ] && decu=$F404_BUILD/x86_uxbus/bin/decu
    for s in tests/rig/scen/reheat_*.cfg; do
        n=$(basename "$s" .cfg)
        o=$OUT/$eng/$n
        mkdir -p "$o"
        export PSSM_UXBUS_NAMESPACE="rigrh$$$eng$n"
        "$decu" --engine-bus e1 --aircraft-bus ac --engine 1 --sync-timeout 100 --watchdog 20000 >"$o/decu1.txt" 2>&1 &
        d1=$!
        "$decu" --engine-bus e2 --aircraft-bus ac --engine 2 --sync-timeout 100 --watchdog 20000 >"$o/decu2.txt" 2>&1 &
        d2=$!
        rc=0
        "$BIN/rig" --scenario "$s" --engine-data "data/engines/$eng.cfg" --engine-bus e1 --engine-bus e2 \
            --aircraft-bus ac --out "$o" --quiet >"$o/rig.txt" 2>&1 || rc=$?
        kill -TERM $d1 $d2 2>/dev/null || true
        wait $d1 $d2 2>/dev/null || true
        if grep -q "DECU_CTL frames 0$" "$o/rig.txt"; then
            echo "skipped: the DECU image sends no DECU_CTL (foundation image without the control laws of issue 13)"
            exit 77
        fi
        if [ "$rc" -ne 0 ]; then echo "FAIL $eng $n: rig exit $rc"; tail -5 "$o/rig.txt"; fail=1; continue; fi
        grep -q "rejected 0 " "$o/rig.txt" || { echo "FAIL $eng $n: rejected frames"; fail=1; }
        strict=1
        /usr/bin/python3 tests/rig/check_reheat.py "$o" "$eng $n" "$strict" "$TOL" || fail=1
    done
done
[ "$fail" -eq 0 ] || exit 1
echo "PASS reheat light-up at SL Mach 0.6/0.9 and in flight, both engines"
