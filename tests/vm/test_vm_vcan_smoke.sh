#!/usr/bin/env bash
# Script test: real SocketCAN traffic on vcan, in the VM (this kernel has no
# CAN) or natively when the kernel can (run-in-vm.sh --native-if-possible).
# candump -L captures on vcan0 (classic) and vcan1 (CAN FD) while cansend
# sends SFF, EFF, zero-length, RTR and CAN FD frames interleaved; the logs
# must hold exactly the expected lines (check_smoke_logs.sh).
# Exit 0 pass, 77 skip (PSSM_SKIP_VM=1 only), anything else fail: a VM that
# cannot boot is a failure.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "${PSSM_SKIP_VM:-0}" = 1 ]; then
    echo "skipped: PSSM_SKIP_VM=1"
    exit 77
fi
out=$(mktemp -d "${TMPDIR:-/tmp}/pssm-vm-smoke.XXXXXX") || exit 1
trap 'rm -rf "$out"' EXIT
t0=$(date +%s%3N)
"$here/run-in-vm.sh" --native-if-possible --vcan 2 --timeout 180 --out "$out" -- "$here/smoke_vcan_inner.sh"
rc=$?
t1=$(date +%s%3N)
if [ "$rc" -ne 0 ]; then
    echo "FAIL: run-in-vm.sh exit $rc"
    exit 1
fi
"$here/check_smoke_logs.sh" "$out" || {
    echo "FAIL: candump logs wrong"
    exit 1
}
echo "PASS: vcan smoke ($(cat "$out/mode")), $((t1 - t0)) ms"
