#!/bin/sh
# The released headers are frozen: every file of each tests/abi/1.N/ tree is
# the one released, by the checksums in tests/abi/SHA256SUMS (written once,
# when the minor is released, and never rewritten), and no file was added
# to or taken from a released tree.  An edit to a released copy fails here.
#
# usage: frozen.sh REPO_ROOT
set -u
root=$(cd "$1" && pwd) || exit 2
dir=$root/tests/abi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; sed 's/^/     /' "$work/err" | head -20; fail=$((fail + 1)); }
cd "$dir" || exit 2

# Each listed file's checksum.
if sha256sum -c --quiet SHA256SUMS >"$work/out" 2>&1; then
    ok "$(wc -l <SHA256SUMS | tr -d ' ') released files match tests/abi/SHA256SUMS"
else
    grep -v '^sha256sum: WARNING' "$work/out" | sed 's/: FAILED$/: edited after its release/' \
        >"$work/err"
    bad "a released header copy changed (restore it: git checkout -- tests/abi/1.N)"
fi

# The files of the released trees are the listed ones, no more, no fewer.
find 1.* -type f | LC_ALL=C sort >"$work/have"
sed 's/^[0-9a-f]\{64\}  //' SHA256SUMS | LC_ALL=C sort >"$work/listed"
if cmp -s "$work/have" "$work/listed"; then
    ok "the released trees hold exactly the listed files"
else
    {
        LC_ALL=C comm -23 "$work/have" "$work/listed" | sed 's/$/: not in SHA256SUMS/'
        LC_ALL=C comm -13 "$work/have" "$work/listed" | sed 's/$/: listed, missing/'
    } >"$work/err"
    bad "the released trees and SHA256SUMS differ"
fi

# Every released minor is in the manifest, 1.0 up without a gap, and none
# is newer than plugin.h's minor.
minor=$(sed -n 's/^#define CHUTE_ABI_MINOR \([0-9][0-9]*\)$/\1/p' \
    "$root/sdk/include/chuteperf/plugin.h")
: >"$work/err"
n=0
while [ -d "1.$n" ]; do
    grep -q "  1\.$n/" SHA256SUMS || echo "1.$n/ has no checksums" >>"$work/err"
    n=$((n + 1))
done
ls -d 1.* | sed 's,^1\.,,' | while read -r m; do
    [ "$m" -lt "$n" ] 2>/dev/null || echo "1.$m/ after a gap (1.$n/ missing)"
done >>"$work/err"
[ "$n" -gt 0 ] && [ "$((n - 1))" -le "${minor:-0}" ] ||
    echo "released 1.0 to 1.$((n - 1)), but plugin.h's minor is '$minor'" >>"$work/err"
if [ ! -s "$work/err" ]; then
    ok "minors 1.0 to 1.$((n - 1)) released and frozen (plugin.h: 1.$minor)"
else
    bad "the released minors"
fi

echo "abi_frozen: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
