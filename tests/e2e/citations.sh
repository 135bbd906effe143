#!/bin/sh
# Every source is cited with one year: each author of the literature the
# program and its documents cite ("Knacke 1991", "Haak (1966)") and each
# report number ("NWC TP 6575, 1991", "AFFDL-TR-66-103 (1966)") with one year
# everywhere in the README, docs/, the sources, the system files and the
# tests with their goldens (the released headers of tests/abi/ aside, which
# are never edited).  Knacke's
# manual, NWC TP 6575, is of 1991 (its reprint of 1992 is not cited).
#
# usage: citations.sh REPO_ROOT
set -u
root=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
cd "$root" || exit 1
files="README.md docs host plugins sdk/include sdk/src sdk/examples conf scripts tests/conf tests/*.sh tests/*.c tests/golden"
# AUTHOR YEAR, AUTHOR (YEAR, AUTHOR, YEAR
# shellcheck disable=SC2086
grep -rhoE '\b(Haak|Knacke|Pflanz|Ludtke|Wolf|Ibrahim|Guglieri|McCarty|Potvin|Heinrich|Lingard|Ewing|Cockrell|Peterson|Doherr)\b,? \(?(1[89][0-9]{2}|20[0-9]{2})\b' \
    $files 2>/dev/null | sed -E 's/[(),]//g; s/  */ /g' | sort -u >"$work/authors"
# REPORT-NUMBER, YEAR or REPORT-NUMBER (YEAR)
# shellcheck disable=SC2086
grep -rhoE '\b[A-Z]{2,}[A-Z-]*( TP| TR| TM)?[ -][0-9][0-9A-Z-]*\)?,? \(?(1[89][0-9]{2}|20[0-9]{2})\b' \
    $files 2>/dev/null | sed -E 's/[(),]//g; s/  */ /g' | sort -u >"$work/reports"
for kind in authors reports; do
    # the name without its year; a name with two years is cited two ways
    sed -E 's/ [0-9]{4}$//' "$work/$kind" | sort | uniq -d >"$work/$kind.twice"
    if [ -s "$work/$kind" ] && [ ! -s "$work/$kind.twice" ]; then
        echo "ok   the $kind cited, each with one year: $(tr '\n' ';' <"$work/$kind")"
        pass=$((pass + 1))
    else
        for n in $(tr ' ' '_' <"$work/$kind.twice"); do
            n=$(echo "$n" | tr '_' ' ')
            echo "FAIL '$n' is cited with several years: $(grep -F "$n " "$work/$kind" | tr '\n' ';')"
            grep -rnE "\b$n\b,? \(?(1[89]|20)[0-9]{2}" $files 2>/dev/null | sed 's/^/     /' | head -10
        done
        [ -s "$work/$kind" ] || echo "FAIL no $kind found: the test looks in the wrong place"
        fail=$((fail + 1))
    fi
done
echo "citations: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
