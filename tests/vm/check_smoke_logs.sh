#!/usr/bin/env bash
# Check the candump -L logs written by smoke_vcan_inner.sh in DIR: the exact
# frames, in order, each on its own interface, with sane timestamps.
# Usage: check_smoke_logs.sh DIR      exit 0 when right, 1 with the reason.
set -u
dir=${1:?usage: check_smoke_logs.sh DIR}
fail() {
    echo "check_smoke_logs: $*" >&2
    for f in "$dir"/vcan0.log "$dir"/vcan1.log; do
        echo "--- $f" >&2
        cat "$f" >&2 2>/dev/null
    done
    exit 1
}
# Expected "<iface> <frame>" per line (candump -L notation; CAN FD flags:
# BRS=1, and kernels >= 6.0 also report FDF=4 on received frames).
exp0=(
    "vcan0 123#DEADBEEF"
    "vcan0 1ABCDEF0#0011223344556677"
    "vcan0 7FF#"
    "vcan0 321#R"
    "vcan0 000#FF"
)
exp1=(
    "vcan1 100#01"
    "vcan1 456##[15]DEADBEEF0102030405000000"
    "vcan1 18DB33F1##[04]000102030405060708090A0B0C0D0E0F101112131415161718191A1B1C1D1E1F202122232425262728292A2B2C2D2E2F303132333435363738393A3B3C3D3E3F"
    "vcan1 001##[26]"
)
now=$(date +%s)
check() { # $1 log, rest: expected patterns
    local log=$1 n=0 prev=0 line ts rest
    shift
    [ -f "$log" ] || fail "$log missing"
    local lines
    lines=$(wc -l <"$log")
    [ "$lines" -eq $# ] || fail "$log: $lines lines, want $#"
    while IFS= read -r line; do
        n=$((n + 1))
        [[ "$line" =~ ^\(([0-9]+)\.([0-9]{6})\)\ (.*)$ ]] || fail "$log:$n: not a candump -L line: '$line'"
        ts=${BASH_REMATCH[1]}${BASH_REMATCH[2]}
        rest=${BASH_REMATCH[3]}
        local s=${BASH_REMATCH[1]}
        local want=${!n}
        [[ "$rest" =~ ^${want}$ ]] || fail "$log:$n: got '$rest', want '$want'"
        [ "$ts" -ge "$prev" ] || fail "$log:$n: timestamp goes back"
        prev=$ts
        [ $((s > now ? s - now : now - s)) -le 600 ] ||
            fail "$log:$n: timestamp $s is not within 600 s of the host clock $now"
    done <"$log"
}
check "$dir/vcan0.log" "${exp0[@]}"
check "$dir/vcan1.log" "${exp1[@]}"
grep -qi 'not CAN FD capable' "$dir/fd_on_classic.err" 2>/dev/null ||
    fail "cansend of a CAN FD frame on classic vcan0: no CAN FD error message ($(cat "$dir/fd_on_classic.err" 2>/dev/null))"
echo "check_smoke_logs: $(cat "$dir/mode" 2>/dev/null || echo '?'): 5 frames on vcan0, 4 on vcan1, exact"
