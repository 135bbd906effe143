#!/bin/sh
# The plugin author's path stays short (issue 25, item 4): plugin.h, the
# entry point, under 150 lines; the smallest shipped plugin, free_fall,
# and every SDK example under 80 lines of code (scripts/code_lines.awk:
# blank and comment-only lines not counted).
#
# usage: sdk_author_path.sh REPO_ROOT
set -u
root=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
: >"$work/err"
lines=$(wc -l <"$root/sdk/include/chuteperf/plugin.h")
[ "$lines" -lt 150 ] && ok "plugin.h: $lines lines" || bad "plugin.h: $lines lines, not under 150"
for src in "$root/plugins/free_fall/free_fall.c" "$root"/sdk/examples/*/*.c; do
    n=$(awk -f "$root/scripts/code_lines.awk" "$src")
    if [ "$n" -gt 0 ] && [ "$n" -lt 80 ]; then
        ok "${src#"$root"/}: $n lines of code"
    else
        bad "${src#"$root"/}: $n lines of code, not under 80"
    fi
done
# The counter itself, on a file whose count is known: 3 lines of code.
printf '/* a\n * b */\n\nint a; /* c */\n// d\nchar *s = "/* e */";\n  /* f */ int g;\n' \
    >"$work/known.c"
n=$(awk -f "$root/scripts/code_lines.awk" "$work/known.c")
[ "$n" -eq 3 ] && ok "the counter counts 3 in a file of 3" || bad "the counter counts $n, not 3"
echo "author_path: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
