#!/usr/bin/python3
"""PSSM DBC generator: DBC files -> C codecs, node tables, Markdown, bus load.

Python 3 standard library only.  Usage:

  dbcgen.py gen  --out DIR  A.dbc [B.dbc ...]   write pssm_can_common.h and, per
                                                DBC, pssm_can_<db>.h plus
                                                fw/pssm_can_<db>.c (float) and
                                                rig/pssm_can_<db>.c (double)
  dbcgen.py check A.dbc ...                     parse and validate only
  dbcgen.py markdown A.dbc ...                  message/signal tables (stdout)
  dbcgen.py busload [--limit PCT] A.dbc ...     bus-load report (stdout); exit 1
                                                when a bus exceeds PCT (40)
  dbcgen.py decode LOG iface=A.dbc ...          decode a candump log to CSV
                                                (independent of the C code; E2E
                                                CRC checked)

<db> is the DBC file stem without a leading "pssm_" (pssm_engine_io.dbc ->
engine_io).  Every error is reported as "file:line: error: text" and makes the
program exit with status 2 before anything is written.  Output is
deterministic (no dates, sorted where order is not given by the DBC) and a
file is rewritten only when its content changes.
"""

import os
import re
import sys
from fractions import Fraction

MINOR_FRAME_HZ = 140
BITRATE = 1000000
MAX_FILTERS = 32
E2E_COUNTER_MAX = 14

# ---------------------------------------------------------------------------
# Model
# ---------------------------------------------------------------------------


class DbcError(Exception):
    pass


class Signal:
    def __init__(self, line):
        self.line = line
        self.name = ""
        self.start = 0
        self.length = 0
        self.little_endian = True
        self.signed = False
        self.factor = Fraction(1)
        self.offset = Fraction(0)
        self.minimum = Fraction(0)
        self.maximum = Fraction(0)
        self.unit = ""
        self.receivers = []
        self.comment = ""
        self.choices = []  # (value, name)
        self.factor_text = "1"
        self.offset_text = "0"
        self.min_text = "0"
        self.max_text = "0"

    # Bit positions in the linear little-endian numbering (byte*8 + bit).
    def bit_positions(self):
        pos = []
        if self.little_endian:
            return list(range(self.start, self.start + self.length))
        p = self.start
        for _ in range(self.length):
            pos.append(p)
            if p % 8 == 0:
                p += 15
            else:
                p -= 1
        return pos

    def field_range(self):
        if self.signed:
            return -(1 << (self.length - 1)), (1 << (self.length - 1)) - 1
        return 0, (1 << self.length) - 1

    def raw_range(self):
        lo = (self.minimum - self.offset) / self.factor
        hi = (self.maximum - self.offset) / self.factor
        if lo > hi:
            lo, hi = hi, lo
        # ceil / floor
        rlo = -((-lo.numerator) // lo.denominator)
        rhi = hi.numerator // hi.denominator
        return rlo, rhi

    def ctype_bits(self):
        for b in (8, 16, 32, 64):
            if self.length <= b:
                return b
        return 64

    def ctype(self):
        return ("int%d_t" if self.signed else "uint%d_t") % self.ctype_bits()


class Message:
    def __init__(self, line):
        self.line = line
        self.frame_id = 0
        self.extended = False
        self.name = ""
        self.length = 0
        self.sender = ""
        self.signals = []
        self.comment = ""
        self.attrs = {}

    def attr(self, name, default=None):
        return self.attrs.get(name, default)

    def receivers(self):
        out = []
        for s in self.signals:
            for r in s.receivers:
                if r not in out:
                    out.append(r)
        return out


class Database:
    def __init__(self, path):
        self.path = path
        self.nodes = []
        self.node_comments = {}
        self.messages = []
        self.comment = ""
        self.attr_defs = {}  # name -> (object type, value type, args, line)
        self.attr_defaults = {}
        self.attrs = {}
        self.raw = b""
        stem = os.path.splitext(os.path.basename(path))[0]
        if stem.startswith("pssm_"):
            stem = stem[5:]
        self.stem = stem

    def msg_by_id(self, fid):
        for m in self.messages:
            if m.frame_id == fid:
                return m
        return None


# ---------------------------------------------------------------------------
# Parser
# ---------------------------------------------------------------------------

NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
RE_BO = re.compile(r"^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$")
RE_SG = re.compile(
    r"^SG_\s+(\w+)\s*(\S*)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*"
    r"\(\s*(" + NUM + r")\s*,\s*(" + NUM + r")\s*\)\s*"
    r"\[\s*(" + NUM + r")\s*\|\s*(" + NUM + r")\s*\]\s*"
    r"\"([^\"]*)\"\s*(.*)$"
)
RE_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
RE_MSG_NAME = re.compile(r"^[A-Z][A-Z0-9_]*$")
RE_SIG_NAME = re.compile(r"^[a-z][a-z0-9_]*$")


def tokenize(text):
    """Split a statement into tokens: strings (kept with quotes), words, punctuation."""
    toks = []
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                if text[j] == "\\":
                    j += 1
                j += 1
            if j >= n:
                raise DbcError("unterminated string")
            toks.append(text[i : j + 1])
            i = j + 1
        elif c in ",;:|@()[]":
            toks.append(c)
            i += 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in ',;:|@()[]"':
                j += 1
            toks.append(text[i:j])
            i = j
    return toks


def unquote(tok):
    if len(tok) < 2 or tok[0] != '"' or tok[-1] != '"':
        raise DbcError("expected a quoted string, got '%s'" % tok)
    return tok[1:-1].replace('\\"', '"')


def parse_int(tok, what):
    try:
        return int(tok, 0)
    except ValueError:
        raise DbcError("%s: '%s' is not an integer" % (what, tok))


STATEMENT_KEYWORDS = ("CM_", "BA_DEF_DEF_", "BA_DEF_", "BA_", "VAL_", "VAL_TABLE_", "SIG_VALTYPE_")
SKIPPED_KEYWORDS = ("NS_", "BS_", "VERSION", "BU_SG_REL_", "BU_EV_REL_", "BU_BO_REL_",
                    "SG_MUL_VAL_", "EV_", "SIG_GROUP_", "BO_TX_BU_", "ENVVAR_DATA_",
                    "SGTYPE_", "CAT_DEF_", "CAT_", "FILTER", "SIGTYPE_VALTYPE_")


def parse_dbc(path):
    db = Database(path)
    errors = []
    try:
        with open(path, "rb") as f:
            db.raw = f.read()
    except OSError as e:
        raise DbcError("%s: error: cannot read: %s" % (path, e.strerror))
    try:
        text = db.raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise DbcError("%s:1: error: not UTF-8 (%s)" % (path, e))
    lines = text.split("\n")

    def err(line, msg):
        errors.append("%s:%d: error: %s" % (path, line, msg))

    msg = None
    i = 0
    in_ns = False
    while i < len(lines):
        lineno = i + 1
        raw = lines[i].rstrip("\r")
        s = raw.strip()
        i += 1
        if not s or s.startswith("//"):
            if not s:
                in_ns = False
            continue
        kw = s.split()[0].rstrip(":")
        if in_ns and raw[:1].isspace():
            continue
        in_ns = False
        if kw == "NS_":
            in_ns = True
            continue
        if kw == "BU_":
            db.nodes = s.split(":", 1)[1].split() if ":" in s else []
            for nd in db.nodes:
                if not RE_IDENT.match(nd):
                    err(lineno, "bad node name '%s'" % nd)
            msg = None
            continue
        if kw == "BO_":
            m = RE_BO.match(s)
            if not m:
                err(lineno, "malformed BO_ line (want: BO_ <id> <name>: <dlc> <sender>)")
                msg = None
                continue
            msg = Message(lineno)
            fid = int(m.group(1))
            if fid & 0x80000000:
                msg.extended = True
                fid &= 0x1FFFFFFF
            msg.frame_id = fid
            msg.name = m.group(2)
            msg.length = int(m.group(3))
            msg.sender = m.group(4)
            db.messages.append(msg)
            continue
        if kw == "SG_":
            if msg is None:
                err(lineno, "SG_ outside a BO_ block")
                continue
            m = RE_SG.match(s)
            if not m:
                err(lineno, "malformed SG_ line (want: SG_ name : start|len@order sign "
                    "(factor,offset) [min|max] \"unit\" receivers)")
                continue
            sg = Signal(lineno)
            sg.name = m.group(1)
            if m.group(2):
                err(lineno, "signal '%s': multiplexing ('%s') is not supported" % (sg.name, m.group(2)))
                continue
            sg.start = int(m.group(3))
            sg.length = int(m.group(4))
            sg.little_endian = m.group(5) == "1"
            sg.signed = m.group(6) == "-"
            sg.factor_text, sg.offset_text = m.group(7), m.group(8)
            sg.min_text, sg.max_text = m.group(9), m.group(10)
            sg.factor = Fraction(m.group(7))
            sg.offset = Fraction(m.group(8))
            sg.minimum = Fraction(m.group(9))
            sg.maximum = Fraction(m.group(10))
            sg.unit = m.group(11)
            rtext = m.group(12).strip()
            if re.search(r"[^\s,]\s+[^\s,]", rtext):
                err(lineno, "signal '%s': receivers must be separated by commas (%s)"
                    % (sg.name, rtext))
            sg.receivers = [r.strip() for r in rtext.split(",") if r.strip()]
            msg.signals.append(sg)
            continue
        if kw in STATEMENT_KEYWORDS:
            # Accumulate up to the terminating ';' outside quotes.
            stmt = s
            start_line = lineno
            while True:
                quoted = False
                done = False
                for ch in stmt:
                    if ch == '"':
                        quoted = not quoted
                    elif ch == ";" and not quoted:
                        done = True
                if done:
                    break
                if i >= len(lines):
                    err(start_line, "%s statement without terminating ';'" % kw)
                    break
                stmt += "\n" + lines[i].rstrip("\r")
                i += 1
            try:
                parse_statement(db, kw, stmt, start_line)
            except DbcError as e:
                err(start_line, str(e))
            msg = None
            continue
        if kw in SKIPPED_KEYWORDS:
            msg = None
            continue
        err(lineno, "unknown keyword '%s'" % kw)
    if errors:
        raise DbcError("\n".join(errors))
    return db


def parse_statement(db, kw, stmt, line):
    toks = tokenize(stmt)
    if not toks or toks[-1] != ";":
        raise DbcError("%s: missing ';'" % kw)
    toks = toks[:-1]
    if kw == "CM_":
        if len(toks) == 2:
            db.comment = unquote(toks[1])
        elif len(toks) == 4 and toks[1] == "BU_":
            db.node_comments[toks[2]] = unquote(toks[3])
        elif len(toks) == 4 and toks[1] == "BO_":
            m = find_msg(db, toks[2])
            m.comment = unquote(toks[3])
        elif len(toks) == 5 and toks[1] == "SG_":
            m = find_msg(db, toks[2])
            find_sig(m, toks[3]).comment = unquote(toks[4])
        else:
            raise DbcError("malformed CM_ statement")
    elif kw == "BA_DEF_":
        obj = ""
        rest = toks[1:]
        if rest and rest[0] in ("BU_", "BO_", "SG_", "EV_"):
            obj = rest[0]
            rest = rest[1:]
        if not rest:
            raise DbcError("malformed BA_DEF_")
        name = unquote(rest[0])
        vtype = rest[1] if len(rest) > 1 else ""
        if vtype not in ("INT", "HEX", "FLOAT", "STRING", "ENUM"):
            raise DbcError("BA_DEF_ '%s': unknown value type '%s'" % (name, vtype))
        args = [t for t in rest[2:] if t != ","]
        db.attr_defs[name] = (obj, vtype, args, line)
    elif kw == "BA_DEF_DEF_":
        if len(toks) != 3:
            raise DbcError("malformed BA_DEF_DEF_")
        name = unquote(toks[1])
        db.attr_defaults[name] = attr_value(db, name, toks[2])
    elif kw == "BA_":
        if len(toks) < 3:
            raise DbcError("malformed BA_")
        name = unquote(toks[1])
        if name not in db.attr_defs:
            raise DbcError("attribute '%s' used without BA_DEF_" % name)
        obj = db.attr_defs[name][0]
        if toks[2] == "BO_":
            if obj != "BO_" or len(toks) != 5:
                raise DbcError("attribute '%s' is not a message attribute" % name)
            m = find_msg(db, toks[3])
            m.attrs[name] = (attr_value(db, name, toks[4]), line)
        elif toks[2] in ("SG_", "BU_", "EV_"):
            pass  # accepted, not used by the generator
        else:
            if obj != "" or len(toks) != 3:
                raise DbcError("malformed BA_ for '%s'" % name)
            db.attrs[name] = attr_value(db, name, toks[2])
    elif kw == "VAL_":
        if len(toks) < 3:
            raise DbcError("malformed VAL_")
        m = find_msg(db, toks[1])
        sg = find_sig(m, toks[2])
        rest = toks[3:]
        if len(rest) % 2:
            raise DbcError("VAL_ %s: odd number of value/name items" % sg.name)
        for k in range(0, len(rest), 2):
            sg.choices.append((parse_int(rest[k], "VAL_ value"), unquote(rest[k + 1])))
    # VAL_TABLE_, SIG_VALTYPE_: accepted, not used


def attr_value(db, name, tok):
    if name not in db.attr_defs:
        raise DbcError("attribute '%s' used without BA_DEF_" % name)
    vtype = db.attr_defs[name][1]
    if vtype in ("INT", "HEX"):
        v = parse_int(tok, "attribute '%s'" % name)
        args = db.attr_defs[name][2]
        if len(args) == 2:
            lo, hi = parse_int(args[0], "min"), parse_int(args[1], "max")
            if not lo <= v <= hi and not (lo == 0 and hi == 0):
                raise DbcError("attribute '%s' value %d outside [%d, %d]" % (name, v, lo, hi))
        return v
    if vtype == "FLOAT":
        return float(tok)
    if vtype == "ENUM":
        if tok.startswith('"'):
            return unquote(tok)
        enum = [unquote(a) for a in db.attr_defs[name][2]]
        k = parse_int(tok, "enum index")
        if not 0 <= k < len(enum):
            raise DbcError("attribute '%s' enum index %d out of range" % (name, k))
        return enum[k]
    return unquote(tok)


def find_msg(db, tok):
    fid = parse_int(tok, "message id") & 0x1FFFFFFF
    m = db.msg_by_id(fid)
    if m is None:
        raise DbcError("unknown message id %s" % tok)
    return m


def find_sig(m, name):
    for s in m.signals:
        if s.name == name:
            return s
    raise DbcError("message %s has no signal '%s'" % (m.name, name))


# ---------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------


def msg_attr(db, m, name):
    if name in m.attrs:
        return m.attrs[name][0]
    return db.attr_defaults.get(name)


def validate(db):
    errs = []
    p = db.path

    def err(line, text):
        errs.append("%s:%d: error: %s" % (p, line, text))

    for req in ("GenMsgCycleTime", "PssmRateDiv"):
        if req not in db.attr_defs:
            err(1, "attribute '%s' is not defined (BA_DEF_ BO_ \"%s\" INT ...)" % (req, req))
    if not db.nodes:
        err(1, "no nodes (BU_)")
    names = {}
    ids = {}
    e2e_ids = {}
    for m in db.messages:
        if not RE_MSG_NAME.match(m.name):
            err(m.line, "message name '%s' must be UPPER_CASE (A-Z, 0-9, _)" % m.name)
        if m.name in names:
            err(m.line, "message name %s already used at line %d" % (m.name, names[m.name]))
        names[m.name] = m.line
        if m.frame_id in ids:
            err(m.line, "frame id 0x%X already used by %s" % (m.frame_id, ids[m.frame_id].name))
        ids[m.frame_id] = m
        if not m.extended and m.frame_id > 0x7FF:
            err(m.line, "message %s: standard id 0x%X above 0x7FF" % (m.name, m.frame_id))
        if not 0 <= m.length <= 8:
            err(m.line, "message %s: length %d is not 0..8 (classic CAN)" % (m.name, m.length))
        if m.sender not in db.nodes:
            err(m.line, "message %s: sender '%s' is not a node (BU_: %s)"
                % (m.name, m.sender, " ".join(db.nodes)))
        if not m.signals:
            err(m.line, "message %s has no signals" % m.name)
        if not m.comment:
            err(m.line, "message %s has no comment (CM_ BO_)" % m.name)
        # Rates.
        div = msg_attr(db, m, "PssmRateDiv")
        cyc = msg_attr(db, m, "GenMsgCycleTime")
        phase = msg_attr(db, m, "PssmPhase") or 0
        if div is None or cyc is None:
            pass
        elif div == 0:
            if phase:
                err(m.line, "message %s: PssmPhase %d on an event message (PssmRateDiv 0)" % (m.name, phase))
            if cyc <= 0:
                err(m.line, "message %s: event message (PssmRateDiv 0) needs GenMsgCycleTime = "
                    "minimum interval in ms" % m.name)
        else:
            exact = Fraction(1000 * div, MINOR_FRAME_HZ)
            if abs(Fraction(cyc) - exact) >= 1:
                err(m.line, "message %s: GenMsgCycleTime %d ms does not match PssmRateDiv %d "
                    "(%.3f ms at %d Hz)" % (m.name, cyc, div, float(exact), MINOR_FRAME_HZ))
            if not 0 <= phase < div:
                err(m.line, "message %s: PssmPhase %d not in 0..%d" % (m.name, phase, div - 1))
        # Signals.
        used = {}
        snames = {}
        for s in m.signals:
            where = "signal %s.%s" % (m.name, s.name)
            if s.name in snames:
                err(s.line, "%s: duplicate signal name" % where)
            snames[s.name] = s.line
            if not RE_SIG_NAME.match(s.name):
                err(s.line, "%s: signal name must be lower_case (a-z, 0-9, _) with its unit" % where)
            if not 1 <= s.length <= 32:
                err(s.line, "%s: length %d not in 1..32 (wider signals are not supported)"
                    % (where, s.length))
                continue
            if s.signed and s.length < 2:
                err(s.line, "%s: a signed signal needs at least 2 bits" % where)
            if s.start > 63:
                err(s.line, "%s: start bit %d beyond 63" % (where, s.start))
                continue
            if s.unit.strip() == "":
                err(s.line, "%s: missing unit (use \"-\" for a plain number)" % where)
            if s.factor == 0:
                err(s.line, "%s: factor 0" % where)
                continue
            if s.minimum == 0 and s.maximum == 0:
                err(s.line, "%s: missing range ([0|0])" % where)
            elif s.minimum > s.maximum:
                err(s.line, "%s: minimum %s above maximum %s" % (where, s.min_text, s.max_text))
            else:
                flo, fhi = s.field_range()
                rlo, rhi = s.raw_range()
                if rlo < flo or rhi > fhi:
                    err(s.line, "%s: range [%s|%s] needs raw %d..%d, a %d-bit %s field holds "
                        "%d..%d" % (where, s.min_text, s.max_text, rlo, rhi, s.length,
                                    "signed" if s.signed else "unsigned", flo, fhi))
            for r in s.receivers:
                if r != "Vector__XXX" and r not in db.nodes:
                    err(s.line, "%s: receiver '%s' is not a node" % (where, r))
            if not [r for r in s.receivers if r != "Vector__XXX"]:
                err(s.line, "%s: no receiver" % where)
            for v, cname in s.choices:
                flo, fhi = s.field_range()
                if not flo <= v <= fhi:
                    err(s.line, "%s: VAL_ %d (%s) does not fit the field" % (where, v, cname))
                if not RE_IDENT.match(cname):
                    err(s.line, "%s: VAL_ name '%s' is not an identifier" % (where, cname))
            for b in s.bit_positions():
                if b >= 8 * m.length:
                    err(s.line, "%s: bit %d outside the %d-byte frame" % (where, b, m.length))
                    break
                if b in used:
                    err(s.line, "%s overlaps signal %s (bit %d)" % (where, used[b], b))
                    break
                used[b] = s.name
        # E2E layout.
        if msg_attr(db, m, "PssmE2E"):
            ok = True
            sig = {s.name: s for s in m.signals}
            c = sig.get("e2e_crc")
            k = sig.get("e2e_counter")
            if not (c and c.start == 0 and c.length == 8 and c.little_endian and not c.signed):
                err(m.line, "message %s: E2E needs signal e2e_crc : 0|8@1+" % m.name)
                ok = False
            if not (k and k.start == 8 and k.length == 4 and k.little_endian and not k.signed):
                err(m.line, "message %s: E2E needs signal e2e_counter : 8|4@1+" % m.name)
                ok = False
            elif k.raw_range() != (0, E2E_COUNTER_MAX):
                err(k.line, "message %s: e2e_counter range must be [0|%d]" % (m.name, E2E_COUNTER_MAX))
            if m.length < 2:
                err(m.line, "message %s: E2E needs at least 2 bytes" % m.name)
            did = msg_attr(db, m, "PssmE2EDataId")
            if ok and did in e2e_ids:
                err(m.line, "message %s: E2E data id %d already used by %s"
                    % (m.name, did, e2e_ids[did]))
            e2e_ids[did] = m.name
        else:
            for s in m.signals:
                if s.name in ("e2e_crc", "e2e_counter"):
                    err(s.line, "signal %s.%s: E2E signal in a message without PssmE2E 1"
                        % (m.name, s.name))
    # Per-engine twins (names differing only in the engine digit 1/2, e.g.
    # DECU1_IND / DECU2_IND, ACFT_ENG_CMD_E1 / _E2) must have identical
    # layouts, so one firmware image can use either with the same code.
    by_name = {m.name: m for m in db.messages}
    for m in db.messages:
        if "1" not in m.name:
            continue
        twin = by_name.get(m.name.replace("1", "2"))
        if twin is None:
            continue
        la = [(s.name, s.start, s.length, s.little_endian, s.signed, s.factor, s.offset,
               s.minimum, s.maximum, s.unit, s.choices) for s in m.signals]
        lb = [(s.name, s.start, s.length, s.little_endian, s.signed, s.factor, s.offset,
               s.minimum, s.maximum, s.unit, s.choices) for s in twin.signals]
        if la != lb or m.length != twin.length:
            err(twin.line, "message %s: layout differs from its engine twin %s"
                % (twin.name, m.name))
    for n in db.nodes:
        rx = [m for m in db.messages if n in m.receivers()]
        if len(rx) > MAX_FILTERS:
            err(1, "node %s receives %d messages, more than %d acceptance filters"
                % (n, len(rx), MAX_FILTERS))
    if errs:
        raise DbcError("\n".join(errs))


def load(paths):
    dbs = []
    errs = []
    stems = {}
    for p in paths:
        try:
            db = parse_dbc(p)
            validate(db)
            validate_ports(db)
            if db.stem in stems:
                raise DbcError("%s:1: error: database name '%s' also from %s" % (p, db.stem, stems[db.stem]))
            stems[db.stem] = p
            dbs.append(db)
        except DbcError as e:
            errs.append(str(e))
    # Names must be unique across all databases (one C namespace).
    seen = {}
    for db in dbs:
        for m in db.messages:
            if m.name in seen:
                errs.append("%s:%d: error: message name %s also defined in %s"
                            % (db.path, m.line, m.name, seen[m.name]))
            seen[m.name] = db.path
    if errs:
        raise DbcError("\n".join(errs))
    return dbs


# ---------------------------------------------------------------------------
# Helpers for emission
# ---------------------------------------------------------------------------


def fnv1a32(data, h=0x811C9DC5):
    for b in data:
        h ^= b
        h = (h * 0x01000193) & 0xFFFFFFFF
    return h


def combined_hash(dbs):
    h = 0x811C9DC5
    for db in sorted(dbs, key=lambda d: os.path.basename(d.path)):
        h = fnv1a32(os.path.basename(db.path).encode() + b"\0", h)
        h = fnv1a32(db.raw, h)
    return h


def c_int(v, s):
    """Integer literal of the signal's C type."""
    bits = s.ctype_bits()
    if s.signed:
        if v == -(1 << (bits - 1)):
            return "(INT%d_C(%d) - 1)" % (bits, v + 1) if bits == 64 else "(%d - 1)" % (v + 1)
        return "INT64_C(%d)" % v if bits == 64 else "%d" % v
    return "UINT64_C(%d)" % v if bits == 64 else "%du" % v


def c_real(fr):
    """Real literal through PSSM_CAN_R (float or double)."""
    x = float(fr)
    t = repr(x)
    if "inf" in t or "nan" in t:
        raise DbcError("non-finite value")
    if t.startswith("-"):
        return "(-PSSM_CAN_R(%s))" % t[1:]
    return "PSSM_CAN_R(%s)" % t


def fmt_num(fr):
    if fr.denominator == 1:
        return str(fr.numerator)
    x = float(fr)
    return ("%.10g" % x)


def rate_hz(db, m):
    div = msg_attr(db, m, "PssmRateDiv")
    if div:
        return Fraction(MINOR_FRAME_HZ, div)
    cyc = msg_attr(db, m, "GenMsgCycleTime")
    return Fraction(1000, cyc) if cyc else Fraction(0)


def rx_timeout(db, m):
    t = msg_attr(db, m, "PssmRxTimeoutFrames")
    div = msg_attr(db, m, "PssmRateDiv") or 0
    if t:
        return t
    return 3 * div


def lname(m):
    return m.name.lower()


def comment_text(t):
    return t.replace("*/", "* /").replace("\n", " ")


def write_if_changed(path, text):
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    try:
        with open(path, "r", encoding="utf-8") as f:
            if f.read() == text:
                return
    except OSError:
        pass
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def worst_case_bits(dlc, extended=False):
    """Classic CAN data frame, worst-case stuffing (Tindell/Davis formula)."""
    if extended:
        return 8 * dlc + 67 + (54 + 8 * dlc - 1) // 4
    return 8 * dlc + 47 + (34 + 8 * dlc - 1) // 4


# ---------------------------------------------------------------------------
# C emission
# ---------------------------------------------------------------------------

HEADER_NOTE = """/* Generated by can_dbc/dbcgen.py from %s: do not edit.
 * Regenerated by make when the DBC changes. */
"""


def emit_common(dbs):
    h = combined_hash(dbs)
    out = []
    out.append("/* Generated by can_dbc/dbcgen.py: do not edit. */\n")
    out.append("#ifndef PSSM_CAN_COMMON_H\n#define PSSM_CAN_COMMON_H\n\n")
    out.append("#include <stdbool.h>\n#include <stddef.h>\n#include <stdint.h>\n\n")
    out.append("/* Physical values: float in the firmware (define PSSM_CAN_REAL_FLOAT),\n"
               " * double in the rig.  Link the matching library: pssm_can_fw or pssm_can_rig. */\n")
    out.append("#ifdef PSSM_CAN_REAL_FLOAT\ntypedef float pssm_can_real_t;\n"
               "#define PSSM_CAN_R(x) x##f\n#else\ntypedef double pssm_can_real_t;\n"
               "#define PSSM_CAN_R(x) x\n#endif\n\n")
    out.append("/* The float build names its _encode/_decode functions with a suffix\n"
               " * _f32 (static inline wrappers in the headers keep the documented\n"
               " * names), so an object compiled for one real type cannot link against\n"
               " * the other library: a mismatch is a link error, never silently wrong\n"
               " * values. */\n\n")
    out.append("/* Error returned (negated) by _pack/_unpack: bad argument or buffer too short. */\n")
    out.append("#define PSSM_CAN_EINVAL 22\n\n")
    out.append("#define PSSM_CAN_MINOR_FRAME_HZ %du /* minor frame 1/140 s */\n" % MINOR_FRAME_HZ)
    out.append("#define PSSM_CAN_BITRATE %du /* classic CAN 2.0 */\n" % BITRATE)
    out.append("#define PSSM_CAN_E2E_COUNTER_MAX %du /* alive counter 0..14 */\n\n" % E2E_COUNTER_MAX)
    out.append("/* FNV-1a 32 over the DBC files (name, NUL, bytes; files in name order):\n")
    for db in sorted(dbs, key=lambda d: os.path.basename(d.path)):
        out.append(" *   %s\n" % os.path.basename(db.path))
    out.append(" */\n#define PSSM_CAN_DBC_HASH 0x%08Xu\n\n" % h)
    out.append("/* Direction of a message seen from one node. */\n")
    out.append("typedef enum { PSSM_CAN_DIR_TX = 0, PSSM_CAN_DIR_RX = 1 } pssm_can_dir_t;\n\n")
    out.append("/* One row of a node's message table: drives the transmit schedule (a\n"
               " * cyclic message is sent in minor frame k when k %% rate_div == phase;\n"
               " * rate_div 0 = event message) and the receive timeouts (stale after\n"
               " * rx_timeout_frames minor frames without a valid frame; 0 = none). */\n")
    out.append("typedef struct {\n"
               "    uint32_t id;                /* CAN identifier */\n"
               "    uint8_t length;             /* DLC, bytes */\n"
               "    uint8_t dir;                /* pssm_can_dir_t */\n"
               "    uint8_t extended;           /* 1: 29-bit identifier */\n"
               "    uint8_t e2e;                /* 1: e2e_crc in byte 0, e2e_counter in byte 1 bits 0..3 */\n"
               "    uint16_t rate_div;          /* minor frames per transmission, 0 = event */\n"
               "    uint16_t phase;             /* minor frame within rate_div */\n"
               "    uint16_t rx_timeout_frames; /* stale after this many frames, 0 = no timeout */\n"
               "    uint16_t e2e_data_id;       /* E2E data id folded into the CRC */\n"
               "    uint16_t cycle_time_ms;     /* GenMsgCycleTime (event: minimum interval) */\n"
               "    const char *name;           /* DBC message name */\n"
               "} pssm_can_msg_info_t;\n\n")
    out.append("/* True when a cyclic message M is due in minor frame FRAME. */\n"
               "static inline bool pssm_can_msg_due(const pssm_can_msg_info_t *m, uint32_t frame)\n"
               "{\n    return (m != NULL) && (m->rate_div != 0u) && ((frame % m->rate_div) == m->phase);\n}\n\n")
    out.append(emit_common_port())
    out.append("#endif /* PSSM_CAN_COMMON_H */\n")
    return "".join(out)


def sig_doc(s):
    lo, hi = s.raw_range()
    parts = []
    if s.comment:
        parts.append(comment_text(s.comment))
    parts.append("Range: %d..%d (%s..%s %s)" % (lo, hi, s.min_text, s.max_text, s.unit))
    parts.append("Scale: %s" % s.factor_text)
    parts.append("Offset: %s" % s.offset_text)
    parts.append("Bits: %d|%d@%s%s" % (s.start, s.length, "1" if s.little_endian else "0",
                                        "-" if s.signed else "+"))
    return parts


def emit_header(db, dbs):
    g = "PSSM_CAN_%s_H" % db.stem.upper()
    out = [HEADER_NOTE % os.path.basename(db.path)]
    out.append("#ifndef %s\n#define %s\n\n" % (g, g))
    out.append("#include <stdbool.h>\n#include <stddef.h>\n#include <stdint.h>\n\n")
    out.append("#include \"hal_can.h\"\n#include \"pssm_can_common.h\"\n#include \"pssm_e2e.h\"\n\n")
    if db.comment:
        out.append("/* %s */\n\n" % comment_text(db.comment))
    up = db.stem.upper()
    out.append("#define PSSM_CAN_%s_DBC_HASH 0x%08Xu /* FNV-1a 32 of %s */\n\n"
               % (up, fnv1a32(db.raw), os.path.basename(db.path)))
    for m in db.messages:
        U = m.name.upper()
        out.append("/* %s: %s */\n" % (m.name, comment_text(m.comment)))
        out.append("#define PSSM_CAN_%s_FRAME_ID (0x%03Xu)\n" % (U, m.frame_id))
        out.append("#define PSSM_CAN_%s_LENGTH (%du)\n" % (U, m.length))
        out.append("#define PSSM_CAN_%s_IS_EXTENDED (%d)\n" % (U, 1 if m.extended else 0))
        out.append("#define PSSM_CAN_%s_CYCLE_TIME_MS (%du)\n" % (U, msg_attr(db, m, "GenMsgCycleTime")))
        out.append("#define PSSM_CAN_%s_RATE_DIV (%du)\n" % (U, msg_attr(db, m, "PssmRateDiv")))
        out.append("#define PSSM_CAN_%s_PHASE (%du)\n" % (U, msg_attr(db, m, "PssmPhase") or 0))
        out.append("#define PSSM_CAN_%s_RX_TIMEOUT_FRAMES (%du)\n" % (U, rx_timeout(db, m)))
        e2e = 1 if msg_attr(db, m, "PssmE2E") else 0
        out.append("#define PSSM_CAN_%s_E2E (%d)\n" % (U, e2e))
        if e2e:
            out.append("#define PSSM_CAN_%s_E2E_DATA_ID (%du)\n" % (U, msg_attr(db, m, "PssmE2EDataId")))
        out.append("#define PSSM_CAN_%s_NAME \"%s\"\n" % (U, m.name))
        for s in m.signals:
            for v, cname in s.choices:
                out.append("#define PSSM_CAN_%s_%s_%s_CHOICE (%s)\n"
                           % (U, s.name.upper(), cname.upper(), c_int(v, s)))
        out.append("\n")
    for m in db.messages:
        n = lname(m)
        out.append("/**\n * Signals in message %s (0x%03X, %d bytes, sent by %s).\n *\n"
                   % (m.name, m.frame_id, m.length, m.sender))
        out.append(" * %s\n */\n" % comment_text(m.comment))
        out.append("struct pssm_can_%s_t {\n" % n)
        for s in m.signals:
            out.append("    /**\n")
            for ptxt in sig_doc(s):
                out.append("     * %s\n" % ptxt)
            out.append("     */\n    %s %s;\n\n" % (s.ctype(), s.name))
        if out[-1].endswith("\n\n"):
            out[-1] = out[-1][:-1]
        out.append("};\n\n")
    for m in db.messages:
        n = lname(m)
        out.append("/* %s */\n" % m.name)
        out.append("int pssm_can_%s_pack(uint8_t *dst_p, const struct pssm_can_%s_t *src_p, "
                   "size_t size);\n" % (n, n))
        out.append("int pssm_can_%s_unpack(struct pssm_can_%s_t *dst_p, const uint8_t *src_p, "
                   "size_t size);\n" % (n, n))
        out.append("int pssm_can_%s_init(struct pssm_can_%s_t *msg_p);\n" % (n, n))
        for s in m.signals:
            t = s.ctype()
            out.append("bool pssm_can_%s_%s_is_in_range(%s value);\n" % (n, s.name, t))
        out.append("#ifdef PSSM_CAN_REAL_FLOAT\n")
        for s in m.signals:
            t = s.ctype()
            f = "pssm_can_%s_%s" % (n, s.name)
            out.append("%s %s_encode_f32(pssm_can_real_t value);\n" % (t, f))
            out.append("pssm_can_real_t %s_decode_f32(%s value);\n" % (f, t))
            out.append("static inline %s %s_encode(pssm_can_real_t value)\n{\n"
                       "    return %s_encode_f32(value);\n}\n" % (t, f, f))
            out.append("static inline pssm_can_real_t %s_decode(%s value)\n{\n"
                       "    return %s_decode_f32(value);\n}\n" % (f, t, f))
        out.append("#else\n")
        for s in m.signals:
            t = s.ctype()
            f = "pssm_can_%s_%s" % (n, s.name)
            out.append("%s %s_encode(pssm_can_real_t value);\n" % (t, f))
            out.append("pssm_can_real_t %s_decode(%s value);\n" % (f, t))
        out.append("#endif\n\n")
    # Node tables.
    out.append("/* Per-node message tables and acceptance filters. */\n")
    for nd in db.nodes:
        ln = nd.lower()
        rows = node_rows(db, nd)
        nrx = len([r for r in rows if r[1] == "RX"])
        out.append("#define PSSM_CAN_%s_%s_MSG_COUNT (%du)\n" % (up, nd.upper(), len(rows)))
        for k, (m, d) in enumerate(rows):
            out.append("#define PSSM_CAN_%s_%s_ROW_%s (%du) /* %s */\n"
                       % (up, nd.upper(), m.name.upper(), k, d))
        out.append("extern const pssm_can_msg_info_t pssm_can_%s_%s_msgs[%d];\n"
                   % (db.stem, ln, max(len(rows), 1)))
        out.append("#define PSSM_CAN_%s_%s_FILTER_COUNT (%du)\n" % (up, nd.upper(), nrx))
        out.append("extern const hal_can_filter_t pssm_can_%s_%s_filters[%d];\n"
                   % (db.stem, ln, max(nrx, 1)))
        out.append("#if defined(BOARD_CAN_MAX_FILTERS)\n")
        out.append("#if %d > BOARD_CAN_MAX_FILTERS\n#error \"%s node %s needs more acceptance "
                   "filters than the board has\"\n#endif\n#endif\n\n" % (nrx, db.stem, nd))
    out.append(emit_port_header(db))
    out.append("#endif /* %s */\n" % g)
    return "".join(out)


def node_rows(db, nd):
    rows = []
    for m in db.messages:
        if m.sender == nd:
            rows.append((m, "TX"))
        elif nd in m.receivers():
            rows.append((m, "RX"))
    return rows


def emit_source(db, real_float):
    out = [HEADER_NOTE % os.path.basename(db.path)]
    if real_float:
        out.append("#define PSSM_CAN_REAL_FLOAT 1\n")
    out.append("#include <string.h>\n\n#include \"pssm_can_%s.h\"\n\n" % db.stem)
    for m in db.messages:
        n = lname(m)
        L = m.length
        has_le = any(s.little_endian for s in m.signals)
        has_be = any(not s.little_endian for s in m.signals)
        # pack
        out.append("int pssm_can_%s_pack(uint8_t *dst_p, const struct pssm_can_%s_t *src_p, "
                   "size_t size)\n{\n" % (n, n))
        if has_le:
            out.append("    uint64_t le = 0u;\n")
        if has_be:
            out.append("    uint64_t be = 0u;\n")
        out.append("\n    if ((dst_p == NULL) || (src_p == NULL) || (size < %du)) {\n"
                   "        return -PSSM_CAN_EINVAL;\n    }\n" % L)
        for s in m.signals:
            mask = (1 << s.length) - 1
            val = "(uint64_t)src_p->%s" % s.name
            if s.signed:
                val = "(uint64_t)(int64_t)src_p->%s" % s.name
            if s.little_endian:
                out.append("    le |= (%s & UINT64_C(0x%X)) << %du;\n" % (val, mask, s.start))
            else:
                msb = (s.start // 8) * 8 + (7 - s.start % 8)
                shift = 63 - (msb + s.length - 1)
                out.append("    be |= (%s & UINT64_C(0x%X)) << %du;\n" % (val, mask, shift))
        for k in range(L):
            parts = []
            if has_le:
                parts.append("(le >> %du)" % (8 * k))
            if has_be:
                parts.append("(be >> %du)" % (56 - 8 * k))
            out.append("    dst_p[%d] = (uint8_t)(%s);\n" % (k, " | ".join(parts)))
        out.append("\n    return %d;\n}\n\n" % L)
        # unpack
        out.append("int pssm_can_%s_unpack(struct pssm_can_%s_t *dst_p, const uint8_t *src_p, "
                   "size_t size)\n{\n" % (n, n))
        if has_le:
            out.append("    uint64_t le = 0u;\n")
        if has_be:
            out.append("    uint64_t be = 0u;\n")
        out.append("\n    if ((dst_p == NULL) || (src_p == NULL) || (size < %du)) {\n"
                   "        return -PSSM_CAN_EINVAL;\n    }\n" % L)
        for k in range(L):
            if has_le:
                out.append("    le |= (uint64_t)src_p[%d] << %du;\n" % (k, 8 * k))
            if has_be:
                out.append("    be |= (uint64_t)src_p[%d] << %du;\n" % (k, 56 - 8 * k))
        for s in m.signals:
            mask = (1 << s.length) - 1
            if s.little_endian:
                src = "((le >> %du) & UINT64_C(0x%X))" % (s.start, mask)
            else:
                msb = (s.start // 8) * 8 + (7 - s.start % 8)
                shift = 63 - (msb + s.length - 1)
                src = "((be >> %du) & UINT64_C(0x%X))" % (shift, mask)
            if s.signed:
                if s.length == 64:
                    out.append("    dst_p->%s = (int64_t)%s;\n" % (s.name, src))
                else:
                    sb = 1 << (s.length - 1)
                    out.append("    dst_p->%s = (%s)((int64_t)(%s ^ UINT64_C(0x%X)) - INT64_C(0x%X));\n"
                               % (s.name, s.ctype(), src, sb, sb))
            else:
                out.append("    dst_p->%s = (%s)%s;\n" % (s.name, s.ctype(), src))
        out.append("\n    return 0;\n}\n\n")
        # init
        out.append("int pssm_can_%s_init(struct pssm_can_%s_t *msg_p)\n{\n" % (n, n))
        out.append("    if (msg_p == NULL) {\n        return -PSSM_CAN_EINVAL;\n    }\n")
        out.append("    memset(msg_p, 0, sizeof(*msg_p));\n\n    return 0;\n}\n\n")
        # per signal
        for s in m.signals:
            t = s.ctype()
            flo, fhi = s.field_range()
            sfx = "_f32" if real_float else ""
            out.append("%s pssm_can_%s_%s_encode%s(pssm_can_real_t value)\n{\n" % (t, n, s.name, sfx))
            out.append("    pssm_can_real_t raw = (value - %s) / %s;\n\n" % (c_real(s.offset), c_real(s.factor)))
            out.append("    /* Saturate to the field (NaN -> field minimum), round to nearest. */\n")
            out.append("    if (!(raw > %s)) {\n        return %s;\n    }\n" % (c_real(Fraction(flo)), c_int(flo, s)))
            out.append("    if (raw >= %s) {\n        return %s;\n    }\n" % (c_real(Fraction(fhi)), c_int(fhi, s)))
            if s.signed:
                out.append("    return (%s)((raw >= PSSM_CAN_R(0.0)) ? (raw + PSSM_CAN_R(0.5)) : "
                           "(raw - PSSM_CAN_R(0.5)));\n}\n\n" % t)
            else:
                out.append("    return (%s)(raw + PSSM_CAN_R(0.5));\n}\n\n" % t)
            out.append("pssm_can_real_t pssm_can_%s_%s_decode%s(%s value)\n{\n" % (n, s.name, sfx, t))
            out.append("    return ((pssm_can_real_t)value * %s) + %s;\n}\n\n" % (c_real(s.factor), c_real(s.offset)))
            out.append("bool pssm_can_%s_%s_is_in_range(%s value)\n{\n" % (n, s.name, t))
            rlo, rhi = s.raw_range()
            bits = s.ctype_bits()
            tlo = -(1 << (bits - 1)) if s.signed else 0
            thi = (1 << (bits - 1)) - 1 if s.signed else (1 << bits) - 1
            conds = []
            if rlo > tlo:
                conds.append("(value >= %s)" % c_int(rlo, s))
            if rhi < thi:
                conds.append("(value <= %s)" % c_int(rhi, s))
            if conds:
                out.append("    return %s;\n}\n\n" % " && ".join(conds))
            else:
                out.append("    (void)value;\n\n    return true;\n}\n\n")
    # Node tables.
    for nd in db.nodes:
        ln = nd.lower()
        rows = node_rows(db, nd)
        out.append("const pssm_can_msg_info_t pssm_can_%s_%s_msgs[%d] = {\n"
                   % (db.stem, ln, max(len(rows), 1)))
        for m, d in rows:
            U = m.name.upper()
            e2e = 1 if msg_attr(db, m, "PssmE2E") else 0
            out.append("    {PSSM_CAN_%s_FRAME_ID, PSSM_CAN_%s_LENGTH, PSSM_CAN_DIR_%s, %d, %d, "
                       "PSSM_CAN_%s_RATE_DIV, PSSM_CAN_%s_PHASE, PSSM_CAN_%s_RX_TIMEOUT_FRAMES, "
                       "%du, PSSM_CAN_%s_CYCLE_TIME_MS, PSSM_CAN_%s_NAME},\n"
                       % (U, U, d, 1 if m.extended else 0, e2e, U, U, U,
                          msg_attr(db, m, "PssmE2EDataId") if e2e else 0, U, U))
        if not rows:
            out.append("    {0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, NULL},\n")
        out.append("};\n\n")
        rx = [m for m, d in rows if d == "RX"]
        out.append("const hal_can_filter_t pssm_can_%s_%s_filters[%d] = {\n"
                   % (db.stem, ln, max(len(rx), 1)))
        for m in rx:
            if m.extended:
                out.append("    {PSSM_CAN_%s_FRAME_ID, HAL_CAN_EXT_ID_MASK, HAL_CAN_FLAG_EXT},\n" % m.name.upper())
            else:
                out.append("    {PSSM_CAN_%s_FRAME_ID, HAL_CAN_STD_ID_MASK, 0u},\n" % m.name.upper())
        if not rx:
            out.append("    {0u, 0u, 0u},\n")
        out.append("};\n\n")
    out.append(emit_port_source(db, real_float))
    text = "".join(out)
    return text.rstrip("\n") + "\n"



# ---------------------------------------------------------------------------
# Generated bus ports: receive dispatch into decoded mailboxes, transmit
# builders, transmit schedule (one pattern for the DECU's buses and the rig)
# ---------------------------------------------------------------------------

MAX_PORT_ROWS = 64  # the transmit schedule is a 64-bit row mask


def is_e2e_sig(db, m, s):
    return bool(msg_attr(db, m, "PssmE2E")) and s.name in ("e2e_crc", "e2e_counter")


def phys_sigs(db, m):
    """Signals carried in the decoded mailbox (the E2E fields are the port's)."""
    return [s for s in m.signals if not is_e2e_sig(db, m, s)]


def is_int_sig(s):
    """Integral scaling (factor 1, offset 0): the physical value is the raw
    integer, kept in its integer type (flags, enums, counters, frame numbers,
    hashes: float cannot hold 32 bits)."""
    return s.factor == 1 and s.offset == 0


def phys_ctype(s):
    return s.ctype() if is_int_sig(s) else "pssm_can_real_t"


def twin_base(db, m):
    """For the engine-2 twin of an engine-1 message (DECU2_IND of DECU1_IND),
    the engine-1 message; else None.  Twins share decoded types."""
    if "2" not in m.name:
        return None
    by_name = {x.name: x for x in db.messages}
    base = by_name.get(m.name.replace("2", "1"))
    if base is None or base is m or base.name.replace("1", "2") != m.name:
        return None
    return base


def port_nodes(db):
    return [nd for nd in db.nodes if node_rows(db, nd)]


def validate_ports(db):
    errs = []
    for nd in db.nodes:
        if len(node_rows(db, nd)) > MAX_PORT_ROWS:
            errs.append("%s:1: error: node %s has %d messages, more than the %d rows of a bus port"
                        % (db.path, nd, len(node_rows(db, nd)), MAX_PORT_ROWS))
    if errs:
        raise DbcError("\n".join(errs))


def emit_common_port():
    return """/* ---- Generated bus ports (see docs/can.md "Bus ports") ---- */

/* Receive status of one message in a port's mailbox. */
typedef struct {
    uint32_t rx_ok;      /* frames that passed every check and were stored */
    uint32_t e2e_fail;   /* E2E rejects: CRC, repeated or skipped counter, counter 15 */
    uint32_t range_fail; /* a signal outside its DBC range: message invalid */
    uint32_t dlc_fail;   /* DLC differs from the DBC length */
    uint32_t last_frame; /* now_frame of the last stored frame */
    uint8_t valid;       /* 1: the last frame of this message passed every check */
    uint8_t received;    /* 1: at least one frame stored since init */
    uint8_t fresh;       /* set by _tick: valid and not older than rx_timeout_frames */
    uint8_t pad;
} pssm_can_rx_status_t;

/* Totals of one port (one node on one bus). */
typedef struct {
    uint32_t frames;       /* frames given to _rx */
    uint32_t rx_ok;        /* frames stored in a mailbox */
    uint32_t rtr;          /* remote (RTR) frames: counted, never decoded */
    uint32_t error_frames; /* error frames: counted, never decoded */
    uint32_t foreign;      /* ids this node does not receive (or EXT mismatch): counted, dropped */
    uint32_t dlc_fail;     /* wrong DLC */
    uint32_t e2e_fail;     /* E2E rejects */
    uint32_t range_fail;   /* out-of-range signals */
    uint32_t tx_frames;    /* frames built by _tx_<msg> */
    uint32_t tx_range;     /* frames built with a signal outside its DBC range */
    int32_t last_row;      /* row of the last frame given to _rx, -1: none / not ours */
} pssm_can_port_counters_t;

/* _rx results: the row (>= 0) of a frame stored in its mailbox, or one of: */
#define PSSM_CAN_RX_E_INVAL       (-1) /* NULL argument */
#define PSSM_CAN_RX_E_ERROR_FRAME (-2) /* error frame: counted, never decoded */
#define PSSM_CAN_RX_E_RTR         (-3) /* remote frame: counted, never decoded */
#define PSSM_CAN_RX_E_FOREIGN     (-4) /* not received by this node: counted */
#define PSSM_CAN_RX_E_DLC         (-5) /* wrong DLC: message invalid */
#define PSSM_CAN_RX_E_E2E         (-6) /* E2E check failed: message invalid */
#define PSSM_CAN_RX_E_RANGE       (-7) /* a signal outside its DBC range: message invalid */

/* Error returned (negated) by _tx_<msg> when a value was outside its DBC
 * range (the frame is still built, saturated to the field). */
#define PSSM_CAN_ERANGE 34

/* Fresh: valid, and (for a cyclic message) received no more than
 * TIMEOUT_FRAMES minor frames before NOW_FRAME (0 = no timeout). */
static inline bool pssm_can_rx_is_fresh(const pssm_can_rx_status_t *st, uint16_t timeout_frames,
                                        uint32_t now_frame)
{
    return (st != NULL) && (st->valid != 0u) &&
           ((timeout_frames == 0u) || ((uint32_t)(now_frame - st->last_frame) <= timeout_frames));
}

/* Every frame a port rejected (RTR, error frames, foreign, DLC, E2E, range). */
static inline uint32_t pssm_can_port_rejects(const pssm_can_port_counters_t *c)
{
    return (c == NULL) ? 0u
                       : (c->rtr + c->error_frames + c->foreign + c->dlc_fail + c->e2e_fail +
                          c->range_fail);
}

"""


def port_name(db, nd):
    return "pssm_can_%s_%s" % (db.stem, nd.lower())


def emit_port_header(db):
    out = ["/* ---- Decoded values and bus ports (see docs/can.md \"Bus ports\") ---- */\n\n"]
    up = db.stem.upper()
    needed = set()
    for nd in port_nodes(db):
        for m, d in node_rows(db, nd):
            needed.add(m.name)
    for m in db.messages:
        if m.name not in needed:
            continue
        n = lname(m)
        base = twin_base(db, m)
        if base is not None:
            out.append("/* %s has the layout of %s (generator-checked twin). */\n" % (m.name, base.name))
            out.append("typedef pssm_can_%s_phys_t pssm_can_%s_phys_t;\n" % (lname(base), n))
            out.append("typedef pssm_can_%s_mb_t pssm_can_%s_mb_t;\n\n" % (lname(base), n))
            continue
        out.append("/* %s decoded: physical values (integral signals in their integer type). */\n"
                   % m.name)
        out.append("typedef struct {\n")
        ps = phys_sigs(db, m)
        for s in ps:
            out.append("    %s %s; /* %s..%s %s */\n" % (phys_ctype(s), s.name, s.min_text,
                                                        s.max_text, comment_text(s.unit)))
        if not ps:
            out.append("    uint8_t none; /* no signal besides the E2E fields */\n")
        out.append("} pssm_can_%s_phys_t;\n\n" % n)
        out.append("/* Mailbox of %s: receive status and the last valid values. */\n" % m.name)
        out.append("typedef struct {\n    pssm_can_rx_status_t st;\n    pssm_can_%s_phys_t v;\n"
                   "} pssm_can_%s_mb_t;\n\n" % (n, n))
    for nd in port_nodes(db):
        P = port_name(db, nd)
        U = "PSSM_CAN_%s_%s" % (up, nd.upper())
        rows = node_rows(db, nd)
        rx = [m for m, d in rows if d == "RX"]
        tx = [m for m, d in rows if d == "TX"]
        out.append("/* Bus port of node %s on %s: receive dispatch into the mailboxes,\n"
                   " * transmit builders, transmit schedule.  Caller-owned, static. */\n"
                   % (nd, db.stem))
        out.append("typedef struct {\n")
        out.append("    pssm_e2e_rx_t e2e;                          /* E2E receiver over the node table */\n")
        out.append("    pssm_e2e_rx_msg_t e2e_msgs[%s_MSG_COUNT]; /* its state, one per row */\n" % U)
        out.append("    pssm_e2e_tx_t e2e_tx[%s_MSG_COUNT];       /* alive counters of TX rows */\n" % U)
        out.append("    pssm_can_port_counters_t cnt;               /* totals */\n")
        out.append("    struct {\n")
        for m in rx:
            out.append("        pssm_can_%s_mb_t %s;\n" % (lname(m), lname(m)))
        if not rx:
            out.append("        uint8_t none; /* this node receives nothing */\n")
        out.append("    } mb; /* one mailbox per received message */\n")
        out.append("} %s_port_t;\n\n" % P)
        out.append("/* Zero the port, start its E2E receiver and senders.  0 or -PSSM_CAN_EINVAL. */\n")
        out.append("int %s_port_init(%s_port_t *port);\n" % (P, P))
        out.append("/* Dispatch one received frame: error and RTR frames, foreign ids, wrong\n"
                   " * DLC are counted and dropped; E2E check where the DBC says; unpack;\n"
                   " * every signal range-checked; stored with NOW_FRAME.  Returns the row\n"
                   " * (%s_ROW_<MSG>) of a stored message or PSSM_CAN_RX_E_*. */\n" % U)
        out.append("int %s_rx(%s_port_t *port, const hal_can_frame_t *frame, uint32_t now_frame);\n"
                   % (P, P))
        out.append("/* Once per minor frame: age the E2E state (frame-clock timeout) and set\n"
                   " * every mailbox's fresh flag for NOW_FRAME. */\n")
        out.append("void %s_tick(%s_port_t *port, uint32_t now_frame);\n" % (P, P))
        out.append("/* A check with no new data outside the frame clock (lockstep wake-up\n"
                   " * without SYNC): counts toward the E2E re-synchronisation silence. */\n")
        out.append("void %s_idle(%s_port_t *port);\n" % (P, P))
        out.append("/* True when RX row ROW holds valid data not older than its DBC\n"
                   " * PssmRxTimeoutFrames at NOW_FRAME (false for TX rows, bad rows). */\n")
        out.append("bool %s_fresh(const %s_port_t *port, uint32_t row, uint32_t now_frame);\n"
                   % (P, P))
        out.append("/* Receive status of row ROW, or NULL (TX row, bad row). */\n")
        out.append("const pssm_can_rx_status_t *%s_status(const %s_port_t *port, uint32_t row);\n"
                   % (P, P))
        out.append("/* Bit r set: TX row r is a cyclic message due in minor frame FRAME\n"
                   " * (frame % rate_div == phase). */\n")
        out.append("uint64_t %s_tx_due(uint32_t frame);\n" % P)
        mask = 0
        for k, (m, d) in enumerate(rows):
            if d == "TX" and msg_attr(db, m, "PssmRateDiv"):
                mask |= 1 << k
        out.append("#define %s_TX_CYCLIC_MASK (UINT64_C(0x%X)) /* cyclic TX rows */\n" % (U, mask))
        for m in tx:
            out.append("/* Build %s from physical values: encode (saturating), pack,%s fill\n"
                       " * id/dlc/flags.  0, -PSSM_CAN_EINVAL, or -PSSM_CAN_ERANGE (a value outside\n"
                       " * its DBC range; the frame is built). */\n"
                       % (m.name, " E2E-protect," if msg_attr(db, m, "PssmE2E") else ""))
            out.append("int %s_tx_%s(%s_port_t *port, const pssm_can_%s_phys_t *v, hal_can_frame_t *out);\n"
                       % (P, lname(m), P, lname(m)))
        out.append("\n")
    return "".join(out)


def field_bounds(s):
    return s.field_range()


def emit_port_source(db, real_float):
    out = ["/* ---- Bus ports ---- */\n\n"]
    up = db.stem.upper()
    ports = port_nodes(db)
    if not ports:
        return ""
    S = "pssm_can_%s" % db.stem
    out.append("/* E2E / DLC check of a frame matched to ROW; 0 when usable. */\n")
    out.append("static int %s_rx_check(pssm_e2e_rx_t *e2e, pssm_can_port_counters_t *cnt,\n"
               "                      pssm_can_rx_status_t *st, uint32_t row, const hal_can_frame_t *frame)\n"
               "{\n" % S)
    out.append("    const pssm_e2e_status_t es = pssm_e2e_rx_frame_row(e2e, (int)row, frame->data, frame->dlc);\n\n"
               "    if (es == PSSM_E2E_ERR_LENGTH) {\n        st->valid = 0u;\n        st->dlc_fail++;\n"
               "        cnt->dlc_fail++;\n        return PSSM_CAN_RX_E_DLC;\n    }\n"
               "    if (!pssm_e2e_status_usable(es)) {\n        st->valid = 0u;\n        st->e2e_fail++;\n"
               "        cnt->e2e_fail++;\n        return PSSM_CAN_RX_E_E2E;\n    }\n    return 0;\n}\n\n")
    out.append("static int %s_rx_range_fail(pssm_can_port_counters_t *cnt, pssm_can_rx_status_t *st)\n"
               "{\n    st->valid = 0u;\n    st->range_fail++;\n    cnt->range_fail++;\n"
               "    return PSSM_CAN_RX_E_RANGE;\n}\n\n" % S)
    out.append("static int %s_rx_store(pssm_can_port_counters_t *cnt, pssm_can_rx_status_t *st, uint32_t row,\n"
               "                      uint32_t now_frame)\n"
               "{\n    st->valid = 1u;\n    st->received = 1u;\n    st->last_frame = now_frame;\n"
               "    st->rx_ok++;\n    cnt->rx_ok++;\n    return (int)row;\n}\n\n" % S)
    for nd in ports:
        P = port_name(db, nd)
        U = "PSSM_CAN_%s_%s" % (up, nd.upper())
        rows = node_rows(db, nd)
        rx = [(k, m) for k, (m, d) in enumerate(rows) if d == "RX"]
        tx = [(k, m) for k, (m, d) in enumerate(rows) if d == "TX"]
        # init
        out.append("int %s_port_init(%s_port_t *port)\n{\n" % (P, P))
        out.append("    if (port == NULL) {\n        return -PSSM_CAN_EINVAL;\n    }\n")
        out.append("    (void)memset(port, 0, sizeof(*port));\n")
        out.append("    if (pssm_e2e_rx_init(&port->e2e, %s_msgs, %s_MSG_COUNT, port->e2e_msgs,\n"
                   "                         %s_MSG_COUNT) != 0) {\n        return -PSSM_CAN_EINVAL;\n    }\n"
                   % (P, U, U))
        out.append("    for (uint32_t i = 0u; i < %s_MSG_COUNT; i++) {\n"
                   "        pssm_e2e_tx_init(&port->e2e_tx[i]);\n    }\n" % U)
        out.append("    port->cnt.last_row = -1;\n    return 0;\n}\n\n")
        # row lookup
        out.append("static uint32_t %s_row_of(uint32_t id, bool extended)\n{\n" % P)
        out.append("    uint32_t row = UINT32_MAX;\n\n")
        std = [(k, m) for k, m in rx if not m.extended]
        ext = [(k, m) for k, m in rx if m.extended]
        for label, group, cond in (("standard", std, "!extended"), ("extended", ext, "extended")):
            if not group:
                continue
            out.append("    if (%s) {\n        switch (id) {\n" % cond)
            for k, m in sorted(group, key=lambda x: x[1].frame_id):
                out.append("        case PSSM_CAN_%s_FRAME_ID:\n            row = %s_ROW_%s;\n"
                           "            break;\n" % (m.name.upper(), U, m.name.upper()))
            out.append("        default:\n            break;\n        }\n    }\n")
        if not rx:
            out.append("    (void)id;\n    (void)extended;\n")
        out.append("    return row;\n}\n\n")
        # per message receive
        for k, m in rx:
            n = lname(m)
            R = "%s_ROW_%s" % (U, m.name.upper())
            out.append("static int %s_rx_%s(%s_port_t *port, const hal_can_frame_t *frame,\n"
                       "                         uint32_t now_frame)\n{\n" % (P, n, P))
            out.append("    pssm_can_%s_mb_t *mb = &port->mb.%s;\n" % (n, n))
            out.append("    struct pssm_can_%s_t raw;\n" % n)
            ps = phys_sigs(db, m)
            out.append("    int rc = %s_rx_check(&port->e2e, &port->cnt, &mb->st, %s, frame);\n\n" % (S, R))
            out.append("    if (rc != 0) {\n        return rc;\n    }\n")
            out.append("    if (pssm_can_%s_unpack(&raw, frame->data, (size_t)frame->dlc) != 0) {\n"
                       "        return %s_rx_range_fail(&port->cnt, &mb->st);\n    }\n" % (n, S))
            for s in ps:
                out.append("    if (!pssm_can_%s_%s_is_in_range(raw.%s)) {\n"
                           "        return %s_rx_range_fail(&port->cnt, &mb->st);\n    }\n"
                           % (n, s.name, s.name, S))
            for s in ps:
                if is_int_sig(s):
                    out.append("    mb->v.%s = raw.%s;\n" % (s.name, s.name))
                else:
                    out.append("    mb->v.%s = pssm_can_%s_%s_decode(raw.%s);\n" % (s.name, n, s.name, s.name))
            out.append("    return %s_rx_store(&port->cnt, &mb->st, %s, now_frame);\n}\n\n" % (S, R))
        # dispatch
        out.append("int %s_rx(%s_port_t *port, const hal_can_frame_t *frame, uint32_t now_frame)\n{\n"
                   % (P, P))
        out.append("    uint32_t row;\n    int rc = PSSM_CAN_RX_E_FOREIGN;\n\n")
        out.append("    if ((port == NULL) || (frame == NULL)) {\n        return PSSM_CAN_RX_E_INVAL;\n    }\n")
        out.append("    port->cnt.frames++;\n    port->cnt.last_row = -1;\n")
        out.append("    if ((frame->flags & HAL_CAN_FLAG_ERR) != 0u) {\n        port->cnt.error_frames++;\n"
                   "        return PSSM_CAN_RX_E_ERROR_FRAME;\n    }\n")
        out.append("    if ((frame->flags & HAL_CAN_FLAG_RTR) != 0u) {\n        port->cnt.rtr++;\n"
                   "        return PSSM_CAN_RX_E_RTR;\n    }\n")
        out.append("    row = %s_row_of(frame->id, (frame->flags & HAL_CAN_FLAG_EXT) != 0u);\n" % P)
        if not rx:
            out.append("    (void)now_frame;\n")
        out.append("    switch (row) {\n")
        for k, m in rx:
            out.append("    case %s_ROW_%s:\n        rc = %s_rx_%s(port, frame, now_frame);\n        break;\n"
                       % (U, m.name.upper(), P, lname(m)))
        out.append("    default:\n        port->cnt.foreign++;\n        return PSSM_CAN_RX_E_FOREIGN;\n    }\n")
        out.append("    port->cnt.last_row = (int32_t)row;\n    return rc;\n}\n\n")
        # status / fresh / tick / idle
        out.append("const pssm_can_rx_status_t *%s_status(const %s_port_t *port, uint32_t row)\n{\n" % (P, P))
        out.append("    const pssm_can_rx_status_t *st = NULL;\n\n")
        out.append("    if (port == NULL) {\n        return NULL;\n    }\n")
        if rx:
            out.append("    switch (row) {\n")
            for k, m in rx:
                out.append("    case %s_ROW_%s:\n        st = &port->mb.%s.st;\n        break;\n"
                           % (U, m.name.upper(), lname(m)))
            out.append("    default:\n        break;\n    }\n")
        else:
            out.append("    (void)row;\n")
        out.append("    return st;\n}\n\n")
        out.append("bool %s_fresh(const %s_port_t *port, uint32_t row, uint32_t now_frame)\n{\n" % (P, P))
        out.append("    const pssm_can_rx_status_t *st = %s_status(port, row);\n\n" % P)
        out.append("    if (st == NULL) {\n        return false;\n    }\n")
        out.append("    return pssm_can_rx_is_fresh(st, %s_msgs[row].rx_timeout_frames, now_frame);\n}\n\n" % P)
        out.append("void %s_tick(%s_port_t *port, uint32_t now_frame)\n{\n" % (P, P))
        out.append("    if (port == NULL) {\n        return;\n    }\n")
        out.append("    pssm_e2e_rx_tick(&port->e2e);\n")
        for k, m in rx:
            out.append("    port->mb.%s.st.fresh =\n        pssm_can_rx_is_fresh(&port->mb.%s.st, "
                       "PSSM_CAN_%s_RX_TIMEOUT_FRAMES, now_frame) ? 1u : 0u;\n"
                       % (lname(m), lname(m), m.name.upper()))
        if not rx:
            out.append("    (void)now_frame;\n")
        out.append("}\n\n")
        out.append("void %s_idle(%s_port_t *port)\n{\n" % (P, P))
        out.append("    if (port != NULL) {\n        pssm_e2e_rx_idle(&port->e2e);\n    }\n}\n\n")
        # schedule
        out.append("uint64_t %s_tx_due(uint32_t frame)\n{\n    uint64_t due = 0u;\n\n" % P)
        any_cyc = any((msg_attr(db, m, "PssmRateDiv") or 0) > 1 for _, m in tx)
        for k, m in tx:
            if msg_attr(db, m, "PssmRateDiv"):
                U2 = m.name.upper()
                if msg_attr(db, m, "PssmRateDiv") == 1:
                    out.append("    due |= UINT64_C(1) << %s_ROW_%s; /* every minor frame */\n" % (U, U2))
                else:
                    out.append("    if ((frame %% PSSM_CAN_%s_RATE_DIV) == PSSM_CAN_%s_PHASE) {\n"
                               "        due |= UINT64_C(1) << %s_ROW_%s;\n    }\n" % (U2, U2, U, U2))
        if not any_cyc:
            out.append("    (void)frame;\n")
        out.append("    return due;\n}\n\n")
        # builders
        for k, m in tx:
            n = lname(m)
            U2 = m.name.upper()
            e2e = bool(msg_attr(db, m, "PssmE2E"))
            out.append("int %s_tx_%s(%s_port_t *port, const pssm_can_%s_phys_t *v, hal_can_frame_t *out)\n{\n"
                       % (P, n, P, n))
            out.append("    struct pssm_can_%s_t raw;\n    int rc = 0;\n    int len;\n\n" % n)
            out.append("    if ((port == NULL) || (v == NULL) || (out == NULL)) {\n"
                       "        return -PSSM_CAN_EINVAL;\n    }\n")
            out.append("    (void)pssm_can_%s_init(&raw);\n" % n)
            for s in phys_sigs(db, m):
                if is_int_sig(s):
                    flo, fhi = s.field_range()
                    bits = s.ctype_bits()
                    if s.length < bits:
                        if s.signed:
                            out.append("    raw.%s = v->%s;\n    if (v->%s > %s) {\n        raw.%s = %s;\n"
                                       "    } else if (v->%s < %s) {\n        raw.%s = %s;\n    } else {\n"
                                       "        /* in the field */\n    }\n"
                                       % (s.name, s.name, s.name, c_int(fhi, s), s.name, c_int(fhi, s),
                                          s.name, c_int(flo, s), s.name, c_int(flo, s)))
                        else:
                            out.append("    raw.%s = (v->%s > %s) ? (%s)%s : v->%s;\n"
                                       % (s.name, s.name, c_int(fhi, s), s.ctype(), c_int(fhi, s), s.name))
                    else:
                        out.append("    raw.%s = v->%s;\n" % (s.name, s.name))
                else:
                    out.append("    raw.%s = pssm_can_%s_%s_encode(v->%s);\n" % (s.name, n, s.name, s.name))
            for s in phys_sigs(db, m):
                out.append("    if (!pssm_can_%s_%s_is_in_range(raw.%s)) {\n        rc = -PSSM_CAN_ERANGE;\n    }\n"
                           % (n, s.name, s.name))
            out.append("    (void)memset(out, 0, sizeof(*out));\n")
            out.append("    len = pssm_can_%s_pack(out->data, &raw, sizeof(out->data));\n" % n)
            out.append("    if (len < 0) {\n        return -PSSM_CAN_EINVAL;\n    }\n")
            if e2e:
                out.append("    if (pssm_e2e_protect(&port->e2e_tx[%s_ROW_%s], PSSM_CAN_%s_E2E_DATA_ID, out->data,\n"
                           "                         (size_t)len) != 0) {\n        return -PSSM_CAN_EINVAL;\n    }\n"
                           % (U, U2, U2))
            out.append("    out->id = PSSM_CAN_%s_FRAME_ID;\n    out->dlc = (uint8_t)len;\n" % U2)
            out.append("    out->flags = %s;\n" % ("HAL_CAN_FLAG_EXT" if m.extended else "0u"))
            out.append("    port->cnt.tx_frames++;\n")
            out.append("    if (rc != 0) {\n        port->cnt.tx_range++;\n    }\n    return rc;\n}\n\n")
    return "".join(out)


def emit_testtab(db, real_float):
    """Test-only table: per message and signal its DBC metadata and adapters to
    the generated functions, so one test can walk every signal."""
    out = [HEADER_NOTE % os.path.basename(db.path)]
    if real_float:
        out.append("#define PSSM_CAN_REAL_FLOAT 1\n")
    out.append("#include \"pssm_can_%s.h\"\n#include \"pssm_can_testtab.h\"\n\n" % db.stem)
    for m in db.messages:
        n = lname(m)
        for s in m.signals:
            t = s.ctype()
            f = "%s_%s" % (n, s.name)
            out.append("static void set_%s(void *m, int64_t raw)\n{\n"
                       "    ((struct pssm_can_%s_t *)m)->%s = (%s)raw;\n}\n\n" % (f, n, s.name, t))
            out.append("static int64_t get_%s(const void *m)\n{\n"
                       "    return (int64_t)((const struct pssm_can_%s_t *)m)->%s;\n}\n\n" % (f, n, s.name))
            out.append("static int64_t enc_%s(double v)\n{\n"
                       "    return (int64_t)pssm_can_%s_encode((pssm_can_real_t)v);\n}\n\n" % (f, f))
            out.append("static double dec_%s(int64_t raw)\n{\n"
                       "    return (double)pssm_can_%s_decode((%s)raw);\n}\n\n" % (f, f, t))
            out.append("static bool inr_%s(int64_t raw)\n{\n"
                       "    return pssm_can_%s_is_in_range((%s)raw);\n}\n\n" % (f, f, t))
        out.append("static int pack_%s(uint8_t *dst, const void *m, size_t size)\n{\n"
                   "    return pssm_can_%s_pack(dst, (const struct pssm_can_%s_t *)m, size);\n}\n\n" % (n, n, n))
        out.append("static int unpack_%s(void *m, const uint8_t *src, size_t size)\n{\n"
                   "    return pssm_can_%s_unpack((struct pssm_can_%s_t *)m, src, size);\n}\n\n" % (n, n, n))
        out.append("static int init_%s(void *m)\n{\n"
                   "    return pssm_can_%s_init((struct pssm_can_%s_t *)m);\n}\n\n" % (n, n, n))
        out.append("static const pssm_can_test_sig_t sigs_%s[] = {\n" % n)
        for s in m.signals:
            f = "%s_%s" % (n, s.name)
            rlo, rhi = s.raw_range()
            out.append("    {\"%s\", %du, %du, %du, %du, INT64_C(%d), INT64_C(%d), %s, %s, %s, %s, "
                       "set_%s, get_%s, enc_%s, dec_%s, inr_%s},\n"
                       % (s.name, s.start, s.length, 1 if s.little_endian else 0, 1 if s.signed else 0,
                          rlo, rhi, repr(float(s.factor)), repr(float(s.offset)),
                          repr(float(s.minimum)), repr(float(s.maximum)), f, f, f, f, f))
        out.append("};\n\n")
    out.append("const pssm_can_test_msg_t pssm_can_test_%s_msgs[] = {\n" % db.stem)
    for m in db.messages:
        n = lname(m)
        out.append("    {\"%s\", PSSM_CAN_%s_FRAME_ID, PSSM_CAN_%s_LENGTH, sizeof(struct pssm_can_%s_t), "
                   "PSSM_CAN_%s_E2E, %du, pack_%s, unpack_%s, init_%s, sigs_%s, %du},\n"
                   % (m.name, m.name.upper(), m.name.upper(), n, m.name.upper(),
                      msg_attr(db, m, "PssmE2EDataId") or 0, n, n, n, n, len(m.signals)))
    out.append("};\n\nconst size_t pssm_can_test_%s_msg_count = %du;\n" % (db.stem, len(db.messages)))
    return "".join(out)


def emit_testtab_header(dbs):
    out = ["/* Generated by can_dbc/dbcgen.py: do not edit.  Test-only signal tables. */\n"]
    out.append("#ifndef PSSM_CAN_TESTTAB_H\n#define PSSM_CAN_TESTTAB_H\n\n")
    out.append("#include <stdbool.h>\n#include <stddef.h>\n#include <stdint.h>\n\n")
    out.append("typedef struct {\n    const char *name;\n    uint8_t start;\n    uint8_t length;\n"
               "    uint8_t little_endian;\n    uint8_t is_signed;\n    int64_t raw_min;\n"
               "    int64_t raw_max;\n    double factor;\n    double offset;\n    double min;\n"
               "    double max;\n    void (*set)(void *msg, int64_t raw);\n"
               "    int64_t (*get)(const void *msg);\n    int64_t (*encode)(double phys);\n"
               "    double (*decode)(int64_t raw);\n    bool (*is_in_range)(int64_t raw);\n"
               "} pssm_can_test_sig_t;\n\n")
    out.append("typedef struct {\n    const char *name;\n    uint32_t id;\n    uint8_t length;\n"
               "    size_t struct_size;\n    int e2e;\n    uint16_t e2e_data_id;\n"
               "    int (*pack)(uint8_t *dst, const void *msg, size_t size);\n"
               "    int (*unpack)(void *msg, const uint8_t *src, size_t size);\n"
               "    int (*init)(void *msg);\n    const pssm_can_test_sig_t *sigs;\n"
               "    size_t n_sigs;\n} pssm_can_test_msg_t;\n\n")
    for db in dbs:
        out.append("extern const pssm_can_test_msg_t pssm_can_test_%s_msgs[];\n" % db.stem)
        out.append("extern const size_t pssm_can_test_%s_msg_count;\n" % db.stem)
    out.append("\n#endif /* PSSM_CAN_TESTTAB_H */\n")
    return "".join(out)


# ---------------------------------------------------------------------------
# Markdown and bus load
# ---------------------------------------------------------------------------


def md_escape(t):
    return t.replace("|", "\\|")


def emit_markdown(dbs):
    out = ["<!-- Generated by `can_dbc/dbcgen.py markdown` from the DBC files: do not edit. -->\n\n"]
    out.append("PSSM_CAN_DBC_HASH = `0x%08X`\n\n" % combined_hash(dbs))
    for db in dbs:
        out.append("## Bus `%s` (%s)\n\n" % (db.stem, os.path.basename(db.path)))
        if db.comment:
            out.append("%s\n\n" % db.comment)
        out.append("| node | role |\n| --- | --- |\n")
        for nd in db.nodes:
            out.append("| %s | %s |\n" % (nd, md_escape(db.node_comments.get(nd, ""))))
        out.append("\n| message | id | bytes | sender | receivers | rate | div | phase | "
                   "rx timeout (frames) | E2E data id |\n")
        out.append("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
        for m in db.messages:
            div = msg_attr(db, m, "PssmRateDiv")
            rate = ("%.4g Hz" % float(rate_hz(db, m))) if div else (
                "event (min %d ms)" % msg_attr(db, m, "GenMsgCycleTime"))
            e2e = str(msg_attr(db, m, "PssmE2EDataId")) if msg_attr(db, m, "PssmE2E") else "-"
            out.append("| %s | 0x%03X | %d | %s | %s | %s | %d | %d | %d | %s |\n"
                       % (m.name, m.frame_id, m.length, m.sender, " ".join(m.receivers()),
                          rate, div, msg_attr(db, m, "PssmPhase") or 0, rx_timeout(db, m), e2e))
        out.append("\n")
        for m in db.messages:
            out.append("### %s (0x%03X)\n\n%s\n\n" % (m.name, m.frame_id, md_escape(m.comment)))
            out.append("| signal | bits | type | factor | offset | min | max | unit | "
                       "values / description |\n")
            out.append("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
            for s in m.signals:
                typ = "%s %s" % ("Intel" if s.little_endian else "Motorola",
                                 "signed" if s.signed else "unsigned")
                desc = md_escape(s.comment)
                if s.choices:
                    desc += (" " if desc else "") + ", ".join("%d=%s" % (v, c) for v, c in s.choices)
                out.append("| %s | %d\\|%d | %s | %s | %s | %s | %s | %s | %s |\n"
                           % (s.name, s.start, s.length, typ, s.factor_text, s.offset_text,
                              s.min_text, s.max_text, md_escape(s.unit), desc))
            out.append("\n")
    out.append(busload_report(dbs)[0])
    return "".join(out)


def busload_report(dbs, limit=40.0):
    out = ["## Bus load (classic CAN %d kbit/s, worst-case bit stuffing)\n\n" % (BITRATE // 1000)]
    out.append("Frame length in bits, worst case: 8n + 47 + floor((34 + 8n - 1)/4) for an\n"
               "11-bit identifier (n data bytes; Davis et al. 2007).  Event messages are\n"
               "counted at their minimum interval (GenMsgCycleTime).\n\n")
    out.append("| bus | messages | bits/s | load | limit |\n| --- | --- | --- | --- | --- |\n")
    over = []
    for db in dbs:
        bps = Fraction(0)
        for m in db.messages:
            bps += worst_case_bits(m.length, m.extended) * rate_hz(db, m)
        load = 100 * bps / BITRATE
        out.append("| %s | %d | %.0f | %.2f %% | %.0f %% |\n"
                   % (db.stem, len(db.messages), float(bps), float(load), limit))
        if load > limit:
            over.append("%s: error: bus %s load %.2f %% above %.0f %%"
                        % (db.path, db.stem, float(load), limit))
    out.append("\n")
    return "".join(out), over


# ---------------------------------------------------------------------------
# candump log decoder (pure Python, independent of the generated C)
# ---------------------------------------------------------------------------


def extract_raw(sig, data, order=None):
    """Raw value of SIG from frame bytes DATA, bit by bit from the DBC rule.
    ORDER: the bit order of raw_order(SIG), when the caller has it."""
    if order is None:
        order = raw_order(sig)
    v = 0
    for i, pos in enumerate(order):
        if data[pos // 8] >> (pos % 8) & 1:
            v |= 1 << i
    if sig.signed and v >> (sig.length - 1) & 1:
        v -= 1 << sig.length
    return v


def raw_order(sig):
    """Frame bit positions of SIG's raw value, least significant first."""
    bits = sig.bit_positions()  # Intel: LSB first; Motorola: MSB first
    return bits if sig.little_endian else list(reversed(bits))


def _crc8_1d_table():
    tab = []
    for b in range(256):
        crc = b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
        tab.append(crc)
    return tab


_CRC8_1D = _crc8_1d_table()


def e2e_crc(data, data_id):
    """CRC-8 polynomial 0x1D, start 0xFF, final XOR 0xFF over the data id
    (low, high byte) and the payload after the CRC byte (a byte-wise table
    of the bit-wise definition)."""
    crc = 0xFF
    for b in [data_id & 0xFF, data_id >> 8] + list(data[1:]):
        crc = _CRC8_1D[crc ^ b]
    return crc ^ 0xFF


def decode_log(lines, buses, out):
    """Decode candump lines "(t) iface id#data" with BUSES {iface: Database};
    write CSV rows time_s,iface,message,signal,raw,physical,check where check
    is ok / crc_error / wrong_length / unknown_id.  Returns the row count."""
    rows = 0
    out.write("time_s,iface,message,signal,raw,physical,check\n")
    # Per database: the message of each (id, extended) (the last one of the
    # DBC, as a scan would find), and per signal its bit order and the text
    # of each physical value met so far (exact Fraction arithmetic, rounded
    # once: the same text as computing it afresh, much faster on a long log).
    index = {}
    for db in set(buses.values()):
        by_id = {}
        for cand in db.messages:
            e2e_id = msg_attr(db, cand, "PssmE2EDataId") if msg_attr(db, cand, "PssmE2E") else None
            by_id[(cand.frame_id, cand.extended)] = (
                cand, e2e_id, [(sg, raw_order(sg), {}) for sg in cand.signals])
        index[id(db)] = by_id
    line_re = re.compile(r"^\((\d+\.\d+)\)\s+(\S+)\s+([0-9A-Fa-f]+)#([0-9A-Fa-f]*)$")
    for lineno, line in enumerate(lines, 1):
        line = line.strip()
        if not line:
            continue
        m = line_re.match(line)
        if not m:
            raise DbcError("log:%d: error: not a candump line: %s" % (lineno, line))
        t, iface, fid_hex, hexdata = m.groups()
        if iface not in buses:
            continue
        db = buses[iface]
        fid = int(fid_hex, 16)
        ext = len(fid_hex) == 8
        hit = index[id(db)].get((fid, ext))
        data = bytes.fromhex(hexdata)
        if hit is None:
            out.write("%s,%s,0x%X,,,,unknown_id\n" % (t, iface, fid))
            rows += 1
            continue
        msg, e2e_id, sigs = hit
        if len(data) != msg.length:
            out.write("%s,%s,%s,,,,wrong_length\n" % (t, iface, msg.name))
            rows += 1
            continue
        check = "ok"
        if e2e_id is not None and data[0] != e2e_crc(data, e2e_id):
            check = "crc_error"
        for sg, order, texts in sigs:
            raw = extract_raw(sg, data, order)
            text = texts.get(raw)
            if text is None:
                text = "%d,%.17g" % (raw, float(raw * sg.factor + sg.offset))
                texts[raw] = text
            out.write("%s,%s,%s,%s,%s,%s\n" % (t, iface, msg.name, sg.name, text, check))
            rows += 1
    return rows


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------


def main(argv):
    if len(argv) >= 2 and argv[1] == "decode":
        # dbcgen.py decode LOG iface=file.dbc ...   (CSV on stdout)
        if len(argv) < 4 or any("=" not in a for a in argv[3:]):
            sys.stderr.write("usage: dbcgen.py decode LOG iface=file.dbc ...\n")
            return 2
        try:
            pairs = [a.split("=", 1) for a in argv[3:]]
            # One DBC may serve several interfaces (both engine I/O buses):
            # each file is loaded once.
            paths = []
            for _, p in pairs:
                if p not in paths:
                    paths.append(p)
            by_path = dict(zip(paths, load(paths)))
            buses = {iface: by_path[p] for iface, p in pairs}
            with open(argv[2], encoding="ascii", errors="replace") as f:
                decode_log(f, buses, sys.stdout)
        except OSError as e:
            sys.stderr.write("%s: error: %s\n" % (argv[2], e.strerror))
            return 2
        except DbcError as e:
            sys.stderr.write(str(e) + "\n")
            return 2
        return 0
    if len(argv) < 2 or argv[1] not in ("gen", "check", "markdown", "busload"):
        sys.stderr.write(__doc__)
        return 2
    mode = argv[1]
    args = argv[2:]
    out_dir = None
    limit = 40.0
    paths = []
    k = 0
    while k < len(args):
        if args[k] == "--out" and k + 1 < len(args):
            out_dir = args[k + 1]
            k += 2
        elif args[k] == "--limit" and k + 1 < len(args):
            limit = float(args[k + 1])
            k += 2
        else:
            paths.append(args[k])
            k += 1
    if not paths:
        sys.stderr.write("dbcgen: no DBC file given\n")
        return 2
    try:
        dbs = load(paths)
        if mode == "gen":
            dbs = sorted(dbs, key=lambda d: d.stem)
            if not out_dir:
                sys.stderr.write("dbcgen: gen needs --out DIR\n")
                return 2
            files = {os.path.join(out_dir, "pssm_can_common.h"): emit_common(dbs)}
            for db in dbs:
                files[os.path.join(out_dir, "pssm_can_%s.h" % db.stem)] = emit_header(db, dbs)
                files[os.path.join(out_dir, "fw", "pssm_can_%s.c" % db.stem)] = emit_source(db, True)
                files[os.path.join(out_dir, "rig", "pssm_can_%s.c" % db.stem)] = emit_source(db, False)
                files[os.path.join(out_dir, "test", "fw", "pssm_can_%s_testtab.c" % db.stem)] = emit_testtab(db, True)
                files[os.path.join(out_dir, "test", "rig", "pssm_can_%s_testtab.c" % db.stem)] = emit_testtab(db, False)
            files[os.path.join(out_dir, "test", "pssm_can_testtab.h")] = emit_testtab_header(dbs)
            for path in sorted(files):
                write_if_changed(path, files[path])
        elif mode == "markdown":
            sys.stdout.write(emit_markdown(dbs))
        elif mode == "busload":
            text, over = busload_report(dbs, limit)
            sys.stdout.write(text)
            if over:
                sys.stderr.write("\n".join(over) + "\n")
                return 1
    except DbcError as e:
        sys.stderr.write(str(e) + "\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
