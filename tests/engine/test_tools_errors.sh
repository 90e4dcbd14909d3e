#!/bin/sh
# Issue 11 items 13 and 14 (tools): every write of pssm_deck and
# pssm_transient is checked (a full file system, here /dev/full, gives a
# clear message and a non-zero exit instead of a half-written file and exit
# 0), and command-line numbers are parsed strictly (" -1", "0x10", "1e3m",
# "inf" and out-of-range values are refused with a message naming the option;
# the whole numbers of the rig and pssm-ctl the same way).
set -u
ROOT=${PSSM_ROOT:-$(pwd)}
BIN=${PSSM_BUILD:-$ROOT/build}/host/bin
D=$BIN/pssm_deck
T=$BIN/pssm_transient
[ -x "$D" ] && [ -x "$T" ] || { echo "pssm_deck / pssm_transient not built"; exit 77; }
[ -x "$BIN/rig" ] && [ -x "$BIN/pssm-ctl" ] || { echo "rig / pssm-ctl not built"; exit 77; }
[ -w /dev/full ] || { echo "no /dev/full here"; exit 77; }
cd "$ROOT" || exit 1
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# refused: want a non-zero exit and MSG on stderr
refuse() { # $1 message, rest: command
    msg=$1
    shift
    if "$@" >"$OUT/o" 2>"$OUT/e"; then
        bad "accepted: $*"
    elif ! grep -q -- "$msg" "$OUT/e"; then
        bad "$*: message '$(cat "$OUT/e")' lacks '$msg'"
    fi
}

# 1. standard output on a full device
"$D" design >/dev/full 2>"$OUT/e" && bad "pssm_deck design > /dev/full exited 0"
grep -q "pssm_deck: write error on standard output: No space left on device" "$OUT/e" ||
    bad "deck stdout message: $(cat "$OUT/e")"
# 2. the sweep's CSV on a full file system
mkdir -p "$OUT/full"
ln -s /dev/full "$OUT/full/envelope.csv"
"$D" sweep -o "$OUT/full" >"$OUT/o" 2>"$OUT/e" && bad "pssm_deck sweep onto /dev/full exited 0"
grep -q "pssm_deck: write error on $OUT/full/envelope.csv: No space left on device" "$OUT/e" ||
    bad "deck sweep message: $(tail -2 "$OUT/e")"
grep -q "0 failed" "$OUT/o" && bad "deck sweep still reported success"
# 3. pssm_transient fig6: its CSV, then its plot script, on a full file system
mkdir -p "$OUT/t1" "$OUT/t2"
ln -s /dev/full "$OUT/t1/fig6.csv"
"$T" fig6 -o "$OUT/t1" >"$OUT/o" 2>"$OUT/e" && bad "pssm_transient fig6 onto /dev/full exited 0"
grep -q "pssm_transient: write error on $OUT/t1/fig6.csv: No space left on device" "$OUT/e" ||
    bad "transient csv message: $(tail -2 "$OUT/e")"
ln -s /dev/full "$OUT/t2/fig6.gp"
"$T" fig6 -o "$OUT/t2" >"$OUT/o" 2>"$OUT/e" && bad "pssm_transient fig6 (plot script on /dev/full) exited 0"
grep -q "pssm_transient: write error on $OUT/t2/fig6.gp" "$OUT/e" ||
    bad "transient gp message: $(tail -2 "$OUT/e")"
# 4. strict numbers
refuse "option --alt '0x10': not a decimal number" "$D" point --alt 0x10 --mach 0 --pla 50
refuse "option --alt ' -1': not a decimal number" "$D" point --alt " -1" --mach 0 --pla 50
refuse "option --mach '0.5m': not a decimal number" "$D" point --alt 0 --mach 0.5m --pla 50
refuse "option --pla 'inf': not a decimal number" "$D" point --alt 0 --mach 0 --pla inf
refuse "option --pla '': not a decimal number" "$D" point --alt 0 --mach 0 --pla ""
refuse "option --alt 1e9: outside -500..25000 m" "$D" point --alt 1e9 --mach 0 --pla 50
refuse "option --wf -0.1: outside 0..20 kg/s" "$D" point --alt 0 --mach 0 --wf -0.1
refuse "option --hz '0x50': not a decimal number" "$T" --hz 0x50 fig6 -o "$OUT/t3"
refuse "option --mach ' 0.1': not a decimal number" "$T" --mach " 0.1" fig6 -o "$OUT/t3"
refuse "option --hz 5: outside 10..10000 Hz" "$T" --hz 5 fig6 -o "$OUT/t3"
# and plain decimals still work
"$D" point --alt 1e3 --mach +0.5 --pla 50.0 >"$OUT/o" 2>"$OUT/e" || bad "plain decimals refused: $(cat "$OUT/e")"
# 5. whole numbers of the rig and pssm-ctl (one parser, sim_cli_uint):
# digits only, within the option's range; refused before anything starts
R=$BIN/rig
C=$BIN/pssm-ctl
SC=data/scenarios/fig6.cfg
refuse "rig: option --frames ' -1': not a whole decimal number" "$R" --scenario $SC --engine-bus x --frames " -1"
refuse "rig: option --frames '+5': not a whole decimal number" "$R" --scenario $SC --engine-bus x --frames +5
refuse "rig: option --late-ms '0x10': not a whole decimal number" "$R" --scenario $SC --engine-bus x --late-ms 0x10
refuse "rig: option --wait-decu '1e3': not a whole decimal number" "$R" --scenario $SC --engine-bus x --wait-decu 1e3
refuse "rig: option --silence-limit-ms 0: outside 1..86400000 ms" "$R" --scenario $SC --engine-bus x --silence-limit-ms 0
refuse "rig: option --frames 99999999999: outside 0..4415040000 frames" "$R" --scenario $SC --engine-bus x --frames 99999999999
refuse "pssm-ctl: option -t ' 5': not a whole decimal number" "$C" -s "$OUT/none.sock" -t " 5" status
refuse "pssm-ctl: option -n '+5': not a whole decimal number" "$C" -s "$OUT/none.sock" -n +5 sub
refuse "pssm-ctl: option -b '5x': not a whole decimal number" "$C" -s "$OUT/none.sock" -b 5x status
refuse "pssm-ctl: option -t 0: outside 1..100000000 ms" "$C" -s "$OUT/none.sock" -t 0 status
# a good number goes on to the connection (and fails there: no rig)
refuse "pssm-ctl: cannot connect to the rig at $OUT/none.sock" "$C" -s "$OUT/none.sock" -t 50 status
"$R" --scenario $SC --engine-bus x --frames 140 --check >"$OUT/o" 2>"$OUT/e" || bad "rig --frames 140 --check refused: $(cat "$OUT/e")"
[ "$fail" -eq 0 ] && echo "tools: write errors and bad numbers refused"
exit "$fail"
