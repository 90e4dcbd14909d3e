#!/usr/bin/env bash
# `make bench`: build the benchmark programs and run every entry of BENCHES
# (host board, optimised build), each printing a Markdown section.  Each
# section goes to build/bench/sections/<name>.md and then into its marked
# place in docs/performance.md (tests/bench/bench_doc.py: only the text
# between "<!-- bench <name>: begin ... -->" and "<!-- bench <name>: end -->"
# is replaced, a section without marks is appended; the hand-written analysis
# around the marks stays).  build/bench/performance.md holds the sections of
# this run alone.  BENCH_ONLY=REGEX runs only the benchmarks whose path
# matches (e.g. BENCH_ONLY='bench_rig|bench_bus_lockstep').  Benchmarks
# assert nothing.
set -eu
cd "$(dirname "$0")/../.."
JOBS=${JOBS:-$(nproc)}
make -s -j"$JOBS" BOARD=host all unit-test >/dev/null
make -s -j"$JOBS" BOARD=x86_uxbus all >/dev/null
make -s -j"$JOBS" BOARD=x86_box all >/dev/null
sec=build/bench/sections
rm -rf "$sec"
mkdir -p "$sec"
out=build/bench/performance.md
export PSSM_ROOT=$PWD PSSM_BUILD=$PWD/build
files=("$sec/header.md")
names=
for b in $(make -s BOARD=host print-BENCHES); do
    if [ -n "${BENCH_ONLY:-}" ] && ! echo "$b" | grep -Eq -- "$BENCH_ONLY"; then
        continue
    fi
    name=$(basename "$b")
    name=${name%.sh}
    echo "== bench $b" >&2
    if ! "$b" >"$sec/$name.md" 2>build/bench/"$name".err; then
        echo "(benchmark $b failed: see build/bench/$name.err)" >>"$sec/$name.md"
    fi
    files+=("$sec/$name.md")
    names="$names $name"
done
{
    echo "The sections between \`<!-- bench NAME -->\` marks are written by \`make bench\`"
    echo "(tests/bench/run_bench.sh; the text around them is kept). The last run, on"
    echo "$(date -u +%Y-%m-%d) ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), kernel $(uname -r)),"
    echo "wrote:$names.  Shared VM without a real-time kernel: wall-clock figures carry"
    echo "host noise; callgrind instruction counts are repeatable."
} >"$sec/header.md"
{
    echo "# Performance (this run's sections)"
    for f in "${files[@]}"; do
        echo
        cat "$f"
    done
} >"$out"
/usr/bin/python3 tests/bench/bench_doc.py docs/performance.md "${files[@]}"
echo "wrote the sections of docs/performance.md ($out: this run alone)"
