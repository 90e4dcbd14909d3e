#!/bin/sh
# Transient-step benchmark: wall times (bench_engine_trans) and callgrind
# instruction counts per step (region toggled on bench_steps).
B=${PSSM_BUILD:-build}/host/bin/bench_engine_trans
[ -x "$B" ] || B=build/host/bin/bench_engine_trans
export PSSM_ROOT=${PSSM_ROOT:-$PWD}
"$B" || exit 1
if command -v valgrind >/dev/null 2>&1; then
    echo
    echo "| callgrind (instructions per 70 Hz step) | steps | per step | iterations | refreshes |"
    echo "| --- | --- | --- | --- | --- |"
    for m in "slam 560" "cycles 1120" "start 2800"; do
        set -- $m
        out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
              --toggle-collect=bench_steps "$B" "$1" "$2" 2>&1)
        ir=$(echo "$out" | sed -n 's/.*Collected : \([0-9]*\).*/\1/p' | tail -1)
        it=$(echo "$out" | sed -n 's/^iterations \([0-9]*\) refreshes \([0-9]*\).*/\1 \2/p')
        set -- $1 $2 $it
        echo "| $1 | $2 | $((ir / $2)) | $3 | $4 |"
    done
fi
