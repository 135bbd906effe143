# The shell tests' preamble: every tests/e2e/*.sh sources it (after setting
# exe, root and work where it has them): the counters, ok and bad, and the
# helpers that run the program, read a CSV and check a refusal.  A test may
# redefine bad to show more (plugin_trust.sh shows stdout too).
pass=0
fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() {
    echo "FAIL $1"
    if [ -n "${work:-}" ] && [ -f "$work/err" ]; then sed 's/^/     err: /' "$work/err" | head -5; fi
    fail=$((fail + 1))
}
# expect WANT_STATUS ARGS...: chuteperf ARGS, stdout to $work/out, stderr to
# $work/err; false (saying why) unless it exits WANT_STATUS
expect() {
    want=$1
    shift
    "$exe" "$@" >"$work/out" 2>"$work/err"
    rc=$?
    drop_closed_form "$work/out"
    if [ "$rc" -eq "$want" ]; then return 0; fi
    echo "     chuteperf $*: exit $rc, want $want; stderr: $(head -c 600 "$work/err")"
    return 1
}
# drop_closed_form FILE: run's and sweep's trailing closed-form columns
# (froude_number ... closed_form_reason, tested in tests/validity.sh) set
# aside, so that the columns before them keep their places
drop_closed_form() {
    if head -n 1 "$1" | grep -q ',closed_form_valid,closed_form_reason$'; then
        awk -F, 'BEGIN { OFS = "," } { NF -= 5; print }' "$1" >"$1.cf" && mv "$1.cf" "$1"
    fi
}
# has out|err PATTERN: $work/out or $work/err holds PATTERN (grep)
has() { grep -q -- "$2" "$work/$1"; }
# col FILE NAME [ROW]: the field of column NAME in row ROW (default 2) of a
# CSV whose fields hold no commas, or NO_COLUMN
col() {
    awk -F, -v name="$2" -v row="${3:-2}" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i }
        NR == row { print (c ? $c : "NO_COLUMN") }' "$1"
}
# rel A B: |A - B| <= 1e-6 |B|
rel() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b != 0 && d <= 1e-6 * (b < 0 ? -b : b)) }'; }
# check_bad NAME SED EXPECTED: $check_base through sed is refused by check
# with exit 2 and the message <file>:EXPECTED
check_bad() {
    sed "$2" "$check_base" >"$work/$1.ini"
    "$exe" check "$work/$1.ini" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$work/$1.ini:$3" "$work/err"; then ok "$1: exit 2, $3"; else bad "$1: exit $rc"; fi
}
