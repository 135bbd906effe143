#!/bin/sh
# No function over 100 lines and no source file over 1,000 lines in host/,
# sdk/src/ and plugins/ (issue 25: a reader sees a function's steps on a
# screen or two, a file holds one job).  A function is counted from the line
# of its name to its closing brace, in the project's style: the function's
# opening and closing braces at the start of a line.
#
# usage: sizes.sh REPO_ROOT
set -u
root=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
cd "$root" || exit 1
max_function=100
max_file=1000
files=$(find host sdk/src plugins -name '*.c' | sort)
[ -n "$files" ] || { echo "FAIL no sources under $root"; exit 1; }
# file:line name length, each function
awk '
FNR == 1 { inside = 0; sigline = 0 }
!inside && /^[A-Za-z_].*\(/ && !/;[ \t]*$/ && !/^#/ { sig = $0; sigline = FNR }
!inside && /^\{/ {
    inside = 1; start = sigline ? sigline : FNR
    name = sig; sub(/\(.*/, "", name); n = split(name, a, /[ *]+/); name = a[n]
}
inside && /^\}/ { inside = 0; print FILENAME ":" start " " name " " FNR - start + 1; sigline = 0 }
' $files >"$work/functions"
n=$(wc -l <"$work/functions")
[ "$n" -gt 100 ] && ok "$n functions found" || bad "only $n functions found: the reader of the sources is broken"
awk -v max=$max_function '$3 > max' "$work/functions" >"$work/long"
if [ -s "$work/long" ]; then
    bad "functions over $max_function lines:"
    sed 's/^/     /' "$work/long"
else
    ok "no function over $max_function lines"
fi
for f in $files $(find host sdk/src plugins -name '*.h' | sort); do
    lines=$(wc -l <"$f")
    [ "$lines" -le $max_file ] || bad "$f: $lines lines, over $max_file"
done
[ "$fail" -eq 0 ] && ok "no source file over $max_file lines"
echo "sizes: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
