#!/usr/bin/python3
"""PSSM schedule generator: an engine's schedule data file -> const C tables
for the DECU firmware (docs/schedules.md).

Python 3 standard library only.  Usage:

  schedgen.py gen --engine ENGINE.cfg --sched ENGINE_sched.cfg --out DIR [--index DIR2]
        write DIR/decu_sched_tab.h, DIR/decu_sched_tab.c (firmware) and, with
        --index, DIR2/decu_sched_index.h/.c (name -> values, tests only; the
        index header includes "decu_sched_tab.h", so DIR2 = DIR for tests)
  schedgen.py check --engine ENGINE.cfg --sched ENGINE_sched.cfg
        parse and validate only

What is generated (names: decu_sched_<group>_<key path joined by _>):
  - every number of the sched file's groups `schedules` and `decu` as
    `const float`; every array of numbers as `const float[]` with a length
    macro DECU_SCHED_<NAME>_LEN; nested groups add their name to the path;
  - group `monitor` (build_monitor): the DECU monitor thresholds, every key
    known and range-checked (per-signal arrays in decu_mon_sig_t order), plus
    the engine file's intake recovery and inlet duct loss for the P1 check
    (decu_sched_engine_intake_recovery_*, decu_sched_engine_inlet_duct_dp);
  - group `engine`: the engine file's reference speeds (design.n1_ref_rpm,
    design.n2_ref_rpm) and design speeds (design.n1_rpm, design.n2_rpm), so the
    firmware's percent speeds come from the same source as the model's;
  - DECU_SCHED_ENGINE_NAME (engine.name) and DECU_SCHED_SRC_HASH (FNV-1a 64
    over the bytes of both source files).
The parser reads the libconfig format (groups, arrays, lists, numbers,
strings, booleans, comments); only numbers and arrays of numbers may appear in
the generated groups.  Every error is "file:line: error: text" and exits with
status 2 before anything is written.  Output is byte-reproducible (no dates,
no paths beyond the source file names, file order) and a file is rewritten
only when its content changes.
"""

import os
import re
import struct
import sys


class CfgError(Exception):
    def __init__(self, path, line, msg):
        super().__init__("%s:%d: error: %s" % (path, line, msg))


# ---------------------------------------------------------------------------
# libconfig parser (values carry their source line)
# ---------------------------------------------------------------------------

class Setting:
    """kind: 'group' (value: list of (name, Setting)), 'array', 'list'
    (value: list of Setting), 'int', 'float', 'bool', 'string'."""

    def __init__(self, kind, value, line):
        self.kind, self.value, self.line = kind, value, line

    def member(self, name):
        for n, s in self.value:
            if n == name:
                return s
        return None


TOKEN_RE = re.compile(r"""
    (?P<ws>[ \t\r\f\v]+)
  | (?P<nl>\n)
  | (?P<comment>\#[^\n]*|//[^\n]*)
  | (?P<ccomment>/\*.*?\*/)
  | (?P<string>"(?:[^"\\\n]|\\.)*")
  | (?P<float>[-+]?(?:[0-9]+\.[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?|[-+]?[0-9]+[eE][-+]?[0-9]+)
  | (?P<hex>0[xX][0-9A-Fa-f]+L{0,2})
  | (?P<int>[-+]?[0-9]+L{0,2})
  | (?P<bool>(?i:true|false)(?![A-Za-z0-9_*-]))
  | (?P<name>[A-Za-z*][-A-Za-z0-9_*]*)
  | (?P<punct>[=:;,{}\[\]()])
    """, re.VERBOSE | re.DOTALL)

ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "f": "\f", "\\": "\\", '"': '"'}


def tokenize(path, text):
    toks = []
    pos, line = 0, 1
    while pos < len(text):
        m = TOKEN_RE.match(text, pos)
        if not m:
            raise CfgError(path, line, "syntax error near %r" % text[pos:pos + 12])
        kind = m.lastgroup
        val = m.group(kind)
        if kind == "nl":
            line += 1
        elif kind == "ccomment":
            line += val.count("\n")
        elif kind not in ("ws", "comment"):
            toks.append((kind, val, line))
        pos = m.end()
    toks.append(("eof", "", line))
    return toks


class Parser:
    def __init__(self, path, text):
        self.path = path
        self.toks = tokenize(path, text)
        self.i = 0

    def peek(self):
        return self.toks[self.i]

    def take(self):
        t = self.toks[self.i]
        self.i += 1
        return t

    def err(self, t, msg):
        raise CfgError(self.path, t[2], msg)

    def expect(self, val):
        t = self.take()
        if t[0] != "punct" or t[1] != val:
            self.err(t, "expected '%s', found '%s'" % (val, t[1] or "end of file"))
        return t

    def settings(self, end):
        items = []
        while True:
            t = self.peek()
            if (end is None and t[0] == "eof") or (t[0] == "punct" and t[1] == end):
                return items
            if t[0] != "name":
                self.err(t, "expected a setting name, found '%s'" % (t[1] or "end of file"))
            self.take()
            if any(n == t[1] for n, _ in items):
                self.err(t, "duplicate setting '%s'" % t[1])
            s = self.take()
            if s[0] != "punct" or s[1] not in "=:":
                self.err(s, "expected '=' or ':' after '%s'" % t[1])
            items.append((t[1], self.value()))
            s = self.peek()
            if s[0] == "punct" and s[1] in ";,":
                self.take()

    def value(self):
        t = self.take()
        k, v, line = t
        if k == "punct" and v == "{":
            items = self.settings("}")
            self.expect("}")
            return Setting("group", items, line)
        if k == "punct" and v in "[(":
            close = "]" if v == "[" else ")"
            elems = []
            while not (self.peek()[0] == "punct" and self.peek()[1] == close):
                e = self.value()
                if v == "[" and e.kind not in ("int", "float", "bool", "string"):
                    self.err(t, "an array [ ... ] holds scalars only")
                elems.append(e)
                s = self.peek()
                if s[0] == "punct" and s[1] == ",":
                    self.take()
                elif not (s[0] == "punct" and s[1] == close):
                    self.err(s, "expected ',' or '%s'" % close)
            self.expect(close)
            if v == "[" and len({"num" if e.kind in ("int", "float") else e.kind
                                 for e in elems}) > 1:
                self.err(t, "array elements differ in type")
            return Setting("array" if v == "[" else "list", elems, line)
        if k == "float":
            return Setting("float", float(v), line)
        if k == "int":
            return Setting("int", int(v.rstrip("L")), line)
        if k == "hex":
            return Setting("int", int(v.rstrip("L"), 16), line)
        if k == "bool":
            return Setting("bool", v.lower() == "true", line)
        if k == "string":
            parts = [v]
            while self.peek()[0] == "string":  # adjacent strings concatenate
                parts.append(self.take()[1])
            out = []
            for p in parts:
                body = p[1:-1]
                j = 0
                while j < len(body):
                    c = body[j]
                    if c == "\\":
                        n = body[j + 1]
                        if n == "x":
                            out.append(chr(int(body[j + 2:j + 4], 16)))
                            j += 4
                            continue
                        if n not in ESCAPES:
                            self.err(t, "unknown escape '\\%s'" % n)
                        out.append(ESCAPES[n])
                        j += 2
                        continue
                    out.append(c)
                    j += 1
            return Setting("string", "".join(out), line)
        if k == "name" and v.startswith("@"):
            self.err(t, "@include is not supported")
        self.err(t, "expected a value, found '%s'" % (v or "end of file"))
        return None


def parse_file(path):
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise CfgError(path, 0, "cannot read file: %s" % e.strerror)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise CfgError(path, 0, "not UTF-8 text")
    if "\n@include" in "\n" + text:
        line = ("\n" + text).split("\n@include")[0].count("\n") + 1
        raise CfgError(path, line, "@include is not supported")
    p = Parser(path, text)
    root = Setting("group", p.settings(None), 1)
    return root, raw


# ---------------------------------------------------------------------------
# Model of the generated tables
# ---------------------------------------------------------------------------

def f32(x):
    """the single-precision value of double x (round to nearest even)"""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def c_float(x):
    v = f32(x)
    if v != v or v in (float("inf"), float("-inf")):
        raise ValueError("not finite in single precision")
    s = "%.9g" % v
    if "e" not in s and "." not in s:
        s += ".0"
    return s + "f"


class Entry:
    def __init__(self, name, cfgpath, values, is_array, src, line):
        self.name, self.cfgpath, self.values = name, cfgpath, values
        self.is_array, self.src, self.line = is_array, src, line


SCHED_GROUPS = ("schedules", "decu")
ENGINE_KEYS = ("design.n1_ref_rpm", "design.n2_ref_rpm", "design.n1_rpm", "design.n2_rpm")
NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")


def walk(src, setting, cfgpath, name, out):
    if setting.kind == "group":
        if not setting.value:
            raise CfgError(src, setting.line, "key '%s': empty group" % cfgpath)
        for key, s in setting.value:
            walk(src, s, cfgpath + "." + key, name + "_" + key.replace("-", "_").lower(), out)
        return
    if setting.kind in ("int", "float"):
        out.append(Entry(name, cfgpath, [float(setting.value)], False, src, setting.line))
        return
    if setting.kind == "array":
        if not setting.value:
            raise CfgError(src, setting.line, "key '%s': empty array" % cfgpath)
        if any(e.kind not in ("int", "float") for e in setting.value):
            raise CfgError(src, setting.line, "key '%s': array of numbers expected" % cfgpath)
        out.append(Entry(name, cfgpath, [float(e.value) for e in setting.value], True, src,
                         setting.line))
        return
    raise CfgError(src, setting.line, "key '%s': %s not supported in a schedule table "
                   "(numbers, arrays of numbers and groups only)" % (cfgpath, setting.kind))


def lookup(root, dotted):
    s = root
    for part in dotted.split("."):
        s = s.member(part) if s is not None and s.kind == "group" else None
    return s


# ---------------------------------------------------------------------------
# Group `monitor`: the DECU monitor thresholds (MSENS lane; docs/monitoring.md)
# ---------------------------------------------------------------------------

MONITOR_GROUP = "monitor"
MONITOR_SIGNALS = ("n1_a", "n1_b", "n2_a", "n2_b", "t1", "p1", "p3", "pjp", "tbt_a", "tbt_b",
                   "pfuel", "flame", "lvdt_mmv", "lvdt_vigv", "lvdt_noz", "lvdt_rh0", "lvdt_rh1")
# every key of the group: (path, kind, lo, hi); kind 'n' number, 'i' integer >= 1,
# 's' per-signal array, 'b' per-signal array of 0/1, 't' breakpoints (ascending), 'v' values
MONITOR_KEYS = (
    ("sig.lo_range", "s", -1e8, 1e8), ("sig.hi_range", "s", -1e8, 1e8),
    ("sig.rate_per_s", "s", 0.0, 1e9), ("sig.noise2", "s", 0.0, 1e7), ("sig.frozen", "b", 0, 1),
    ("counter.latch", "i", 1, 1000), ("counter.inc_range", "i", 1, 1000),
    ("counter.inc_rate", "i", 1, 1000), ("counter.inc_noise", "i", 1, 1000),
    ("counter.frozen_s", "n", 0.05, 60.0), ("xcheck_confirm_s", "n", 0.007, 10.0),
    ("analytic.t1_tol_k", "n", 0.1, 50.0), ("analytic.t1_lag_s", "n", 0.0, 30.0),
    ("analytic.t1_confirm_s", "n", 0.007, 30.0), ("analytic.p1_tol_frac", "n", 0.001, 0.5),
    ("analytic.p1_confirm_s", "n", 0.007, 30.0), ("analytic.p3_tol_frac", "n", 0.01, 1.0),
    ("analytic.p3_confirm_s", "n", 0.007, 30.0), ("analytic.p3_min_n2c_pct", "n", 0.0, 120.0),
    ("analytic.p3_hold_s", "n", 0.0, 60.0), ("analytic.p3_p1.n2c_pct", "t", 0.0, 150.0),
    ("analytic.p3_p1.ratio", "v", 1.0, 100.0),
    ("comms.eng_lost_frames", "i", 1, 140), ("comms.acft_lost_frames", "i", 1, 140),
    ("comms.acft_safe_s", "n", 0.007, 60.0), ("comms.e2e_limit", "i", 1, 1000),
    ("comms.e2e_leak_frames", "i", 1, 10000), ("comms.bus_off_check_frames", "i", 1, 10000),
    ("comms.acft_bus_off_recovery_s", "n", 0.007, 10.0),
)
# the engine file's intake data the P1 check needs (one source with the model)
MONITOR_ENGINE_KEYS = (("losses.intake_recovery.mach", "t", 0.0, 5.0),
                       ("losses.intake_recovery.recovery", "v", 0.5, 1.0),
                       ("losses.inlet_duct_dp", "n", 0.0, 0.5))


def monitor_value(src, s, path, kind, lo, hi):
    """check one key of the monitor group; the values as floats"""
    if kind in ("n", "i"):
        if s.kind not in ("int", "float"):
            raise CfgError(src, s.line, "key '%s': a number expected" % path)
        v = [float(s.value)]
    else:
        if s.kind != "array" or not s.value or any(e.kind not in ("int", "float") for e in s.value):
            raise CfgError(src, s.line, "key '%s': an array of numbers expected" % path)
        v = [float(e.value) for e in s.value]
    n_sig = len(MONITOR_SIGNALS)
    if kind in ("s", "b") and len(v) != n_sig:
        raise CfgError(src, s.line, "key '%s': %d values expected, one per signal (%s), got %d" %
                       (path, n_sig, " ".join(MONITOR_SIGNALS), len(v)))
    for x in v:
        if not (lo <= x <= hi) or (kind == "i" and x != int(x)) or (kind == "b" and x not in (0, 1)):
            raise CfgError(src, s.line, "key '%s': value %r outside %s..%s%s" %
                           (path, x, lo, hi, " (integer)" if kind in ("i", "b") else ""))
    if kind == "t" and any(b <= a for a, b in zip(v, v[1:])):
        raise CfgError(src, s.line, "key '%s': breakpoints must ascend" % path)
    return v


def build_monitor(engine_path, eroot, sched_path, sroot, entries):
    """group `monitor` of the sched file (every key known and checked) and the
    engine file's intake data -> entries decu_sched_monitor_*"""
    g = sroot.member(MONITOR_GROUP)
    if g is None:
        raise CfgError(sched_path, 1, "key '%s': missing group" % MONITOR_GROUP)
    if g.kind != "group":
        raise CfgError(sched_path, g.line, "key '%s': must be a group { ... }" % MONITOR_GROUP)
    known = set(k for k, _, _, _ in MONITOR_KEYS)

    def leaves(s, path):
        if s.kind == "group":
            for k, c in s.value:
                yield from leaves(c, path + "." + k if path else k)
        else:
            yield path, s
    for path, s in leaves(g, ""):
        if path not in known:
            raise CfgError(sched_path, s.line, "key 'monitor.%s': unknown key" % path)
    vals = {}
    for path, kind, lo, hi in MONITOR_KEYS:
        s = lookup(g, path)
        if s is None:
            raise CfgError(sched_path, g.line, "key 'monitor.%s': missing" % path)
        vals[path] = monitor_value(sched_path, s, "monitor." + path, kind, lo, hi)
        name = "decu_sched_monitor_" + path.replace(".", "_")
        entries.append(Entry(name, "monitor." + path, vals[path], kind not in ("n", "i"),
                             sched_path, s.line))
    for i, sig in enumerate(MONITOR_SIGNALS):
        if not vals["sig.lo_range"][i] < vals["sig.hi_range"][i]:
            s = lookup(g, "sig.hi_range")
            raise CfgError(sched_path, s.line, "key 'monitor.sig.hi_range': %s: must exceed "
                           "lo_range" % sig)
    if len(vals["analytic.p3_p1.n2c_pct"]) != len(vals["analytic.p3_p1.ratio"]):
        s = lookup(g, "analytic.p3_p1.ratio")
        raise CfgError(sched_path, s.line, "key 'monitor.analytic.p3_p1.ratio': one value per "
                       "breakpoint of n2c_pct")
    eng = eroot.member("engine")
    ev = {}
    for path, kind, lo, hi in MONITOR_ENGINE_KEYS:
        s = lookup(eng, path) if eng is not None else None
        if s is None:
            raise CfgError(engine_path, eng.line if eng else 1,
                           "key 'engine.%s': missing (the DECU's P1 check needs it)" % path)
        ev[path] = monitor_value(engine_path, s, "engine." + path, kind, lo, hi)
        entries.append(Entry("decu_sched_engine_" + path.split(".", 1)[1].replace(".", "_"),
                             "engine." + path, ev[path], kind != "n", engine_path, s.line))
    if len(ev["losses.intake_recovery.mach"]) != len(ev["losses.intake_recovery.recovery"]):
        s = lookup(eng, "losses.intake_recovery.recovery")
        raise CfgError(engine_path, s.line, "key 'engine.losses.intake_recovery.recovery': one "
                       "value per breakpoint of mach")


def build(engine_path, sched_path):
    eroot, eraw = parse_file(engine_path)
    sroot, sraw = parse_file(sched_path)
    entries = []
    for key, s in sroot.value:
        if key == MONITOR_GROUP:
            continue  # build_monitor
        if key not in SCHED_GROUPS:
            raise CfgError(sched_path, s.line, "key '%s': unknown group (expected %s)" %
                           (key, " and ".join(SCHED_GROUPS)))
        if s.kind != "group":
            raise CfgError(sched_path, s.line, "key '%s': must be a group { ... }" % key)
        walk(sched_path, s, key, "decu_sched_" + key, entries)
    for g in SCHED_GROUPS:
        if sroot.member(g) is None:
            raise CfgError(sched_path, 1, "key '%s': missing group" % g)
    eng = eroot.member("engine")
    if eng is None or eng.kind != "group":
        raise CfgError(engine_path, eng.line if eng else 1, "key 'engine': missing group")
    for k in ENGINE_KEYS:
        s = lookup(eng, k)
        parent = lookup(eng, k.rsplit(".", 1)[0]) or eng
        if s is None or s.kind not in ("int", "float"):
            raise CfgError(engine_path, s.line if s else parent.line,
                           "key 'engine.%s': missing or not a number" % k)
        entries.append(Entry("decu_sched_engine_" + k.split(".")[-1], "engine." + k,
                             [float(s.value)], False, engine_path, s.line))
    build_monitor(engine_path, eroot, sched_path, sroot, entries)
    nm = eng.member("name")
    if nm is None or nm.kind != "string":
        raise CfgError(engine_path, nm.line if nm else eng.line, "key 'engine.name': missing string")
    if not re.match(r'^[ -~]*$', nm.value) or '"' in nm.value or "\\" in nm.value:
        raise CfgError(engine_path, nm.line, "key 'engine.name': printable ASCII without quotes")
    seen = {}
    for e in entries:
        if not NAME_RE.match(e.name):
            raise CfgError(e.src, e.line, "key '%s': gives the C name '%s' (use a-z, 0-9, _)" %
                           (e.cfgpath, e.name))
        if e.name in seen:
            o = seen[e.name]
            raise CfgError(e.src, e.line, "key '%s': C name %s already used by '%s' (%s:%d)" %
                           (e.cfgpath, e.name, o.cfgpath, os.path.basename(o.src), o.line))
        seen[e.name] = e
        for v in e.values:
            try:
                c_float(v)
            except (ValueError, OverflowError):
                raise CfgError(e.src, e.line, "key '%s': value %r not a finite float" %
                               (e.cfgpath, v))
    h = 0xcbf29ce484222325
    for raw in (sraw, eraw):
        for b in raw:
            h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return entries, nm.value, h


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------

def gen_h(entries, ename, h, srcs):
    o = ["/* Generated by app/schedgen/schedgen.py from %s: do not edit." % ", ".join(srcs),
         " * The DECU's schedules and calibrations, one source with the engine model",
         " * (docs/schedules.md). Names: decu_sched_<group>_<key path>. */",
         "#ifndef DECU_SCHED_TAB_H", "#define DECU_SCHED_TAB_H", "",
         '#define DECU_SCHED_ENGINE_NAME "%s"' % ename,
         "#define DECU_SCHED_SRC_HASH 0x%016xULL /* FNV-1a 64 of the source files */" % h, ""]
    for e in entries:
        o.append("/* %s (%s:%d) */" % (e.cfgpath, os.path.basename(e.src), e.line))
        if e.is_array:
            m = e.name.upper() + "_LEN"
            o.append("#define %s %du" % (m, len(e.values)))
            o.append("extern const float %s[%s];" % (e.name, m))
        else:
            o.append("extern const float %s;" % e.name)
    o += ["", "#endif", ""]
    return "\n".join(o)


def gen_c(entries, srcs):
    o = ["/* Generated by app/schedgen/schedgen.py from %s: do not edit. */" % ", ".join(srcs),
         '#include "decu_sched_tab.h"', ""]
    for e in entries:
        if e.is_array:
            vals = ", ".join(c_float(v) for v in e.values)
            o.append("const float %s[%s] = {%s};" % (e.name, e.name.upper() + "_LEN", vals))
        else:
            o.append("const float %s = %s;" % (e.name, c_float(e.values[0])))
    o.append("")
    return "\n".join(o)


def gen_index(entries, srcs, stem, ename, h):
    o = ["/* Generated by app/schedgen/schedgen.py from %s: do not edit." % ", ".join(srcs),
         " * Test-only index of the generated schedule tables (not firmware). */",
         "#include <stddef.h>", "", '#include "decu_sched_index.h"', '#include "decu_sched_tab.h"',
         "", 'const char decu_sched_index_stem[] = "%s";' % stem,
         "const char decu_sched_index_engine_name[] = DECU_SCHED_ENGINE_NAME;",
         "const unsigned long long decu_sched_index_hash = DECU_SCHED_SRC_HASH;",
         "const decu_sched_index_t decu_sched_index[] = {"]
    for e in entries:
        if e.is_array:
            o.append('    {"%s", "%s", %s, %s},' % (e.name, e.cfgpath, e.name, e.name.upper() + "_LEN"))
        else:
            o.append('    {"%s", "%s", &%s, 1u},' % (e.name, e.cfgpath, e.name))
    o += ["};", "const size_t decu_sched_index_n = sizeof decu_sched_index / sizeof decu_sched_index[0];",
          ""]
    return "\n".join(o)


INDEX_H = """/* Generated by app/schedgen/schedgen.py: do not edit. Test-only index of the
 * generated tables, the same for every engine. */
#ifndef DECU_SCHED_INDEX_H
#define DECU_SCHED_INDEX_H
#include <stddef.h>
typedef struct {
    const char *name; /* C name */
    const char *path; /* libconfig path in the source file (engine.* = engine file) */
    const float *v;
    unsigned n;
} decu_sched_index_t;
extern const decu_sched_index_t decu_sched_index[];
extern const char decu_sched_index_stem[];        /* engine file stem, e.g. ej200_class */
extern const char decu_sched_index_engine_name[]; /* DECU_SCHED_ENGINE_NAME */
extern const unsigned long long decu_sched_index_hash;
extern const size_t decu_sched_index_n;
#endif
"""


def write_if_changed(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    try:
        with open(path, "r", encoding="utf-8") as f:
            if f.read() == text:
                return
    except OSError:
        pass
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    args = argv[1:]
    if not args or args[0] not in ("gen", "check"):
        sys.stderr.write(__doc__)
        return 2
    cmd, opts = args[0], {}
    rest = args[1:]
    while rest:
        if rest[0] not in ("--engine", "--sched", "--out", "--index") or len(rest) < 2:
            sys.stderr.write("schedgen: bad argument %r (see --help)\n" % rest[0])
            return 2
        opts[rest[0][2:]] = rest[1]
        rest = rest[2:]
    if "engine" not in opts or "sched" not in opts or (cmd == "gen" and "out" not in opts):
        sys.stderr.write("schedgen: need --engine, --sched%s\n" % (" and --out" if cmd == "gen" else ""))
        return 2
    try:
        entries, ename, h = build(opts["engine"], opts["sched"])
    except CfgError as e:
        sys.stderr.write(str(e) + "\n")
        return 2
    if cmd == "check":
        print("%s: %d tables and scalars" % (opts["sched"], len(entries)))
        return 0
    srcs = [os.path.basename(opts["sched"]), os.path.basename(opts["engine"])]
    stem = os.path.splitext(os.path.basename(opts["engine"]))[0]
    out = opts["out"]
    write_if_changed(os.path.join(out, "decu_sched_tab.h"), gen_h(entries, ename, h, srcs))
    write_if_changed(os.path.join(out, "decu_sched_tab.c"), gen_c(entries, srcs))
    if "index" in opts:
        write_if_changed(os.path.join(opts["index"], "decu_sched_index.h"), INDEX_H)
        write_if_changed(os.path.join(opts["index"], "decu_sched_index.c"),
                         gen_index(entries, srcs, stem, ename, h))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
