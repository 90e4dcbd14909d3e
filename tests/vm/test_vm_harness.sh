#!/usr/bin/env bash
# Script test of run-in-vm.sh itself (always the VM path):
#  1. one boot: exit status, stdout/stderr streamed separately into a plain
#     file after and before the caller's own writes, working directory under
#     /tmp, other host files under /tmp visible, guest writes there kept in
#     the guest, environment, writable --out folder, read-only host root; and,
#     nested in the same guest (a kernel with CAN), the native path:
#     have-native-vcan.sh says yes and run-in-vm.sh --native-if-possible runs
#     the vcan smoke traffic in a private network namespace;
#  2. --timeout kills a hanging guest: exit 124, in time;
#  3. a VM that cannot boot: exit 125 and a message; bad options: 125.
# Exit 0 pass, 77 skip (PSSM_SKIP_VM=1), else fail.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "${PSSM_SKIP_VM:-0}" = 1 ]; then
    echo "skipped: PSSM_SKIP_VM=1"
    exit 77
fi
run=$here/run-in-vm.sh
w=$(mktemp -d "${TMPDIR:-/tmp}/pssm-vm-harness.XXXXXX") || exit 1
trap 'rm -rf "$w"' EXIT
nfail=0
fail() {
    echo "FAIL: $*"
    nfail=$((nfail + 1))
}

# --- 1 -----------------------------------------------------------------
mkdir -p "$w/cwd" "$w/out"
echo "caller file" >"$w/cwd/input.txt"
mkdir -p "$w/elsewhere"
echo "host file outside the working directory" >"$w/elsewhere/other.txt"
cat >"$w/cwd/guest.sh" <<'GUEST'
set -u
echo "guest stdout 1"
echo "guest stderr 1" >&2
echo "cwd=$(pwd)"
echo "input=$(cat input.txt)"
echo "var=$HARNESS_VAR vm=$PSSM_VM"
echo "written in the guest" >"$PSSM_VM_OUT/from_guest.txt"
if touch /etc/pssm-vm-must-fail 2>/dev/null; then echo "root=writable"; else echo "root=read-only"; fi
echo scratch >/tmp/scratch && echo "tmp=writable"
echo "other=$(cat "$HARNESS_OTHER")"
echo "guest wrote" >guest-wrote.txt && echo "cwd-write=$(cat guest-wrote.txt)"
if "$HARNESS_DIR/have-native-vcan.sh"; then echo "have-native=yes"; else echo "have-native=no"; fi
mkdir -p "$PSSM_VM_OUT/native"
"$HARNESS_DIR/run-in-vm.sh" --native-if-possible --vcan 2 --timeout 60 --out "$PSSM_VM_OUT/native" \
    -- "$HARNESS_DIR/smoke_vcan_inner.sh"
echo "nested=$?"
echo "guest stderr 2" >&2
exit 3
GUEST
(
    cd "$w/cwd" || exit 1
    {
        echo "caller before"
        HARNESS_VAR='a b $c' HARNESS_DIR=$here HARNESS_OTHER=$w/elsewhere/other.txt "$run" --timeout 120 --out "$w/out" -- bash guest.sh
        echo "rc=$?"
        echo "caller after"
    } >"$w/stdout.txt" 2>"$w/stderr.txt"
)
expect_out="caller before
guest stdout 1
cwd=$w/cwd
input=caller file
var=a b \$c vm=1
root=read-only
tmp=writable
other=host file outside the working directory
cwd-write=guest wrote
have-native=yes
nested=0
rc=3
caller after"
if [ "$(cat "$w/stdout.txt")" != "$expect_out" ]; then
    fail "stdout of the guest run differs"
    diff <(printf '%s\n' "$expect_out") "$w/stdout.txt"
fi
grep -v '^pssm-vm' "$w/stderr.txt" >"$w/stderr.guest"
if [ "$(cat "$w/stderr.guest")" != "guest stderr 1
guest stderr 2" ]; then
    fail "stderr of the guest run differs"
    cat "$w/stderr.txt"
fi
[ "$(cat "$w/out/from_guest.txt" 2>/dev/null)" = "written in the guest" ] || fail "--out folder not written"
[ ! -e "$w/cwd/guest-wrote.txt" ] || fail "a guest write below /tmp reached the host"
if "$here/check_smoke_logs.sh" "$w/out/native"; then
    [ "$(cat "$w/out/native/mode")" = native ] || fail "nested run was not native"
else
    fail "native-path smoke logs wrong"
fi

# --- 2 -----------------------------------------------------------------
t0=$(date +%s)
"$run" --timeout 3 -- sleep 100 >"$w/t.out" 2>&1
rc=$?
dt=$(($(date +%s) - t0))
[ "$rc" -eq 124 ] || fail "timeout run: exit $rc, want 124"
[ "$dt" -le 12 ] || fail "timeout run took $dt s (timeout 3 s)"
grep -q 'timeout after 3 s' "$w/t.out" || fail "timeout run: no timeout message"

# --- 3 -----------------------------------------------------------------
echo "not a kernel" >"$w/bad-kernel"
PSSM_VM_KERNEL=$w/bad-kernel "$run" --timeout 30 -- true >"$w/b.out" 2>&1
rc=$?
[ "$rc" -eq 125 ] || fail "unbootable VM: exit $rc, want 125"
grep -q 'VM failed' "$w/b.out" || fail "unbootable VM: no 'VM failed' message"
"$run" --vcan x -- true >"$w/o.out" 2>&1
rc=$?
[ "$rc" -eq 125 ] && grep -q -- "--vcan 'x'" "$w/o.out" || fail "bad --vcan: exit $rc, $(cat "$w/o.out")"
"$run" --timeout 5 >"$w/o.out" 2>&1
[ $? -eq 125 ] && grep -q 'no command' "$w/o.out" || fail "no command: $(cat "$w/o.out")"

if [ "$nfail" -ne 0 ]; then
    echo "$nfail check(s) failed"
    exit 1
fi
echo "PASS: run-in-vm.sh harness (status, streams, cwd, env, out, ro root, native path, timeout, boot failure)"
