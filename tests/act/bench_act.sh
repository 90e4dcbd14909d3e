#!/usr/bin/env bash
# Benchmark of one engine's actuators + sensors per 140 Hz frame: median wall
# time and callgrind instructions; prints a Markdown section.
set -eu
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
BIN=$BUILD/host/bin/bench_act
if [ ! -x "$BIN" ]; then
    make -s -C "$ROOT" BOARD=host "build/host/bin/bench_act" >/dev/null
    BIN=$ROOT/build/host/bin/bench_act
fi
timing=$("$BIN" time)
median=$(echo "$timing" | awk '{print $2}')
p90=$(echo "$timing" | awk '{print $6}')
ir_per=n/a
if command -v valgrind >/dev/null 2>&1; then
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    ir() { # total instructions of a run of $1 frames
        valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$1" "$BIN" count "$1" \
            >/dev/null 2>"$tmp/log.$1"
        sed -n 's/^summary: *//p' "$tmp/cg.$1" | awk '{print $1}'
    }
    a=$(ir 1000)
    b=$(ir 11000)
    ir_per=$(( (b - a) / 10000 ))
fi
cat <<MD
## Actuators and sensors (model/act, model/sens), one engine per 140 Hz frame

MFMU + ABFCU (2 zones) + VACU + NACU ($(awk '/^#define MDL_ACT_NSUB/ {print $3}' "$ROOT/model/act/mdl_act_common.h") sub-steps each) + 20 sensor lanes, \`tests/act/bench_act\`.

| measure | value |
| --- | --- |
| median wall time per frame | ${median} ns |
| 90th percentile (batches of 140 frames) | ${p90} ns |
| instructions per frame (callgrind, difference of 11000 and 1000 frames) | ${ir_per} |
| budget | 5000 ns |
MD
