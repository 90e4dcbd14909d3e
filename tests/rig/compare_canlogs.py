#!/usr/bin/env python3
"""Compare two candump-format logs of the same run: the same frames (iface,
ID, data) the same number of times, in the same order per interface and
direction-independent ID (timestamps differ: one is the kernel's receive
time of candump's socket, the other the rig's)."""
import collections
import re
import sys

LINE = re.compile(r'^\(\d{10}\.\d{6}\) (\S+) (\S+#\S*)$')


def load(path):
    per = collections.defaultdict(list)
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            m = LINE.match(line.rstrip('\n'))
            if not m:
                sys.exit(f'{path}:{lineno}: not a candump line')
            iface, frame = m.group(1), m.group(2)
            per[(iface, frame.split('#')[0])].append(frame)
    return per


def main():
    a, b = load(sys.argv[1]), load(sys.argv[2])
    bad = 0
    for key in sorted(set(a) | set(b)):
        if a.get(key, []) != b.get(key, []):
            la, lb = a.get(key, []), b.get(key, [])
            first = next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y), min(len(la), len(lb)))
            print(f'{key[0]} id {key[1]}: {len(la)} vs {len(lb)} frames, first difference at #{first}',
                  file=sys.stderr)
            bad += 1
    if bad:
        return 1
    n = sum(len(v) for v in a.values())
    print(f'{sys.argv[1]} and {sys.argv[2]}: the same {n} frames in the same order per id')
    return 0


if __name__ == '__main__':
    sys.exit(main())
