#!/usr/bin/env bash
# Float/double guard: code compiled for one real type links against its own
# library and fails to link against the other (the float build's
# _encode/_decode carry a _f32 suffix), so a missing -DPSSM_CAN_REAL_FLOAT is
# a build error, not silently wrong values.
set -u
ROOT=${PSSM_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
BUILD=${PSSM_BUILD:-$ROOT/build}
O=$BUILD/host
cd "$ROOT" || exit 1
for l in "$O/lib/libpssm_can_fw.a" "$O/lib/libpssm_can_rig.a"; do
    [ -f "$l" ] || { echo "missing $l (make BOARD=host all)"; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/user.c" <<'C'
#include <stdio.h>
#include "pssm_can_engine_io.h"
int main(void)
{
    uint16_t raw = pssm_can_eng_speeds_n1a_rpm_encode((pssm_can_real_t)12000.25);
    printf("%u %.2f\n", (unsigned)raw, (double)pssm_can_eng_speeds_n1a_rpm_decode(raw));
    return raw == 48001u ? 0 : 1;
}
C
CC=${CC:-gcc}
FLAGS="-std=c11 -Wall -Wextra -Werror -Ihal/include -I$O/gen"
fail=0
$CC $FLAGS -DPSSM_CAN_REAL_FLOAT=1 -o "$tmp/fw_ok" "$tmp/user.c" "$O/lib/libpssm_can_fw.a" && "$tmp/fw_ok" || { echo "FAIL: float user + fw lib"; fail=1; }
$CC $FLAGS -o "$tmp/rig_ok" "$tmp/user.c" "$O/lib/libpssm_can_rig.a" && "$tmp/rig_ok" || { echo "FAIL: double user + rig lib"; fail=1; }
if $CC $FLAGS -o "$tmp/bad1" "$tmp/user.c" "$O/lib/libpssm_can_fw.a" 2>/dev/null; then
    echo "FAIL: double user linked against the float library"
    fail=1
fi
if $CC $FLAGS -DPSSM_CAN_REAL_FLOAT=1 -o "$tmp/bad2" "$tmp/user.c" "$O/lib/libpssm_can_rig.a" 2>/dev/null; then
    echo "FAIL: float user linked against the double library"
    fail=1
fi
exit $fail
