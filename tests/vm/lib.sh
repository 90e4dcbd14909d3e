# Shared helpers of the tests/vm scripts (sourced, not run).
#
# Cache folder (outside the repo) for the Debian kernel and the initramfs:
#   $PSSM_VM_CACHE, else $XDG_CACHE_HOME/pssm-vm, else /var/cache/pssm-vm when
#   writable (root), else $HOME/.cache/pssm-vm.

pssm_vm_cache_dir() {
    if [ -n "${PSSM_VM_CACHE:-}" ]; then
        printf '%s\n' "$PSSM_VM_CACHE"
    elif [ -n "${XDG_CACHE_HOME:-}" ]; then
        printf '%s\n' "$XDG_CACHE_HOME/pssm-vm"
    elif [ -w /var/cache ] || [ -w /var/cache/pssm-vm ]; then
        printf '%s\n' /var/cache/pssm-vm
    else
        printf '%s\n' "${HOME:-/tmp}/.cache/pssm-vm"
    fi
}

pssm_vm_die() {
    printf 'pssm-vm: error: %s\n' "$*" >&2
    exit "${PSSM_VM_DIE_STATUS:-1}"
}

pssm_vm_note() {
    printf 'pssm-vm: %s\n' "$*" >&2
}
