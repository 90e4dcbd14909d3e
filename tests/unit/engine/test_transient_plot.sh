#!/bin/sh
# pssm_transient script test: the paper's Fig. 6 sequence run open loop on the
# model (windmill, start, idle, slam to max reheat, shut-down, run-down);
# CSV + PNG kept under $PSSM_BUILD/artifacts/engine/.
# Checks the physics in the CSV: Mach 0.08 windmill near zero N2, light-off
# within 10 s, idle 20-60 s after the start with TGT below 950 K, idle held,
# slam reaches 90 % of its thrust in 1.5-5 s with N2 monotonic, the shut-down
# from max reheat extinguishes the burner and the spools run down towards
# rest; more than 99 % of the steps converged.  Then the Fig. 9 consistency run
# (fig9.csv/png) with checks against the steady-state mode.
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
# the paper's Fig. 6 timeline: windmill 0-10 s, start at 10 s, idle, slam at 50 s,
# max reheat to 60 s, shut-down at 60 s, run-down to 120 s
T_START, T_SLAM, T_CUT = 10.0, 50.0, 60.0
wm, idle, top, end = at(9.9), at(49.9), at(59.9), rows[-1]
# windmill at Mach 0.08: N2 near zero, no flame, converged
assert wm["n2_pct"] < 2.0 and wm["flame"] == 0 and wm["converged"] == 1, wm
# start: light-off within 10 s of the start, idle 20-60 s after it, TGT below 950 K
t_lit = next(r["t_s"] for r in rows if r["flame"] == 1)
assert T_START < t_lit < T_START + 10.0, t_lit
t_idle = next(r["t_s"] for r in rows if r["t_s"] > T_START and r["n2_pct"] >= idle["n2_pct"] - 1.0)
assert 20.0 <= t_idle - T_START <= 60.0, t_idle
start = [r for r in rows if T_START <= r["t_s"] <= t_idle]
assert max(r["tgt_k"] for r in start) < 950.0
assert all(b["n2_pct"] >= a["n2_pct"] - 0.5 for a, b in zip(start, start[1:])), "start N2 falls"
assert at(t_idle - 1.0)["starter"] == 0 and at(T_START + 1.0)["starter"] == 1
# idle held, then slam to max reheat (cold-soaked engine: see docs/engine.md)
assert 60 < idle["n2_pct"] < 72, idle
assert top["fn_kn"] > 75 and top["n2_pct"] > 90 and top["wfr_kgps"] > 0, top
slam = [r for r in rows if T_SLAM <= r["t_s"] <= T_SLAM + 4.0]
assert all(b["n2_pct"] >= a["n2_pct"] - 0.05 for a, b in zip(slam, slam[1:])), "N2 not monotonic"
t90 = next(r["t_s"] for r in rows if r["t_s"] > T_SLAM and r["fn_kn"] > 0.9 * top["fn_kn"])
assert 1.5 < t90 - T_SLAM < 5.0, t90
# shut-down from max reheat: no fuel, flame out at once, N2 falls monotonically
# towards the Mach 0.08 windmill (near rest) by the end of the run
assert end["t_s"] > 119.0 and end["flame"] == 0 and end["n2_pct"] < 10.0, end
down = [r for r in rows if r["t_s"] > T_CUT + 0.1]
assert all(r["flame"] == 0 and r["wf_kgps"] == 0 and r["wfr_kgps"] == 0 for r in down)
assert all(b["n2_pct"] <= a["n2_pct"] + 1e-3 for a, b in zip(down, down[1:])), "run-down N2 rises"
assert at(T_CUT + 10.0)["n2_pct"] < 0.8 * top["n2_pct"]
conv = sum(r["converged"] for r in rows) / len(rows)
assert conv > 0.99, conv
print("fig6 ok: light-off %.2f s, idle %.1f s after start, start TGT %.0f K, t90 %.2f s, "
      "max FN %.1f kN, N2 end %.2f %%, converged %.2f %%, rows %d"
      % (t_lit, t_idle - T_START, max(r["tgt_k"] for r in start), t90 - T_SLAM, top["fn_kn"],
         end["n2_pct"], 100 * conv, len(rows)))
PY
# Fig. 9 consistency: slam decel, slam accel, slow decel against the steady-state mode,
# heat soakage on and off
"$B" fig9 -o "$OUT" > "$OUT/fig9.log"
cat "$OUT/fig9.log"
[ -s "$OUT/fig9.png" ] || { echo "missing fig9.png"; exit 1; }
/usr/bin/python3 - "$OUT/fig9.csv" <<'PY'
import csv, sys
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
def at(t):
    return min(rows, key=lambda r: abs(r["t_s"] - t))
rel = lambda a, b: abs(a - b) / abs(b)
# held long enough, the transient is on the steady-state answer (max dry, soakage on and off)
top = at(59.9)
assert rel(top["fn_soak_kn"], top["fn_steady_kn"]) < 1e-3, top
assert rel(top["n2_soak_pct"], top["n2_steady_pct"]) < 5e-4, top
assert rel(at(40.0)["fn_nosoak_kn"], at(40.0)["fn_steady_kn"]) < 2e-3, at(40.0)
for t in (29.9, 109.9):  # idle: soakage off settled; on within 1 % N2 and 0.1 kN
    r = at(t)
    assert rel(r["n2_nosoak_pct"], r["n2_steady_pct"]) < 5e-3, r
    assert rel(r["n2_soak_pct"], r["n2_steady_pct"]) < 1e-2, r
    assert abs(r["fn_soak_kn"] - r["fn_steady_kn"]) < 0.1, r
# slam acceleration: with soakage the final approach is slow (the metal takes heat),
# the deficit shrinking monotonically; without it the engine is there within 10 s
d = [at(t)["fn_steady_kn"] - at(t)["fn_soak_kn"] for t in range(34, 60)]
assert d[0] > 0.03 * at(34.0)["fn_steady_kn"], d[0]
assert all(b <= a + 0.01 for a, b in zip(d, d[1:])), d
assert d[-1] < 0.002 * at(59.0)["fn_steady_kn"], d[-1]
assert d[0] > (at(34.0)["fn_steady_kn"] - at(34.0)["fn_nosoak_kn"]) + 0.02 * at(34.0)["fn_steady_kn"]
# slam deceleration: the hot metal gives its heat back, thrust and N2 stay higher
r = at(6.0)
assert r["fn_soak_kn"] > r["fn_nosoak_kn"] and r["n2_soak_pct"] > r["n2_nosoak_pct"], r
# slow deceleration: close to the steady line all the way (within 3 kN)
assert all(abs(at(t)["fn_nosoak_kn"] - at(t)["fn_steady_kn"]) < 3.0 for t in range(61, 80)), "slow decel"
print("fig9 ok: slam accel deficit with soakage %.1f %% at 4 s, %.2f %% at 29 s; max dry "
      "settled within %.3f %%" % (100 * d[0] / at(34.0)["fn_steady_kn"],
      100 * d[-1] / at(59.0)["fn_steady_kn"],
      100 * rel(top["fn_soak_kn"], top["fn_steady_kn"])))
PY
echo "transient plot ok ($OUT/fig6.png, $OUT/fig9.png)"
