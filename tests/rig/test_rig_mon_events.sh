#!/usr/bin/env bash
# Closed-loop event tests of issue 14 (DECU monitoring), UNIX-socket bus,
# lockstep, one engine per run (tests/rig/mon_lib.sh), the plant's
# malfunctions (docs/malfunctions.md) from the scenario file:
#   surge       hpc_surge at 2 s, 3000 m Mach 0.6, PLA 75
#   fan_surge   fan_surge at 2 s, same point
#   stall       hpc_stall (locked HPC stall) at 2 s, same point
#   flameout    flameout at 2 s, same point
#   buzz        rh_buzz at 2 s, 10000 ft Mach 1.0, max reheat
#   screech     rh_screech at 2 s, same point
#   hung_start  starter_weak factor 0.3 at 0.5 s, start at 1 s, SLS (abort, 30 s dry motoring)
#   noz_jam     noz_jam at 1 s, PLA 110 -> 75 at 2 s, 10000 ft Mach 1.0
#   vigv_jam    vigv_jam at 1 s, PLA 75 -> 40 at 2 s, 3000 m Mach 0.6
#   mmv_jam     mmv_jam at 1 s, PLA 75 -> 60 at 2 s
#   noz_slow    noz_slow factor 0.1 at 1 s, PLA 110 -> 75 at 2 s
# tests/rig/check_mon_events.py checks detection time, the DECU's action in
# the plant trace, the DECUn_WARN word and the fault record read back.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/x86_uxbus/bin
OUT=$BUILD/artifacts/rig_mon_events
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
. tests/rig/mon_lib.sh
run() { # name dur alt mach initial pla events malfs
    local n=$1
    shift
    mon_scen "$OUT/$n.cfg" "$n" "$@"
    mon_run "$OUT/$n.cfg" "$OUT/$n"
}
run surge 6 3000 0.6 running 75 '' '{ t_s = 2.0; name = "hpc_surge"; }'
run fan_surge 6 3000 0.6 running 75 '' '{ t_s = 2.0; name = "fan_surge"; }'
run stall 6 3000 0.6 running 75 '' '{ t_s = 2.0; name = "hpc_stall"; }'
run flameout 6 3000 0.6 running 75 '' '{ t_s = 2.0; name = "flameout"; }'
run buzz 6 3048 1.0 running 110 '' '{ t_s = 2.0; name = "rh_buzz"; }'
run screech 6 3048 1.0 running 110 '' '{ t_s = 2.0; name = "rh_screech"; }'
run hung_start 62 0 0.0 windmill 0 '{ t_s = 1.0; master = true; start = true; pla_deg = 20.0; }' \
    '{ t_s = 0.5; name = "starter_weak"; args = "factor=0.3"; }'
run noz_jam 6 3048 1.0 running 110 '{ t_s = 2.0; pla_deg = 75.0; }' '{ t_s = 1.0; name = "noz_jam"; }'
run vigv_jam 6 3000 0.6 running 75 '{ t_s = 2.0; pla_deg = 40.0; }' '{ t_s = 1.0; name = "vigv_jam"; }'
run mmv_jam 6 3000 0.6 running 75 '{ t_s = 2.0; pla_deg = 60.0; }' '{ t_s = 1.0; name = "mmv_jam"; }'
run noz_slow 6 3048 1.0 running 110 '{ t_s = 2.0; pla_deg = 75.0; }' '{ t_s = 1.0; name = "noz_slow"; args = "factor=0.1"; }'
/usr/bin/python3 tests/rig/check_mon_events.py "$OUT" || exit 1
echo "PASS closed-loop events"
