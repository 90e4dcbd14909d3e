#!/usr/bin/env bash
# The traffic half of the vcan smoke test: runs where vcan0 and vcan1 exist
# (inside the VM, or natively in a private network namespace), writes the
# candump logs to $PSSM_VM_OUT for test_vm_vcan_smoke.sh / check_smoke_logs.sh.
#
# vcan0 becomes a classic CAN interface (MTU 16); vcan1 becomes CAN FD (MTU 72).
# Frames are sent interleaved on both, so each log must hold exactly its own.
set -eu
out=${PSSM_VM_OUT:?PSSM_VM_OUT not set (run through run-in-vm.sh)}
export PATH="$PATH:/usr/sbin:/sbin"

# (vcan starts with MTU 72; the MTU changes only while the link is down)
for i in 0:16 1:72; do
    ip link set "vcan${i%:*}" down
    ip link set "vcan${i%:*}" mtu "${i#*:}"
    ip link set "vcan${i%:*}" up
done

timeout 30 candump -L -n 5 vcan0 >"$out/vcan0.log" &
p0=$!
timeout 30 candump -L -n 4 vcan1 >"$out/vcan1.log" &
p1=$!

# candump is ready once its raw receiver is in the kernel's receive lists.
wait_rx() { # $1 interface
    local i=0
    while [ "$i" -lt 200 ]; do
        if grep -Eq "^ +$1 +[0-9A-Fa-f]+ +[0-9A-Fa-f]+ .* raw\$" /proc/net/can/rcvlist_all; then
            return 0
        fi
        sleep 0.05
        i=$((i + 1))
    done
    echo "smoke: candump on $1 never registered a receiver" >&2
    cat /proc/net/can/rcvlist_all >&2
    return 1
}
wait_rx vcan0
wait_rx vcan1

cansend vcan0 123#DEADBEEF
cansend vcan1 100#01
cansend vcan0 1ABCDEF0#0011223344556677
cansend vcan1 456##1DEADBEEF0102030405
cansend vcan0 7FF#
cansend vcan1 18DB33F1##0000102030405060708090A0B0C0D0E0F101112131415161718191A1B1C1D1E1F202122232425262728292A2B2C2D2E2F303132333435363738393A3B3C3D3E3F
cansend vcan0 321#R
cansend vcan1 001##2
cansend vcan0 000#FF
# A CAN FD frame on the classic interface must be refused.
if cansend vcan0 456##1DE >"$out/fd_on_classic.err" 2>&1; then
    echo "smoke: CAN FD frame accepted on classic vcan0" >&2
    exit 1
fi

wait "$p0" "$p1"
date +%s >"$out/guest_time_s"
if [ "${PSSM_VM:-0}" = 1 ]; then echo vm; else echo native; fi >"$out/mode"
