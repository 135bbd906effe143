#!/bin/sh
# CHUTE_TARGET_MINOR (sdk/include/chuteperf/abi.h): today's SDK building a
# plugin for an older host.  For each older minor N:
#   - the layout a plugin sees through -DCHUTE_TARGET_MINOR=N (every size,
#     offset and constant of tests/abi/layout.inc to layout_1_N.inc) is the
#     one it saw through the released header tests/abi/1.N;
#   - every libchuteperf symbol of release 1.N is declared, and every one a
#     later release added is not (tests/abi/1.*/libchuteperf.symbols);
#   - each declaration of the table below is declared from its minor on and
#     not in the minor before;
# and a real plugin built for an older minor loads and runs: the mortar
# example for 1.4 (it fails to compile for 1.3, which has no simulation),
# the sail example for 1.1, each with the minor and the frozen size of its
# minor in its header, and giving the same output as when built for today.
#
# usage: abi_target_minor.sh CC CHUTEPERF LIBCHUTEPERF REPO_ROOT EXAMPLES_DIR
set -u
cc=$1
exe=$2
lib=$3
root=$4
examples=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
: >"$work/err"
export LC_ALL=C
inc=$root/sdk/include
abi=$root/tests/abi
libdir=$(dirname "$lib")
today=$(sed -n 's/^#define CHUTE_ABI_MINOR \([0-9][0-9]*\)$/\1/p' "$inc/chuteperf/plugin.h")
cflags="-std=c11 -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L"

# compile N FILE: FILE compiled for minor N against today's headers
compile() {
    $cc $cflags -DCHUTE_TARGET_MINOR="$1" -I"$inc" -c "$2" -o "$work/o.o" 2>"$work/err"
}

# ---- Layouts -----------------------------------------------------------------
cat >"$work/print.c" <<'EOF'
#include <stddef.h>
#include <stdio.h>
extern const size_t LAYOUT[];
extern const size_t LAYOUT_COUNT;
int main(void)
{
    for (size_t i = 0; i < LAYOUT_COUNT; i++)
        printf("%zu\n", LAYOUT[i]);
    return 0;
}
EOF
n=1
while [ "$n" -le "$today" ]; do
    names="-DLAYOUT=abi_layout_1_$n -DLAYOUT_COUNT=abi_layout_1_${n}_count"
    {
        echo '#include <chuteperf/plugin.h>'
        echo '#include <stddef.h>'
        echo '#define SIZE(type) sizeof(type)'
        echo '#define SIZE_LIST sizeof(chute_list_1_0)'
        echo '#define LIST_1_0 chute_list_1_0'
        echo '#define L(x) (size_t)(x),'
        echo "const size_t abi_layout_1_$n[] = {"
        echo '#include "layout.inc"'
        i=1
        while [ "$i" -le "$n" ]; do echo "#include \"layout_1_$i.inc\""; i=$((i + 1)); done
        echo '};'
        echo "const size_t abi_layout_1_${n}_count ="
        echo "    sizeof abi_layout_1_$n / sizeof abi_layout_1_$n[0];"
    } >"$work/target_$n.c"
    if $cc -std=c11 -I"$abi/1.$n" -I"$abi" $names "$abi/layout_1_$n.c" "$work/print.c" \
           -o "$work/released" 2>"$work/err" &&
       $cc -std=c11 -DCHUTE_TARGET_MINOR="$n" -I"$inc" -I"$abi" $names "$work/target_$n.c" \
           "$work/print.c" -o "$work/target" 2>"$work/err" &&
       "$work/released" >"$work/released.txt" && "$work/target" >"$work/target.txt" &&
       test -s "$work/released.txt" &&
       diff "$work/released.txt" "$work/target.txt" >"$work/err"; then
        ok "1.$n: the layout through CHUTE_TARGET_MINOR=$n is the released header's" \
           "($(wc -l <"$work/target.txt") values)"
    else
        bad "1.$n: the layout through CHUTE_TARGET_MINOR=$n differs from tests/abi/1.$n's"
    fi
    n=$((n + 1))
done

# ---- libchuteperf's symbols ------------------------------------------------------
all=$abi/1.$today/libchuteperf.symbols
n=1
while [ "$n" -lt "$today" ]; do
    {
        echo '#include <chuteperf/plugin.h>'
        echo 'void use(void);'
        echo 'void use(void)'
        echo '{'
        sed 's/.*/    (void)\&&;/' "$abi/1.$n/libchuteperf.symbols"
        echo '}'
    } >"$work/declared.c"
    if compile "$n" "$work/declared.c"; then
        ok "1.$n: its $(wc -l <"$abi/1.$n/libchuteperf.symbols") symbols declared"
    else
        bad "1.$n: a symbol of release 1.$n is not declared for CHUTE_TARGET_MINOR=$n"
    fi
    hidden=0
    for sym in $(sort "$abi/1.$n/libchuteperf.symbols" | comm -13 - "$all"); do
        printf '#include <chuteperf/plugin.h>\nvoid use(void);\nvoid use(void) { (void)&%s; }\n' \
            "$sym" >"$work/newer.c"
        if compile "$n" "$work/newer.c" ||
           ! grep -q "undeclared.*$sym\|$sym.*undeclared" "$work/err"; then
            echo "do not compile, saying it is undeclared" >>"$work/err"
            bad "1.$n: $sym, newer than 1.$n, is declared for CHUTE_TARGET_MINOR=$n"
        else
            hidden=$((hidden + 1))
        fi
    done
    ok "1.$n: the $hidden symbols of later releases hidden"
    n=$((n + 1))
done

# ---- Declarations that are not symbols: minor|name|statement -----------------
cat >"$work/table" <<'EOF'
2|CHUTE_PARAM_CHOICES|(void)CHUTE_PARAM_CHOICES
2|chute_canopy_module|(void)sizeof(chute_canopy_module)
2|canopy|(void)sizeof(((chute_system *)0)->canopy)
2|case_warning|(void)sizeof(((chute_host *)0)->case_warning)
2|chute_case_warningf|(void)&chute_case_warningf
2|CHUTE_OPENING_HAAK|(void)CHUTE_OPENING_HAAK
3|update|(void)sizeof(((chute_plugin *)0)->update)
3|CHUTE_GAS_CONSTANT_AIR|(void)CHUTE_GAS_CONSTANT_AIR
3|CHUTE_REFUSE_KEY|CHUTE_REFUSE_KEY((const chute_host *)0, "k")
3|CHUTE_PLUGIN_SIZE_1_3|(void)CHUTE_PLUGIN_SIZE_1_3
4|CHUTE_DIM_ANGLE|(void)CHUTE_DIM_ANGLE
4|simulation|(void)sizeof(((chute_plugin *)0)->simulation)
4|chute_sim_point|(void)sizeof(chute_sim_point)
4|chute_sim_together|(void)&chute_sim_together
5|ignores|(void)sizeof(((chute_contract *)0)->ignores)
5|v0_used_ms|(void)sizeof(((chute_state *)0)->v0_used_ms)
5|notes|(void)sizeof(((chute_plugin *)0)->notes)
5|chute_param_note|(void)sizeof(chute_param_note)
5|CHUTE_INPUT_SPEED|(void)CHUTE_INPUT_SPEED
5|CHUTE_FIXED_CONTRACT_INPUTS|CHUTE_FIXED_CONTRACT_INPUTS(fn, 0, 0, 0, 0, 0, 0)
6|growth_by|(void)sizeof(((chute_system *)0)->growth_by)
6|event_kind|(void)sizeof(((chute_sim_bodies *)0)->event_kind)
6|pack_airspeed_ms|(void)sizeof(((chute_sim_point *)0)->pack_airspeed_ms)
6|CHUTE_DESIGN_MAX_FINITE|(void)CHUTE_DESIGN_MAX_FINITE
6|chute_fill_clock|(void)sizeof(chute_fill_clock)
6|CHUTE_SIM_EVENT_DISREEF|(void)CHUTE_SIM_EVENT_DISREEF
EOF
while IFS='|' read -r minor name stmt; do
    [ "$minor" -le "$today" ] || continue
    case $stmt in
    CHUTE_FIXED_CONTRACT_INPUTS*) # a definition at file scope, then a use of it
        keep="int (*keep)(void *, chute_contract *)"
        body="$stmt $keep; $keep = fn;" ;;
    *) body="void use(void); void use(void) { $stmt; }" ;;
    esac
    printf '#include <chuteperf/plugin.h>\n%s\n' "$body" >"$work/decl.c"
    if ! compile "$minor" "$work/decl.c"; then
        bad "$name is not declared for CHUTE_TARGET_MINOR=$minor"
    elif [ "$minor" -gt 1 ] &&
         { compile $((minor - 1)) "$work/decl.c" || ! grep -q "$name" "$work/err"; }; then
        echo "compiled for CHUTE_TARGET_MINOR=$((minor - 1)), or failed for another reason" \
            >"$work/err"
        bad "$name (ABI 1.$minor) is declared for 1.$((minor - 1))"
    else
        ok "$name: declared from 1.$minor on, hidden before"
    fi
done <"$work/table"

# ---- A plugin for an older host, loaded ------------------------------------------
cat >"$work/entry.c" <<'EOF'
/* The entry symbol's header of a plugin: its minor, its size, and whether
 * the size is the frozen size of that minor. */
#include <chuteperf/plugin.h>

#include <dlfcn.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    static const size_t frozen[] = {CHUTE_PLUGIN_SIZE_1_0, CHUTE_PLUGIN_SIZE_1_1,
                                    CHUTE_PLUGIN_SIZE_1_1, CHUTE_PLUGIN_SIZE_1_3,
                                    CHUTE_PLUGIN_SIZE_1_4, CHUTE_PLUGIN_SIZE_1_5,
                                    CHUTE_PLUGIN_SIZE_1_5};
    void *h = argc == 2 ? dlopen(argv[1], RTLD_NOW) : NULL;
    const chute_plugin *p = h ? dlsym(h, "chute_plugin_entry_v1") : NULL;
    if (!p || p->hdr.minor >= sizeof frozen / sizeof frozen[0])
        return 1;
    printf("%u %s\n", (unsigned)p->hdr.minor,
           p->hdr.size == frozen[p->hdr.minor] ? "frozen" : "not the frozen size");
    return 0;
}
EOF
# (libchuteperf loaded with it, for the plugins' references to it)
$cc $cflags -I"$inc" "$work/entry.c" -o "$work/entry" -L"$libdir" -Wl,--no-as-needed \
    -lchuteperf -Wl,-rpath,"$libdir" -ldl 2>"$work/err" || bad "the entry reader does not build"

# plugin ID MINOR DIR: build sdk/examples/ID/ID.c for MINOR into DIR/ID.so
plugin() {
    mkdir -p "$3"
    $cc $cflags -fPIC -shared -fvisibility=hidden -DCHUTE_TARGET_MINOR="$2" -I"$inc" \
        "$root/sdk/examples/$1/$1.c" -o "$3/$1.so" -L"$libdir" -lchuteperf -lm 2>"$work/err"
}

# same WHAT DIR ARGS...: chuteperf ARGS with the plugins of DIR and with
# today's examples give the same bytes
same() {
    what=$1
    dir=$2
    shift 2
    CHUTEPERF_PLUGIN_PATH="$dir" "$exe" "$@" >"$work/old.out" 2>"$work/old.err"
    rc_old=$?
    CHUTEPERF_PLUGIN_PATH="$examples" "$exe" "$@" >"$work/new.out" 2>"$work/new.err"
    rc_new=$?
    if [ "$rc_old" -eq 0 ] && [ "$rc_new" -eq 0 ] && test -s "$work/new.out" &&
       cmp -s "$work/old.out" "$work/new.out" && cmp -s "$work/old.err" "$work/new.err"; then
        ok "$what: the same output as today's build"
    else
        diff "$work/old.out" "$work/new.out" >"$work/err"
        cat "$work/old.err" >>"$work/err"
        bad "$what: exit $rc_old (today's $rc_new), or other bytes than today's build"
    fi
}

mortar=$root/sdk/examples/mortar/system.ini
if plugin mortar 4 "$work/m4"; then
    ok "mortar builds with CHUTE_TARGET_MINOR=4 and -Werror"
    [ "$("$work/entry" "$work/m4/mortar.so")" = "4 frozen" ] &&
        ok "mortar for 1.4: minor 4, 1.4's frozen size" ||
        bad "mortar for 1.4: its header says '$("$work/entry" "$work/m4/mortar.so")'"
    same "mortar for 1.4, run" "$work/m4" run "$mortar" --format csv
    same "mortar for 1.4, simulate" "$work/m4" simulate "$mortar" --format csv
    { cat "$mortar"
      printf '[dispersion]\nmortar.ejection_speed = uniform(8 m/s, 14 m/s)\n'
    } >"$work/mc.ini"
    same "mortar for 1.4, montecarlo (update)" "$work/m4" montecarlo "$work/mc.ini" \
        --samples 200 --quiet --format csv
else
    bad "mortar does not build with CHUTE_TARGET_MINOR=4"
fi
if plugin mortar 3 "$work/m3"; then
    echo "built" >"$work/err"
    bad "mortar, which has simulation callbacks (1.4), builds for 1.3"
elif grep -q 'simulation' "$work/err"; then
    ok "mortar for 1.3 fails to compile, at its simulation (ABI 1.4)"
else
    bad "mortar for 1.3 fails to compile, but not at the simulation"
fi
if plugin sail 1 "$work/s1"; then
    ok "sail builds with CHUTE_TARGET_MINOR=1 and -Werror"
    [ "$("$work/entry" "$work/s1/sail.so")" = "1 frozen" ] &&
        ok "sail for 1.1: minor 1, 1.1's frozen size" ||
        bad "sail for 1.1: its header says '$("$work/entry" "$work/s1/sail.so")'"
    same "sail for 1.1, run" "$work/s1" run "$root/sdk/examples/sail/system.ini" --format csv
else
    bad "sail does not build with CHUTE_TARGET_MINOR=1"
fi

# Out of range: refused with the reason.
printf '#include <chuteperf/plugin.h>\n' >"$work/range.c"
for n in 0 $((today + 1)); do
    if compile "$n" "$work/range.c" ||
       ! grep -q 'CHUTE_TARGET_MINOR must be between' "$work/err"; then
        bad "CHUTE_TARGET_MINOR=$n is not refused with the reason"
    else
        ok "CHUTE_TARGET_MINOR=$n refused"
    fi
done

echo "target_minor: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
