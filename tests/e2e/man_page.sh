#!/bin/sh
# The man page documents every command and every option the program's
# --help lists, and formats without warnings where groff is installed.
#
# usage: man_page.sh CHUTEPERF MANPAGE
set -u
exe=$1
page=$2
# the counters, ok and bad (tests/e2e/lib.sh)
. "$(dirname "$0")/lib.sh"
# The man page's text with roff's escaped hyphens plain.
text=$(sed 's/\\-/-/g' "$page")
for cmd in run check list describe timeline plot; do
    if printf '%s' "$text" | grep -q "^\.B.* $cmd\b\|^\.B $cmd\b\|^\.BI \"*$cmd\b\|^\.BI \" *$cmd\b\|^\.B $cmd$"; then
        pass=$((pass + 1))
    else
        echo "FAIL the man page does not document the command '$cmd'"; fail=$((fail + 1))
    fi
done
# Every option of --help.
for opt in $("$exe" --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    if printf '%s' "$text" | grep -q -- "$opt"; then
        pass=$((pass + 1))
    else
        echo "FAIL the man page does not document $opt"; fail=$((fail + 1))
    fi
done
# Every host section of describe.
for section in system conditions load canopy lines strength; do
    if printf '%s' "$text" | grep -q "^\.B \[$section\]"; then
        pass=$((pass + 1))
    else
        echo "FAIL the man page does not document [$section]"; fail=$((fail + 1))
    fi
done
# The page's version is the program's (one version number).
version=$("$exe" --version | sed -n 's/^chuteperf \([0-9.]*\) .*/\1/p')
if [ -n "$version" ] && grep -q "^\.TH CHUTEPERF 1 .* \"chuteperf $version\"" "$page" &&
   ! grep -q '@[A-Z_]*@' "$page"; then
    pass=$((pass + 1))
else
    echo "FAIL the man page's .TH does not carry the version $version"; fail=$((fail + 1))
fi
if command -v groff >/dev/null 2>&1; then
    warnings=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
    if [ -z "$warnings" ]; then pass=$((pass + 1)); else echo "FAIL groff: $warnings"; fail=$((fail + 1)); fi
fi
echo "man: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
