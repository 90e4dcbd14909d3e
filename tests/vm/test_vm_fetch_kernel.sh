#!/usr/bin/env bash
# Script test of fetch-kernel.sh:
#  1. the real cache: --print names a complete kernel folder (vmlinuz, config,
#     modules.dep from depmod, vcan.ko) and a second call downloads nothing;
#  2. apt that resolves nothing (stub apt-cache/apt-get first in PATH) and an
#     empty cache: exit 1 with a clear message, nothing left behind;
#  3. the same apt stubs with a cached kernel: exit 0, the cached one is used.
# Exit 0 pass, 77 skip (PSSM_SKIP_VM=1), else fail.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "${PSSM_SKIP_VM:-0}" = 1 ]; then
    echo "skipped: PSSM_SKIP_VM=1"
    exit 77
fi
w=$(mktemp -d "${TMPDIR:-/tmp}/pssm-vm-fetch.XXXXXX") || exit 1
trap 'rm -rf "$w"' EXIT
nfail=0
fail() {
    echo "FAIL: $*"
    nfail=$((nfail + 1))
}

# --- 1 -----------------------------------------------------------------
k=$("$here/fetch-kernel.sh" --print 2>"$w/1.err")
rc=$?
if [ "$rc" -ne 0 ]; then
    fail "fetch-kernel.sh exit $rc: $(tail -3 "$w/1.err")"
else
    abi=$(cat "$k/.abi" 2>/dev/null)
    [ -f "$k/.complete" ] || fail "$k: no .complete marker"
    [ -s "$k/boot/vmlinuz-$abi" ] || fail "$k: no boot/vmlinuz-$abi"
    grep -q '^CONFIG_CAN_VCAN=m' "$k/boot/config-$abi" 2>/dev/null || fail "$k: config has no CONFIG_CAN_VCAN=m"
    grep -Eq '^kernel/drivers/net/can/vcan\.ko(\.[a-z]+)?: .*can-dev' "$k/lib/modules/$abi/modules.dep" 2>/dev/null ||
        fail "$k: modules.dep has no vcan entry depending on can-dev"
    k2=$("$here/fetch-kernel.sh" --print 2>"$w/2.err")
    [ "$k2" = "$k" ] || fail "second call printed '$k2', first '$k'"
    ! grep -q 'fetching' "$w/2.err" || fail "second call fetched again"
fi

# --- 2 -----------------------------------------------------------------
mkdir -p "$w/bin"
printf '#!/bin/sh\nexit 0\n' >"$w/bin/apt-cache"
printf '#!/bin/sh\necho "stub apt-get: no network" >&2\nexit 100\n' >"$w/bin/apt-get"
chmod +x "$w/bin/apt-cache" "$w/bin/apt-get"
PATH="$w/bin:$PATH" PSSM_VM_CACHE="$w/empty" "$here/fetch-kernel.sh" >"$w/3.out" 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "no apt, no cache: exit $rc, want 1"
grep -q 'apt cannot resolve linux-image-amd64' "$w/3.out" || fail "no apt, no cache: message '$(tail -1 "$w/3.out")'"
left=$(find "$w/empty/kernel" -mindepth 1 ! -name .lock 2>/dev/null)
[ -z "$left" ] || fail "no apt, no cache: left in the cache: $left"

# --- 3 -----------------------------------------------------------------
mkdir -p "$w/cached/kernel/linux-image-9.9.9-1-amd64_9.9.9-1"
touch "$w/cached/kernel/linux-image-9.9.9-1-amd64_9.9.9-1/.complete"
ln -s linux-image-9.9.9-1-amd64_9.9.9-1 "$w/cached/kernel/current"
out=$(PATH="$w/bin:$PATH" PSSM_VM_CACHE="$w/cached" "$here/fetch-kernel.sh" --print 2>"$w/4.err")
rc=$?
[ "$rc" -eq 0 ] || fail "no apt, cached kernel: exit $rc, want 0 ($(tail -1 "$w/4.err"))"
[ "$out" = "$w/cached/kernel/linux-image-9.9.9-1-amd64_9.9.9-1" ] || fail "no apt, cached kernel: printed '$out'"
grep -q 'using cached' "$w/4.err" || fail "no apt, cached kernel: no 'using cached' note"

if [ "$nfail" -ne 0 ]; then
    echo "$nfail check(s) failed"
    exit 1
fi
echo "PASS: fetch-kernel.sh (cache complete, idempotent, clear error without apt, offline with cache)"
