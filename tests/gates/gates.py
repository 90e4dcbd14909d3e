#!/usr/bin/python3
"""PSSM quality gates: `make check`, `make format`, `make coverage`.

Run from the top of a PSSM tree (the Makefile does):

    gates.py check            every gate below, one summary line each
    gates.py format           clang-format -i every tracked C file
    gates.py format-check     clang-format 14 check
    gates.py build            build every board (host: all + unit-test)
    gates.py cppcheck         plain cppcheck warnings/style on all project C
    gates.py misra            cppcheck MISRA C:2012 addon on app/ and hal/
    gates.py tidy             clang-tidy, curated checks (tests/gates/clang-tidy.yaml)
    gates.py analyzer         gcc -fanalyzer -Werror on firmware sources
    gates.py stack            worst call path stack against BOARD_STACK_BUDGET_BYTES
    gates.py borders          architecture borders (includes, allocator, image symbols,
                              payload bytes, external symbol prefixes)
    gates.py coverage         --coverage build, unit (+ rig) tests, gcovr branch coverage
    gates.py libc-stack       measure glibc's stack use (for tests/gates/stack_extern.txt)

The gates discover files (git ls-files, the compile commands that make would
run), so new parts are checked as they land.  Files under
tests/gates/fixtures/ (planted violations) are never checked.  Every finding
is printed as "file:line: gate: message"; a gate that fails ends with
"FAIL <gate>: ...".  Python standard library only.
"""

import concurrent.futures
import fnmatch
import json
import os
import re
import shlex
import shutil
import struct
import subprocess
import sys
import tempfile
import time

sys.setrecursionlimit(20000)  # the stack gate walks call chains recursively

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.getcwd()
BUILD = os.environ.get("BUILD", "build")
if os.path.isabs(BUILD) and not os.path.relpath(BUILD, ROOT).startswith(".."):
    BUILD = os.path.relpath(BUILD, ROOT)
BUILD = os.path.normpath(BUILD)
JOBS = int(os.environ.get("JOBS", "2"))
CC = os.environ.get("CC", "gcc")
CLANG_FORMAT = os.environ.get("CLANG_FORMAT", "clang-format")
CLANG_TIDY = os.environ.get("CLANG_TIDY", "clang-tidy")
CPPCHECK = os.environ.get("CPPCHECK", "cppcheck")
EXCLUDE = ("tests/gates/fixtures/",)
CHECK_DIR = os.path.join(BUILD, "check")

# Firmware = the DECU image's sources: app/, hal/ and the generated CAN code.
GEN_RE = re.compile(r"(^|/)gen/")


GEN_KEY = re.compile(r"^.*?/gen/")
# Generated code that is not firmware: the rig's codecs and test tables.
GEN_NOT_FW = re.compile(r"/gen/(.*/)?(rig|test|fixture)/")


def is_gen(path):
    return path.startswith(BUILD + "/") and GEN_RE.search(path) is not None


def is_fw(path):
    """app/, hal/, the generated firmware codecs and the E2E helper in can_dbc/."""
    if is_gen(path):
        return GEN_NOT_FW.search(path) is None
    return (path.startswith("app/") or path.startswith("hal/")
            or (path.startswith("can_dbc/") and path.endswith((".c", ".h"))))


def excluded(path):
    return any(path.startswith(e) for e in EXCLUDE)


def say(msg=""):
    print(msg, flush=True)


# Sub-makes get their BOARD/BUILD on the command line, not from the make
# that runs `make check` (its MAKEFLAGS would carry BOARD=..., -n, jobserver).
CLEAN_ENV = {k: v for k, v in os.environ.items()
             if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "BOARD", "SAN")}


def run(cmd, **kw):
    kw.setdefault("env", CLEAN_ENV)
    kw.setdefault("stdout", subprocess.PIPE)
    kw.setdefault("stderr", subprocess.STDOUT)
    kw.setdefault("universal_newlines", True)
    try:
        return subprocess.run(cmd, cwd=ROOT, **kw)
    except FileNotFoundError:
        msg = "error: %s is not installed (see .ci/setup-deps)" % cmd[0]
        return subprocess.CompletedProcess(cmd, 127, msg, msg)


def rel(path):
    p = os.path.normpath(path)
    if os.path.isabs(p):
        r = os.path.relpath(p, ROOT)
        if not r.startswith(".."):
            return r
    return p


# ---------------------------------------------------------------------------
# Discovery
# ---------------------------------------------------------------------------
def tracked_c():
    """Tracked C sources and headers (git ls-files; a walk outside git)."""
    files = []
    r = run(["git", "ls-files", "-z", "--", "*.c", "*.h"], stderr=subprocess.DEVNULL)
    if r.returncode == 0:
        files = [f for f in r.stdout.split("\0") if f]
    else:
        for d, subdirs, names in os.walk(ROOT):
            rd = os.path.relpath(d, ROOT)
            subdirs[:] = [s for s in subdirs if not s.startswith(".")
                          and os.path.join(rd, s) not in (BUILD, "out", "./" + BUILD)]
            for n in names:
                if n.endswith((".c", ".h")):
                    files.append(os.path.normpath(os.path.join(rd, n)))
    return sorted(f for f in files if not excluded(f) and os.path.isfile(os.path.join(ROOT, f)))


def boards():
    """Every board (boards/*/board.mk), or those named in GATES_BOARDS."""
    d = os.path.join(ROOT, "boards")
    have = sorted(b for b in os.listdir(d) if os.path.isfile(os.path.join(d, b, "board.mk")))
    want = os.environ.get("GATES_BOARDS", "").split()
    return [b for b in have if b in want] if want else have


def board_targets(board):
    return ["all", "unit-test"] if board == "host" else ["all"]


def make_var(board, var):
    r = run(["make", "-s", "BOARD=" + board, "BUILD=" + BUILD, "print-" + var],
            stderr=subprocess.DEVNULL)
    return r.stdout.strip()


def board_out(board):
    return os.path.join(BUILD, board)


def compile_commands():
    """The compile commands make would run for every board (make -nB), one
    entry per source file (first board wins: the image boards come first)."""
    order = [b for b in boards() if b != "host"] + (["host"] if "host" in boards() else [])
    seen = {}
    for b in order:
        r = run(["make", "-nB", "BOARD=" + b, "BUILD=" + BUILD] + board_targets(b),
                stderr=subprocess.DEVNULL)
        for line in r.stdout.splitlines():
            line = line.strip()
            if not line.startswith(CC + " ") or " -c " not in line:
                continue
            try:
                argv = shlex.split(line)
            except ValueError:
                continue
            srcs = [a for a in argv if a.endswith(".c")]
            if not srcs or "-o" not in argv:
                continue
            src = rel(srcs[-1])
            # Generated code is the same for every board: check it once.
            key = GEN_KEY.sub("<gen>/", src) if is_gen(src) else src
            if key in seen or excluded(src):
                continue
            seen[key] = {"directory": ROOT, "file": src, "arguments": argv,
                         "output": argv[argv.index("-o") + 1], "board": b}
    return [seen[k] for k in sorted(seen)]


def write_db(entries, path, transform=None):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    out = []
    for e in entries:
        args = transform(e["arguments"]) if transform else e["arguments"]
        # "command" rather than "arguments": cppcheck 2.10 mis-reads quoted
        # -D values (-DDIR="x") from an arguments array.
        out.append({"directory": e["directory"], "file": e["file"],
                    "command": " ".join(shlex.quote(a) for a in args)})
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
    return path


def read_table(name, ncols):
    """A machine-readable list in tests/gates/: '#' comments, NCOLS
    whitespace-separated fields, then a reason (required)."""
    rows = []
    path = os.path.join(HERE, name)
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split(None, ncols)
            if len(parts) < ncols + 1 or not parts[ncols].strip():
                raise SystemExit("%s:%d: needs %d fields and a reason" % (rel(path), n, ncols))
            rows.append(parts[:ncols] + [parts[ncols].strip(), n])
    return rows


def globs_match(globs, path):
    return any(fnmatch.fnmatch(path, g) for g in globs.split(","))


# ---------------------------------------------------------------------------
# Gates. Each returns a list of finding strings (empty = pass) and may print.
# ---------------------------------------------------------------------------
def gate_format_check():
    files = [f for f in tracked_c()]
    if not files:
        return []
    r = run([CLANG_FORMAT, "--version"])
    if " 14." not in r.stdout:
        say("format: warning: the style is pinned for clang-format 14, found: " + r.stdout.strip())
    r = run([CLANG_FORMAT, "--dry-run", "--Werror", "--style=file"] + files)
    bad = {}
    for line in r.stdout.splitlines():
        m = re.match(r"^(.+?):(\d+):\d+: (?:error|warning): code should be clang-formatted", line)
        if m:
            bad.setdefault(rel(m.group(1)), m.group(2))
    if r.returncode != 0 and not bad:
        return ["format: clang-format failed: " + r.stdout.strip()[:500]]
    return ["%s:%s: format: not clang-formatted (run `make format`)" % (f, l)
            for f, l in sorted(bad.items())]


def cmd_format():
    files = tracked_c()
    r = run([CLANG_FORMAT, "-i", "--style=file"] + files)
    sys.stdout.write(r.stdout)
    say("format: %d files formatted with %s" % (len(files), CLANG_FORMAT))
    return r.returncode


def gate_build():
    os.makedirs(CHECK_DIR, exist_ok=True)
    found = []
    for b in boards():
        cmd = ["make", "-j%d" % JOBS, "BOARD=" + b, "BUILD=" + BUILD] + board_targets(b)
        r = run(cmd)
        log = os.path.join(CHECK_DIR, "make-%s.log" % b)
        with open(log, "w") as f:
            f.write(r.stdout)
        if r.returncode != 0:
            say("\n".join(r.stdout.splitlines()[-30:]))
            found.append("build: `%s` failed (log %s)" % (" ".join(cmd), log))
    return found


TEMPLATE = "{file}:{line}:{column}: {severity}: {id}: {message}"
CPPCHECK_RE = re.compile(r"^(.+?):(\d+):(\d+): (\w+): ([\w.\-]+): (.*)$")


def cppcheck(entries, extra, tag):
    if not entries:
        return []
    db = write_db(entries, os.path.join(CHECK_DIR, tag, "compile_commands.json"))
    # The build dir keeps cppcheck's dump and ctu-info files (the addon would
    # otherwise write them beside the sources) and caches unchanged files.
    cache = os.path.join(CHECK_DIR, tag, "cppcheck-build")
    os.makedirs(cache, exist_ok=True)
    cmd = [CPPCHECK, "--project=" + db, "--cppcheck-build-dir=" + cache,
           "--std=c11", "--library=posix", "--quiet",
           "-j%d" % JOBS, "--template=" + TEMPLATE,
           "--suppress=missingIncludeSystem", "--suppress=missingInclude",
           "--suppress=unmatchedSuppression", "--suppress=checkersReport"] + extra
    r = run(cmd)
    out = []
    for line in r.stdout.splitlines():
        m = CPPCHECK_RE.match(line)
        if m:
            out.append((rel(m.group(1)), int(m.group(2)), m.group(5), m.group(6), m.group(4)))
        elif "error" in line.lower() and "cppcheck" in line.lower():
            out.append(("-", 0, "cppcheckError", line, "error"))
    return sorted(set(out))


def project_entries(db):
    return [e for e in db if not excluded(e["file"])]


def gate_cppcheck(db):
    supp = read_table("cppcheck_suppressions.txt", 2)
    enable = ["--enable=warning,style,performance,portability"]
    res = cppcheck(project_entries(db), enable, "cppcheck")
    # Tracked C files no board builds (tools, probes): checked on their own.
    built = {e["file"] for e in db}
    loose = [f for f in tracked_c() if f.endswith(".c") and f not in built]
    if loose:
        entries = [{"directory": ROOT, "file": f,
                    "arguments": [CC, "-std=c11", "-D_DEFAULT_SOURCE", "-Ihal/include",
                                  "-I" + os.path.dirname(f), "-c", f]} for f in loose]
        res = sorted(set(res) | set(cppcheck(entries, enable, "cppcheck-loose")))
        say("cppcheck: %d built files, %d files no board builds: %s" %
            (len(built), len(loose), " ".join(loose[:6]) + (" ..." if len(loose) > 6 else "")))
    out, used = [], set()
    for f, l, i, msg, sev in res:
        if f.startswith("/usr/") or excluded(f):
            continue
        hit = next((x for x in supp if x[0] == i and globs_match(x[1], f)), None)
        if hit:
            used.add(hit[3])
        else:
            out.append("%s:%d: cppcheck: %s: %s [%s]" % (f, l, sev, msg, i))
    for x in supp:
        if x[3] not in used:
            say("cppcheck: note: tests/gates/cppcheck_suppressions.txt:%d (%s %s) matched "
                "nothing: remove it" % (x[3], x[0], x[1]))
    return out


def misra_deviations():
    rows = read_table("misra_deviations.txt", 2)
    docs = ""
    p = os.path.join(ROOT, "docs", "contributing.md")
    if os.path.isfile(p):
        with open(p) as f:
            docs = f.read()
    problems = []
    for rule, globs, reason, n in rows:
        rule = rule.split("@")[0]
        if not re.match(r"^\d+\.\d+$", rule):
            problems.append("tests/gates/misra_deviations.txt:%d: misra: bad rule '%s'" % (n, rule))
        elif docs and ("Rule %s " % rule) not in docs and ("Rule %s|" % rule) not in docs:
            problems.append("tests/gates/misra_deviations.txt:%d: misra: deviation of Rule %s "
                            "is not documented in docs/contributing.md" % (n, rule))
    return rows, problems


# MISRA scope: app/ and hal/ (hal/tools/ included: the HAL's own programs).
MISRA_DIRS = ("app/", "hal/")
MISRA_EXCLUDE = ()


def misra_scope(path):
    return path.startswith(MISRA_DIRS) and not (MISRA_EXCLUDE and path.startswith(MISRA_EXCLUDE))


_lines = {}


def source_line(path, line):
    if path not in _lines:
        try:
            with open(os.path.join(ROOT, path), errors="replace") as fh:
                _lines[path] = fh.read().splitlines()
        except OSError:
            _lines[path] = []
    src = _lines[path]
    return src[line - 1] if 0 < line <= len(src) else ""


def deviation_applies(dev, rule, path, line):
    """dev[0] is 'N.M' or 'N.M@fn1,fn2' (only findings on a line calling
    one of those functions); dev[1] the file globs."""
    drule, _, fns = dev[0].partition("@")
    if drule != rule or not globs_match(dev[1], path):
        return False
    if not fns:
        return True
    text = source_line(path, line)
    return any(re.search(r"\b%s\s*\(" % re.escape(fn), text) for fn in fns.split(","))


def gate_misra(db):
    rows, problems = misra_deviations()
    fw = [e for e in project_entries(db) if misra_scope(e["file"])]
    if not fw:
        say("misra: no app/ or hal/ sources yet")
        return problems
    res = cppcheck(fw, ["--addon=misra"], "misra")
    used = {}
    found = list(problems)
    for f, l, i, msg, sev in res:
        if not misra_scope(f):
            continue  # MISRA is applied to the firmware folders only
        m = re.match(r"misra-c2012-(\d+\.\d+)$", i)
        if not m:
            if i.startswith("misra"):
                found.append("%s:%d: misra: %s [%s]" % (f, l, msg, i))
            continue  # core cppcheck findings belong to the cppcheck gate
        rule = m.group(1)
        dev = next((d for d in rows if deviation_applies(d, rule, f, l)), None)
        if dev:
            used[dev[3]] = used.get(dev[3], 0) + 1
        else:
            found.append("%s:%d: misra: violation of MISRA C:2012 Rule %s (not in "
                         "tests/gates/misra_deviations.txt) [%s]" % (f, l, rule, i))
    say("misra: %d files, %d deviated findings under %d recorded deviations" %
        (len(fw), sum(used.values()), len(rows)))
    by_rule = {}
    for f in found:
        m = re.search(r"Rule (\d+\.\d+) \(not in", f)
        if m:
            by_rule[m.group(1)] = by_rule.get(m.group(1), 0) + 1
    if by_rule:
        say("misra: open findings by rule: " + ", ".join(
            "%s x%d" % (r, n) for r, n in sorted(by_rule.items(), key=lambda x: (-x[1], x[0]))))
    return found


# gcc-only options clang does not take (the database is made from gcc lines).
GCC_ONLY = re.compile(r"^(-fstack-usage|-fcallgraph-info.*|-fanalyzer|-fno-sanitize-recover.*|"
                      r"-Werror.*|-W.*|-MMD|-MP|--coverage|-fprofile.*|-ftest-coverage)$")


def clang_args(argv):
    return [a for a in argv if not GCC_ONLY.match(a)]


TIDY_RE = re.compile(r"^(.+?):(\d+):(\d+): (warning|error): (.*?) \[([\w.,\-]+)\]$")


def gate_tidy(db):
    entries = [e for e in project_entries(db)]
    if not entries:
        return []
    dbdir = os.path.join(CHECK_DIR, "tidy")
    write_db(entries, os.path.join(dbdir, "compile_commands.json"), clang_args)
    cfg = os.path.join(HERE, "clang-tidy.yaml")

    def one(e):
        r = run([CLANG_TIDY, "--quiet", "--config-file=" + cfg, "-p", dbdir, e["file"]],
                stderr=subprocess.STDOUT)
        return e["file"], r.returncode, r.stdout

    found = set()
    with concurrent.futures.ThreadPoolExecutor(JOBS) as ex:
        for src, rc, out in ex.map(one, entries):
            hits = 0
            for line in out.splitlines():
                m = TIDY_RE.match(line)
                if m:
                    f = rel(m.group(1))
                    if f.startswith("/usr/") or excluded(f):
                        continue
                    hits += 1
                    found.add("%s:%s: tidy: %s [%s]" % (f, m.group(2), m.group(5), m.group(6)))
            if rc != 0 and hits == 0:
                found.add("%s:0: tidy: clang-tidy failed: %s" % (src, out.strip()[-400:]))
    say("tidy: %d files" % len(entries))
    return sorted(found)


def gate_analyzer(db):
    fw = [e for e in project_entries(db) if is_fw(e["file"])]
    if not fw:
        say("analyzer: no firmware sources yet")
        return []
    tmp = tempfile.mkdtemp(prefix="pssm-analyzer-")

    def one(item):
        i, e = item
        argv = list(e["arguments"])
        o = argv.index("-o")
        argv[o + 1] = os.path.join(tmp, "%d.o" % i)
        argv = [a for a in argv if a not in ("-MMD", "-MP")] + ["-fanalyzer", "-Werror"]
        r = run(argv)
        return e["file"], r.returncode, r.stdout

    found = []
    try:
        with concurrent.futures.ThreadPoolExecutor(JOBS) as ex:
            for src, rc, out in ex.map(one, enumerate(fw)):
                msgs = [l for l in out.splitlines()
                        if re.match(r"^.+?:\d+:\d+: (warning|error): ", l)]
                for l in msgs:
                    found.append("analyzer: " + l)
                if rc != 0 and not msgs:
                    found.append("%s:0: analyzer: gcc -fanalyzer failed: %s" % (src, out[-400:]))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    say("analyzer: %d firmware sources" % len(fw))
    return found


# ---------------------------------------------------------------------------
# Stack budget
# ---------------------------------------------------------------------------
CI_NODE = re.compile(r'^node: \{ title: "([^"]+)" label: "([^"]*)"(.*)\}$')
CI_EDGE = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
SU_LABEL = re.compile(r"^(.*?)\\n(.*?)\\n(\d+) bytes \(([a-z,]+)\)")


def read_ci(path):
    """One -fcallgraph-info=su file -> (source, defined, edges)."""
    src = None
    defined = {}  # title -> (name, loc, bytes, qualifier)
    edges = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("graph: { title:"):
                src = line.split('"')[1]
                continue
            m = CI_NODE.match(line)
            if m:
                lm = SU_LABEL.match(m.group(2))
                if lm:
                    defined[m.group(1)] = (lm.group(1), lm.group(2), int(lm.group(3)), lm.group(4))
                continue
            m = CI_EDGE.match(line)
            if m:
                edges.append((m.group(1), m.group(2)))
    return src, defined, edges


def elf_sections(data):
    """Minimal ELF64 little-endian reader: [(name, type, flags, offset, size,
    link, info, entsize)]."""
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        return []
    shoff = struct.unpack_from("<Q", data, 0x28)[0]
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    raw = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
    strtab_off = raw[shstrndx][4]

    def name(off):
        end = data.index(b"\0", strtab_off + off)
        return data[strtab_off + off:end].decode()
    return [(name(h[0]), h[1], h[2], h[4], h[5], h[6], h[7], h[9]) for h in raw]


def address_taken(obj, src, defined_titles):
    """Functions whose address the object takes, as call-graph titles
    (static functions are 'src:name').  From the object's relocations: a
    reference to a function's entry that is not the operand of a call or
    jump instruction (e8/e9/0f 8x rel32) takes its address; unwind and
    debug sections are ignored."""
    with open(obj, "rb") as f:
        data = f.read()
    secs = elf_sections(data)
    if not secs:
        return set()
    symtab = next((x for x in secs if x[1] == 2), None)  # SHT_SYMTAB
    if symtab is None:
        return set()
    strs = secs[symtab[5]]
    syms = []
    for i in range(symtab[4] // 24):
        st_name, st_info, _, st_shndx, st_value, st_size = struct.unpack_from(
            "<IBBHQQ", data, symtab[3] + i * 24)
        end = data.index(b"\0", strs[3] + st_name)
        nm_ = data[strs[3] + st_name:end].decode(errors="replace")
        syms.append((nm_, st_info & 0xF, st_info >> 4, st_shndx, st_value, st_size))
    funcs_at = {}  # (section index, value) -> (name, local)
    for nm_, typ, bind, shndx, value, size in syms:
        if typ == 2 and shndx not in (0, 0xFFF1, 0xFFF2):  # STT_FUNC, defined
            funcs_at[(shndx, value)] = (nm_, bind == 0)
    taken = set()
    for rsec in secs:
        if rsec[1] != 4 or rsec[6] >= len(secs):  # SHT_RELA
            continue
        target = secs[rsec[6]]
        if re.match(r"^\.(eh_frame|debug|note|comment)", target[0]):
            continue
        code = bool(target[2] & 0x4)  # SHF_EXECINSTR
        for j in range(rsec[4] // 24):
            r_off, r_info, r_add = struct.unpack_from("<QQq", data, rsec[3] + j * 24)
            sym = syms[r_info >> 32]
            rtype = r_info & 0xFFFFFFFF
            if code and rtype in (2, 4) and r_off >= 1:  # R_X86_64_PC32, PLT32
                at = target[3] + r_off
                op1, op2 = data[at - 1], data[at - 2] if r_off >= 2 else 0
                if op1 in (0xE8, 0xE9) or (op2 == 0x0F and 0x80 <= op1 <= 0x8F):
                    continue  # a call, tail call or conditional tail call
            name = None
            if sym[1] == 3:  # STT_SECTION: section-relative, must hit an entry
                for off in (r_add, r_add + 4):
                    if (sym[3], off) in funcs_at:
                        name, local = funcs_at[(sym[3], off)]
                        break
            elif sym[0]:
                name, local = sym[0], sym[2] == 0
            if name is None:
                continue
            title = "%s:%s" % (src, name)
            taken.add(title if local and title in defined_titles else name)
    # The assembler resolves `lea fn(%rip)` to a function in the same section
    # without a relocation: find those in the disassembly.
    r = run(["objdump", "-d", "--no-show-raw-insn", obj], stderr=subprocess.DEVNULL)
    for m in re.finditer(r"\blea\s+\S+\(%rip\),%\w+\s+# [0-9a-f]+ <([^>+]+)>$", r.stdout, re.M):
        title = "%s:%s" % (src, m.group(1))
        taken.add(title if title in defined_titles else m.group(1))
    return taken


# Signal handlers are found in the source: `.sa_handler = fn`,
# `.sa_sigaction = fn` or `signal(SIG, fn)`.
SIGNAL_INSTALL = re.compile(r"\bsa_(?:handler|sigaction)\s*=\s*&?\s*(\w+)|"
                            r"\b(?:signal|bsd_signal|sysv_signal|sigset)\s*\([^,()]+,\s*&?\s*(\w+)\s*\)")


def signal_handlers_in(src):
    try:
        with open(os.path.join(ROOT, src), errors="replace") as fh:
            text = strip_c(fh.read())
    except OSError:
        return set()
    return {a or b for a, b in SIGNAL_INSTALL.findall(text)} - {"SIG_IGN", "SIG_DFL"}


def auxv_minsigstksz():
    """This machine's kernel signal frame size (AT_MINSIGSTKSZ: it grows
    with the CPU's register state, 3376 B with AVX-512), 0 if unknown."""
    r = run(["/bin/true"], env=dict(CLEAN_ENV, LD_SHOW_AUXV="1"))
    m = re.search(r"AT_MINSIGSTKSZ:\s+(\d+)", r.stdout)
    return int(m.group(1)) if m else 0


# x86-64 System V: a leaf function may use 128 bytes below the stack pointer
# that its -fstack-usage figure does not count; every path ends in a leaf.
RED_ZONE = 128


def read_extern_costs():
    costs = {}
    for name, nbytes, reason, n in read_table("stack_extern.txt", 2):
        costs[name] = int(nbytes)
    return costs


def stack_board(board, costs):
    o = board_out(board)
    objdir = os.path.join(ROOT, o, "obj")
    budget_s = make_var(board, "BOARD_STACK_BUDGET_BYTES")
    if not budget_s.isdigit():
        return ["boards/%s/board.mk:0: stack: BOARD_STACK_BUDGET_BYTES is not set" % board]
    budget = int(budget_s)
    cis = []
    for d, _, names in os.walk(objdir):
        cis += [os.path.join(d, n) for n in names if n.endswith(".ci")]
    if not cis:
        say("stack %s: no firmware call graphs (.ci) under %s yet" % (board, rel(objdir)))
        return []
    image = os.path.join(ROOT, o, "bin", "decu")
    have_image = os.path.isfile(image)
    if have_image:
        # Only the objects the linker put into the DECU image (not test
        # tables, not the rig's codecs, not other programs' main): an object
        # is in when all its global functions are in the image, same size.
        image_syms = {n: z for n, t, z in nm_sized(image) if t in "Tt"}
    defined, edges, src_of = {}, [], {}
    objs = []
    obj_syms = nm_sized_many([ci[:-3] + ".o" for ci in cis]) if have_image else {}
    for ci in sorted(cis):
        src, dfn, eds = read_ci(ci)
        obj = ci[:-3] + ".o"
        if src is None:
            continue
        if have_image:
            osyms = obj_syms.get(obj, [])
            mine = [(n, z) for n, t, z in osyms if t == "T"] or \
                   [(n, z) for n, t, z in osyms if t == "t"]
            if not mine or any(image_syms.get(n) != z for n, z in mine):
                continue
        defined.update(dfn)
        edges += eds
        for t in dfn:
            src_of[t] = src
        objs.append((obj, src, set(dfn)))
    if have_image:
        say("stack %s: %d functions in %d objects of the image %s" %
            (board, len(defined), len(objs), rel(image)))
    else:
        say("stack %s: no DECU image yet: every firmware object counted" % board)
    titles = set(defined)
    taken = set()
    # Signal handlers: functions whose address is taken by an object that
    # registers handlers (calls sigaction/signal).  The kernel calls them on
    # top of whatever runs, with its own signal frame; they are not targets
    # of the firmware's indirect calls.
    handlers = set()
    for obj, src, dts in objs:
        if os.path.isfile(obj):
            taken |= address_taken(obj, src, titles) & titles
        for name in signal_handlers_in(src):
            title = "%s:%s" % (src, name)
            if title in titles or name in titles:
                handlers.add(title if title in titles else name)
    taken -= handlers
    found = []
    calls = {t: set() for t in titles}
    indirect_callers = set()
    externs = set()
    for s, t in edges:
        if s not in calls:
            continue
        if t == "__indirect_call":
            indirect_callers.add(s)
            calls[s] |= {("ind", x) for x in taken}
        elif t in titles:
            calls[s].add(("dir", t))
        else:
            externs.add(t)
            calls[s].add(("ext", t))
    for t, (name, loc, nbytes, q) in sorted(defined.items()):
        if q == "dynamic":
            found.append("%s: stack: %s uses dynamic stack (alloca or VLA): not allowed in "
                         "firmware" % (loc, name))
    # Worst path by depth-first search; a back edge is recursion.
    memo, state, recursion = {}, {}, []

    def cost_ext(t):
        return costs.get(t, costs.get("*", 0))

    def worst(t, stack):
        if t in memo:
            return memo[t]
        state[t] = 1
        best, path = 0, []
        for kind, c in sorted(calls[t]):
            if kind == "ext":
                w, p = cost_ext(c), [("ext", c, cost_ext(c))]
            elif state.get(c) == 1:
                cyc = stack[stack.index(c):] + [c] if c in stack else [t, c]
                recursion.append(cyc)
                continue
            else:
                w, p = worst(c, stack + [c])
                p = [(kind, c, defined[c][2])] + p
            if w > best:
                best, path = w, p
        state[t] = 2
        memo[t] = (defined[t][2] + best, path)
        return memo[t]

    callees = set()
    for t in titles:
        callees |= {c for k, c in calls[t] if k != "ext"}
    # The image's entry is main; without an image every uncalled function.
    if have_image and "main" in titles:
        roots = ["main"]
    else:
        roots = sorted(t for t in titles if t not in callees and t not in handlers) or sorted(titles)
    results = []
    for r in sorted(titles):
        if r not in memo:
            worst(r, [r])
    # Every handler may interrupt the deepest point once, and handlers of
    # different signals may nest (empty sa_mask): add them all.
    sigframe = max(costs.get("<signal-frame>", 0), auxv_minsigstksz())
    sig_extra = sum(sigframe + memo[h][0] + RED_ZONE for h in handlers)
    for r in roots:
        results.append((memo[r][0] + RED_ZONE + sig_extra, r))
    seen_cyc = set()
    for cyc in recursion:
        key = tuple(sorted(set(cyc)))
        if key in seen_cyc:
            continue
        seen_cyc.add(key)
        names = " -> ".join(defined[c][0] if c in defined else c for c in cyc)
        found.append("%s: stack: recursion (unbounded stack): %s" %
                     (defined[cyc[0]][1] if cyc[0] in defined else "-", names))

    def chain(root):
        parts = ["%s (%d)" % (defined[root][0], defined[root][2])]
        for kind, c, nb in memo[root][1]:
            if kind == "ext":
                parts.append("%s (extern, %d)" % (c, nb))
            else:
                parts.append("%s%s (%d)" % ("[indirect] " if kind == "ind" else "",
                                            defined[c][0], nb))
        return " -> ".join(parts)

    def fmt(root):
        total = memo[root][0] + RED_ZONE + sig_extra
        text = chain(root) + " + %d B red zone" % RED_ZONE
        for h in sorted(handlers):
            text += "; + signal handler %s: %d B kernel frame + %s + %d B red zone" % (
                defined[h][0], sigframe, chain(h), RED_ZONE)
        return total, text

    results.sort(reverse=True)
    main = next((t for t in roots if t == "main"), None)
    if results:
        total, text = fmt(results[0][1])
        say("stack %s: worst path %d B of budget %d B: %s" % (board, total, budget, text))
        if main and main != results[0][1]:
            mt, mtext = fmt(main)
            say("stack %s: from main %d B: %s" % (board, mt, mtext))
        if indirect_callers:
            say("stack %s: indirect calls bounded by the %d address-taken firmware functions" %
                (board, len(taken)))
        unk = sorted(e for e in externs if e not in costs)
        if unk:
            say("stack %s: %d external functions charged the default %d B: %s" %
                (board, len(unk), costs.get("*", 0), " ".join(unk[:12]) +
                 (" ..." if len(unk) > 12 else "")))
    for total, r in results:
        if total > budget:
            _, text = fmt(r)
            found.append("%s: stack: worst call path from %s needs %d B, over the budget of "
                         "%d B (boards/%s/board.mk BOARD_STACK_BUDGET_BYTES): %s" %
                         (defined[r][1], defined[r][0], total, budget, board, text))
    return found


def gate_stack():
    costs = read_extern_costs()
    found = []
    for b in boards():
        found += stack_board(b, costs)
    return found


# ---------------------------------------------------------------------------
# Architecture borders
# ---------------------------------------------------------------------------
ALLOCATOR = {"malloc", "calloc", "realloc", "free", "strdup", "strndup", "aligned_alloc",
             "posix_memalign", "memalign", "valloc", "pvalloc", "reallocarray"}
PLANT_SYMS = re.compile(r"^(mdl_\w+|klu_\w+|amd_\w+|colamd\w*|btf_\w+|SuiteSparse_\w+|"
                        r"config_\w+)$")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
# Payload heuristic (files that name a CAN frame type, outside hal/, tests/,
# generated code and tests/gates/payload_allow.txt): byte access to a
# frame's data (indexing, pointer arithmetic, dereference), or an indexed
# byte shifted by a multiple of 8 (hand packing into a local buffer).
# Handing frame.data whole to pssm_can_* / pssm_e2e_* or memcpy is allowed.
PAYLOAD_BYTE = re.compile(r"(\.|->)\s*data\s*(\[|\+(?!\+)|-(?![->]))|\*\s*\(?\s*\w+\s*(\.|->)\s*data\b")
BYTE_SHIFT = re.compile(r"\w\s*\[[^\]]*\][^;]*(<<|>>)\s*\(?\s*(8|16|24|32|40|48|56)u?\b|"
                        r"(<<|>>)\s*\(?\s*(8|16|24|32|40|48|56)u?\b[^;]*\w\s*\[[^\]]*\]")
PREFIXES = [("app/", ("decu_",), ("main",)),
            ("hal/", ("hal_",), ("main",)),
            ("model/", ("mdl_",), ("main",)),
            ("sim_host/", ("rig_", "sim_"), ("main",))]


def strip_c(text):
    """Comments and string/char literals blanked, line structure kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + (c if j < n else ""))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def nm(path, extra=()):
    r = run(["nm", "-P"] + list(extra) + [path], stderr=subprocess.DEVNULL)
    syms = []
    for line in r.stdout.splitlines():
        f = line.split()
        if len(f) >= 2 and not line.endswith(":"):
            syms.append((f[0], f[1]))
    return syms


def nm_sized(path):
    """nm -P -S: [(symbol, type, size)] (size 0 when nm gives none)."""
    r = run(["nm", "-P", "-S", path], stderr=subprocess.DEVNULL)
    out = []
    for line in r.stdout.splitlines():
        f = line.split()
        if len(f) >= 2 and not line.endswith(":"):
            out.append((f[0], f[1], int(f[3], 16) if len(f) >= 4 else 0))
    return out


def nm_sized_many(objs):
    """nm -P -S -A of many objects at once -> {object: [(symbol, type, size)]}."""
    out = {o: [] for o in objs}
    objs = [o for o in objs if os.path.isfile(o)]
    for i in range(0, len(objs), 200):
        r = run(["nm", "-P", "-S", "-A"] + objs[i:i + 200], stderr=subprocess.DEVNULL)
        for line in r.stdout.splitlines():
            head, _, rest = line.partition(": ")
            f = rest.split()
            if head in out and len(f) >= 2:
                out[head].append((f[0], f[1], int(f[3], 16) if len(f) >= 4 else 0))
    return out


def nm_many(objs):
    """nm -P -A of many objects at once -> {object: [(symbol, type)]}."""
    out = {o: [] for o in objs}
    for i in range(0, len(objs), 200):
        chunk = objs[i:i + 200]
        r = run(["nm", "-P", "-A"] + chunk, stderr=subprocess.DEVNULL)
        for line in r.stdout.splitlines():
            head, _, rest = line.partition(": ")
            f = rest.split()
            if head in out and len(f) >= 2:
                out[head].append((f[0], f[1]))
    return out


def source_of_obj(objdir, obj):
    r = os.path.relpath(obj, objdir)
    return r[:-2] + ".c"


def gate_borders():
    found = []
    payload_allow = read_table("payload_allow.txt", 1)
    files = tracked_c()
    for f in files:
        with open(os.path.join(ROOT, f), errors="replace") as fh:
            text = fh.read()
        clean = strip_c(text)
        raw_lines = text.splitlines()
        for n, line in enumerate(raw_lines, 1):
            m = INCLUDE_RE.match(line)
            if not m:
                continue
            inc = m.group(2)
            base = os.path.basename(inc)
            if f.startswith("app/") and (re.search(r"(^|/)model/", inc) or base.startswith("mdl_")):
                found.append("%s:%d: borders: app/ includes plant code <%s>: the DECU sees the "
                             "engine only through the bus" % (f, n, inc))
            if f.startswith("model/") and (re.search(r"(^|/)hal/", inc) or base.startswith("hal_")
                                           or inc.startswith("linux/can")
                                           or inc == "sys/socket.h"):
                found.append("%s:%d: borders: model/ includes <%s>: the plant is pure "
                             "computation, no HAL, no I/O" % (f, n, inc))
        # Payload bytes: files that handle CAN frames must not index .data.
        if f.startswith("tests/") or not f.endswith(".c"):
            continue
        if any(fnmatch.fnmatch(f, a[0]) for a in payload_allow):
            continue
        if not re.search(r"\b(hal_can_frame_t|can_frame|canfd_frame)\b", clean):
            continue
        for n, line in enumerate(clean.splitlines(), 1):
            why = None
            if PAYLOAD_BYTE.search(line):
                why = "indexes CAN payload bytes (.data[i], .data + i, *.data)"
            elif BYTE_SHIFT.search(line):
                why = "packs or unpacks bytes by hand (an indexed byte shifted by 8*n)"
            if why:
                found.append("%s:%d: borders: %s outside the generated code / HAL / E2E "
                             "helper (use pssm_can_<msg>_pack/_unpack): %s" %
                             (f, n, why, raw_lines[n - 1].strip()))
    for b in boards():
        o = board_out(b)
        objdir = os.path.join(ROOT, o, "obj")
        if not os.path.isdir(objdir):
            continue
        wanted = {}
        for d, _, names in os.walk(objdir):
            for name in sorted(names):
                if not name.endswith(".o"):
                    continue
                obj = os.path.join(d, name)
                src = source_of_obj(objdir, obj)
                if not excluded(src) and (is_fw(src) or any(src.startswith(p[0])
                                                            for p in PREFIXES)):
                    wanted[obj] = src
        by_obj = nm_many(sorted(wanted))
        for obj, src in sorted(wanted.items()):
            syms = by_obj.get(obj, [])
            if is_fw(src):
                for s, t in syms:
                    if t == "U" and s in ALLOCATOR:
                        found.append("%s:0: borders: object %s references the allocator "
                                     "(%s): firmware memory is static" % (src, rel(obj), s))
            for prefix, want, allowed in PREFIXES:
                if not src.startswith(prefix):
                    continue
                for s, t in syms:
                    if t in "TDBR" and not s.startswith(want) and s not in allowed:
                        found.append("%s:0: borders: external symbol '%s' lacks the %s "
                                     "prefix %s (make it static or rename)" %
                                     (src, s, prefix, "/".join(want)))
        image = os.path.join(ROOT, o, "bin", "decu")
        if os.path.isfile(image):
            bad = sorted({s for s, t in nm(image) if PLANT_SYMS.match(s)})
            if bad:
                found.append("%s:0: borders: the DECU image contains plant/rig symbols: %s" %
                             (rel(image), " ".join(bad[:10]) + (" ..." if len(bad) > 10 else "")))
        else:
            say("borders %s: no DECU image (%s) yet: image checks skipped" % (b, rel(image)))
    return sorted(set(found))


# ---------------------------------------------------------------------------
# Coverage
# ---------------------------------------------------------------------------
def cmd_coverage():
    cov = os.environ.get("COV_BUILD", os.path.join(BUILD, "cov"))
    flags = ["CFLAGS_EXTRA=--coverage -O0", "LDFLAGS_EXTRA=--coverage", "BUILD=" + cov]
    for d, _, names in os.walk(os.path.join(ROOT, cov)):
        for n in names:
            if n.endswith(".gcda"):
                os.remove(os.path.join(d, n))
    rig_boards = [b for b in ("x86_uxbus",) if b in boards()]
    for b, targets in [("host", ["all", "unit-test"])] + [(b, ["all"]) for b in rig_boards]:
        r = run(["make", "-j%d" % JOBS, "BOARD=" + b] + flags + targets)
        if r.returncode != 0:
            say("\n".join(r.stdout.splitlines()[-30:]))
            say("FAIL coverage: build of %s failed" % b)
            return 1
    tests = make_var_cov("UNIT_TESTS", cov)
    env = dict(CLEAN_ENV, CMOCKA_MESSAGE_OUTPUT="stdout", PSSM_ROOT=ROOT,
               PSSM_BUILD=os.path.join(ROOT, cov), PSSM_SKIP_VM="1")
    nfail = 0
    for t in tests:
        r = run([t], env=env, timeout=600)
        if r.returncode != 0:
            nfail += 1
            say("coverage: unit test %s failed (exit %d)" % (t, r.returncode))
    scripts = [s for s in make_var_cov("SCRIPT_TESTS", cov)
               if re.search(os.environ.get("COV_SCRIPTS", r"(^|/)(rig|scenario)"), s)]
    logdir = os.path.join(ROOT, cov, "logs")
    os.makedirs(logdir, exist_ok=True)
    for s in scripts:
        r = run([s], env=env, timeout=900)
        log = os.path.join(logdir, os.path.basename(s) + ".log")
        with open(log, "w") as fh:
            fh.write(r.stdout)
        if r.returncode not in (0, 77):
            nfail += 1
            say("\n".join(r.stdout.splitlines()[-15:]))
            say("coverage: script test %s failed (exit %d, log %s)" % (s, r.returncode, rel(log)))
    html = os.path.join(cov, "coverage", "index.html")
    os.makedirs(os.path.dirname(html), exist_ok=True)
    summ = os.path.join(cov, "coverage", "summary.json")
    filters = ["--filter", r"app/", "--filter", r"hal/",
               "--filter", re.escape(cov) + r"/[^/]+/gen/",
               # generated test tables and fixtures are test code; hal/tools are
               # host-side programs, not the image (and gcovr 5.2 cannot merge
               # hal_bench.c, built once per backend with other line numbers).
               "--exclude", r".*/gen/(.*/)?(test|fixture)/", "--exclude", r"hal/tools/"]
    detail = os.path.join(cov, "coverage", "coverage.json")
    r = run(["gcovr", "-r", ROOT, "--object-directory", os.path.join(ROOT, cov)] + filters +
            ["--exclude-unreachable-branches", "--html-details", html,
             "--json-summary", summ, "--json", detail, "-s"])
    if r.returncode != 0:
        say(r.stdout)
        say("FAIL coverage: gcovr failed")
        return 1
    with open(summ) as f:
        s = json.load(f)
    say("coverage: lines %.1f%% (%d/%d), branches %.1f%% (%d/%d), functions %.1f%% (%d/%d) "
        "of app/, hal/ and generated code; %d unit tests, %d rig/scenario scripts; HTML %s" %
        (s["line_percent"], s["line_covered"], s["line_total"],
         s["branch_percent"], s["branch_covered"], s["branch_total"],
         s.get("function_percent", 0.0), s.get("function_covered", 0), s.get("function_total", 0),
         len(tests), len(scripts), html))
    # Per part: the generated code is compiled per board (host for the unit
    # tests, x86_uxbus for the rig), so each board's copy is its own part.
    parts = {}
    with open(os.path.join(ROOT, detail)) as f:
        for fe in json.load(f)["files"]:
            path = fe["file"]
            m = re.match(re.escape(cov) + r"/([^/]+)/gen/(?:(fw|rig)/)?", path)
            key = ("generated %s %s" % (m.group(1), m.group(2) or "headers") if m
                   else path.split("/")[0] + "/")
            p = parts.setdefault(key, [0, 0, 0, 0])
            for ln in fe["lines"]:
                if ln.get("gcovr/noncode") or ln.get("gcovr/excluded"):
                    continue
                p[1] += 1
                p[0] += 1 if ln["count"] > 0 else 0
                for br in ln["branches"]:
                    p[3] += 1
                    p[2] += 1 if br["count"] > 0 else 0
    for key in sorted(parts):
        lc, lt, bc, bt = parts[key]
        say("coverage:   %-28s lines %5.1f%% (%d/%d), branches %5.1f%% (%d/%d)" %
            (key, 100.0 * lc / max(lt, 1), lc, lt, 100.0 * bc / max(bt, 1), bc, bt))
    if nfail:
        say("FAIL coverage: %d test programs failed under coverage" % nfail)
        return 1
    return 0


def make_var_cov(var, cov):
    r = run(["make", "-s", "BOARD=host", "BUILD=" + cov, "print-" + var],
            stderr=subprocess.DEVNULL)
    return r.stdout.split()


# ---------------------------------------------------------------------------
def report(name, found, t0=None):
    took = "" if t0 is None else " (%.1f s)" % (time.monotonic() - t0)
    for f in found:
        say(f)
    if found:
        say("FAIL %s: %d finding%s%s" % (name, len(found), "" if len(found) == 1 else "s", took))
    else:
        say("ok   %s%s" % (name, took))
    return not found


def cmd_libc_stack():
    """Build and run libc_stack_probe.c (static, like the image)."""
    exe = os.path.join(CHECK_DIR, "libc_stack_probe")
    os.makedirs(CHECK_DIR, exist_ok=True)
    r = run([CC, "-std=c11", "-D_DEFAULT_SOURCE", "-O2", "-Wall", "-Wextra", "-Werror", "-static",
             "-pthread", "-o", exe, os.path.join(HERE, "libc_stack_probe.c")])
    if r.returncode != 0:
        say(r.stdout)
        return 1
    r = run([exe], stderr=subprocess.DEVNULL)
    sys.stdout.write(r.stdout)
    return r.returncode


def main(argv):
    if len(argv) != 2:
        say(__doc__)
        return 2
    what = argv[1]
    if what == "format":
        return cmd_format()
    if what == "coverage":
        return cmd_coverage()
    if what == "libc-stack":
        return cmd_libc_stack()
    simple = {"format-check": gate_format_check, "build": gate_build,
              "stack": gate_stack, "borders": gate_borders}
    needs_db = {"cppcheck": gate_cppcheck, "misra": gate_misra, "tidy": gate_tidy,
                "analyzer": gate_analyzer}
    if what in simple:
        return 0 if report(what, simple[what]()) else 1
    if what in needs_db:
        return 0 if report(what, needs_db[what](compile_commands())) else 1
    if what != "check":
        say(__doc__)
        return 2
    results = []
    start = time.monotonic()
    t0 = time.monotonic()
    results.append(("format-check", report("format-check", gate_format_check(), t0)))
    t0 = time.monotonic()
    results.append(("build", report("build", gate_build(), t0)))
    db = compile_commands()
    write_db(db, os.path.join(CHECK_DIR, "compile_commands.json"))
    for name, fn in [("cppcheck", gate_cppcheck), ("misra", gate_misra), ("tidy", gate_tidy),
                     ("analyzer", gate_analyzer)]:
        t0 = time.monotonic()
        results.append((name, report(name, fn(db), t0)))
    for name, fn in [("stack", gate_stack), ("borders", gate_borders)]:
        t0 = time.monotonic()
        results.append((name, report(name, fn(), t0)))
    bad = [n for n, ok in results if not ok]
    say("")
    took = time.monotonic() - start
    if bad:
        say("make check: FAILED gates: %s (%.0f s)" % (" ".join(bad), took))
        return 1
    say("make check: all %d gates passed (%.0f s)" % (len(results), took))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
