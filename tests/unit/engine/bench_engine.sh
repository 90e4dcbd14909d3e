#!/bin/sh
# Engine benchmark: wall times (bench_engine) and callgrind instruction counts
# per point and per engine pass (region toggled on bench_region).
B=${PSSM_BUILD:-build}/host/bin/bench_engine
[ -x "$B" ] || B=build/host/bin/bench_engine
export PSSM_ROOT=${PSSM_ROOT:-$PWD}
"$B" || exit 1
if command -v valgrind >/dev/null 2>&1; then
    echo
    echo "| callgrind (instructions) | per call |"
    echo "| --- | --- |"
    for m in "warm 50" "cold 20" "pass 200"; do
        set -- $m
        out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
              --toggle-collect=bench_region "$B" "$1" "$2" 2>&1)
        ir=$(echo "$out" | sed -n 's/.*Collected : \([0-9]*\).*/\1/p' | tail -1)
        echo "| $1 | $((ir / $2)) |"
    done
fi
