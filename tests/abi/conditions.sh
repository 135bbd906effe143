#!/bin/sh
# A stage cannot write the case conditions: tests/abi/conditions.c compiles
# when it only reads them and fails to compile, naming the field, when it
# writes one.
#
# usage: conditions.sh CC SDK_INCLUDE_DIR SOURCE
set -u
cc=$1
inc=$2
src=$3
out=$(mktemp)
trap 'rm -f "$out"' EXIT
if ! "$cc" -std=c11 -Wall -Werror -fsyntax-only -I "$inc" "$src" 2>"$out"; then
    echo "FAIL reading the conditions does not compile:"; cat "$out"; exit 1
fi
if "$cc" -std=c11 -fsyntax-only -DWRITE_CONDITIONS -I "$inc" "$src" 2>"$out"; then
    echo "FAIL writing st->v0_ms compiles: the conditions are not read-only"; exit 1
fi
if ! grep -q "v0_ms" "$out" || ! grep -qi "read-only\|const" "$out"; then
    echo "FAIL the compiler refused for another reason:"; cat "$out"; exit 1
fi
echo "ok   st->v0_ms = 1.0 does not compile: $(grep -i 'read-only\|const' "$out" | head -n 1)"
echo "conditions: 2 passed, 0 failed"
