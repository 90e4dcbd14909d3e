#!/usr/bin/env bash
# Benchmark of the SocketCAN VM (tests/vm): boot time, the smoke test, and
# the round-trip cost of CAN frames between two processes under TCG against
# native.  Prints a Markdown section (for docs/performance.md and docs/vm.md).
# Env: PSSM_BUILD (build folder, default <repo>/build), BENCH_REPS (5).
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${PSSM_BUILD:-$root/build}
reps=${BENCH_REPS:-5}
run=$here/run-in-vm.sh
pp=$build/host/bin/vm_pingpong
if [ ! -x "$pp" ]; then
    make -s -C "$root" BOARD=host BUILD="$build" "$build/host/bin/vm_pingpong" >&2 || exit 1
fi
w=$(mktemp -d "${TMPDIR:-/tmp}/pssm-vm-bench.XXXXXX") || exit 1
trap 'rm -rf "$w"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR) print v[int((NR + 1) / 2)]; else print "n/a" }'; }
key() { sed -n "s/^$1=//p" "$2"; }

# 1. boot: `true` in the VM, reps times.
: >"$w/boot"
for _ in $(seq "$reps"); do
    "$run" --timing "$w/t" -- true || exit 1
    echo "$(key guest_vcan_up_s "$w/t") $(key host_qemu_ms "$w/t") $(key host_total_ms "$w/t")" >>"$w/boot"
done
up_s=$(cut -d' ' -f1 "$w/boot" | median)
qemu_ms=$(cut -d' ' -f2 "$w/boot" | median)
total_ms=$(cut -d' ' -f3 "$w/boot" | median)
max_total_ms=$(cut -d' ' -f3 "$w/boot" | sort -g | tail -1)

# 2. the smoke test, whole.
: >"$w/smoke"
for _ in $(seq 3); do
    t0=$(date +%s%3N)
    PSSM_SKIP_VM=0 "$here/test_vm_vcan_smoke.sh" >/dev/null || exit 1
    echo $(($(date +%s%3N) - t0)) >>"$w/smoke"
done
smoke_ms=$(median <"$w/smoke")

# 3. ping-pong round trips (2 processes, 8-byte frames).
n=2000
field() { sed -n "s/.*$1=\([0-9.]*\).*/\1/p"; }
row() { # label, output line of vm_pingpong
    printf '| %s | %s | %s | %s | %s |\n' "$1" "$(field p50_us <<<"$2")" "$(field mean_us <<<"$2")" \
        "$(field p99_us <<<"$2")" "$(field frames_per_s <<<"$2")"
}
native_unix=$("$pp" unix "$n") || exit 1
native_can="n/a (no CAN in this kernel)"
if "$here/have-native-vcan.sh"; then
    native_can=$("$run" --native-if-possible -- "$pp" can vcan0 "$n") || exit 1
fi
vm1=$("$run" --smp 1 -- bash -c "'$pp' can vcan0 $n && '$pp' unix $n") || exit 1
# 4. one process per frame, as a shell test does: 200 cansend in the VM
# against 200 spawns of /bin/true natively (cansend itself cannot run here).
spawn_loop='t0=$(date +%s%N); for i in $(seq 200); do '
vm_cansend_us=$("$run" -- bash -c "$spawn_loop"'cansend vcan0 123#0011; done; echo $((($(date +%s%N) - t0) / 200000))') || exit 1
native_true_us=$(bash -c "$spawn_loop"'/bin/true; done; echo $((($(date +%s%N) - t0) / 200000))')
vm_true_us=$("$run" -- bash -c "$spawn_loop"'/bin/true; done; echo $((($(date +%s%N) - t0) / 200000))') || exit 1
vm2=$("$run" --smp 2 -- bash -c "'$pp' can vcan0 $n && '$pp' unix $n") || exit 1
# 5. CPU-bound work: floating point in awk, integer work in gzip.
cpu='TIMEFORMAT=%R; { time awk "BEGIN { s = 0; for (i = 0; i < 3000000; i++) s += sqrt(i); print s }" >/dev/null; time (head -c 20000000 /dev/zero | gzip -1 >/dev/null); } 2>&1'
read -r -d '' nat_fp nat_gz < <(bash -c "$cpu" | tr '\n' ' '; printf '\0')
read -r -d '' vm_fp vm_gz < <("$run" -- bash -c "$cpu" | tr '\n' ' '; printf '\0')
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.1f", a / b; else print "n/a" }'; }

cat <<MD
### SocketCAN VM (tests/vm)

Host: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the end; qemu TCG (no KVM),
Debian kernel $(cat "$(dirname "$(readlink -f "$(. "$here/lib.sh" && pssm_vm_cache_dir)/kernel/current/.abi")")/.package" 2>/dev/null), 1 vCPU, 1024 MiB.

| measure | median of $reps | note |
|---|---|---|
| guest uptime when vcan0 is up | ${up_s} s | kernel boot + module loads + ip link |
| qemu process, \`true\` as command | ${qemu_ms} ms | start to power-off |
| whole \`run-in-vm.sh -- true\` | ${total_ms} ms (max ${max_total_ms}) | incl. harness |
| whole vcan smoke test (median of 3) | ${smoke_ms} ms | 2 candump, 10 cansend |

Round trip of one 8-byte frame between two processes (vm_pingpong, $n rounds), microseconds:

| where | p50 | mean | p99 | frames/s |
|---|---|---|---|---|
$(row "native, AF_UNIX dgram" "$native_unix")
$(if [ "${native_can#n/a}" = "$native_can" ]; then row "native, CAN_RAW vcan0" "$native_can"; else echo "| native, CAN_RAW vcan0 | $native_can | | | |"; fi)
$(row "VM 1 vCPU, CAN_RAW vcan0" "$(sed -n 1p <<<"$vm1")")
$(row "VM 1 vCPU, AF_UNIX dgram" "$(sed -n 2p <<<"$vm1")")
$(row "VM 2 vCPU, CAN_RAW vcan0" "$(sed -n 1p <<<"$vm2")")
$(row "VM 2 vCPU, AF_UNIX dgram" "$(sed -n 2p <<<"$vm2")")

One process per frame (a shell loop of 200), microseconds per iteration:
\`cansend vcan0 123#0011\` in the VM ${vm_cansend_us}, \`/bin/true\` in the VM ${vm_true_us},
\`/bin/true\` natively ${native_true_us}.

CPU-bound work, seconds (native / VM / slowdown): awk sqrt loop 3e6
${nat_fp} / ${vm_fp} / $(ratio "$vm_fp" "$nat_fp")x; gzip -1 of 20 MB
${nat_gz} / ${vm_gz} / $(ratio "$vm_gz" "$nat_gz")x.
MD
