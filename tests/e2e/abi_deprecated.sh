#!/bin/sh
# ABI 1.0's leftovers (docs/abi.md): each use of one compiles with -Werror as
# it always did, and is a warning, naming it, with -DCHUTE_WARN_DEPRECATED
# (an error with -Werror too); the headers alone, every shipped plugin and
# every SDK example compile with -DCHUTE_WARN_DEPRECATED -Werror: none of
# them uses a leftover.
#
# usage: abi_deprecated.sh CC REPO_ROOT
set -u
cc=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
: >"$work/err"
export LC_ALL=C
inc=$root/sdk/include
cflags="-std=c11 -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L -I$inc"

# name|statement: a use of each leftover
cat >"$work/table" <<'EOF'
CHUTE_MAX_EVENTS|int a[CHUTE_MAX_EVENTS]; (void)a
CHUTE_LIST_MAX|int a[CHUTE_LIST_MAX]; (void)a
chute_list_1_0|chute_list_1_0 l = {0}; (void)l
n_events|chute_state *st = 0; (void)sizeof(st->n_events)
events|chute_state *st = 0; (void)sizeof(st->events)
canopy_type|const chute_system *sys = 0; (void)sizeof(sys->canopy_type)
chute_canopy_filling_time|(void)&chute_canopy_filling_time
EOF
while IFS='|' read -r name stmt; do
    printf '#include <chuteperf/plugin.h>\nvoid use(void);\nvoid use(void) { %s; }\n' "$stmt" \
        >"$work/use.c"
    if ! $cc $cflags -c "$work/use.c" -o "$work/o.o" 2>"$work/err"; then
        bad "$name: a use of it does not compile with -Werror"
    elif $cc $cflags -DCHUTE_WARN_DEPRECATED -c "$work/use.c" -o "$work/o.o" 2>"$work/err" ||
         ! grep -q "$name" "$work/err"; then
        echo "(not refused with -DCHUTE_WARN_DEPRECATED -Werror, naming it)" >>"$work/err"
        bad "$name: no warning with -DCHUTE_WARN_DEPRECATED"
    elif ! $cc ${cflags%%-Werror*} -DCHUTE_WARN_DEPRECATED -I"$inc" -c "$work/use.c" \
             -o "$work/o.o" 2>"$work/err"; then
        bad "$name: with -DCHUTE_WARN_DEPRECATED and without -Werror, an error"
    else
        ok "$name: compiles as before; with -DCHUTE_WARN_DEPRECATED a warning naming it"
    fi
done <"$work/table"

printf '#include <chuteperf/plugin.h>\n' >"$work/none.c"
if $cc $cflags -DCHUTE_WARN_DEPRECATED -c "$work/none.c" -o "$work/o.o" 2>"$work/err"; then
    ok "the headers alone: no warning with -DCHUTE_WARN_DEPRECATED"
else
    bad "the headers alone warn with -DCHUTE_WARN_DEPRECATED"
fi
for src in "$root"/plugins/*/*.c "$root"/sdk/examples/*/*.c; do
    if $cc $cflags -DCHUTE_WARN_DEPRECATED -c "$src" -o "$work/o.o" 2>"$work/err"; then
        ok "${src#"$root"/} uses no leftover"
    else
        bad "${src#"$root"/} uses a leftover of ABI 1.0 (or fails to compile)"
    fi
done

echo "deprecated: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
