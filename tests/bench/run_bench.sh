#!/usr/bin/env bash
# `make bench`: build the benchmark programs and run every entry of BENCHES
# (host board, optimised build), each printing a Markdown section.  The
# sections are assembled into docs/performance.md (the one file a benchmark
# run writes in the source tree, on purpose: it is the record of the numbers)
# and a copy goes to build/bench/.  Benchmarks assert nothing.
set -eu
cd "$(dirname "$0")/../.."
JOBS=${JOBS:-$(nproc)}
make -s -j"$JOBS" BOARD=host all unit-test >/dev/null
make -s -j"$JOBS" BOARD=x86_uxbus all >/dev/null
make -s -j"$JOBS" BOARD=x86_box all >/dev/null
mkdir -p build/bench
out=build/bench/performance.md
{
    echo "# Performance"
    echo
    echo "Measured by \`make bench\` on $(date -u +%Y-%m-%d), $(nproc) cores,"
    echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), kernel $(uname -r)."
    echo "Shared VM without a real-time kernel: wall-clock figures carry host"
    echo "noise; callgrind instruction counts are repeatable."
    echo
} >"$out"
export PSSM_ROOT=$PWD PSSM_BUILD=$PWD/build
for b in $(make -s BOARD=host print-BENCHES); do
    echo "== bench $b" >&2
    if ! "$b" >>"$out" 2>build/bench/"$(basename "$b")".err; then
        echo "(benchmark $b failed: see build/bench/$(basename "$b").err)" >>"$out"
    fi
    echo >>"$out"
done
cp "$out" docs/performance.md
echo "wrote docs/performance.md"
