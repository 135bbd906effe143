#!/bin/sh
# Canopy types: `list` shows them in a section of their own, `describe
# canopy:<type>` gives every constant with its source, a type's filling law
# is the one the chain uses (t_f = n D_o / V_s for the types without Haak's
# equation, n the type's or the file's), a constant the literature does not
# give is refused until the file gives it, and the four types of ABI 1.0
# keep their numbers (the goldens hold those).  Canopy modules
# (<type>.canopy.so): found in the plugin path, listed, described and used;
# each defect refused with its reason; a built-in type's id kept.
#
# usage: canopy_types.sh CHUTEPERF REPO_ROOT MODULE_DIR EXAMPLES_DIR
set -u
exe=$1
root=$2
modules=$3
examples=$4
unset CHUTEPERF_PLUGIN_PATH || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad, and the helpers of tests/e2e/lib.sh
. "$root/tests/e2e/lib.sh"
base=$root/tests/conf/base.ini
types="extended_skirt flat_circular hemispherical ringslot extended_skirt_14 conical ringsail ribbon cross annular"

"$exe" list >"$work/out" 2>"$work/err"
sed -n '/^canopy types/,/^$/p' "$work/out" | sed '1d;/^$/d' | awk '{ print $1 }' >"$work/listed"
if [ "$(tr '\n' ' ' <"$work/listed")" = "$types " ] && grep -q '^static_line ' "$work/out"; then
    ok "list: the ten canopy types in a section of their own, after the methods"
else
    bad "list: canopy types $(tr '\n' ' ' <"$work/listed")"
fi

for t in $types; do
    "$exe" describe "canopy:$t" >"$work/out" 2>"$work/err"
    rc=$?
    # every constant is a value with a source, or "not given" with why
    lines=$(grep -cE '^;   (growth exponent j|C_x|fill constant n|typical C_D0|added-mass coefficient k_a|D_p / D_o) +([0-9.]+ +(Knacke 1991|Ibrahim \(1965\))|- +not given: .+)' "$work/out")
    if [ $rc -eq 0 ] && [ "$lines" -eq 6 ] && grep -qx "type = $t" "$work/out" &&
        grep -q '^;   reference area  *S_o' "$work/out"; then
        ok "describe canopy:$t: six constants with sources, the reference area, a template"
    else
        bad "describe canopy:$t: exit $rc, $lines constant lines"
    fi
done
"$exe" describe canopy:flat_circular >"$work/out"
grep -q '^;   C_x  *1.7  *Knacke 1991, Table 5-1$' "$work/out" &&
    grep -q "^;   filling law  *Haak's filling equation with Eqn 18's constants" "$work/out" &&
    ok "describe canopy:flat_circular: C_x 1.7 (Table 5-1), Eqn 18" || bad "flat_circular's constants"
"$exe" describe canopy:conicl >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "unknown canopy type 'conicl' (did you mean 'conical'?): not built in, and no conicl.canopy.so in .*; the built-in types: $(echo $types | sed 's/ /, /g')$" "$work/err" &&
    ok "describe canopy:conicl: exit 2, did you mean 'conical'" || bad "describe of an unknown type"

# system NAME TYPE [EXTRA]: base.ini with that canopy type and extra [canopy] keys
system() {
    awk -v t="$2" -v extra="${3:-}" '/^type = / { print "type = " t; if (extra != "") print extra; next } { print }' \
        "$base" >"$work/$1.ini"
}
# t_f of every case against n D_o / V_s (D_o = 35 ft; CSV in ft/s and s)
law() {
    "$exe" run "$work/$1.ini" --format csv >"$work/out" 2>"$work/err"
    rc=$?
    bad_rows=$(awk -F, -v n="$2" 'NR > 1 { want = n * 35 / $5; d = $8 - want; if (d < 0) d = -d
        if (d > 1e-8 * want || $23 != "") print }' "$work/out" | wc -l)
    rows=$(($(wc -l <"$work/out") - 1))
    if [ $rc -eq 0 ] && [ "$rows" -eq 4 ] && [ "$bad_rows" -eq 0 ]; then
        ok "$1: t_f = $2 D_o / V_s in all $rows cases"
    else
        bad "$1: exit $rc, $bad_rows of $rows cases off n D_o / V_s with n = $2"
    fi
}
system ringsail ringsail
law ringsail 7
system cross cross
law cross 11.7
system ribbon_given ribbon "fill_constant = 9.5"
law ribbon_given 9.5

# A constant the literature does not give: refused until the file gives it.
system conical conical
"$exe" check "$work/conical.ini" >"$work/out" 2>"$work/err"
rc=$?
cp "$work/err" "$work/conical.err"
[ $rc -eq 2 ] && grep -q "the canopy type gives no fill constant n for its filling law t_f = n D_o / V_s: give \[canopy\] fill_constant" "$work/err" &&
    ok "conical without fill_constant: exit 2, says which constant" || bad "conical without n"
system conical_given conical "fill_constant = 6"
law conical_given 6
"$exe" run "$work/conical_given.ini" --format json >"$work/out" 2>"$work/err"
grep -q '"canopy": {"type": "conical"' "$work/out" && grep -q '"fill_constant": {"value": 6.0' "$work/out" &&
    ok "JSON: the canopy type by its id and the constant the file gives" || bad "JSON parameters"
"$exe" run "$work/ringsail.ini" --format json >"$work/out" 2>"$work/err"
grep -q '"fill_constant": {"value": 7.0' "$work/out" &&
    "$exe" run "$base" --format json >"$work/out" 2>"$work/err" && grep -q '"fill_constant": null' "$work/out" &&
    ok "JSON: the fill constant as used (the type's 7 for ringsail; none for Eqn 3)" || bad "JSON resolved n"

# A fill constant where the type's law has none: refused at its line; out
# of range: refused, file:line.
system n_haak flat_circular "fill_constant = 8"
"$exe" check "$work/n_haak.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "n_haak.ini:13: \[canopy\] 'fill_constant': canopy type 'flat_circular' fills by Haak's filling equation, which has no fill constant" "$work/err" &&
    ok "flat_circular with fill_constant: exit 2 at its line" || bad "fill_constant for a Haak type"
system n_high ringsail "fill_constant = 31"
"$exe" check "$work/n_high.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "n_high.ini:13: \[canopy\] 'fill_constant': '31' is above the maximum 30" "$work/err" &&
    ok "fill_constant = 31: exit 2, file:line, above the maximum" || bad "fill_constant out of range"
system cx_given flat_circular "cx = 1.6"
"$exe" run "$work/cx_given.ini" --format json >"$work/out" 2>"$work/err" &&
    grep -q '"cx": {"value": 1.6, "unit": ""}' "$work/out" &&
    ok "cx in [canopy]: accepted, the JSON's parameters show it" || bad "cx"
# The refusal of a type without n points at the type's line (12), not the chain's.
grep -q "conical.ini:12: stage 'inflation' refused the system: \[canopy\] 'type'" "$work/conical.err" &&
    ok "conical without fill_constant: the message points at the line of type" || bad "conical: line"

# A type of no finite-mass law, under finite mass: refused as before.
system ringslot_finite ringslot
"$exe" check "$work/ringslot_finite.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "no finite-mass filling equation for a ringslot canopy" "$work/err" &&
    ok "ringslot under finite mass: refused" || bad "ringslot under finite mass"

# ---- Canopy modules ----------------------------------------------------------
# The SDK's example: listed as a module, described, used by its system file;
# without the file's fill constant (the module gives none) refused, naming it.
export CHUTEPERF_PLUGIN_PATH="$examples"
"$exe" list >"$work/out" 2>"$work/err"
grep -q '^triconical  *module  *triconical (solid cloth)' "$work/out" &&
    ok "list: the example module in the canopy types' section" || bad "list: example module"
"$exe" describe canopy:triconical >"$work/out" 2>"$work/err" &&
    grep -q '^;   C_x  *1.8  *Knacke 1991, Table 5-1$' "$work/out" &&
    grep -q '^;   fill constant n  *-  *not given: Knacke 1991 gives no fill constant' "$work/out" &&
    ok "describe canopy:triconical: the module's constants and sources" || bad "describe module"
tri=$root/sdk/examples/triconical/system.ini
"$exe" run "$tri" --format csv >"$work/out" 2>"$work/err" &&
    [ "$(wc -l <"$work/out")" -eq 2 ] &&
    "$exe" run "$tri" --format json >"$work/json" 2>"$work/err" &&
    grep -q '"type": "triconical"' "$work/json" &&
    ok "the example's system file runs with the module" || bad "run with the module"
# Its t_f is n D_o / V_s with the file's n = 10: 10 x 28 ft / V_s.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "v_s_fts") v = i; if ($i == "t_f_s") t = i } }
         NR == 2 { d = $t - 10 * 28 / $v; exit !(d < 1e-6 && d > -1e-6) }' "$work/out" &&
    ok "the module's law: t_f = 10 x 28 ft / V_s" || bad "module law: $(cat "$work/out")"
grep -v '^fill_constant' "$tri" >"$work/tri_no_n.ini"
"$exe" check "$work/tri_no_n.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "tri_no_n.ini:18: .*'type': the canopy type gives no fill constant n" "$work/err" &&
    ok "the module's n not given and none in the file: exit 2 at the type's line" || bad "module n"
sed 's/^type = triconical/type = triconicl/' "$tri" >"$work/tri_typo.ini"
"$exe" check "$work/tri_typo.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "tri_typo.ini:18: \[canopy\] 'type': unknown canopy type 'triconicl' (did you mean 'triconical'?): not built in, and no triconicl.canopy.so in $examples" "$work/err" &&
    ok "a misspelt module type: exit 2, file:line, did you mean" || bad "type typo"
sed 's|^type = triconical|type = ../triconical|' "$tri" >"$work/tri_path.ini"
"$exe" check "$work/tri_path.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "tri_path.ini:18: \[canopy\] 'type': '../triconical' is not a canopy type: a type is 1 to 64 characters of \[a-z0-9_\], never a path" "$work/err" &&
    ok "a path as the type: refused" || bad "type path"

# Test modules, one defect each: refused by describe (exit 2) and by `list`
# (marked refused, with the reason), never used.
export CHUTEPERF_PLUGIN_PATH="$modules"
refused() { # name expected-reason
    "$exe" describe "canopy:$1" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$work/out" ] && grep -qF -- "$2" "$work/err"; then
        ok "module $1 refused: $2"
    else
        bad "module $1: exit $rc"
    fi
}
refused copy_model "CHUTE_FILL_HAAK takes one of libchuteperf's models (&chute_filling_eqn3, &chute_filling_eqn18), not a copy"
refused haak_null "CHUTE_FILL_HAAK takes one of libchuteperf's models (&chute_filling_eqn3, &chute_filling_eqn18), and its filling is NULL"
refused law_unknown "its filling law 7 is not one of chute_fill_law"
refused bad_cx "its constant 'cx' is 0.5, outside [1, 5] (the range of [canopy] cx)"
refused low_growth "its constant 'growth_exponent' is 0.05, outside [0.1, 12] (the range of [canopy] growth_exponent)"
refused low_cd0 "its constant 'cd0' is 0.005, outside [0.01, 3] (the range of [canopy] drag_coefficient)"
refused old_constants "its constants' header says ABI 1.1"
refused no_source "the source of its constant 'cx' is NULL"
refused other_constants "its constants are for 'someone_else', not 'other_constants'"
refused method_symbol "is not a chuteperf canopy module: no symbol 'chute_canopy_entry_v1'"
refused renamed "declares the id 'good_module'; a canopy module's id must match its file name"
"$exe" describe canopy:flat_circular >"$work/out" 2>"$work/err" &&
    grep -q "^;   C_x  *1.7 " "$work/out" &&
    ok "a module file named flat_circular.canopy.so does not replace the built-in type" ||
    bad "built-in id kept"
"$exe" list >"$work/out" 2>"$work/err"
grep -q "^good_module  *module " "$work/out" && grep -q "^haak_module  *module " "$work/out" &&
    grep -q "^copy_model  *refused  *'$modules/copy_model.canopy.so': CHUTE_FILL_HAAK" "$work/out" &&
    grep -q "^flat_circular  *refused .*the canopy type 'flat_circular' is built in" "$work/out" &&
    ok "list: good modules, and each bad one refused with its reason" || bad "list modules"
# A good module with Haak's Eqn 18: the same numbers as flat_circular.
system haak_module haak_module
system haak_builtin flat_circular
"$exe" run "$work/haak_module.ini" --format csv >"$work/a" 2>"$work/err" &&
    "$exe" run "$work/haak_builtin.ini" --format csv >"$work/b" 2>>"$work/err" &&
    cut -d, -f2-21 "$work/a" >"$work/a2" && cut -d, -f2-21 "$work/b" >"$work/b2" &&
    cmp -s "$work/a2" "$work/b2" &&
    ok "a module selecting Eqn 18 gives flat_circular's numbers" || bad "haak module numbers"
# A module of minor 1.2 is found only in the plugin path: without it, unknown.
unset CHUTEPERF_PLUGIN_PATH
"$exe" check "$work/haak_module.ini" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "unknown canopy type 'haak_module'" "$work/err" &&
    ok "a module outside the search path: unknown type, exit 2" || bad "module not in path"

echo "canopy: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
