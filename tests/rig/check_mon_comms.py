#!/usr/bin/env python3
"""Checks of tests/rig/test_rig_mon_comms.sh (see there).

  check_mon_comms.py OUTDIR"""
import csv
import re
import sys

out = sys.argv[1]
bad = []


def check(c, what):
    print(("ok   " if c else "FAIL ") + what)
    if not c:
        bad.append(what)


def load(n):
    d = "%s/%s" % (out, n)
    r = list(csv.DictReader(open(d + "/engine1.csv")))
    return r, open(d + "/decu1.txt").read(), open(d + "/faults.txt").read(), open(d + "/rig_rc").read().strip()


def running(r, a):
    return all(x["eng_state"] in ("2", "3") for x in r[max(a, 10):]) and float(r[-1]["flame"]) >= 0.5


# SIGSTOP of the rig: the sync-timeout path, 21 ms = 3 frames
r, log, faults, rc = load("sigstop")
check(rc == "0", "sigstop: rig exit %s after SIGSTOP/SIGCONT" % rc)
lost = re.findall(r"engine bus lost \(no SIM_SYNC for (\d+) ms after frame (\d+)\)", log)
back = [int(x) for x in re.findall(r"engine bus back: inputs fresh (\d+) frames after the first SYNC", log)]
# the last loss is the end of the run; the stop is one of the earlier ones
check(len(lost) >= 2, "sigstop: the stop detected in the sync-timeout path (%d losses logged)" % len(lost))
check(all(int(ms) <= 22 for ms, _ in lost), "sigstop: detected after %s ms (3 minor frames = 21.4 ms)" % sorted({ms for ms, _ in lost}))
check(len(back) >= 1 and max(back) <= 10, "sigstop: inputs fresh again %s frames after SYNC (<= 10)" % back)
check("code 0x0501" in faults, "sigstop: fault record 0x0501 read back")
check(running(r, 0) and len(r) >= 120 * 140 - 1, "sigstop: the closed loop ran on to the end (%d frames), no shut-down" % len(r))
for _, k in lost[:-1]:
    k = int(k)
    if 5 < k < len(r) - 5:
        w0, w1 = float(r[k]["wf_kgps"]), float(r[k + 1]["wf_kgps"])
        check(abs(w1 - w0) < 0.02 * max(w0, 0.1), "sigstop: no bump over the outage at frame %d (WF %.4f -> %.4f)" % (k, w0, w1))

# muted engine bus (SYNC goes on): the frame clock
r, log, faults, rc = load("eio_mute")
check(rc == "0", "eio_mute: rig exit %s" % rc)
m = re.search(r"engine bus lost \(no sensor frame for \d+ frames\), frame (\d+)", log)
b = re.search(r"engine bus back after (\d+) lost frames, frame (\d+)", log)
check(m is not None and int(m.group(1)) - 280 <= 4, "eio_mute: lost at frame %s (muted from 280: within 3 frames of the first missing)" % (m.group(1) if m else None))
check(b is not None and int(b.group(2)) - 420 <= 10, "eio_mute: back at frame %s (unmuted at 420: within 10)" % (b.group(2) if b else None))
if m and b:
    a, z = int(m.group(1)) + 1, int(b.group(2)) - 1
    wf = [float(x["wf_kgps"]) for x in r[a:z]]
    check(max(wf) - min(wf) < 0.02 * max(wf), "eio_mute: fuel held while lost (WF %.4f .. %.4f)" % (min(wf), max(wf)))
    check(all(x["status_mode"] == "3" for x in r[a + 7:z - 7]), "eio_mute: DECU mode FAIL_FIXED while lost")
    check(any(int(float(x["decu_warn"])) & (1 << 15) for x in r[a:z]), "eio_mute: DECUn_WARN caut_engine_io")
check("code 0x0501" in faults, "eio_mute: fault record 0x0501 read back")
check(running(r, 0), "eio_mute: no shut-down")

# lost cockpit command
r, log, faults, rc = load("acft_loss")
check(rc == "0", "acft_loss: rig exit %s" % rc)
m = re.search(r"aircraft bus lost \(no command for \d+ frames\), frame (\d+)", log)
s = re.search(r"aircraft bus lost 1 s, frame (\d+): safe state", log)
b = re.search(r"aircraft bus back after \d+ frames, frame (\d+)", log)
# the command comes every 2 frames: the first one missing is due at 280 or 281
check(m is not None and int(m.group(1)) - 281 <= 3, "acft_loss: lost at frame %s (3 frames after the first missing was due)" % (m.group(1) if m else None))
check(s is not None, "acft_loss: safe state after 1 s (frame %s)" % (s.group(1) if s else None))
check(b is not None and int(b.group(1)) - 560 <= 10, "acft_loss: back at frame %s (command again at 560: within 10)" % (b.group(1) if b else None))
if s:
    k = int(s.group(1))
    check(all(x["rh_lit"] == "0" for x in r[k + 140:560]), "acft_loss: reheat cancelled in the safe state")
    check(all(x["status_mode"] == "2" for x in r[k + 7:555]), "acft_loss: DECU mode REVERSIONARY in the safe state")
check("code 0x0502" in faults, "acft_loss: fault record 0x0502 read back")
check(running(r, 0), "acft_loss: no shut-down")
# aircraft-bus bus-off (the instructor's controller fault 2.0 .. 3.5 s, frames 280 .. 490;
# SIM_CONTROL every 14 frames, the recovery sequence 14 frames)
r, log, faults, rc = load("acft_bus_off")
check(rc == "0", "acft_bus_off: rig exit %s" % rc)
o = re.search(r"aircraft bus bus-off \((\d+)\), frame (\d+): off the bus", log)
l = re.search(r"aircraft bus lost \(bus-off\), frame (\d+)", log)
s = re.search(r"aircraft bus lost 1 s, frame (\d+): safe state", log)
b = re.search(r"aircraft bus back after bus-off: (\d+) frames, (\d+) bus-offs, (\d+) recoveries, frame (\d+)", log)
st = re.search(r"aircraft bus: bus-offs (\d+) recoveries (\d+) outages (\d+)", log)
k0 = int(o.group(2)) if o else -1
check(o is not None and 280 <= k0 <= 280 + 15, "acft_bus_off: bus-off seen at frame %d (fault from 280, SIM_CONTROL every 14 frames)" % k0)
check(l is not None and int(l.group(1)) == k0, "acft_bus_off: aircraft bus lost in the same frame (%s)" % (l.group(1) if l else None))
check(s is not None and int(s.group(1)) == k0 + 139, "acft_bus_off: safe state 1 s later (frame %s)" % (s.group(1) if s else None))
kb = int(b.group(4)) if b else -1
check(b is not None and 490 <= kb <= 490 + 15 + 14 + 3,
      "acft_bus_off: back on the bus at frame %d (cleared at 490: the flag within 15, the running recovery sequence within 14, the command within 3)" % kb)
if b and st:
    n_off, n_rec = int(st.group(1)), int(st.group(2))
    # a bus-off at the first fault frame, then one per recovery attempt while the fault persists
    check(n_off == n_rec and 14 <= n_off <= 17, "acft_bus_off: %d bus-offs, %d recoveries, %d outage(s) (1.5 s / 0.1 s recovery)" % (n_off, n_rec, int(st.group(3))))
    check(int(st.group(3)) == 1, "acft_bus_off: one outage")
if o and s and b:
    # the DECU off the bus: the rig sees its words stale (acft_valid bits 0)
    check(all(int(float(x["acft_valid"])) == 0 for x in r[k0 + 30:kb - 14]), "acft_bus_off: the DECU's aircraft-bus words stale at the rig while off the bus")
    check(all(int(float(x["acft_valid"])) != 0 for x in r[kb + 30:]), "acft_bus_off: the DECU's words fresh again after the recovery")
    # the last valid command (PLA 110) held: reheat lit although the pilot went to 60 at frame 350
    ks = int(s.group(1))
    check(all(x["rh_lit"] == "1" for x in r[k0:ks]), "acft_bus_off: last valid command held (reheat on from %d to the safe state, pilot at PLA 60 from 350)" % k0)
    check(all(x["rh_lit"] == "0" for x in r[ks + 140:kb]), "acft_bus_off: reheat out in the safe state")
    n_end, n_safe = float(r[-1]["n1_pct"]), float(r[kb - 1]["n1_pct"])
    check(n_end < n_safe - 2.0, "acft_bus_off: PLA 60 followed after the recovery (N1 %.1f %% -> %.1f %%)" % (n_safe, n_end))
check("code 0x0506" in faults, "acft_bus_off: fault record 0x0506 (aircraft bus-off) read back")
check("code 0x0502" in faults, "acft_bus_off: fault record 0x0502 (aircraft bus lost) read back")
check(running(r, 0), "acft_bus_off: no shut-down")
print("%d check(s) failed" % len(bad) if bad else "all comms checks passed")
sys.exit(1 if bad else 0)
