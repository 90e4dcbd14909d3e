#!/usr/bin/env bash
# Exit 0 when this kernel can run the vcan tests natively: an AF_CAN raw
# socket opens, and a vcan interface exists (vcan0) or can be created (as
# root in a throw-away network namespace, else directly).  Exit 1 otherwise.
# -v: print the reason on stderr.
set -u
export PATH="$PATH:/usr/sbin:/sbin"
verbose=0
[ "${1:-}" = -v ] && verbose=1
say() { if [ "$verbose" = 1 ]; then printf 'have-native-vcan: %s\n' "$*" >&2; fi; }

# Let the kernel load the modules if they exist (harmless when it cannot).
modprobe -q can_raw 2>/dev/null
modprobe -q vcan 2>/dev/null

if ! /usr/bin/python3 -c '
import socket, sys
try:
    socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW).close()
except OSError as e:
    print(e, file=sys.stderr); sys.exit(1)
' 2>/dev/null; then
    say "no: socket(AF_CAN, SOCK_RAW, CAN_RAW) fails on this kernel ($(uname -r))"
    exit 1
fi
if ip -d link show vcan0 2>/dev/null | grep -qw vcan; then
    say "yes: AF_CAN works and vcan0 exists"
    exit 0
fi
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null 2>&1; then
    if unshare --net -- ip link add dev vcan0 type vcan 2>/dev/null; then
        say "yes: AF_CAN works and vcan interfaces can be created"
        exit 0
    fi
elif ip link add dev pssmprobe0 type vcan 2>/dev/null; then
    ip link del dev pssmprobe0 2>/dev/null
    say "yes: AF_CAN works and vcan interfaces can be created"
    exit 0
fi
say "no: AF_CAN works but no vcan0 and 'ip link add type vcan' fails"
exit 1
