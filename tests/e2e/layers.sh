#!/bin/sh
# host/ by layer (host/README.md): a file includes headers of its own folder
# and of the folders below it, never above, so no circle can run between
# folders.  The order, top down: cli output engine system plugins stages
# base.  The built-in stages see only the SDK; base sees only libc.  The
# arrows that still run up are listed below with what they are for: the
# test fails on any other, and on a listed one that is gone (strike it).
#
# usage: layers.sh REPO_ROOT
set -u
root=$1
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
cd "$root/host" || exit 1
order="cli output engine system plugins stages base"
rank() {
    n=0
    for l in $order; do
        [ "$l" = "$1" ] && { echo $n; return; }
        n=$((n + 1))
    done
    echo -1
}
# FILE -> HEADER: the up-arrows left to remove (issue 25)
known=""
seen=""
for f in */*.c */*.h; do
    layer=${f%%/*}
    own=$(rank "$layer")
    if [ "$own" -lt 0 ]; then
        echo "FAIL $f: folder '$layer' is no layer of host/README.md"
        fail=$((fail + 1))
        continue
    fi
    for inc in $(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f"); do
        case $inc in
        chuteperf/*) [ "$layer" = base ] && { echo "FAIL $f: base/ includes the SDK ($inc)"; fail=$((fail + 1)); }
            continue ;;
        */*) to=${inc%%/*} ;;
        *) echo "FAIL $f: #include \"$inc\" names no layer folder"; fail=$((fail + 1)); continue ;;
        esac
        r=$(rank "$to")
        if [ "$r" -lt 0 ]; then
            echo "FAIL $f: #include \"$inc\": '$to' is no layer"
            fail=$((fail + 1))
        elif [ "$r" -lt "$own" ]; then
            if printf '%s\n' "$known" | grep -qxF "$f -> $inc"; then
                seen="$seen
$f -> $inc"
            else
                echo "FAIL $f (layer $layer) includes $inc, a layer above it"
                fail=$((fail + 1))
            fi
        elif [ "$layer" = stages ] && [ "$to" != stages ]; then
            echo "FAIL $f: a built-in stage includes $inc (stages see only the SDK)"
            fail=$((fail + 1))
        fi
    done
done
printf '%s\n' "$known" | while IFS= read -r k; do
    printf '%s\n' "$seen" | grep -qxF "$k" || echo "FAIL the listed up-arrow '$k' is gone: strike it from tests/e2e/layers.sh"
done >"${TMPDIR:-/tmp}/layers.$$"
if [ -s "${TMPDIR:-/tmp}/layers.$$" ]; then
    cat "${TMPDIR:-/tmp}/layers.$$"
    fail=$((fail + 1))
fi
rm -f "${TMPDIR:-/tmp}/layers.$$"
[ "$fail" -eq 0 ] && { echo "ok   every include of host/ runs down the layers (or is a listed up-arrow)"; pass=1; }
echo "layers: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
