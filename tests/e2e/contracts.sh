#!/bin/sh
# A stage's contract is what it does, and the host's services are used only
# where plugin.h says (tests/plugins/liar.c, one misuse per mode): a lie or
# a misuse fails the system at `check` (exit 2, file:line) or the case at
# `run` (exit 1, the stage named, no numbers), never passes as a result.
#
# usage: contracts.sh CHUTEPERF REPO_ROOT LIAR_PLUGIN_DIR:BROKEN_PLUGIN_DIR
set -u
exe=$1
root=$2
export CHUTEPERF_PLUGIN_PATH=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
base=$root/tests/conf/base.ini

# system NAME CHAIN [MODE] [EXTRA]: base.ini with the chain, [liar] mode, extra lines
system() {
    sed "s/^chain = .*/chain = $2/" "$base" >"$work/$1.ini"
    [ -n "${3:-}" ] && printf '[%s]\nmode = %s\n' "${5:-liar}" "$3" >>"$work/$1.ini"
    [ -n "${4:-}" ] && printf '%b' "$4" >>"$work/$1.ini"
    :
}
# refused NAME MESSAGE: check exits 2 with the message, nothing on stdout
refused() {
    "$exe" check "$work/$1.ini" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$work/out" ] && grep -qF -- "$2" "$work/err"; then
        ok "$1: refused: $(cat "$work/err")"
    else
        bad "$1: check exit $rc, want 2 and '$2'"
    fi
}
# fails NAME MESSAGE: check passes, every case of run fails with the message
fails() {
    "$exe" check "$work/$1.ini" >/dev/null 2>"$work/err" || { bad "$1: check refused it"; return; }
    "$exe" run "$work/$1.ini" --format csv >"$work/out" 2>"$work/err"
    rc=$?
    rows=$(($(wc -l <"$work/out") - 1))
    failed=$(grep -cF -- "$2" "$work/out")
    if [ $rc -eq 1 ] && [ "$rows" -gt 0 ] && [ "$failed" -eq "$rows" ]; then
        ok "$1: all $rows cases fail: $2"
    else
        bad "$1: run exit $rc, $failed of $rows rows carry '$2'"
    fi
}

c="static_line, inflation, liar, descent"
system honest "$c" honest '[strength]\ndesign_factor = 1.5\nlink_strength = 3000 lbf\n'
"$exe" run "$work/honest.ini" --format csv >"$work/out" 2>"$work/err" &&
    head -n 1 "$work/out" | grep -q ',liar_load_lbf,margin_liar_load,froude_number,' && ok "honest: runs" || bad "honest"
# a case that fails after a stage set its declared result prints none of
# it: a failed case's row has no numbers but the conditions
system failed_after "static_line, inflation, liar, run_error, descent" honest \
    '[strength]\ndesign_factor = 1.5\nlink_strength = 3000 lbf\n'
"$exe" run "$work/failed_after.ini" --format csv >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && [ "$(col "$work/out" liar_load_lbf)" = "" ] &&
    [ "$(col "$work/out" margin_liar_load)" = "" ] && [ "$(col "$work/out" f_o_lbf)" = "" ] &&
    grep -q "deliberate failure" "$work/out" &&
    ok "a case failed after a stage set its result: no result in its row" ||
    bad "failed after a declared result: $(head -c 400 "$work/out")"
# the same where the case fails after its chain ran (the drift: a wind that
# does not reach --altitudes): its row has no declared result either
system drift_fail "$c" honest \
    '[strength]\ndesign_factor = 1.5\nlink_strength = 3000 lbf\n[wind]\naltitudes = 0 ft, 15000 ft\nspeeds = 5 kt, 10 kt\nfrom = 0 deg, 10 deg\n'
sed -i 's/^height_above_ground = 1500 ft/height_above_ground = 1500 ft\nheading = 0 deg/' "$work/drift_fail.ini"
"$exe" run "$work/drift_fail.ini" --altitudes '6500 ft, 16000 ft' --format csv >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && [ "$(col "$work/out" liar_load_lbf 2)" != "" ] && [ "$(col "$work/out" liar_load_lbf 4)" = "" ] &&
    [ "$(col "$work/out" f_o_lbf 4)" = "" ] && [ "$(col "$work/out" downrange_ft 4)" = "" ] &&
    grep -q "the drift: no wind at" "$work/out" &&
    ok "a case failed by its drift: no result in its row, the case before it whole" ||
    bad "failed by its drift: $(head -c 600 "$work/out")"
system built "$c" name_built_at_run_time
"$exe" check "$work/built.ini" >/dev/null 2>"$work/err" && ok "a name in a local buffer is copied: accepted" ||
    bad "name built at run time"

# Contracts that lie: found as the case runs.
system provides_lie "$c" provides_lie
fails provides_lie "liar: the stage's contract says it computes V_e, t_T, but it did not"
system leaves_lie "static_line, inflation, liar" leaves_lie
fails leaves_lie "liar: the stage's contract says it leaves the landing (the load on the ground), but it left full open"
system regress "$c" regress
fails regress "liar: the stage left the case at phase 2, back before where it started, after full open"
# A stage without a contract is checked as the next ones run.
system nc_regress "static_line, inflation, liar_nc, descent" regress "" liar_nc
fails nc_regress "liar_nc: the stage left the case at phase 2, back before where it started"
system nc_before "static_line, liar_nc, descent" honest "" liar_nc
fails nc_before "descent: the stage starts from full open, and the case is at line stretch"

# Contracts that cannot be: refused before any case.
system accepts_none "$c" accepts_none
refused accepts_none "stage 'liar' states a contract that accepts no phase"
system accepts_garbage "$c" accepts_garbage
refused accepts_garbage "stage 'liar' states a contract that accepts phases that do not exist"
system leaves_garbage "$c" leaves_garbage
refused leaves_garbage "stage 'liar' states a contract that leaves a phase that does not exist"
system leaves_before "$c" leaves_before
refused leaves_before "leaves a phase before one it starts from"
system accepts_landed "static_line, inflation, liar" accepts_landed
refused accepts_landed "'liar' cannot follow 'inflation': it starts from the landing (the load on the ground), and 'inflation' leaves full open"
system contract_fails "$c" contract_fails
n=$(grep -n '^chain' "$work/contract_fails.ini" | cut -d: -f1)
refused contract_fails "contract_fails.ini:$n: stage 'liar': its contract callback failed (status 1)"

# Host services where plugin.h does not allow them.
system declare_in_run "$c" declare_in_run
fails declare_in_run "liar: declare_result called outside create"
system declare_in_contract "$c" declare_in_contract
refused declare_in_contract "stage 'liar': declare_result called outside create"
system set_in_create "$c" set_in_create
refused set_in_create "stage 'liar' refused the system: set_result called outside run"
system set_bad_handle "$c" set_bad_handle
fails set_bad_handle "liar: set_result with handle -1, which is not one of its declared results"
system set_other "static_line, inflation, liar, liar_twin, descent" set_other
fails set_other "liar: set_result with handle 1, which is not one of its declared results"
system set_past_end "$c" set_past_end
fails set_past_end "liar: set_result with handle 1, which is not one of its declared results"
system refuse_in_run "$c" refuse_in_run
fails refuse_in_run "liar: refuse_key called outside create"
system refuse_unknown "$c" refuse_unknown
n=$(grep -n '^\[liar\]' "$work/refuse_unknown.ini" | cut -d: -f1)
refused refuse_unknown "refuse_unknown.ini:$n: stage 'liar' refused the system: refused on purpose"

# Names that would make two columns or keys one, members that are the host's.
system name_reserved "$c" name_reserved
refused name_reserved "result 'file': the name is one of the output's own columns or keys"
system name_system "$c" name_system
refused name_system "result 'system': the name is one of the output's own columns or keys"
system name_suffix "$c" name_suffix
refused name_suffix "result 'peak_lbf': the name ends in a unit suffix of the CSV's columns"
system dim_count "$c" dim_count
refused dim_count "result 'liar_load': unknown dimension 8"
system name_margin "$c" name_margin
refused name_margin "result 'margin_f_o': the name begins like a margin's column"
system name_long "$c" name_long
refused name_long "a declared result's name is too long"
system symbol_long "$c" symbol_long
refused symbol_long "result 'liar_load': its symbol is too long (at most 16 bytes)"
system member_riser "$c" member_riser
refused member_riser "result 'liar_load': the member 'riser' is one the host's own [strength] keys name"
system member_bogus "$c" member_bogus
refused member_bogus "result 'liar_load': member 77 is not a chute_member"

system help_escape "$c" help_escape
refused help_escape "result 'liar_load': its help is not UTF-8 text without control characters"
# A symbol of one character is the table's heading.
system symbol_one "$c" symbol_one
"$exe" run "$work/symbol_one.ini" >"$work/out" 2>"$work/err" && grep -q "F_o lbf *L lbf" "$work/out" &&
    ok "symbol_one: the table's heading is 'L lbf'" || bad "symbol_one: heading"
# err may be NULL: the host still says why.
system no_buffer "$c" no_buffer
refused no_buffer "result 'file': the name is one of the output's own columns or keys"

echo "contracts: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
