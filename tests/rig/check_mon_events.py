#!/usr/bin/env python3
"""Checks of tests/rig/test_rig_mon_events.sh (one run per event).

  check_mon_events.py OUTDIR

For every run: the DECU's detection line ("monitor: WHAT ..., frame F") and
its detection time from the malfunction's frame; the DECU's action as the
plant saw it (engine1.csv: fuel dip, nozzle open, igniters, reheat out,
start aborted, demand held); the DECUn_WARN bit in the trace within 30
frames of the detection (the word goes out at 20 Hz); the fault record read
back over the engine bus; and (except the aborted start) no shut-down."""
import csv
import re
import sys

out = sys.argv[1]
# warn bits in the rig's trace packing (sim_host/rig_acft.c warn_bits)
B_FLAMEOUT, B_SURGE, B_HUNG, B_RH_FAIL, B_ACT = 1 << 4, 1 << 5, 1 << 7, 1 << 9, 1 << 14
IGN = 4 | 8  # discretes: ign_main_a, ign_main_b
bad = []
rows = []


def load(n):
    r = list(csv.DictReader(open("%s/%s/engine1.csv" % (out, n))))
    log = open("%s/%s/decu1.txt" % (out, n)).read()
    faults = open("%s/%s/faults.txt" % (out, n)).read()
    rc = open("%s/%s/rig_rc" % (out, n)).read().strip()
    return r, log, faults, rc


def col(r, k, a, b):
    return [float(x[k]) for x in r[a:b]]


def case(n, what, k0, bound_s, bit, code, action, running=True):
    r, log, faults, rc = load(n)
    fails = []

    def check(c, w):
        if not c:
            fails.append(w)

    check(rc == "0", "rig exit %s" % rc)
    m = re.search(r"monitor: %s.*frame (\d+)" % what, log)
    check(m is not None, "no '%s' detection" % what)
    det = None
    if m:
        f = int(m.group(1))
        det = (f - k0) / 140.0
        check(0.0 <= det <= bound_s, "detection %.3f s not within 0..%.2f s" % (det, bound_s))
        w = [int(float(x["decu_warn"])) for x in r[f:f + 30]]
        check(any(v & bit for v in w), "DECUn_WARN bit 0x%x not set after the detection" % bit)
        for c in code:
            check(("code 0x%04x" % c) in faults, "fault record 0x%04x not read back" % c)
        msg = action(r, f)
        if msg:
            fails.append(msg)
    if running:
        seg = r[k0:]
        check(all(x["eng_state"] in ("2", "3") for x in seg), "engine left IDLE/RUNNING")
        check(float(r[-1]["flame"]) >= 0.5, "main burner out at the end")
    txt = "%.0f ms" % (det * 1000.0) if det is not None else "-"
    rows.append("| %s | %s | %s |" % (n, txt, "ok" if not fails else "FAIL: " + "; ".join(fails)))
    print(("ok   " if not fails else "FAIL ") + "%s: detection %s" % (n, txt) + ("" if not fails else " -- " + "; ".join(fails)))
    if fails:
        bad.append(n)


def fuel_dip(frac, within):
    def a(r, f):
        wf0 = float(r[int(1.9 * 140)]["wf_kgps"])
        wmin = min(col(r, "wf_kgps", f, f + within))
        return None if wmin < frac * wf0 else "no fuel dip (min %.3f of %.3f kg/s)" % (wmin, wf0)
    return a


def surge_action(r, f):
    m = fuel_dip(0.85, 70)(r, f)
    if m:
        return m
    n0 = float(r[int(1.9 * 140)]["noz_dem"])
    nmax = max(col(r, "noz_dem", f, f + 140))
    return None if nmax > n0 + 0.02 else "nozzle not opened (%.3f -> max %.3f)" % (n0, nmax)


def stall_action(r, f):
    m = fuel_dip(0.65, 140)(r, f)
    if m:
        return m
    return None if r[-1]["surge_phase"] == "0" else "still stalled at the end (phase %s)" % r[-1]["surge_phase"]


def relight_action(r, f):
    ign = [int(float(x["discretes"])) & IGN for x in r[f:f + 3]]
    if not any(ign):
        return "igniters not on at the detection"
    lit = next((i for i in range(f, len(r)) if float(r[i]["flame"]) >= 0.5), None)
    if lit is None or lit > f + 140:
        return "not relit within 1 s"
    return None


def rh_cancel_action(r, f):
    return None if all(x["rh_lit"] == "0" for x in r[f + 140:]) else "reheat still lit 1 s after the detection"


def abort_action(r, f):
    # fuel and ignition off; the starter kept on 30 s (dry motoring), then off
    after = r[f + 3:]
    if any(int(float(x["discretes"])) & (1 | IGN) for x in after):
        return "HP shut-off valve or igniters on after the abort"
    mot = [i for i in range(f, len(r)) if int(float(r[i]["discretes"])) & 2]
    if not mot or not 29.5 <= (mot[-1] - f) / 140.0 <= 30.5:
        return "no 30 s dry motoring after the abort (start valve %s)" % (
            "never open" if not mot else "open %.1f s" % ((mot[-1] - f) / 140.0))
    if any(int(float(x["discretes"])) & 2 for x in r[mot[-1] + 1:]):
        return "start valve open again after the dry motoring"
    if any(x["eng_state"] in ("1", "2", "3") for x in after):
        return "engine state starting/running after the abort"
    return None


def held(dem):
    def a(r, f):
        v = col(r, dem, f + 3, len(r))
        return None if max(v) - min(v) < 0.01 else "%s not held (%.3f .. %.3f)" % (dem, min(v), max(v))
    return a


def none(r, f):
    return None


case("surge", "surge", 280, 0.35, B_SURGE, [0x0301], surge_action)
case("fan_surge", "surge", 280, 0.35, B_SURGE, [0x0301], surge_action)
case("stall", "locked stall", 280, 0.6, B_SURGE, [0x0303], stall_action)
case("flameout", "flame-out", 280, 0.05, B_FLAMEOUT, [0x0302, 0x030B], relight_action)
case("buzz", "reheat buzz", 280, 0.5, B_RH_FAIL, [0x0304], rh_cancel_action)
case("screech", "reheat buzz", 280, 0.5, B_RH_FAIL, [0x0304], rh_cancel_action)
case("hung_start", "hung start", 140, 40.0, B_HUNG, [0x0306, 0x030F], abort_action, running=False)
case("noz_jam", "actuator NOZ jammed", 140, 2.5, B_ACT, [0x0421], held("noz_dem"))
case("vigv_jam", "actuator VIGV jammed", 140, 2.5, B_ACT, [0x0419], held("vigv_dem"))
case("mmv_jam", "actuator MMV jammed", 140, 2.5, B_ACT, [0x0401], held("mmv_dem"))
case("noz_slow", "actuator NOZ (?:slow|jammed)", 140, 2.5, B_ACT, [], none)
open(out + "/table.md", "w").write("| event | detection | checks |\n| --- | --- | --- |\n" + "\n".join(rows) + "\n")
print("%d event(s) failed" % len(bad) if bad else "all events passed")
sys.exit(1 if bad else 0)
