#!/usr/bin/env bash
# PSSM test runner: `make test` calls this.
#
# 1. builds the boards the tests need (host for unit tests, x86_uxbus and
#    x86_box for the two-process rig tests), plain and with ASan+UBSan;
# 2. runs every cmocka unit test (UNIT_TESTS of the host board), plain and
#    sanitized, counting cmocka's own PASSED/FAILED lines;
# 3. runs every script test (SCRIPT_TESTS: rig, scenario, VM/vcan), each one
#    test, passed when it exits 0;
# 4. prints one closing line "N passed, N failed" and exits non-zero on any
#    failure.  Logs of every test go to build/test-logs/.
#
# Environment: JOBS (parallel make jobs), PSSM_SKIP_VM=1 skips tests that need
# the VM (they are then counted as skipped, not passed), PSSM_SKIP_SAN=1
# skips the sanitizer pass, TEST_FILTER=regex runs only matching tests.
set -u
cd "$(dirname "$0")/.."
ROOT=$PWD
JOBS=${JOBS:-$(nproc)}
BUILD=${BUILD:-build}
LOGDIR=$BUILD/test-logs
mkdir -p "$LOGDIR"
export PSSM_ROOT=$ROOT PSSM_BUILD=$ROOT/$BUILD

passed=0
failed=0
skipped=0
failed_names=()

note() { printf '%s\n' "$*"; }

build() {
    note "== make $*"
    if ! make -s -j"$JOBS" "$@" >"$LOGDIR/make-$(echo "$*" | tr ' =/' '___').log" 2>&1; then
        cat "$LOGDIR/make-$(echo "$*" | tr ' =/' '___').log" | tail -40
        note "BUILD FAILED: make $*"
        return 1
    fi
}

want() { [ -z "${TEST_FILTER:-}" ] || [[ "$1" =~ $TEST_FILTER ]]; }

run_cmocka() { # $1 label, $2 binary
    local label=$1 bin=$2 log
    log="$LOGDIR/$label.log"
    want "$label" || return 0
    local t0=$SECONDS
    CMOCKA_MESSAGE_OUTPUT=stdout timeout 600 "$bin" >"$log" 2>&1
    local rc=$?
    local dt=$((SECONDS - t0))
    local p f
    p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
    f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
    sk=$(sed -n 's/^\[  SKIPPED \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
    p=${p:-0}
    f=${f:-0}
    sk=${sk:-0}
    skipped=$((skipped + sk))
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi # crashed or sanitizer abort
    passed=$((passed + p))
    failed=$((failed + f))
    if [ "$f" -ne 0 ]; then
        failed_names+=("$label")
        note "FAIL  $label ($p passed, $f failed; log $log)"
        tail -30 "$log"
    else
        if [ "$sk" -ne 0 ]; then note "ok    $label ($p, $sk skipped) ${dt}s"; else note "ok    $label ($p) ${dt}s"; fi
    fi
}

run_script() { # $1 label, $2 script
    local label=$1 script=$2 log rc
    log="$LOGDIR/$label.log"
    want "$label" || return 0
    local t0=$SECONDS
    timeout 1200 "$script" >"$log" 2>&1
    rc=$?
    local dt=$((SECONDS - t0))
    if [ "$rc" -eq 0 ]; then
        passed=$((passed + 1))
        note "ok    $label ${dt}s"
    elif [ "$rc" -eq 77 ]; then
        skipped=$((skipped + 1))
        note "skip  $label ($(tail -1 "$log"))"
    else
        failed=$((failed + 1))
        failed_names+=("$label")
        note "FAIL  $label (exit $rc; log $log)"
        tail -40 "$log"
    fi
}

builds_ok=1
build BOARD=host unit-test all || builds_ok=0
build BOARD=x86_uxbus all || builds_ok=0
build BOARD=x86_box all || builds_ok=0
if [ "${PSSM_SKIP_SAN:-0}" != 1 ]; then
    build BOARD=host SAN=1 unit-test || builds_ok=0
fi
if [ "$builds_ok" -ne 1 ]; then
    failed=$((failed + 1))
    failed_names+=("build")
fi

for t in $(make -s BOARD=host print-UNIT_TESTS); do
    [ -x "$t" ] && run_cmocka "$(basename "$t")" "$t"
done
if [ "${PSSM_SKIP_SAN:-0}" != 1 ]; then
    for t in $(make -s BOARD=host SAN=1 print-UNIT_TESTS); do
        [ -x "$t" ] && run_cmocka "san-$(basename "$t")" "$t"
    done
fi
for s in $(make -s BOARD=host print-SCRIPT_TESTS); do
    run_script "$(basename "${s%.sh}")" "$s"
done

note ""
if [ "${#failed_names[@]}" -ne 0 ]; then
    note "failed: ${failed_names[*]}"
fi
if [ "$skipped" -ne 0 ]; then
    note "$passed passed, $failed failed, $skipped skipped"
else
    note "$passed passed, $failed failed"
fi
[ "$failed" -eq 0 ]
