#!/usr/bin/env bash
# Run a command with real SocketCAN (vcan) interfaces: inside a small Linux VM
# (qemu, TCG) when this kernel has no CAN support, or natively when it has
# (--native-if-possible).  See docs/vm.md.
#
# Usage: run-in-vm.sh [options] -- COMMAND [ARGS...]
#        run-in-vm.sh [options] --shell
#
#   --vcan N              create vcan0..vcan(N-1), up (default 1; 0 allowed)
#   --mtu 16|72           MTU of those interfaces: 16 classic CAN only, 72 CAN
#                         FD capable (default 72, as vcan creates them)
#   --module NAME         also load NAME at boot: can-isotp, can-j1939 or vxcan
#                         (repeatable; natively: modprobe)
#   --timeout S           kill the VM (or the native command) after S seconds
#                         and exit 124 (default 300; boot included)
#   --mem M               guest memory, MiB (default 1024)
#   --smp N               guest CPUs (default 1: under TCG a second vCPU makes
#                         process-to-process wakeups 4-30x slower, docs/vm.md)
#   --out DIR             writable folder shared with the guest at the same
#                         path (default: a temporary folder, removed at exit);
#                         the command sees it as $PSSM_VM_OUT
#   --native-if-possible  run COMMAND directly when have-native-vcan.sh says
#                         the kernel can do vcan (as root: in a private network
#                         namespace with fresh vcan interfaces)
#   --shell               boot, set everything up, then an interactive busybox
#                         shell on the console instead of COMMAND
#   --timing FILE         write boot and run times (key=value lines) to FILE
#   --verbose             kernel console and harness notes to stderr
#
# The guest chroots into the host's root, shared read-only over 9p, so host
# binaries run unchanged, in the caller's working directory, with the
# caller's exported environment plus PSSM_VM=1 and PSSM_VM_OUT (the native
# path sets PSSM_VM=0).  /tmp shows the host's /tmp with a guest tmpfs layered
# on top (overlayfs: writes stay in the guest); /run and /dev/shm are tmpfs.  COMMAND's stdin is /dev/null; its stdout and stderr
# are streamed to ours (separately).  Exit status: COMMAND's; 124 on timeout;
# 125 when the VM or the harness failed (the console tail is printed).
#
# Environment: PSSM_VM_MODE=auto|vm|native (with --native-if-possible: auto
# chooses, vm forces the VM, native fails when native vcan is impossible);
# PSSM_VM_CACHE (cache folder, see lib.sh); PSSM_VM_QEMU (qemu binary).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=lib.sh
. "$here/lib.sh"
# shellcheck disable=SC2034 # read by pssm_vm_die in lib.sh
PSSM_VM_DIE_STATUS=125
export PATH="$PATH:/usr/sbin:/sbin"

vcan=1
mtu=72
extra_modules=""
timeout_s=300
mem_mib=1024
smp=1
timing=""
out=""
native_ok=0
shell=0
verbose=0

usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2; }
need_arg() { [ $# -ge 2 ] && [ -n "$2" ] || pssm_vm_die "option $1 needs a value"; }
is_uint() { [[ "$1" =~ ^[0-9]+$ ]]; }

while [ $# -gt 0 ]; do
    case "$1" in
    --vcan)
        need_arg "$@"
        is_uint "$2" && [ "$2" -le 64 ] || pssm_vm_die "--vcan '$2': want 0..64"
        vcan=$2
        shift 2
        ;;
    --module)
        need_arg "$@"
        case "$2" in can-isotp | can-j1939 | vxcan) ;; *) pssm_vm_die "--module '$2': want can-isotp, can-j1939 or vxcan" ;; esac
        extra_modules="$extra_modules $2"
        shift 2
        ;;
    --mtu)
        need_arg "$@"
        [ "$2" = 16 ] || [ "$2" = 72 ] || pssm_vm_die "--mtu '$2': want 16 (classic CAN) or 72 (CAN FD)"
        mtu=$2
        shift 2
        ;;
    --timeout)
        need_arg "$@"
        is_uint "$2" && [ "$2" -ge 1 ] || pssm_vm_die "--timeout '$2': want whole seconds >= 1"
        timeout_s=$2
        shift 2
        ;;
    --mem)
        need_arg "$@"
        is_uint "$2" && [ "$2" -ge 128 ] && [ "$2" -le 16384 ] || pssm_vm_die "--mem '$2': want 128..16384 MiB"
        mem_mib=$2
        shift 2
        ;;
    --smp)
        need_arg "$@"
        is_uint "$2" && [ "$2" -ge 1 ] && [ "$2" -le 16 ] || pssm_vm_die "--smp '$2': want 1..16"
        smp=$2
        shift 2
        ;;
    --out)
        need_arg "$@"
        out=$2
        shift 2
        ;;
    --timing)
        need_arg "$@"
        timing=$2
        shift 2
        ;;
    --native-if-possible) native_ok=1 && shift ;;
    --shell) shell=1 && shift ;;
    --verbose | -v) verbose=1 && shift ;;
    -h | --help) usage && exit 0 ;;
    --)
        shift
        break
        ;;
    *) pssm_vm_die "unknown option '$1' (see --help; put the command after --)" ;;
    esac
done
if [ "$shell" = 0 ] && [ $# -eq 0 ]; then
    pssm_vm_die "no command given (usage: run-in-vm.sh [options] -- COMMAND [ARGS...])"
fi
if [ "$shell" = 1 ] && [ $# -ne 0 ]; then
    pssm_vm_die "--shell takes no command"
fi
mode=${PSSM_VM_MODE:-auto}
case "$mode" in auto | vm | native) ;; *) pssm_vm_die "PSSM_VM_MODE='$mode': want auto, vm or native" ;; esac

note() { if [ "$verbose" = 1 ]; then pssm_vm_note "$*"; fi; }
now_ms() { date +%s%3N; }
t_start=$(now_ms)

cwd=$(pwd -P)
tmp_root=${TMPDIR:-/tmp}
own_out=0
if [ -z "$out" ]; then
    out=$(mktemp -d "$tmp_root/pssm-vm-out.XXXXXX") || pssm_vm_die "mktemp failed"
    own_out=1
else
    mkdir -p -- "$out" || pssm_vm_die "cannot create --out folder '$out'"
    out=$(cd -- "$out" && pwd -P) || pssm_vm_die "cannot enter --out folder"
fi
case "$out" in *[[:space:]]* | *,* | *\'* | *\\*) pssm_vm_die "--out path must not contain spaces, commas, quotes or backslashes: '$out'" ;; esac
ctl=""
qpid=""
relays=()
cleanup() {
    if [ -n "$qpid" ]; then kill "$qpid" 2>/dev/null; fi
    if [ "${#relays[@]}" -ne 0 ]; then kill "${relays[@]}" 2>/dev/null; fi
    if [ -n "$ctl" ]; then rm -rf -- "$ctl"; fi
    if [ "$own_out" = 1 ]; then rm -rf -- "$out"; fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# ---------------------------------------------------------------------------
# Native path: the kernel has CAN.  As root, a private network namespace
# with its own vcan interfaces (no clash with other runs, nothing to clean);
# otherwise existing vcan interfaces are used.
# ---------------------------------------------------------------------------
run_native() {
    export PSSM_VM_OUT=$out PSSM_VM=0
    local setup
    # shellcheck disable=SC2016
    setup='set -e
ip link set lo up
i=0
while [ "$i" -lt "$1" ]; do
  ip link show "vcan$i" >/dev/null 2>&1 || ip link add dev "vcan$i" type vcan
  ip link set "vcan$i" down
  ip link set "vcan$i" mtu "$2"
  ip link set "vcan$i" up
  i=$((i + 1))
done
shift 2
exec "$@"'
    local rc m
    for m in $extra_modules; do
        [ -d "/sys/module/${m//-/_}" ] || modprobe "$m" || pssm_vm_die "native: modprobe $m failed"
    done
    if [ "$(id -u)" -eq 0 ] && unshare --net -- true 2>/dev/null; then
        note "native: private network namespace with $vcan vcan interface(s)"
        timeout -k 5 "$timeout_s" unshare --net -- /bin/sh -c "$setup" sh "$vcan" "$mtu" "$@" </dev/null
        rc=$?
    else
        local i=0
        while [ "$i" -lt "$vcan" ]; do
            ip link show "vcan$i" >/dev/null 2>&1 ||
                pssm_vm_die "native: vcan$i missing and not root to create it"
            i=$((i + 1))
        done
        note "native: using the existing vcan interfaces"
        timeout -k 5 "$timeout_s" "$@" </dev/null
        rc=$?
    fi
    [ "$rc" -eq 124 ] && pssm_vm_note "timeout after ${timeout_s} s (native)"
    if [ -n "$timing" ]; then
        printf 'mode=native\nhost_total_ms=%s\n' "$(($(now_ms) - t_start))" >"$timing"
    fi
    return "$rc"
}

if [ "$native_ok" = 1 ] && [ "$shell" = 0 ] && [ "$mode" != vm ]; then
    if "$here/have-native-vcan.sh"; then
        run_native "$@"
        exit $?
    elif [ "$mode" = native ]; then
        pssm_vm_die "PSSM_VM_MODE=native but this kernel cannot do vcan ($("$here/have-native-vcan.sh" -v 2>&1 | tail -1))"
    fi
fi

# ---------------------------------------------------------------------------
# VM path.
# ---------------------------------------------------------------------------
qemu=${PSSM_VM_QEMU:-qemu-system-x86_64}
command -v "$qemu" >/dev/null 2>&1 || pssm_vm_die "$qemu not found (apt-get install qemu-system-x86)"
busybox=""
for b in /bin/busybox /usr/bin/busybox; do
    # (grep without -q: with pipefail, an early exit of grep fails the pipe)
    if [ -x "$b" ] && "$b" --list 2>/dev/null | grep -x cpio >/dev/null &&
        ! { command -v ldd >/dev/null && ldd "$b" >/dev/null 2>&1; }; then
        busybox=$b
        break
    fi
done
[ -n "$busybox" ] || pssm_vm_die "no static busybox with cpio (apt-get install busybox-static)"

cache=$(pssm_vm_cache_dir)
kdir=$cache/kernel/current
if [ ! -f "$kdir/.complete" ]; then
    note "no kernel in $cache yet: fetching"
    "$here/fetch-kernel.sh" >&2 || pssm_vm_die "no kernel for the VM (tests/vm/fetch-kernel.sh failed)"
fi
kdir=$(cd "$kdir" && pwd -P) || pssm_vm_die "kernel cache $kdir unreadable"
abi=$(cat "$kdir/.abi")
vmlinuz=$kdir/boot/vmlinuz-$abi
moddir=$kdir/lib/modules/$abi
[ -r "$vmlinuz" ] && [ -f "$moddir/modules.dep" ] || pssm_vm_die "kernel cache $kdir incomplete (rm -rf it and run fetch-kernel.sh)"

# Boot the uncompressed kernel through its PVH entry when possible: saves the
# in-guest decompression of the bzImage, about 2.5 s under TCG.
kernel=$vmlinuz
if grep -q '^CONFIG_PVH=y' "$kdir/boot/config-$abi" 2>/dev/null; then
    if [ ! -s "$kdir/vmlinux-$abi" ]; then
        exec 8>"$cache/.build.lock" && flock 8
        [ -s "$kdir/vmlinux-$abi" ] || /usr/bin/python3 - "$vmlinuz" "$kdir/vmlinux-$abi" <<'PY'

import lzma, os, sys, zlib
src, dst = sys.argv[1], sys.argv[2]
data = open(src, "rb").read()
out = None
i = data.find(b"\xfd7zXZ\x00")
if i >= 0:
    out = lzma.LZMADecompressor(format=lzma.FORMAT_XZ).decompress(data[i:])
else:
    i = data.find(b"\x1f\x8b\x08")
    if i >= 0:
        out = zlib.decompressobj(16 + zlib.MAX_WBITS).decompress(data[i:])
if not out or out[:4] != b"\x7fELF":
    sys.exit(1)
tmp = "%s.tmp.%d" % (dst, os.getpid())
try:
    with open(tmp, "wb") as f:
        f.write(out)
    os.replace(tmp, dst)
except OSError:
    if os.path.exists(tmp):
        os.unlink(tmp)
    raise
PY
        exec 8>&-
    fi
    [ -s "$kdir/vmlinux-$abi" ] && kernel=$kdir/vmlinux-$abi
fi

# Modules, in load order (dependencies first, from modules.dep).
modules_wanted="can can-raw can-bcm can-gw can-dev vcan virtio_pci 9pnet_virtio 9p overlay"
# In the initramfs too, loaded on request (--module); their dependencies are
# in the list above.
modules_optional="can-isotp can-j1939 vxcan"

self_hash=$(cat "$0" "$here/lib.sh" | sha256sum | cut -c1-16)
key=$(printf '%s\n' "$abi" "$kdir" "$modules_wanted" "$modules_optional" "$self_hash" | sha256sum | cut -c1-16)
initrd_dir=$cache/initramfs
initrd=$initrd_dir/initramfs-$abi-$key.cpio

# modpath NAME -> path relative to $moddir of NAME's module file (- and _ equal)
modpath() {
    local re=${1//[-_]/[-_]}
    grep -oE "^([^:]*/)?${re}\.ko(\.xz|\.zst|\.gz)?:" "$moddir/modules.dep" | head -1 | tr -d :
}
builtin_mod() {
    local re=${1//[-_]/[-_]}
    grep -qE "(^|/)${re}\.ko$" "$moddir/modules.builtin" 2>/dev/null
}
declare -A seen=()
load_order=()
visit() { # $1 relative module path
    local p=$1 deps d
    [ -n "${seen[$p]:-}" ] && return 0
    seen[$p]=1
    deps=$(grep -E "^${p//./\\.}:" "$moddir/modules.dep" | head -1 | cut -d: -f2)
    for d in $deps; do visit "$d"; done
    load_order+=("$p")
}
optional_paths=()
resolve_modules() {
    local m p
    for m in $modules_wanted; do
        p=$(modpath "$m")
        if [ -z "$p" ]; then
            builtin_mod "$m" && continue
            pssm_vm_die "module $m not found in $moddir"
        fi
        visit "$p"
    done
    for m in $modules_optional; do
        p=$(modpath "$m")
        [ -n "$p" ] && [ -z "${seen[$p]:-}" ] && optional_paths+=("$p")
    done
}
# copy_module PATH LIST: decompress/copy one module into the initramfs tree
# (cwd = the build folder) and append its file name to LIST.
copy_module() {
    local p=$1 list=$2 b
    b=$(basename "$p")
    case "$b" in
    *.ko.xz) xz -dc "$moddir/$p" >"root/lib/modules/${b%.xz}" 2>/dev/null ||
        "$busybox" xz -dc "$moddir/$p" >"root/lib/modules/${b%.xz}" ;;
    *.ko.zst) zstd -qdc "$moddir/$p" >"root/lib/modules/${b%.zst}" ;;
    *.ko.gz) gzip -dc "$moddir/$p" >"root/lib/modules/${b%.gz}" ;;
    *.ko) cp "$moddir/$p" "root/lib/modules/$b" ;;
    *) return 3 ;;
    esac
    b=${b%.xz}
    b=${b%.zst}
    echo "${b%.gz}" >>"$list"
}

write_init() { # the guest's /init, busybox sh
    cat <<'INIT'
#!/bin/busybox sh
# PSSM VM init (generated by tests/vm/run-in-vm.sh).
export PATH=/bin
/bin/busybox --install -s /bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
say() { echo "pssm-vm-init: $*" >/dev/console; }
die() {
    say "FAILED: $*"
    [ -d /ctl/ok ] && echo "$*" >/ctl/error
    sync
    poweroff -f
}
while read -r m; do
    insmod "/lib/modules/$m" || die "insmod $m"
done </modules.list
mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144 ctl /ctl || die "mount ctl share"
mkdir /ctl/ok 2>/dev/null
. /ctl/params || die "read /ctl/params"
for m in $PSSM_MODULES; do
    f=$(grep -E "^$(echo "$m" | sed 's/[-_]/[-_]/g')\.ko\$" /modules.optional)
    [ -n "$f" ] || die "module $m is not in the initramfs"
    insmod "/lib/modules/$f" || die "insmod $f"
done

ip link set lo up || die "lo up"
i=0
while [ "$i" -lt "$PSSM_VCAN" ]; do
    ip link add dev "vcan$i" type vcan || die "ip link add vcan$i"
    ip link set "vcan$i" mtu "$PSSM_MTU" || die "ip link set vcan$i mtu $PSSM_MTU"
    ip link set "vcan$i" up || die "ip link set vcan$i up"
    i=$((i + 1))
done
cut -d' ' -f1 /proc/uptime >/ctl/vcan_up_s

R=/newroot
mount -t 9p -o "trans=virtio,version=9p2000.L,msize=262144,$PSSM_ROOT_OPTS,ro" root $R || die "mount host root"
mount -t proc proc $R/proc || die "proc"
mount -t sysfs sysfs $R/sys || die "sysfs"
mount -t devtmpfs devtmpfs $R/dev || die "devtmpfs"
mkdir -p $R/dev/pts $R/dev/shm
mount -t devpts devpts $R/dev/pts
mount -t tmpfs tmpfs $R/dev/shm
# /tmp: the host's /tmp (read-only lower layer: the caller's files, a repo
# cloned below /tmp) with a guest tmpfs on top for writes; plain tmpfs when
# overlayfs fails.
mount -o bind $R/tmp /hosttmp || die "bind /tmp"
mount -t tmpfs -o mode=755 tmpfs /tmpup || die "tmpfs for /tmp"
mkdir -p /tmpup/upper /tmpup/work
chmod 1777 /tmpup/upper
if ! mount -t overlay -o lowerdir=/hosttmp,upperdir=/tmpup/upper,workdir=/tmpup/work overlay $R/tmp; then
    say "overlayfs on /tmp failed: plain tmpfs"
    mount -t tmpfs -o mode=1777 tmpfs $R/tmp || die "tmpfs /tmp"
    case "$PSSM_CWD" in
    /tmp/*)
        mkdir -p "$R$PSSM_CWD"
        mount -o bind "/hosttmp${PSSM_CWD#/tmp}" "$R$PSSM_CWD" || die "bind $PSSM_CWD"
        ;;
    esac
fi
mount -t tmpfs -o mode=755 tmpfs $R/run || die "tmpfs /run"
mkdir -p "$R$PSSM_OUT" 2>/dev/null
mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144 out "$R$PSSM_OUT" || die "mount out share at $PSSM_OUT"
mkdir -p $R/run/pssm-vm
cp /ctl/cmd.sh $R/run/pssm-vm/cmd.sh || die "copy cmd.sh"
cut -d' ' -f1 /proc/uptime >/ctl/ready_s

if [ "$PSSM_SHELL" = 1 ]; then
    echo "pssm-vm shell: host root (read-only) at $R, outputs at $R$PSSM_OUT;"
    echo "  'chroot $R /bin/bash' for host tools; 'exit' powers off."
    cd $R
    setsid cttyhack sh
    rc=$?
else
    stty -F /dev/ttyS1 raw -echo
    stty -F /dev/ttyS2 raw -echo
    chroot $R "$PSSM_BASH" /run/pssm-vm/cmd.sh </dev/null >/dev/ttyS1 2>/dev/ttyS2
    rc=$?
    # tcsetattr(TCSADRAIN): wait until the serial ports sent everything.
    stty -F /dev/ttyS1 raw -echo
    stty -F /dev/ttyS2 raw -echo
fi
cut -d' ' -f1 /proc/uptime >/ctl/done_s
echo "$rc" >/ctl/status
sync
umount "$R$PSSM_OUT" 2>/dev/null
poweroff -f
INIT
}

build_initrd() {
    resolve_modules
    mkdir -p "$initrd_dir" || pssm_vm_die "cannot create $initrd_dir"
    local w
    w=$(mktemp -d "$initrd_dir/.build.XXXXXX") || pssm_vm_die "mktemp in $initrd_dir"
    (
        set -e
        cd "$w"
        mkdir -p root/bin root/lib/modules root/proc root/sys root/dev root/ctl root/newroot root/hosttmp root/tmpup root/tmp
        cp "$busybox" root/bin/busybox
        write_init >root/init
        chmod 755 root/init
        : >root/modules.list
        : >root/modules.optional
        for p in "${load_order[@]}"; do
            copy_module "$p" root/modules.list
        done
        for p in "${optional_paths[@]}"; do
            copy_module "$p" root/modules.optional
        done
        cd root
        find . | sort | "$busybox" cpio -o -H newc >../initrd.cpio 2>/dev/null
    ) || {
        rm -rf "$w"
        pssm_vm_die "building the initramfs failed"
    }
    mv -f "$w/initrd.cpio" "$initrd"
    rm -rf "$w"
    # Drop stale initramfs images (other script or kernel versions).
    find "$initrd_dir" -maxdepth 1 -name 'initramfs-*.cpio' ! -name "$(basename "$initrd")" -mtime +1 -delete 2>/dev/null
    note "built $initrd"
}
if [ ! -s "$initrd" ]; then
    exec 8>"$cache/.build.lock" && flock 8
    [ -s "$initrd" ] || build_initrd
    exec 8>&-
fi

# Control share: parameters and the command for the guest, status back.
ctl=$(mktemp -d "$tmp_root/pssm-vm-ctl.XXXXXX") || pssm_vm_die "mktemp failed"
{
    printf 'PSSM_VCAN=%s\n' "$vcan"
    printf 'PSSM_MTU=%s\n' "$mtu"
    printf "PSSM_MODULES='%s'\n" "$extra_modules"
    printf 'PSSM_SHELL=%s\n' "$shell"
    printf "PSSM_CWD='%s'\n" "${cwd//\'/\'\\\'\'}"
    printf "PSSM_OUT='%s'\n" "$out"
    printf "PSSM_BASH='%s'\n" "$BASH"
    printf "PSSM_ROOT_OPTS='%s'\n" "${PSSM_VM_ROOT_OPTS:-cache=loose}"
} >"$ctl/params"
{
    echo "# generated by run-in-vm.sh: the caller's environment and command"
    export -p | grep -vE '^declare -x (BASH_[A-Z_]*|SHLVL|OLDPWD|PWD|_)='
    printf 'export PSSM_VM=1 PSSM_VM_OUT=%q\n' "$out"
    printf 'cd -- %q || exit 125\n' "$cwd"
    printf 'exec'
    printf ' %q' "$@"
    printf '\n'
} >"$ctl/cmd.sh"

console=$ctl/console.log
qargs=(
    -nodefaults -no-user-config -nographic -no-reboot
    -machine "${PSSM_VM_MACHINE:-q35}" -cpu "${PSSM_VM_CPU:-max}" -smp "$smp" -m "$mem_mib"
    -kernel "${PSSM_VM_KERNEL:-$kernel}" -initrd "$initrd"
    -append "console=ttyS0 ${PSSM_VM_APPEND:-quiet} panic=-1 mitigations=off cryptomgr.notests"
    -net none
    -virtfs "local,path=${ctl//,/,,},mount_tag=ctl,security_model=none,multidevs=remap"
    -virtfs "local,path=/,mount_tag=root,security_model=none,readonly=on,multidevs=remap"
    -virtfs "local,path=$out,mount_tag=out,security_model=none,multidevs=remap"
)
# The guest's stdout/stderr (ttyS1/ttyS2) reach ours through FIFOs and relay
# processes that write to our own file descriptors: qemu reopening
# /proc/self/fd/1 would get its own file offset and overwrite the caller's
# output when that is a plain file.
relays=()
relay() { # $1 fifo, $2 target fd, [$3 copy-to file]
    mkfifo "$1" || pssm_vm_die "mkfifo $1"
    if [ -n "${3:-}" ]; then
        tee "$3" <"$1" >&"$2" &
    else
        cat <"$1" >&"$2" &
    fi
    relays+=($!)
}
if [ "$shell" = 1 ]; then
    qargs+=(-serial mon:stdio)
else
    if [ "$verbose" = 1 ]; then
        relay "$ctl/con.fifo" 2 "$console"
        qargs+=(-chardev "file,id=con,path=$ctl/con.fifo")
    else
        qargs+=(-chardev "file,id=con,path=$console")
    fi
    relay "$ctl/out.fifo" 1
    relay "$ctl/err.fifo" 2
    # shellcheck disable=SC2054 # commas belong to qemu's option syntax
    qargs+=(-device isa-serial,chardev=con,index=0
        -chardev "file,id=cout,path=$ctl/out.fifo" -device isa-serial,chardev=cout,index=1
        -chardev "file,id=cerr,path=$ctl/err.fifo" -device isa-serial,chardev=cerr,index=2)
fi
# shellcheck disable=SC2206
qargs+=(${PSSM_VM_QEMU_ARGS:-}) # extra qemu options, for experiments
note "qemu ${qargs[*]}"

t_boot=$(now_ms)
if [ "$shell" = 1 ]; then
    "$qemu" "${qargs[@]}"
    qrc=$?
else
    timeout -k 5 "$timeout_s" "$qemu" "${qargs[@]}" </dev/null &
    qpid=$!
    wait "$qpid"
    qrc=$?
    qpid=""
    # qemu closed the FIFOs (or never opened them when it failed early).
    # Opening a FIFO read-write never blocks: it releases a relay still
    # waiting in open(), which then reads EOF.
    for f in "$ctl"/*.fifo; do
        exec {ufd}<>"$f" && exec {ufd}>&-
    done
    wait "${relays[@]}" 2>/dev/null
    relays=()
fi
t_end=$(now_ms)

if [ -f "$ctl/vcan_up_s" ]; then
    note "guest: vcan up at $(cat "$ctl/vcan_up_s") s, ready at $(cat "$ctl/ready_s" 2>/dev/null) s of guest uptime;" \
        "host: qemu ran $((t_end - t_boot)) ms, whole $((t_end - t_start)) ms"
fi
if [ -n "$timing" ]; then
    {
        echo "mode=vm"
        echo "guest_vcan_up_s=$(cat "$ctl/vcan_up_s" 2>/dev/null)"
        echo "guest_ready_s=$(cat "$ctl/ready_s" 2>/dev/null)"
        echo "guest_done_s=$(cat "$ctl/done_s" 2>/dev/null)"
        echo "host_to_qemu_ms=$((t_boot - t_start))"
        echo "host_qemu_ms=$((t_end - t_boot))"
        echo "host_total_ms=$((t_end - t_start))"
    } >"$timing"
fi
if [ -f "$ctl/status" ]; then
    rc=$(cat "$ctl/status")
    is_uint "$rc" || rc=125
    exit "$rc"
fi
if [ "$qrc" -eq 124 ] || [ "$qrc" -eq 137 ]; then
    pssm_vm_note "timeout after ${timeout_s} s: VM killed"
    exit 124
fi
pssm_vm_note "VM failed (qemu exit $qrc)${ctl:+$([ -f "$ctl/error" ] && printf ': %s' "$(cat "$ctl/error")")}"
if [ -s "$console" ]; then
    pssm_vm_note "last console lines:"
    tail -25 "$console" >&2
fi
exit 125
