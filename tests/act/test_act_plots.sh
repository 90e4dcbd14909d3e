#!/usr/bin/env bash
# Script test: runs the Fig. 3 / Fig. 4 cases, writes CSVs and PNG plots to
# $PSSM_BUILD/artifacts/act/ and checks them.  Exit 77 (skip) without gnuplot.
set -eu
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
BIN=$BUILD/host/bin/act_plots
OUT=$BUILD/artifacts/act
[ -x "$BIN" ] || { echo "missing $BIN (make BOARD=host all)"; exit 1; }
command -v gnuplot >/dev/null || { echo "gnuplot not installed"; exit 77; }
mkdir -p "$OUT"
rm -f "$OUT"/fig3_abfcu.* "$OUT"/fig4_mmv.*
"$BIN" "$OUT"
for f in fig3_abfcu.csv fig4_mmv.csv; do
    n=$(wc -l <"$OUT/$f")
    [ "$n" -gt 100 ] || { echo "FAIL: $OUT/$f has only $n lines"; exit 1; }
done
gnuplot -e "dir='$OUT'" "$ROOT/tests/act/plots.gp"
for f in fig3_abfcu.png fig4_mmv.png; do
    p=$OUT/$f
    [ -s "$p" ] || { echo "FAIL: $p missing"; exit 1; }
    # PNG signature and a plausible size for a 1000x700 plot with curves
    sig=$(head -c 8 "$p" | od -An -tx1 | tr -d ' \n')
    [ "$sig" = 89504e470d0a1a0a ] || { echo "FAIL: $p is not a PNG"; exit 1; }
    sz=$(stat -c %s "$p")
    [ "$sz" -gt 20000 ] || { echo "FAIL: $p only $sz bytes"; exit 1; }
    echo "ok $p ($sz bytes)"
done
# The 70 Hz trace must oscillate far more than the 140 Hz one (last 0.2 s).
awk -F, 'NR > 1 && $1 >= 0.6 { d70 = $3 - $2; d140 = $4 - $2; s70 += d70 * d70; s140 += d140 * d140; n++ }
     END { r70 = sqrt(s70 / n); r140 = sqrt(s140 / n);
           printf "tail rms error: 70 Hz %.4f mm, 140 Hz %.6f mm\n", r70, r140;
           exit !(r70 > 0.3 && r140 < 0.001) }' "$OUT/fig3_abfcu.csv"
# The plant libraries are pure: no heap, no I/O, no clock, no libc PRNG.
for lib in "$BUILD/host/lib/libmodel_act.a" "$BUILD/host/lib/libmodel_sens.a"; do
    [ -f "$lib" ] || { echo "FAIL: missing $lib"; exit 1; }
    bad=$(nm -u "$lib" | awk '{print $2}' |
        grep -E '^(malloc|calloc|realloc|free|fopen|fclose|printf|fprintf|puts|fwrite|fputs|write|read|time|clock_gettime|gettimeofday|rand|srand|random)$' || true)
    [ -z "$bad" ] || { echo "FAIL: $lib uses: $bad"; exit 1; }
    echo "ok $(basename "$lib"): no heap, I/O or clock symbols"
done
