#!/usr/bin/env bash
# The schedule generator (app/schedgen/schedgen.py): byte-reproducible output for
# both engines, no dates; every broken input gives "file:line: error: ..." with
# the right line, exit status 2 and no output written.
set -u
cd "${PSSM_ROOT:-$(dirname "$0")/../../..}"
PY=${PYTHON:-/usr/bin/python3}
GEN="$PY app/schedgen/schedgen.py"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

for e in ej200_class f404_class; do
    for k in 1 2; do
        $GEN gen --engine data/engines/$e.cfg --sched data/engines/${e}_sched.cfg --out "$T/$e.$k" \
            --index "$T/$e.$k" || bad "$e: generation failed"
    done
    for f in decu_sched_tab.h decu_sched_tab.c decu_sched_index.c; do
        cmp -s "$T/$e.1/$f" "$T/$e.2/$f" || bad "$e: $f differs between two runs"
    done
    if grep -E -q '20[0-9][0-9]-[0-9][0-9]|[0-9]:[0-9][0-9]:[0-9]|/work/|/home/|/tmp/' "$T/$e.1/decu_sched_tab.h" "$T/$e.1/decu_sched_tab.c"; then
        bad "$e: date, time or absolute path in the output"
    fi
    grep -q '^extern const float decu_sched_schedules_nozzle_pjp_p1_ratio\[DECU_SCHED_SCHEDULES_NOZZLE_PJP_P1_RATIO_LEN\];' \
        "$T/$e.1/decu_sched_tab.h" || bad "$e: pjp_p1 table declaration missing"
    grep -q '^#define DECU_SCHED_SRC_HASH 0x[0-9a-f]\{16\}ULL' "$T/$e.1/decu_sched_tab.h" || bad "$e: no hash"
done
cmp -s "$T/ej200_class.1/decu_sched_tab.c" "$T/f404_class.1/decu_sched_tab.c" && bad "both engines give the same tables"

# broken inputs: name, expected line, expected text, file content (engine file: the EJ200 one)
S=data/engines/ej200_class_sched.cfg
E=data/engines/ej200_class.cfg
check_err() { # $1 case, $2 file with the error, $3 line, $4 text regex, [$5 engine file]
    local out rc eng=${5:-$E} sch=$2
    [ -z "${5:-}" ] || sch=$S
    out=$($GEN gen --engine "$eng" --sched "$sch" --out "$T/out.$1" 2>&1)
    rc=$?
    [ "$rc" -eq 2 ] || bad "$1: exit $rc, want 2 ($out)"
    echo "$out" | grep -E -q "^$(printf '%s' "$2" | sed 's/[.[\*^$/]/\\&/g'):$3: error: .*$4" ||
        bad "$1: want '$2:$3: error: ...$4', got '$out'"
    [ ! -e "$T/out.$1" ] || bad "$1: output written despite the error"
}
mk() { cp "$S" "$T/$1.cfg"; }

mk syntax; printf 'schedules = { x = [ 1.0, ; };\n' >"$T/syntax.cfg"
check_err syntax "$T/syntax.cfg" 1 "expected a value"
mk unknown_group; printf '\nextra = { a = 1.0; };\n' >>"$T/unknown_group.cfg"
check_err unknown_group "$T/unknown_group.cfg" "$(($(wc -l <"$S") + 2))" "unknown group"
mk string; sed -i 's/tbt_max_k = 1400.0;/tbt_max_k = "hot";/' "$T/string.cfg"
check_err string "$T/string.cfg" "$(grep -n 'tbt_max_k = 1400.0' "$S" | cut -d: -f1)" "schedules.limits.tbt_max_k': string not supported"
mk mixed; sed -i 's/ratio = \[ 1.0559,/ratio = [ "a",/' "$T/mixed.cfg"
check_err mixed "$T/mixed.cfg" "$(grep -n 'ratio = \[ 1.0559' "$S" | cut -d: -f1)" "differ in type"
mk dup; sed -i 's/^  pla_idle_deg = 20.0;/  pla_idle_deg = 20.0;  pla_idle_deg = 21.0;/' "$T/dup.cfg"
check_err dup "$T/dup.cfg" "$(grep -n '^  pla_idle_deg' "$S" | cut -d: -f1)" "duplicate setting 'pla_idle_deg'"
mk collide; sed -i 's/^  limits = {/  limits_n1_max_pct = 1.0;\n  limits = {/' "$T/collide.cfg"
check_err collide "$T/collide.cfg" "$(($(grep -n 'n1_max_pct = 103.0' "$S" | cut -d: -f1) + 1))" "already used"
mk empty; sed -i 's/rh0 = { dp_set_pa = 0.5e6;  pos_frac = \[ 0.0, 1.0 \];/rh0 = { dp_set_pa = 0.5e6;  pos_frac = [ ];/' "$T/empty.cfg"
check_err empty "$T/empty.cfg" "$(grep -n 'rh0 = {' "$S" | cut -d: -f1)" "decu.act.rh0.pos_frac': empty array"
mk huge; sed -i 's/p3_max_pa = 3.2e6;/p3_max_pa = 3.2e60;/' "$T/huge.cfg"
check_err huge "$T/huge.cfg" "$(grep -n 'p3_max_pa = 3.2e6' "$S" | cut -d: -f1)" "not a finite float"
mk nodecu; sed -i '/^decu = {/,$d' "$T/nodecu.cfg"
check_err nodecu "$T/nodecu.cfg" 1 "key 'decu': missing group"
check_err missing "$T/none.cfg" 0 "cannot read file"
sed 's/n2_ref_rpm = 16800.0;//' "$E" >"$T/eng.cfg"
check_err engine_key "$T/eng.cfg" "$(grep -n 'design = {' "$E" | cut -d: -f1)" "engine.design.n2_ref_rpm': missing" "$T/eng.cfg"
# group monitor (build_monitor): every key known, per-signal arrays complete, ranges
mk mon_typo; sed -i 's/p3_tol_frac = 0.15;/p3_tol_fraq = 0.15;/' "$T/mon_typo.cfg"
check_err mon_typo "$T/mon_typo.cfg" "$(grep -n 'p3_tol_frac = 0.15;' "$S" | cut -d: -f1)" "monitor.analytic.p3_tol_fraq': unknown key"
mk mon_len; sed -i 's/frozen = \[ 0, 0, 0, 0, 1,/frozen = [ 0, 0, 0, 1,/' "$T/mon_len.cfg"
check_err mon_len "$T/mon_len.cfg" "$(grep -n 'frozen = \[' "$S" | cut -d: -f1)" "monitor.sig.frozen': 17 values expected"
mk mon_range; sed -i 's/t1_tol_k = 3.0;/t1_tol_k = 300.0;/' "$T/mon_range.cfg"
check_err mon_range "$T/mon_range.cfg" "$(grep -n 't1_tol_k = 3.0;' "$S" | cut -d: -f1)" "monitor.analytic.t1_tol_k': value 300.0 outside"
mk mon_order; sed -i 's/n2c_pct = \[ 60.0, 62.867,/n2c_pct = [ 63.0, 62.867,/' "$T/mon_order.cfg"
check_err mon_order "$T/mon_order.cfg" "$(grep -n 'p3_p1 = { n2c_pct' "$S" | cut -d: -f1)" "p3_p1.n2c_pct': breakpoints must ascend"
mk mon_none; sed -i '/^monitor = {/,$d' "$T/mon_none.cfg"
check_err mon_none "$T/mon_none.cfg" 1 "key 'monitor': missing group"

if [ "$fails" -ne 0 ]; then
    echo "$fails failure(s)"
    exit 1
fi
echo "schedgen: reproducible for both engines, 16 broken inputs rejected with file:line"
