#!/usr/bin/env bash
# Test of the quality gates themselves (issue 7).
#
# 1. Builds a miniature PSSM tree (tests/gates/mktree.sh: the fixture tree
#    plus the real Makefile, board fragments and gate machinery) in a temp
#    folder and requires `make check` to pass on it.
# 2. For every planted violation in tests/gates/fixtures/plants/<case>/
#    (files/ is copied over a copy of the clean tree; `case` names the gate
#    and the message expected), requires that gate to FAIL and to print the
#    expected message (an extended regex naming the file and line); the
#    cases run JOBS (default 2) at a time, their lines printed in order.
# 3. Requires `make coverage` to print its summary line and write the HTML
#    report, and `make format` to repair the mis-formatted plant.
# Exit 0 when every case behaves, 1 otherwise; prints one line per case.
set -u
here=$(cd "$(dirname "$0")" && pwd)
for tool in clang-format cppcheck clang-tidy gcc git readelf nm; do
    command -v "$tool" >/dev/null || { echo "skip: $tool not installed"; exit 77; }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/pssm-gates.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
export JOBS=${JOBS:-2}
unset BUILD
fails=0
t_check=0
t_cov=0
note() { printf '%s\n' "$*"; }

clean=$tmp/clean
t0=$SECONDS
"$here/mktree.sh" "$clean" || { note "FAIL could not make the fixture tree"; exit 1; }
if (cd "$clean" && make -s check) >"$tmp/clean.log" 2>&1; then
    t_check=$((SECONDS - t0))
    note "ok   clean tree passes make check ($(grep -c '^ok ' "$tmp/clean.log") gates ok)"
else
    note "FAIL clean tree does not pass make check:"
    cat "$tmp/clean.log"
    exit 1
fi

# Nothing may be written into the source tree (cppcheck's addon would put
# .dump/.ctu-info files beside the sources without its build dir).
stray=$(cd "$clean" && git ls-files --others | grep -v '^build/' || true)
if [ -z "$stray" ]; then
    note "ok   make check writes nothing into the source tree"
else
    note "FAIL make check wrote into the source tree: $stray"
    fails=$((fails + 1))
fi

t0=$SECONDS
if (cd "$clean" && make -s coverage) >"$tmp/cov.log" 2>&1 &&
    grep -Eq '^coverage: lines [0-9.]+% \([0-9]+/[0-9]+\), branches [0-9.]+% .* 1 unit tests' "$tmp/cov.log" &&
    [ -s "$clean/build/cov/coverage/index.html" ]; then
    note "ok   make coverage: $(grep '^coverage:' "$tmp/cov.log" | cut -c1-120)"
    t_cov=$((SECONDS - t0))
else
    note "FAIL make coverage gave no summary or no HTML report:"
    tail -20 "$tmp/cov.log"
    fails=$((fails + 1))
fi

# One planted case in its own copy of the clean tree; its lines go to
# $tmp/<case>.out, its failure count to $tmp/<case>.fails.
plant_case() {
    local dir=$1 name gate expect t log rc nf=0
    name=$(basename "$dir")
    gate=$(sed -n 's/^gate: //p' "$dir/case")
    expect=$(sed -n 's/^expect: //p' "$dir/case")
    t=$tmp/$name
    cp -a "$clean" "$t"
    cp -r "$dir/files/." "$t/"
    (cd "$t" && git add -A)
    log=$tmp/$name.log
    (
        cd "$t" || exit 2
        export GATES_BOARDS=host # one board is enough to show each gate failing
        case $gate in
        stack | borders) python3 tests/gates/gates.py build >/dev/null || exit 3 ;;
        esac
        python3 tests/gates/gates.py "$gate"
    ) >"$log" 2>&1
    rc=$?
    {
        if [ "$rc" -eq 1 ] && grep -Eq -- "$expect" "$log" && grep -q "^FAIL $gate:" "$log"; then
            note "ok   $name: gate $gate fails: $(grep -E -m1 -- "$expect" "$log" | cut -c1-150)"
        else
            note "FAIL $name: gate $gate exit $rc, expected a failure matching: $expect"
            sed 's/^/     | /' "$log" | tail -25
            nf=$((nf + 1))
        fi
        if [ "$name" = format ]; then
            if (cd "$t" && make -s format >/dev/null && make -s format-check >/dev/null); then
                note "ok   format: make format repairs it, format-check then passes"
            else
                note "FAIL format: make format did not repair the planted line"
                nf=$((nf + 1))
            fi
        fi
    } >"$tmp/$name.out"
    echo "$nf" >"$tmp/$name.fails"
    rm -rf "$t"
}

# The cases are independent (each in its own copy, one board, one gate, mostly
# one process): JOBS of them at a time, each gate with one job; the results
# are printed in the cases' order.
t_plants=$SECONDS
for dir in "$here"/fixtures/plants/*/; do
    JOBS=1 plant_case "$dir" &
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
done
wait
for dir in "$here"/fixtures/plants/*/; do
    name=$(basename "$dir")
    cat "$tmp/$name.out"
    fails=$((fails + $(cat "$tmp/$name.fails" 2>/dev/null || echo 1)))
done
note "timing: clean make check ${t_check}s, make coverage ${t_cov}s, $(ls -d "$here"/fixtures/plants/*/ | wc -l) planted cases ${JOBS} at a time $((SECONDS - t_plants))s"

n=$(ls -d "$here"/fixtures/plants/*/ | wc -l)
note "$((n + 4 - fails)) of $((n + 4)) gate checks behave"
[ "$fails" -eq 0 ]
