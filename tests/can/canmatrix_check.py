#!/usr/bin/python3
"""Cross-check with a third-party DBC tool (canmatrix, Debian python3-canmatrix).

1. canmatrix loads every DBC; its view of every message and signal (id, DLC,
   sender, cycle time, size, byte order, sign, factor, offset, min, max,
   unit, receivers, value tables) equals ours (can_dbc/dbcgen.py's parser).
2. canmatrix decodes a candump log written by our generated C code into the
   same raw and physical values our decode functions gave.

usage: canmatrix_check.py LOG VALUES iface=file.dbc ...
exit 0 ok, 1 mismatch, 77 canmatrix missing.
"""
import os
import sys
from decimal import Decimal

try:
    import canmatrix
    import canmatrix.formats
except ImportError:
    print("canmatrix not installed (apt-get install python3-canmatrix)")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "can_dbc"))
import dbcgen  # noqa: E402


def main(argv):
    log, values = argv[1], argv[2]
    buses = dict(a.split("=", 1) for a in argv[3:])
    errors = []
    cms = {}
    n_sig_meta = 0
    for iface, path in buses.items():
        cm = canmatrix.formats.loadp_flat(path)
        ours = dbcgen.parse_dbc(path)
        cms[iface] = cm
        if len(cm.frames) != len(ours.messages):
            errors.append("%s: canmatrix sees %d frames, we %d" % (path, len(cm.frames), len(ours.messages)))
        for m in ours.messages:
            f = cm.frame_by_id(canmatrix.ArbitrationId(m.frame_id, extended=m.extended))
            if f is None:
                errors.append("%s: canmatrix has no frame 0x%X" % (path, m.frame_id))
                continue
            want = (m.name, m.length, [m.sender], dbcgen.msg_attr(ours, m, "GenMsgCycleTime") or 0,
                    m.extended)
            got = (f.name, f.size, list(f.transmitters), int(f.cycle_time or 0),
                   bool(f.arbitration_id.extended))
            if want != got:
                errors.append("%s %s: canmatrix %r, ours %r" % (path, m.name, got, want))
            cs = {s.name: s for s in f.signals}
            for s in m.signals:
                c = cs.get(s.name)
                if c is None:
                    errors.append("%s %s.%s missing in canmatrix" % (path, m.name, s.name))
                    continue
                n_sig_meta += 1
                mine = (s.length, s.little_endian, s.signed, Decimal(s.factor_text), Decimal(s.offset_text),
                        Decimal(s.min_text), Decimal(s.max_text), s.unit, sorted(s.receivers),
                        sorted((v, n) for v, n in s.choices))
                theirs = (c.size, bool(c.is_little_endian), bool(c.is_signed), Decimal(c.factor),
                          Decimal(c.offset), Decimal(c.min), Decimal(c.max), c.unit, sorted(c.receivers),
                          sorted((int(v), str(n)) for v, n in c.values.items()))
                if mine != theirs:
                    errors.append("%s %s.%s: canmatrix %r, ours %r" % (path, m.name, s.name, theirs, mine))
    # Decode the log.
    expect = {}
    with open(values) as fv:
        for line in fv:
            iface, fid, msg, sig, raw, phys = line.split()
            expect.setdefault((iface, fid), []).append((msg, sig, int(raw), float(phys)))
    # Values are written 1 line per signal, frames in log order: rebuild per frame.
    frames = []
    with open(log) as fl:
        for line in fl:
            ts, iface, frame = line.split()
            fid, data = frame.split("#")
            frames.append((iface, fid, bytes.fromhex(data)))
    cursor = {}
    n_vals = 0
    for iface, fid, data in frames:
        f = cms[iface].frame_by_id(canmatrix.ArbitrationId(int(fid, 16), extended=len(fid) == 8))
        decoded = f.decode(bytearray(data))
        per = expect[(iface, fid)]
        k = cursor.get((iface, fid), 0)
        nsig = len(f.signals)
        rows = per[k:k + nsig]
        cursor[(iface, fid)] = k + nsig
        for msg, sig, raw, phys in rows:
            d = decoded[sig]
            got_phys = float(d.phys_value)
            tol = 1e-9 * max(1.0, abs(phys))
            if int(d.raw_value) != raw or abs(got_phys - phys) > tol:
                errors.append("%s %s#%s %s.%s: canmatrix raw %s phys %r, ours raw %d phys %r"
                              % (iface, fid, data.hex(), msg, sig, d.raw_value, got_phys, raw, phys))
            n_vals += 1
    for e in errors[:40]:
        print("MISMATCH", e)
    print("canmatrix %s: %d frames decoded, %d values and %d signal definitions compared, %d mismatches"
          % (getattr(canmatrix, "__version__", "?"), len(frames), n_vals, n_sig_meta, len(errors)))
    return 1 if errors or n_vals == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
