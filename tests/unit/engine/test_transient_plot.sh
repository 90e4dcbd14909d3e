#!/bin/sh
# pssm_transient script test: the paper's Fig. 6 sequence (as far as the model
# covers it) run open loop; CSV + PNG kept under $PSSM_BUILD/artifacts/engine/.
# Checks the physics in the CSV: idle held, slam reaches max reheat in 2-5 s,
# N2 rises monotonically during the slam, chop returns towards idle, fuel
# shut-off extinguishes the burner and the spools run down.
set -eu
ROOT=${PSSM_ROOT:-$(pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
B=$BUILD/host/bin/pssm_transient
[ -x "$B" ] || { echo "pssm_transient not built"; exit 77; }
command -v gnuplot >/dev/null 2>&1 || { echo "no gnuplot"; exit 77; }
cd "$ROOT"
OUT=$BUILD/artifacts/engine
mkdir -p "$OUT"
"$B" fig6 -o "$OUT" > "$OUT/fig6.log"
cat "$OUT/fig6.log"
[ -s "$OUT/fig6.png" ] || { echo "missing fig6.png"; exit 1; }
/usr/bin/python3 - "$OUT/fig6.csv" <<'PY'
import csv, sys
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
def at(t):
    return min(rows, key=lambda r: abs(r["t_s"] - t))
idle, top, chop, cut = at(4.9), at(19.9), at(31.9), rows[-1]
assert 60 < idle["n2_pct"] < 72, idle
assert abs(at(1.0)["fn_kn"] - idle["fn_kn"]) < 0.01 * idle["fn_kn"]
assert top["fn_kn"] > 85 and top["n2_pct"] > 90, top
slam = [r for r in rows if 5.0 <= r["t_s"] <= 9.0]
assert all(b["n2_pct"] >= a["n2_pct"] - 0.05 for a, b in zip(slam, slam[1:])), "N2 not monotonic"
t95 = next(r["t_s"] for r in rows if r["t_s"] > 5 and r["fn_kn"] > 0.95 * top["fn_kn"])
assert 1.5 < t95 - 5.0 < 5.0, t95
assert chop["n2_pct"] < idle["n2_pct"] + 4.0 and chop["fn_kn"] < 5.0, chop
assert cut["t_s"] > 32.0 and cut["flame"] == 0 and cut["n2_pct"] < chop["n2_pct"] - 20.0, cut
print("fig6 ok: t95 %.2f s, max FN %.1f kN, rows %d" % (t95 - 5.0, top["fn_kn"], len(rows)))
PY
echo "transient plot ok ($OUT/fig6.png)"
