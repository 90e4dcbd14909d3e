#!/usr/bin/env bash
# Fetch the Debian kernel that the SocketCAN VM boots (tests/vm/run-in-vm.sh).
#
# Idempotent: resolves the current linux-image-<abi>-amd64 package that
# linux-image-amd64 depends on, and when that version is not in the cache yet
# downloads it with `apt-get download`, unpacks it with `dpkg -x` and runs
# `depmod -b` on the unpacked tree (the package ships no modules.dep).  The
# kernel is never installed on the host.  Layout of the cache (see lib.sh):
#   kernel/<package>_<version>/     unpacked package, with a .complete marker
#   kernel/current -> <package>_<version>
# Older unpacked kernels are removed.  Without apt lists or network, an
# already cached kernel is kept and used.  Exit 0 when a kernel is ready.
#
# Usage: fetch-kernel.sh [--print]   (--print: print the kernel folder)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=lib.sh
. "$here/lib.sh"

print=0
case "${1:-}" in
--print) print=1 ;;
"") ;;
-h | --help)
    sed -n '2,16p' "$0"
    exit 0
    ;;
*) pssm_vm_die "unknown option '$1' (usage: fetch-kernel.sh [--print])" ;;
esac

cache=$(pssm_vm_cache_dir)
kdir=$cache/kernel
mkdir -p "$kdir" || pssm_vm_die "cannot create cache folder $kdir"
# One fetch at a time (parallel test runs share the cache).
exec 9>"$kdir/.lock"
flock 9 || pssm_vm_die "cannot lock $kdir/.lock"

for tool in apt-cache apt-get dpkg depmod; do
    command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] || [ -x "/sbin/$tool" ] ||
        pssm_vm_die "'$tool' not found (needs a Debian system with apt, dpkg and kmod)"
done
export PATH="$PATH:/usr/sbin:/sbin"

have_current() { [ -f "$kdir/current/.complete" ]; }

finish() { # $1: folder name under kernel/
    ln -sfn "$1" "$kdir/current.tmp.$$"
    mv -T "$kdir/current.tmp.$$" "$kdir/current"
    # Keep only the current kernel (and in-progress downloads of others).
    local d
    for d in "$kdir"/linux-image-*; do
        [ -d "$d" ] || continue
        [ "$(basename "$d")" = "$1" ] && continue
        rm -rf "$d"
    done
    if [ "$print" = 1 ]; then printf '%s\n' "$kdir/$1"; fi
    exit 0
}

resolve() { # prints "<package> <version>" of the current kernel, or nothing
    local pkg ver
    pkg=$(apt-cache depends linux-image-amd64 2>/dev/null |
        awk '$1 == "Depends:" && $2 ~ /^linux-image-[0-9]/ { print $2; exit }')
    [ -n "$pkg" ] || return 0
    ver=$(apt-cache policy "$pkg" 2>/dev/null | awk '$1 == "Candidate:" { print $2; exit }')
    [ -n "$ver" ] && [ "$ver" != "(none)" ] || return 0
    printf '%s %s\n' "$pkg" "$ver"
}

updated=0
apt_update() {
    [ "$updated" = 0 ] || return 1
    updated=1
    [ "$(id -u)" -eq 0 ] || return 1
    pssm_vm_note "running apt-get update to find the kernel package"
    apt-get update -q >&2 || return 1
}

read -r pkg ver < <(resolve) || true
if [ -z "${pkg:-}" ]; then
    if have_current; then
        pssm_vm_note "apt does not resolve linux-image-amd64; using cached $(readlink "$kdir/current")"
        finish "$(readlink "$kdir/current")"
    fi
    apt_update || true
    read -r pkg ver < <(resolve) || true
    [ -n "${pkg:-}" ] || pssm_vm_die "apt cannot resolve linux-image-amd64 (no Debian apt lists? run 'apt-get update' as root)"
fi

name="${pkg}_${ver//:/%3a}"
if [ -f "$kdir/$name/.complete" ]; then
    finish "$name"
fi

pssm_vm_note "fetching kernel $pkg $ver into $kdir"
work=$(mktemp -d "$kdir/.fetch.XXXXXX")
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
dl_opts=(-q)
# apt's sandbox user cannot write into root's cache folder: download as root.
if [ "$(id -u)" -eq 0 ]; then dl_opts+=(-o APT::Sandbox::User=root); fi
if ! (cd "$work" && apt-get download "${dl_opts[@]}" "$pkg=$ver" >&2); then
    if apt_update && read -r pkg ver < <(resolve) && [ -n "${pkg:-}" ] &&
        (cd "$work" && apt-get download "${dl_opts[@]}" "$pkg=$ver" >&2); then
        name="${pkg}_${ver//:/%3a}"
    elif have_current; then
        pssm_vm_note "cannot download $pkg $ver; using cached $(readlink "$kdir/current")"
        finish "$(readlink "$kdir/current")"
    else
        pssm_vm_die "apt-get download $pkg=$ver failed (network or apt sources?); no cached kernel in $kdir"
    fi
fi
deb=$(ls "$work"/*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || pssm_vm_die "apt-get download left no .deb in $work"
dpkg -x "$deb" "$work/tree" || pssm_vm_die "dpkg -x $deb failed"
rm -f "$deb"
abi=$(ls "$work/tree/lib/modules" 2>/dev/null | head -1)
[ -n "$abi" ] && [ -f "$work/tree/boot/vmlinuz-$abi" ] ||
    pssm_vm_die "$pkg: no boot/vmlinuz-<abi> and lib/modules/<abi> in the package"
depmod -b "$work/tree" "$abi" || pssm_vm_die "depmod -b on the unpacked $pkg failed"
grep -q '/vcan\.ko' "$work/tree/lib/modules/$abi/modules.dep" ||
    pssm_vm_die "$pkg has no vcan module"
printf '%s\n' "$abi" >"$work/tree/.abi"
printf '%s %s\n' "$pkg" "$ver" >"$work/tree/.package"
touch "$work/tree/.complete"
rm -rf "${kdir:?}/$name"
mv -T "$work/tree" "$kdir/$name"
finish "$name"
