#!/usr/bin/env python3
"""Put benchmark sections into docs/performance.md without touching the rest.

usage: bench_doc.py DOC SECTION_FILE...

Each SECTION_FILE (build/bench/sections/NAME.md, one benchmark's Markdown
output) replaces the text between the marks

    <!-- bench NAME: begin (make bench writes between these marks) -->
    <!-- bench NAME: end -->

in DOC; a section without marks in DOC is appended at the end, inside new
marks.  Everything outside the marks (hand-written analysis, before/after
tables) stays byte for byte.  A mark that is unpaired, duplicated or out of
order is an error (DOC unchanged, exit 2)."""
import os
import re
import sys

BEGIN = "<!-- bench {}: begin (make bench writes between these marks) -->"
END = "<!-- bench {}: end -->"
MARK = re.compile(r"^<!-- bench ([A-Za-z0-9_.-]+): (begin|end)\b.*-->$")


def sections(lines, path):
    """{name: (begin_index, end_index)} of the marked sections."""
    found, open_name, open_at = {}, None, None
    for i, line in enumerate(lines):
        m = MARK.match(line.rstrip("\n"))
        if not m:
            continue
        name, kind = m.group(1), m.group(2)
        if kind == "begin":
            if open_name is not None:
                raise ValueError(f"{path}:{i + 1}: begin of '{name}' inside '{open_name}'")
            if name in found:
                raise ValueError(f"{path}:{i + 1}: section '{name}' marked twice")
            open_name, open_at = name, i
        else:
            if open_name != name:
                raise ValueError(f"{path}:{i + 1}: end of '{name}' without its begin")
            found[name] = (open_at, i)
            open_name = None
    if open_name is not None:
        raise ValueError(f"{path}:{open_at + 1}: section '{open_name}' never ends")
    return found


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    doc = argv[1]
    with open(doc, encoding="utf-8") as f:
        lines = f.readlines()
    try:
        sections(lines, doc)
    except ValueError as e:
        print(f"bench_doc: {e}", file=sys.stderr)
        return 2
    for path in argv[2:]:
        name = os.path.splitext(os.path.basename(path))[0]
        with open(path, encoding="utf-8") as f:
            body = f.read()
        if body and not body.endswith("\n"):
            body += "\n"
        new = body.splitlines(keepends=True)
        have = sections(lines, doc)
        if name in have:
            b, e = have[name]
            lines[b + 1:e] = new
            print(f"bench_doc: {doc}: section '{name}' replaced")
        else:
            if lines and lines[-1].strip() != "":
                lines.append("\n")
            lines += [BEGIN.format(name) + "\n"] + new + [END.format(name) + "\n"]
            print(f"bench_doc: {doc}: section '{name}' appended (no marks yet)")
    tmp = doc + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.writelines(lines)
    os.replace(tmp, doc)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
